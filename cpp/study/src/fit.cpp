#include "microimpact/study/fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact::study {
namespace {

// Parameter vectors drawn for the band, and the points of its fine grid.
constexpr int band_samples = 200;
constexpr int curve_points = 121;

// The free keys of `free` with the bounds given for them, else their defaults.
std::vector<FreeKey> bounded_keys(const Case& c, const std::vector<std::string>& free,
                                  const std::vector<KeyBounds>& bounds, const ArgumentNames& names) {
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        const std::string& key = bounds[i].key;
        for (std::size_t j = 0; j < i; ++j)
            if (bounds[j].key == key) throw FitInputError(FitInputError::Input::bounds, one_line(key), "given twice");
        if (std::find(free.begin(), free.end(), key) == free.end())
            throw FitInputError(FitInputError::Input::bounds, one_line(key),
                                fmt::format("not a free key (name it in {})", names.name("free")));
    }
    std::vector<FreeKey> keys;
    for (const std::string& name : free) {
        if (name.empty()) throw FitInputError(FitInputError::Input::free_keys, "", "an empty key name (KEY[,KEY...])");
        const auto b = std::find_if(bounds.begin(), bounds.end(), [&](const KeyBounds& x) { return x.key == name; });
        if (b == bounds.end()) keys.push_back(default_free_key(c, name));
        else keys.push_back({name, b->lo, b->hi, fit_scale(name).value_or(KeyScale::linear)});
    }
    validate_free_keys(c, keys);
    return keys;
}

}  // namespace

int starts_argument(const GivenInteger& starts, const ArgumentNames& names) {
    return static_cast<int>(integer_argument(starts, 1, 1000, names.name("starts")));
}

int max_iterations_argument(const GivenInteger& max_iterations, const ArgumentNames& names) {
    return static_cast<int>(integer_argument(max_iterations, 1, 100000, names.name("max_iterations")));
}

std::uint64_t fit_seed_argument(const GivenInteger& seed, const ArgumentNames& names) {
    constexpr auto most = static_cast<long long>(max_fit_seed);
    return static_cast<std::uint64_t>(integer_argument(seed, 0, most, names.name("seed")));
}

std::vector<FreeKey> free_keys_argument(const Case& c, const std::vector<std::string>& free,
                                        const std::vector<KeyBounds>& bounds, const ArgumentNames& names) {
    try {
        return bounded_keys(c, free, bounds, names);
    } catch (const FitInputError& e) {
        if (e.input == FitInputError::Input::data) throw;
        const std::string name = names.name(e.input == FitInputError::Input::bounds ? "bounds" : "free");
        throw InputError(fmt::format("{}: {}{}", name, e.key.empty() ? "" : e.key + ": ", e.what()));
    }
}

bool binned_sigma_argument(const std::string& sigma, const ArgumentNames& names) {
    if (!sigma.empty() && sigma != "binned")
        throw InputError(fmt::format("{0}: \"{1}\": expected binned (without {0}: the data's sigma column, else one "
                                     "pooled estimate)",
                                     names.name("sigma"), one_line(sigma)));
    return !sigma.empty();
}

void check_fit_data(const Material& mat, const CorData& data, std::size_t free_keys, const std::string& source) {
    if (data.v0.size() <= free_keys)
        throw InputError(fmt::format("{}: {} data points for {} free keys: at least {} are needed", source,
                                     data.v0.size(), free_keys, free_keys + 1));
    for (const double v0 : data.v0) try {
            check_velocity(mat, v0, "v0");
        } catch (const ParameterError& e) {
            throw input_error(e, source);
        }
}

FitResult fit_search(const Case& c, const CorData& data, const std::vector<FreeKey>& keys, const FitOptions& options,
                     const std::string& source) {
    try {
        return fit_cor(c, data, keys, options);
    } catch (const FitStartError& e) {
        throw InputError(fmt::format("{}: {}", source, e.what()));
    } catch (const FitInputError& e) {  // sigma binned on data it cannot bin
        throw InputError(fmt::format("{}: {}{}", source, e.key.empty() ? "" : e.key + ": ", e.what()));
    }
}

FitBand fit_curve(const FitResult& fit, const CorData& data, const FitOptions& f) {
    const auto [lo, hi] = std::minmax_element(data.v0.begin(), data.v0.end());
    for (const double widen : {2.0, 1.0}) {
        std::vector<double> v0s;
        const double a = std::log(*lo / widen), b = std::log(*hi * widen);
        for (int k = 0; k < curve_points; ++k) v0s.push_back(std::exp(a + (b - a) * k / (curve_points - 1)));
        try {
            return fit_band(fit, v0s, band_samples, f.seed, f.integrator, f.jobs);
        } catch (const std::invalid_argument&) {
            if (widen == 1.0) throw;
        }
    }
    throw std::logic_error("fit_curve: unreachable");
}

}  // namespace microimpact::study
