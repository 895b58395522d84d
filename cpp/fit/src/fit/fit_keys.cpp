// The inputs of a fit: the data's rules, which keys may be free and on which scale, their
// default bounds, and the map between the solver's variable and a bounded key
// (docs/model.md sections 12.1 and 12.2).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "fit_detail.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

using fit_detail::KeyMap;

FitInputError::FitInputError(Input input_, std::string key_, const std::string& what, std::size_t point_)
    : std::invalid_argument(what), input(input_), key(std::move(key_)), point(point_) {}

namespace {

FitInputError data_error(std::size_t i, const char* column, const std::string& what) {
    return FitInputError(FitInputError::Input::data, column, what, i);
}

// Material keys and their scale. Not here: the grid and v0 (the data give the velocities),
// the integer options of the scheme and the adhesion law (not numbers of a material).
constexpr std::array<std::pair<std::string_view, KeyScale>, 20> fit_scales{{
    {"radius", KeyScale::log},          {"mass", KeyScale::log},
    {"density", KeyScale::log},         {"radius2", KeyScale::log},
    {"mass2", KeyScale::log},           {"density2", KeyScale::log},
    {"young", KeyScale::log},           {"poisson", KeyScale::linear},
    {"substrate_young", KeyScale::log}, {"substrate_poisson", KeyScale::linear},
    {"a0", KeyScale::log},              {"adhesion_force", KeyScale::log},
    {"hamaker", KeyScale::log},         {"yield_strength", KeyScale::log},
    {"damping", KeyScale::linear},      {"tail_eps", KeyScale::log},
    {"effective_modulus", KeyScale::log}, {"surface_energy", KeyScale::log},
    {"work_of_adhesion", KeyScale::log},  {"restitution", KeyScale::linear},
}};

// Default bounds of the linear keys: the range of real materials within the valid range.
std::pair<double, double> linear_default(std::string_view key) {
    if (key == "damping") return {0.0, 2.0};
    if (key == "restitution") return {0.0, 1.0};  // 0 is invalid: the valid limit is found
    return {0.0, 0.49};  // poisson, substrate_poisson
}

FitInputError free_error(const std::string& key, const std::string& what) {
    return FitInputError(FitInputError::Input::free_keys, key, what);
}
FitInputError bounds_error(const std::string& key, const std::string& what) {
    return FitInputError(FitInputError::Input::bounds, key, what);
}

std::string fittable_keys() {
    std::string s;
    for (const auto& [name, scale] : fit_scales) s += (s.empty() ? "" : ", ") + std::string(name);
    return s;
}

// The key's table entry and its scale, or the reason it cannot be free.
std::pair<const CaseKey*, KeyScale> fittable(std::string_view name) {
    const std::string key(name);
    const CaseKey* k = find_case_key(name);
    if (!k) throw free_error(key, "unknown key (the keys that can be fitted: " + fittable_keys() + ")");
    if (!is_real_key(*k)) throw free_error(key, "not a real-valued key: only real material keys can be fitted");
    if (is_oblique_key(*k)) throw free_error(key, "an oblique impact key: a fit is of head-on COR data");
    const std::optional<KeyScale> scale = fit_scale(name);
    if (!scale) throw free_error(key, "a velocity of the grid or of one impact, not of the material: the data give the velocities");
    return {k, *scale};
}

// The case with one key set to x is valid (nothing) or the reason it is not.
std::optional<std::string> invalid_with(const Case& c, const CaseKey& key, double x) {
    Case t = c;
    set_real_value(t, key, x);
    return fit_detail::invalid_reason(t);
}

// From the valid x_in towards x_out (invalid): the last valid point, by bisection in s.
double valid_limit(const Case& c, const KeyMap& m, double x_in, double x_out) {
    double s_in = m.s_of(x_in), s_out = m.s_of(x_out);
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (s_in + s_out);
        (invalid_with(c, *m.key, m.x_of(mid)) ? s_out : s_in) = mid;
    }
    return m.x_of(s_in);
}

}  // namespace

void validate_cor_data(const CorData& d) {
    if (d.v0.empty()) throw data_error(0, "", "no data points");
    if (d.cor.size() != d.v0.size()) throw std::invalid_argument("validate_cor_data: v0 and cor differ in length");
    if (!d.sigma.empty() && d.sigma.size() != d.v0.size())
        throw data_error(0, "sigma", "one sigma per point, or none");
    for (std::size_t i = 0; i < d.v0.size(); ++i) {
        try {  // the range of the case's v0 (docs/model.md section 1.4)
            validate_speed("v0", d.v0[i]);
        } catch (const ParameterError& e) {
            throw data_error(i, "v0", e.reason());
        }
        if (!(std::isfinite(d.cor[i]) && d.cor[i] >= 0.0))
            throw data_error(i, "cor", "must be a finite number >= 0 (got " + shortest(d.cor[i]) + "): 0 is a stick");
        if (!(d.cor[i] <= max_measured_cor))
            throw data_error(i, "cor",
                             "must be <= 2 (got " + shortest(d.cor[i]) +
                                 "): a particle leaving with more than 4 times the energy it came with is no "
                                 "measurement of a COR");
        if (!d.sigma.empty() && !(std::isfinite(d.sigma[i]) && d.sigma[i] > 0.0))
            throw data_error(i, "sigma", "must be a finite number > 0 (got " + shortest(d.sigma[i]) + ")");
        if (!d.sigma.empty() && !(d.sigma[i] >= min_sigma))
            throw data_error(i, "sigma",
                             "must be >= 1e-100 (got " + shortest(d.sigma[i]) +
                                 "): below, the residuals and chi-square leave the range of doubles");
    }
}

std::optional<KeyScale> fit_scale(std::string_view key) {
    for (const auto& [name, scale] : fit_scales)
        if (name == key) return scale;
    return std::nullopt;
}

FreeKey default_free_key(const Case& c, std::string_view name) {
    const auto [key, scale] = fittable(name);
    const std::optional<double> x0 = numeric_value(c, *key);
    if (!x0) throw free_error(std::string(name), "has no value in the case: give it there, or give its bounds");
    if (scale == KeyScale::log && !(*x0 > 0.0))
        throw free_error(std::string(name), "is 0 in the case and fitted on a log scale: give its bounds (> 0)");
    auto [lo, hi] = scale == KeyScale::log ? std::pair{*x0 / 10.0, *x0 * 10.0} : linear_default(name);
    if (scale == KeyScale::linear) {  // a case value outside the default range widens it
        lo = std::min(lo, *x0);
        hi = std::max(hi, *x0);
    }
    const KeyMap m{key, scale, 0.0, 0.0, 0.0, 0.0};
    if (invalid_with(c, *key, lo)) lo = valid_limit(c, m, *x0, lo);
    if (invalid_with(c, *key, hi)) hi = valid_limit(c, m, *x0, hi);
    if (!(lo < hi)) throw free_error(std::string(name), "no valid range around its value " + shortest(*x0));
    return {std::string(name), lo, hi, scale};
}

void validate_free_keys(const Case& c, const std::vector<FreeKey>& keys) {
    if (keys.empty()) throw free_error("", "no free key");
    for (std::size_t j = 0; j < keys.size(); ++j) {
        const FreeKey& k = keys[j];
        const CaseKey* key = fittable(k.key).first;
        if (const std::string_view by = replacing_key(c.material, k.key); !by.empty())
            throw free_error(k.key, "the case gives " + std::string(by) + ", which replaces it");
        for (std::size_t l = 0; l < j; ++l)
            if (keys[l].key == k.key) throw free_error(k.key, "given twice");
        const std::string range = "LO = " + shortest(k.lo) + ", HI = " + shortest(k.hi);
        if (!(std::isfinite(k.lo) && std::isfinite(k.hi))) throw bounds_error(k.key, "must be finite numbers (" + range + ")");
        if (!(k.lo < k.hi)) throw bounds_error(k.key, "LO must be below HI (" + range + ")");
        if (k.scale == KeyScale::log && !(k.lo > 0.0))
            throw bounds_error(k.key, "must be > 0: the key is fitted on a log scale (" + range + ")");
        for (const double x : {k.lo, k.hi})
            if (const auto why = invalid_with(c, *key, x))
                throw bounds_error(k.key, (x == k.lo ? "LO = " : "HI = ") + shortest(x) +
                                              " is outside the key's valid range: " + *why);
    }
    // Every key at its first start together.
    const std::vector<KeyMap> maps = fit_detail::key_maps(keys);
    std::vector<double> s;
    for (const KeyMap& m : maps) s.push_back(fit_detail::first_start(c, m));
    if (const auto why = fit_detail::invalid_reason(fit_detail::with_values(c, maps, s)))
        throw bounds_error(keys.front().key, "the first start (the case's values inside the bounds) is not a valid case: " + *why);
}

std::string_view to_string(KeyScale scale) { return scale == KeyScale::log ? "log" : "linear"; }

std::string_view to_string(FitMethod method) {
    switch (method) {
        case FitMethod::lmaccel: return "lmaccel";
        case FitMethod::dogleg: return "dogleg";
        case FitMethod::lm: break;
    }
    return "lm";
}

namespace fit_detail {

double KeyMap::s_of(double x) const { return scale == KeyScale::log ? std::log(x) : x; }
double KeyMap::x_of(double s) const { return scale == KeyScale::log ? std::exp(s) : s; }
double KeyMap::value(double s) const { return std::clamp(x_of(s), x_lo, x_hi); }
double KeyMap::s_of_u(double u) const { return s_lo + (s_hi - s_lo) * (0.5 * (1.0 + std::tanh(u))); }
double KeyMap::u_of_s(double s) const { return std::atanh(2.0 * ((s - s_lo) / (s_hi - s_lo)) - 1.0); }
double KeyMap::ds_du(double u) const {
    const double t = std::tanh(u);
    return 0.5 * (s_hi - s_lo) * (1.0 - t * t);
}

std::vector<KeyMap> key_maps(const std::vector<FreeKey>& keys) {
    std::vector<KeyMap> maps;
    for (const FreeKey& k : keys) {
        KeyMap m{find_case_key(k.key), k.scale, 0.0, 0.0, k.lo, k.hi};
        m.s_lo = m.s_of(k.lo);
        m.s_hi = m.s_of(k.hi);
        maps.push_back(m);
    }
    return maps;
}

Case with_values(const Case& c, const std::vector<KeyMap>& maps, const std::vector<double>& s) {
    Case t = c;
    for (std::size_t j = 0; j < maps.size(); ++j) set_real_value(t, *maps[j].key, maps[j].value(s[j]));
    return t;
}

std::optional<std::string> invalid_reason(const Case& c) {
    try {
        validate_case(c);
        derive_material(c.material);
    } catch (const ParameterError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

double first_start(const Case& c, const KeyMap& m) {
    const double width = m.s_hi - m.s_lo;
    const std::optional<double> x = numeric_value(c, *m.key);
    const double s = x && (m.scale == KeyScale::linear || *x > 0.0) ? m.s_of(*x) : 0.5 * (m.s_lo + m.s_hi);
    return std::clamp(s, m.s_lo + start_margin * width, m.s_hi - start_margin * width);
}

}  // namespace fit_detail

}  // namespace microimpact
