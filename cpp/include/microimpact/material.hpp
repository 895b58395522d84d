// Derived constants of a case (MODEL.md section 1), computed once and immutable.
#pragma once

#include <cstdint>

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

}  // namespace microimpact
