#include "microimpact/kernels/parameter_error.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

namespace microimpact {

std::string shortest(double x) {
    if (std::isnan(x)) return "nan";  // never -nan: the sign of a NaN means nothing
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return ec == std::errc() ? std::string(buf.data(), end) : std::string("?");
}

std::string got(const std::string& shown) { return " (got " + shown + ")"; }

namespace {

// What would make Tomas's law defined, each change alone (docs/model.md section 1.4).
std::string kappa_remedies(const ParameterError& e) {
    std::string s = "; valid with ";
    if (e.limit > 0.0) s += "yield_strength > " + shortest(e.limit) + " Pa, or ";
    s += e.detail + " < " + shortest(e.estimate) + (e.detail == "hamaker" ? " J" : " J/m^2");
    if (e.count == 1) s += ", or adhesion_law = \"plastic-core\" (which needs kappa_p < 1)";
    return s;
}

// The one place the kernels' rules are put into words (docs/model.md section 1.4); the
// Fortran's messages module writes the same words.
std::string describe(Rule rule, const ParameterError& e) {
    const std::string v = shortest(e.value);
    switch (rule) {
        case Rule::positive: return "must be a finite number > 0" + got(v);
        case Rule::non_negative: return "must be a finite number >= 0" + got(v);
        case Rule::poisson_ratio: return "must be in (-1, 0.5)" + got(v);
        case Rule::micro_radius: return "must be <= 1e-3 m: the contact model is for micro-particles" + got(v);
        case Rule::tail_eps_range: return "must be in (0, 1]" + got(v);
        case Rule::kappa_tomas:
            return "kappa_p = p_vdW/p_f = " + v + " must be < 2/3 for adhesion_law \"tomas\"" + kappa_remedies(e);
        case Rule::kappa_plastic_core:
            return "kappa_p = p_vdW/p_f = " + v + " must be < 1 for adhesion_law \"plastic-core\"" +
                   kappa_remedies(e);
        case Rule::overlap_too_large:
            return "an impact at " + v + " m/s would overlap by about " + shortest(e.estimate) +
                   " m > R/2 = " + shortest(e.limit) + " m; the contact model needs h << R";
        case Rule::bound: return e.detail + got(v);
        case Rule::implied_density:
            return "implies a density of " + shortest(e.estimate) + " kg/m^3 for a radius of " +
                   shortest(e.limit) + " m, outside the range of solids [1, 1e5] kg/m^3 (give mass or density)";
        case Rule::both_given: return "cannot be given together with " + e.detail;
        case Rule::needs_key: return "needs " + e.detail;
        case Rule::adhesion_overlap:
            return "adhesion alone would press the contact in by about " + shortest(e.estimate) +
                   " m > R/2 = " + shortest(e.limit) + " m; the contact model needs h << R (got " + v + ")";
        case Rule::at_least: return "must be >= " + shortest(e.limit) + ", " + e.detail + got(v);
    }
    return "invalid value" + got(v);
}

}  // namespace

ParameterError::ParameterError(std::string key_) : std::invalid_argument(key_), key(std::move(key_)) {}

void ParameterError::word(std::string reason) {
    what_ = key + ": " + reason;
    reason_ = std::move(reason);
}

ParameterError::ParameterError(std::string key_, Rule rule_, double value_, double limit_, double estimate_)
    : ParameterError(std::move(key_), rule_, value_, limit_, estimate_, "", 0) {}

ParameterError::ParameterError(std::string key_, Rule rule_, std::string detail_, double value_)
    : ParameterError(std::move(key_), rule_, value_, 0.0, 0.0, std::move(detail_), 0) {}

ParameterError::ParameterError(std::string key_, Rule rule_, double value_, double limit_, double estimate_,
                               std::string detail_, std::int64_t count_)
    : ParameterError(std::move(key_)) {
    rule = rule_;
    value = value_;
    limit = limit_;
    estimate = estimate_;
    count = count_;
    detail = std::move(detail_);
    word(describe(rule_, *this));
}

}  // namespace microimpact
