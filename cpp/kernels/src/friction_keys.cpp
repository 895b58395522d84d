#include "microimpact/kernels/friction_keys.hpp"

#include <limits>
#include <string>

#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {
namespace {

constexpr double largest = std::numeric_limits<double>::max();

void require_switch(std::string_view key, const std::optional<double>& x) {
    if (x && !(*x == 0.0 || *x == 1.0)) throw ParameterError(std::string(key), Rule::bound, "must be 0 or 1 (off or on)", *x);
}

// A key that only means something with `other`.
void require_with(std::string_view key, const std::optional<double>& x, bool other, const char* what) {
    if (x && !other) throw ParameterError(std::string(key), Rule::needs_key, what, *x);
}

}  // namespace

void require_within(std::string_view key, double x, double lo, double hi, const char* text) {
    if (!(x >= lo && x <= hi)) throw ParameterError(std::string(key), Rule::bound, text, x);
}

void validate_friction_keys(const FrictionKeys& p) {
    if (p.friction) require_within("friction", *p.friction, 0.0, 10.0, "must be in [0, 10]: friction coefficients of solids are 0 to about 1");
    require_with("tangential_damping", p.tangential_damping, p.friction.has_value(), "friction");
    if (p.tangential_damping)
        require_within("tangential_damping", *p.tangential_damping, 0.0, 2.0, "must be in [0, 2], as damping");
    require_with("friction_adhesion", p.friction_adhesion, p.friction.has_value(), "friction");
    require_switch("friction_adhesion", p.friction_adhesion);
    if (p.rolling_friction) {
        require_within("rolling_friction", *p.rolling_friction, 0.0, 10.0, "must be in [0, 10]");
        if (!p.rolling_stiffness) throw ParameterError("rolling_friction", Rule::needs_key, "rolling_stiffness", *p.rolling_friction);
    }
    require_with("rolling_stiffness", p.rolling_stiffness, p.rolling_friction.has_value(), "rolling_friction");
    if (p.rolling_stiffness) require_within("rolling_stiffness", *p.rolling_stiffness, 1e-300, largest, "must be a finite number >= 1e-300");
    require_with("rolling_damping", p.rolling_damping, p.rolling_friction.has_value(), "rolling_friction");
    if (p.rolling_damping) require_within("rolling_damping", *p.rolling_damping, 0.0, largest, "must be a finite number >= 0");
    require_with("twisting_marshall", p.twisting_marshall, p.friction.has_value(), "friction (its constants are the tangential ones)");
    require_switch("twisting_marshall", p.twisting_marshall);
}

FrictionLaw friction_law(const FrictionKeys& p, const MaterialParameters& m) {
    FrictionLaw law;
    law.G_star = effective_shear_modulus(m.young, m.poisson, m.substrate_young, m.substrate_poisson);
    law.mu = p.friction.value_or(0.0);
    law.alpha_t = p.tangential_damping.value_or(0.0);
    law.adhesive_limit = p.friction_adhesion.value_or(1.0) == 1.0;
    law.rolling = p.rolling_friction.has_value();
    law.k_roll = p.rolling_stiffness.value_or(0.0);
    law.gamma_roll = p.rolling_damping.value_or(0.0);
    law.mu_roll = p.rolling_friction.value_or(0.0);
    law.twisting = p.twisting_marshall.value_or(0.0) == 1.0;
    return law;
}

}  // namespace microimpact
