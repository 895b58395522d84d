// The samples of a scatter (docs/model.md section 11.1): the distributions, their text form,
// and the draws from one GSL generator with truncation of the invalid ones.
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {
namespace {

std::string percent(std::int64_t part, std::int64_t whole) {
    std::array<char, 32> buf{};
    const double x = 100.0 * static_cast<double>(part) / static_cast<double>(whole);
    return {buf.data(), std::to_chars(buf.data(), buf.data() + buf.size(), x, std::chars_format::fixed, 1).ptr};
}

// The message of a refusal held as an exception_ptr.
std::string what_of(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const std::exception& x) {
        return x.what();
    }
}

// The keys a scatter may vary, for the messages.
std::string real_keys() {
    std::string s;
    for (const CaseKey& k : case_keys())
        if (is_real_key(k) && !is_oblique_key(k) && k.name != "v_min" && k.name != "v_max" && k.name != "v0")
            s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}

struct Form {
    Distribution distribution;
    std::string_view name, first, second;  // the parameters' names in messages
};
constexpr std::array<Form, 3> forms{{{Distribution::normal, "normal", "MEAN", "SD"},
                                     {Distribution::lognormal, "lognormal", "MEDIAN", "SIGMA"},
                                     {Distribution::uniform, "uniform", "LO", "HI"}}};
const Form& form_of(Distribution d) {
    for (const Form& f : forms)
        if (f.distribution == d) return f;
    return forms[0];
}

double parse_number(std::string_view text, std::string_view name) {
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        throw ScatterError(std::string(name) + ": not a number: \"" + std::string(text) + "\"");
    return x;
}

struct RngDeleter {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

double draw(gsl_rng* rng, const Variation& v) {
    switch (v.distribution) {
        case Distribution::normal: return v.a + gsl_ran_gaussian(rng, v.b);
        case Distribution::lognormal: return gsl_ran_lognormal(rng, std::log(v.a), v.b);
        case Distribution::uniform: break;
    }
    return gsl_ran_flat(rng, v.a, v.b);
}

}  // namespace

std::string_view to_string(Distribution d) { return form_of(d).name; }

Variation parse_variation(std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw ScatterError("expected KEY=DIST, e.g. yield_strength=lognormal:500e6:0.3");
    const std::string_view key = text.substr(0, eq), dist = text.substr(eq + 1);
    const std::size_t c1 = dist.find(':');
    const std::string_view name = dist.substr(0, c1);
    const Form* form = nullptr;
    for (const Form& f : forms)
        if (f.name == name) form = &f;
    if (!form)
        throw ScatterError("unknown distribution \"" + std::string(name) +
                           "\" (expected normal:MEAN:SD, lognormal:MEDIAN:SIGMA or uniform:LO:HI)");
    const std::string usage = std::string(form->name) + ":" + std::string(form->first) + ":" + std::string(form->second);
    const std::size_t c2 = c1 == std::string_view::npos ? c1 : dist.find(':', c1 + 1);
    if (c2 == std::string_view::npos || dist.find(':', c2 + 1) != std::string_view::npos)
        throw ScatterError(std::string(form->name) + " takes two numbers: " + usage);
    Variation v{std::string(key), form->distribution, parse_number(dist.substr(c1 + 1, c2 - c1 - 1), form->first),
                parse_number(dist.substr(c2 + 1), form->second)};
    validate_variation(v);
    return v;
}

std::string to_string(const Variation& v) {
    return v.key + "=" + std::string(to_string(v.distribution)) + ":" + shortest(v.a) + ":" + shortest(v.b);
}

void validate_variation(const Variation& v) {
    const CaseKey* key = find_case_key(v.key);
    if (!key) throw ScatterError("unknown key \"" + v.key + "\" (a scatter varies the real keys: " + real_keys() + ")");
    if (!is_real_key(*key))
        throw ScatterError(v.key + " is not a real-valued key (a scatter varies the real keys: " + real_keys() + ")");
    if (is_oblique_key(*key)) throw ScatterError(v.key + " is an oblique impact key: a scatter is of head-on COR curves");
    if (v.key == "v_min" || v.key == "v_max")
        throw ScatterError(v.key + " sets the velocity grid, which all samples share: it cannot vary");
    if (v.key == "v0") throw ScatterError("v0 is not used by a scatter: its velocities are the case's grid");
    const Form& f = form_of(v.distribution);
    for (const auto& [name, x] : {std::pair{f.first, v.a}, std::pair{f.second, v.b}})
        if (!std::isfinite(x)) throw ScatterError(std::string(name) + " must be a finite number (got " + shortest(x) + ")");
    switch (v.distribution) {
        case Distribution::normal:
            if (v.b < 0.0) throw ScatterError("SD must be >= 0 (got " + shortest(v.b) + ")");
            break;
        case Distribution::lognormal:
            if (!(v.a > 0.0)) throw ScatterError("MEDIAN must be > 0 (got " + shortest(v.a) + ")");
            if (v.b < 0.0) throw ScatterError("SIGMA must be >= 0 (got " + shortest(v.b) + ")");
            break;
        case Distribution::uniform:
            if (!(v.a < v.b))
                throw ScatterError("LO must be < HI (got " + shortest(v.a) + " >= " + shortest(v.b) + ")");
            break;
    }
}

ScatterError seed_error(const std::string& got) {
    return ScatterError("must be an integer from 1 to 4294967295 (gsl_rng_mt19937 uses 32 bits of the seed and "
                        "takes 0 as its default 4357; got " + got + ")");
}

void validate_seed(std::uint64_t seed) {
    if (seed < 1 || seed > max_seed) throw seed_error(std::to_string(seed));
}

void validate_samples(std::int64_t samples, std::int64_t grid_points) {
    if (samples < 1 || samples > max_scatter_samples)
        throw ScatterError("must be an integer from 1 to " + std::to_string(max_scatter_samples) + " (got " +
                           std::to_string(samples) + ")");
    if (samples > max_scatter_impacts / std::max<std::int64_t>(grid_points, 1))
        throw ScatterError(std::to_string(samples) + " samples x " + std::to_string(grid_points) +
                           " velocities are more than the 1e8 impacts a scatter keeps (16 bytes each): fewer "
                           "samples or a smaller n_points");
}

RejectedDrawsError::RejectedDrawsError(std::int64_t rejected_, std::int64_t draws_, std::exception_ptr first_)
    : ScatterError(std::to_string(rejected_) + " of " + std::to_string(draws_) + " draws (" +
                   percent(rejected_, draws_) +
                   " %) outside the valid range of the case, more than the 1 % a truncation may remove; the "
                   "first: " + what_of(first_)),
      rejected(rejected_), draws(draws_), first(std::move(first_)) {}

Case sample_case(const Case& nominal, const std::vector<Variation>& vary, const std::vector<double>& values) {
    Case c = nominal;
    for (std::size_t i = 0; i < vary.size(); ++i) set_real_value(c, *find_case_key(vary[i].key), values[i]);
    return c;
}

std::exception_ptr sample_problem(const Case& c, const std::vector<double>& velocities) {
    try {
        validate_case(c);
        const Material mat = derive_material(c.material);
        check_velocity(mat, c.grid.v_max, "v_max");
        check_sweep(mat, velocities, c.reference);
    } catch (const ParameterError&) {
        return std::current_exception();
    }
    return nullptr;
}

// Rejections can only stop the run once more than max_rejected_fraction of the draws it
// will have made (the pilot, or the samples and the rejections) are rejected.
Draws draw_samples(const Case& nominal, const std::vector<Variation>& vary, std::int64_t samples,
                   std::uint64_t seed) {
    const std::vector<double> velocities = velocity_grid(nominal.grid);
    validate_seed(seed);
    validate_samples(samples, static_cast<std::int64_t>(velocities.size()));
    for (std::size_t i = 0; i < vary.size(); ++i) {
        validate_variation(vary[i]);
        for (std::size_t j = 0; j < i; ++j)
            if (vary[j].key == vary[i].key) throw ScatterError(vary[i].key + " is varied twice");
        if (const std::string_view by = replacing_key(nominal.material, vary[i].key); !by.empty())
            throw ScatterError(vary[i].key + " cannot vary: the case gives " + std::string(by) + ", which replaces it");
    }
    const std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
    if (!rng) throw std::bad_alloc();
    gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
    Draws d;
    d.values.reserve(static_cast<std::size_t>(samples));
    std::exception_ptr first;
    const auto too_many = [&] {
        const double made = static_cast<double>(std::max(rejection_pilot_draws, samples + d.rejected));
        return static_cast<double>(d.rejected) > max_rejected_fraction * made;
    };
    while (static_cast<std::int64_t>(d.values.size()) < samples || d.draws < rejection_pilot_draws) {
        std::vector<double> x(vary.size());
        for (std::size_t i = 0; i < vary.size(); ++i) x[i] = draw(rng.get(), vary[i]);
        ++d.draws;
        if (const std::exception_ptr problem = sample_problem(sample_case(nominal, vary, x), velocities)) {
            ++d.rejected;
            if (!first) first = problem;
            if (too_many()) throw RejectedDrawsError(d.rejected, d.draws, first);
        } else if (static_cast<std::int64_t>(d.values.size()) < samples) {
            d.values.push_back(std::move(x));
        }
    }
    return d;
}

}  // namespace microimpact
