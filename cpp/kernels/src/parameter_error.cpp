#include "microimpact/kernels/parameter_error.hpp"

#include <array>
#include <charconv>

namespace microimpact {
namespace {

std::string shortest(double x) {
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return ec == std::errc() ? std::string(buf.data(), end) : std::string("?");
}

std::string got(const std::string& value) { return " (got " + value + ")"; }

}  // namespace

ParameterError::ParameterError(std::string key_, Rule rule_, double value_, double limit_, double estimate_)
    : std::invalid_argument(key_), key(std::move(key_)), rule(rule_), value(value_), limit(limit_),
      estimate(estimate_), what_(key + ": " + describe(*this, plain_numbers())) {}

ParameterError::ParameterError(std::string key_, Rule rule_, std::int64_t count_, std::int64_t count_limit_)
    : std::invalid_argument(key_), key(std::move(key_)), rule(rule_), count(count_), count_limit(count_limit_),
      what_(key + ": " + describe(*this, plain_numbers())) {}

NumberStyle plain_numbers() { return {&shortest, &shortest}; }

// The one place the rules are put into words (docs/model.md section 1.4); the Fortran's
// messages module writes the same words.
std::string describe(const ParameterError& e, const NumberStyle& style) {
    const std::string v = style.real(e.value);
    switch (e.rule) {
        case Rule::positive: return "must be a finite number > 0" + got(v);
        case Rule::non_negative: return "must be a finite number >= 0" + got(v);
        case Rule::poisson_ratio: return "must be in (-1, 0.5)" + got(v);
        case Rule::micro_radius: return "must be <= 1e-3 m: the contact model is for micro-particles" + got(v);
        case Rule::tail_eps_range: return "must be in (0, 1]" + got(v);
        case Rule::integer_at_least:
            return "must be an integer >= " + std::to_string(e.count_limit) + got(std::to_string(e.count));
        case Rule::steps_per_contact:
            return "must be an integer >= " + std::to_string(e.count_limit) + got(std::to_string(e.count)) +
                   ": fewer steps per Hertz contact time cannot resolve the contact";
        case Rule::greater_than_v_min: return "must be greater than v_min" + got(v + " <= " + style.real(e.limit));
        case Rule::kappa_tomas: return "kappa_p = p_vdW/p_f = " + v + " must be < 2/3 for adhesion_law \"tomas\"";
        case Rule::kappa_plastic_core:
            return "kappa_p = p_vdW/p_f = " + v + " must be < 1 for adhesion_law \"plastic-core\"";
        case Rule::overlap_too_large:
            return "an impact at " + v + " m/s would overlap by about " + style.short_real(e.estimate) +
                   " m > R/2 = " + style.short_real(e.limit) + " m; the contact model needs h << R";
    }
    return "invalid value" + got(v);
}

}  // namespace microimpact
