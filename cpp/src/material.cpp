#include "microimpact/material.hpp"

#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <string_view>

#include "fortran_text.hpp"

namespace microimpact {

using detail::fortran_es10_3;
using detail::fortran_g0;

Material derive_material(const Case& c, const std::string& source) {
    using std::numbers::pi;
    Material mat{};
    mat.R = c.radius;
    mat.m = c.mass;
    mat.a0 = c.a0;
    mat.F_H0 = c.adhesion_force;
    mat.alpha_d = c.damping;
    mat.tail_eps = c.tail_eps;
    mat.elastic = !c.yield_strength.has_value();
    mat.adhesion_law = c.adhesion_law;
    mat.n_hertz = c.n_hertz;
    mat.n_gap = c.n_gap;
    mat.max_steps = c.max_steps;

    // Operation order as in legacy_fortran/src/material.f90.
    mat.E_star = 2.0 / ((1.0 - c.poisson * c.poisson) / c.young +
                        (1.0 - c.substrate_poisson * c.substrate_poisson) / c.substrate_young);
    mat.E_j = mat.E_star / 2.0;
    mat.k_H = (2.0 / 3.0) * mat.E_star * std::sqrt(mat.R);
    mat.p_vdW = c.hamaker / (6.0 * pi * mat.a0 * mat.a0 * mat.a0);
    mat.gamma = c.hamaker / (24.0 * pi * mat.a0 * mat.a0);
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
    mat.p_f = *c.yield_strength;
    const double x = pi * mat.p_f / mat.E_star;
    mat.h_Y = mat.R * (x * x);
    mat.F_Y = mat.k_H * (mat.h_Y * std::sqrt(mat.h_Y));
    mat.k_P = pi * mat.R * mat.p_f;
    mat.kappa_p = mat.p_vdW / mat.p_f;

    // The adhesion laws divide by kappa_A - kappa_p (kappa_A >= 2/3) or by 1 - kappa_p.
    if (mat.adhesion_law == AdhesionLaw::tomas && !(mat.kappa_p < 2.0 / 3.0))
        throw InputError(fmt::format("{}: yield_strength: kappa_p = p_vdW/p_f = {} must be < 2/3 "
                                     "for adhesion_law \"tomas\"", source, fortran_g0(mat.kappa_p)));
    if (mat.adhesion_law == AdhesionLaw::plastic_core && !(mat.kappa_p < 1.0))
        throw InputError(fmt::format("{}: yield_strength: kappa_p = p_vdW/p_f = {} must be < 1 "
                                     "for adhesion_law \"plastic-core\"", source, fortran_g0(mat.kappa_p)));
    return mat;
}

// Largest overlap of an impact at v0 without adhesion and damping: Hertz, and for a
// yielding case also the plastic branch (m v0^2 / 2 = k_P h^2 / 2). Operation order as
// overlap_estimate in legacy_fortran/src/material.f90.
double overlap_estimate(const Material& mat, double v0) {
    double h = std::pow(5.0 * mat.m * v0 * v0 / (4.0 * mat.k_H), 0.4);
    if (!mat.elastic) h = std::max(h, v0 * std::sqrt(mat.m / mat.k_P));
    return h;
}

void check_velocity(const Material& mat, double v0, const std::string& source, std::string_view name) {
    const double h = overlap_estimate(mat, v0);
    if (!(h <= 0.5 * mat.R))
        throw InputError(
            fmt::format("{}: {}: an impact at {} m/s would overlap by about {} m > R/2 = {} m; "
                        "the contact model needs h << R",
                        source, name, fortran_g0(v0), fortran_es10_3(h), fortran_es10_3(0.5 * mat.R)));
}

}  // namespace microimpact
