// Tsuji et al. (1992) nonlinear viscous damping, branch D of docs/model.md section 3.4.
#pragma once

#include <cmath>

#include "microimpact/kernels/material.hpp"

namespace microimpact {

// F_d = alpha_d sqrt(m k_H) d^0.25 v*, with d the elastic deformation of the active contact
// branch (h on A, h - h_A on B). It has the sign of v*: it opposes the motion.
inline double tsuji_damping(const Material& mat, double d, double v_star) {
    return mat.damp_coef * std::sqrt(std::sqrt(d)) * v_star;
}

}  // namespace microimpact
