// The repulsion of the contact (docs/model.md section 3.1): Hertz's elastic law and Tomas's
// elastic-plastic branch above the yield point.
#pragma once

#include <cmath>

#include "microimpact/kernels/material.hpp"

namespace microimpact {

// Hertz: F = k_H d^1.5 for an elastic deformation d >= 0.
inline double hertz_force(double k_H, double d) { return k_H * (d * std::sqrt(d)); }

// Above yield, h > h_Y: F = pi R p_f (h - h_Y/3), continuous with Hertz at Y.
inline double plastic_force(const Material& mat, double h) { return mat.k_P * (h - mat.h_Y / 3.0); }

}  // namespace microimpact
