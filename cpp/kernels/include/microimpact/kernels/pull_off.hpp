// The load-dependent pull-off force after yield and the unloading curve it sets
// (docs/model.md section 3.1): Tomas's linear adhesion law, or the plastic-core variant.
#pragma once

#include <cmath>

#include "microimpact/kernels/material.hpp"

namespace microimpact {

// F_HA after a yielded load up to (h_U, F_U).
//   tomas:        F_H0 + kappa F_U,  kappa = kappa_p / (kappa_A - kappa_p), kappa_A = 1 - h_Y/(3 h_U)
//   plastic-core: F_H0 + kappa_p / (1 - kappa_p) (F_U - F_Y)
inline double pull_off_force(const Material& mat, double h_U, double F_U) {
    if (mat.adhesion_law == AdhesionLaw::tomas) {
        const double kappa_A = 1.0 - mat.h_Y / (3.0 * h_U);
        const double kappa = mat.kappa_p / (kappa_A - mat.kappa_p);
        return mat.F_H0 + kappa * F_U;
    }
    return mat.F_H0 + (mat.kappa_p / (1.0 - mat.kappa_p)) * (F_U - mat.F_Y);
}

// h_A, where the Hertzian unloading curve through (h_U, F_U - F_H0) reaches -F_HA. It may be
// negative just above yield (the curve reaches -F_HA in the gap): never clamped.
inline double unloading_end(const Material& mat, double h_U, double F_U, double F_HA) {
    return h_U - std::pow(((F_U - mat.F_H0) + F_HA) / mat.k_H, 2.0 / 3.0);
}

}  // namespace microimpact
