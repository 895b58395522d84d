#include "microimpact/kernels/material.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {
namespace {

// The model is for micro-particles (docs/model.md section 1.4).
constexpr double max_radius = 1.0e-3;

bool finite_positive(double x) { return x > 0.0 && x <= std::numeric_limits<double>::max(); }
bool finite_non_negative(double x) { return x >= 0.0 && x <= std::numeric_limits<double>::max(); }

// NaN fails every comparison, so every rule below refuses it.
void require_positive(std::string_view key, double x) {
    if (!finite_positive(x)) throw ParameterError(std::string(key), Rule::positive, x);
}
void require_non_negative(std::string_view key, double x) {
    if (!finite_non_negative(x)) throw ParameterError(std::string(key), Rule::non_negative, x);
}
void require_poisson_ratio(std::string_view key, double x) {
    if (!(x > -1.0 && x < 0.5)) throw ParameterError(std::string(key), Rule::poisson_ratio, x);
}

}  // namespace

std::string_view to_string(AdhesionLaw law) {
    switch (law) {
        case AdhesionLaw::tomas: return "tomas";
        case AdhesionLaw::plastic_core: break;
    }
    return "plastic-core";
}

// Same rules, same order as validate_material in legacy_fortran/kernels/material.f90.
void validate_material(const MaterialParameters& p) {
    require_positive("radius", p.radius);
    if (!(p.radius <= max_radius)) throw ParameterError("radius", Rule::micro_radius, p.radius);
    require_positive("mass", p.mass);
    require_positive("young", p.young);
    require_poisson_ratio("poisson", p.poisson);
    require_positive("substrate_young", p.substrate_young);
    require_poisson_ratio("substrate_poisson", p.substrate_poisson);
    require_positive("a0", p.a0);
    require_non_negative("adhesion_force", p.adhesion_force);
    require_non_negative("hamaker", p.hamaker);
    if (p.yield_strength) require_positive("yield_strength", *p.yield_strength);
    require_non_negative("damping", p.damping);
    if (!(p.tail_eps > 0.0 && p.tail_eps <= 1.0)) throw ParameterError("tail_eps", Rule::tail_eps_range, p.tail_eps);
}

// Operation order as derive_material in legacy_fortran/kernels/material.f90.
Material derive_material(const MaterialParameters& p) {
    using std::numbers::pi;
    Material mat{};
    mat.R = p.radius;
    mat.m = p.mass;
    mat.a0 = p.a0;
    mat.F_H0 = p.adhesion_force;
    mat.alpha_d = p.damping;
    mat.tail_eps = p.tail_eps;
    mat.elastic = !p.yield_strength.has_value();
    mat.adhesion_law = p.adhesion_law;

    mat.E_star = 2.0 / ((1.0 - p.poisson * p.poisson) / p.young +
                        (1.0 - p.substrate_poisson * p.substrate_poisson) / p.substrate_young);
    mat.E_j = mat.E_star / 2.0;
    mat.k_H = (2.0 / 3.0) * mat.E_star * std::sqrt(mat.R);
    mat.p_vdW = p.hamaker / (6.0 * pi * mat.a0 * mat.a0 * mat.a0);
    mat.gamma = p.hamaker / (24.0 * pi * mat.a0 * mat.a0);
    mat.s_c = mat.a0 * (1.0 / std::sqrt(mat.tail_eps) - 1.0);
    mat.damp_coef = mat.alpha_d * std::sqrt(mat.m * mat.k_H);

    if (mat.elastic) {
        mat.p_f = 0.0;
        mat.h_Y = std::numeric_limits<double>::infinity();
        mat.F_Y = std::numeric_limits<double>::infinity();
        mat.k_P = 0.0;
        mat.kappa_p = 0.0;
        return mat;
    }
    mat.p_f = *p.yield_strength;
    const double x = pi * mat.p_f / mat.E_star;
    mat.h_Y = mat.R * (x * x);
    mat.F_Y = mat.k_H * (mat.h_Y * std::sqrt(mat.h_Y));
    mat.k_P = pi * mat.R * mat.p_f;
    mat.kappa_p = mat.p_vdW / mat.p_f;

    // The pull-off laws divide by kappa_A - kappa_p (kappa_A >= 2/3) or by 1 - kappa_p.
    if (mat.adhesion_law == AdhesionLaw::tomas && !(mat.kappa_p < 2.0 / 3.0))
        throw ParameterError("yield_strength", Rule::kappa_tomas, mat.kappa_p);
    if (mat.adhesion_law == AdhesionLaw::plastic_core && !(mat.kappa_p < 1.0))
        throw ParameterError("yield_strength", Rule::kappa_plastic_core, mat.kappa_p);
    return mat;
}

// Operation order as overlap_estimate in legacy_fortran/kernels/material.f90.
double overlap_estimate(const Material& mat, double v0) {
    double h = std::pow(5.0 * mat.m * v0 * v0 / (4.0 * mat.k_H), 0.4);
    if (!mat.elastic) h = std::max(h, v0 * std::sqrt(mat.m / mat.k_P));
    return h;
}

void check_velocity(const Material& mat, double v0, std::string_view key) {
    const double h = overlap_estimate(mat, v0);
    if (!(h <= 0.5 * mat.R)) throw ParameterError(std::string(key), Rule::overlap_too_large, v0, 0.5 * mat.R, h);
}

}  // namespace microimpact
