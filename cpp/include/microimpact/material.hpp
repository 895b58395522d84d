// Derived constants of a case (MODEL.md section 1), computed once and immutable.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "microimpact/case.hpp"

namespace microimpact {

struct Material {
    double R, m, a0, F_H0, p_f, alpha_d, tail_eps;
    bool elastic;                 // no yield strength: never yields
    AdhesionLaw adhesion_law;
    std::int64_t n_hertz, n_gap, max_steps;
    double E_star;                // Tomas's effective modulus (twice Johnson's)
    double E_j;                   // Johnson's modulus E_star / 2 (Hertz contact time)
    double k_H;                   // Hertz coefficient, F = k_H h^1.5
    double h_Y, F_Y;              // yield point; +inf for an elastic case
    double k_P;                   // plastic stiffness pi R p_f (0 for an elastic case)
    double p_vdW, kappa_p, gamma;
    double s_c;                   // detachment-tail cut-off gap
    double damp_coef;             // alpha_d sqrt(m k_H)
};

// Throws InputError (naming `source`) when the adhesion law is undefined for kappa_p.
Material derive_material(const Case& c, const std::string& source = "case");

// Largest overlap of an impact at v0, estimated without adhesion and damping: Hertz, and for
// a yielding case also the plastic branch (m v0^2 / 2 = k_P h^2 / 2).
double overlap_estimate(const Material& mat, double v0);

// The physical-range guard on velocities (docs/model.md, check_velocity in material.f90):
// throws InputError naming `source` and `name` (the key or flag that set v0) when the
// estimated largest overlap of an impact at v0 exceeds R/2.
void check_velocity(const Material& mat, double v0, const std::string& source, std::string_view name);

}  // namespace microimpact
