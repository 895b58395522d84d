// The van der Waals detachment tail, branch C of docs/model.md section 3.3.
#pragma once

#include "microimpact/kernels/material.hpp"

namespace microimpact {

// F_c = -F_HA (a0 / (a0 + s))^2 for a gap s = h_A - h below the cut-off s_c.
inline double tail_force(const Material& mat, double F_HA, double s) {
    const double q = mat.a0 / (mat.a0 + s);
    return -F_HA * (q * q);
}

// Energy the tail takes from a particle leaving A: F_HA a0^2 (1/a0 - 1/(a0 + s_c)).
inline double tail_work(const Material& mat, double F_HA) {
    return F_HA * mat.a0 * mat.a0 * (1.0 / mat.a0 - 1.0 / (mat.a0 + mat.s_c));
}

}  // namespace microimpact
