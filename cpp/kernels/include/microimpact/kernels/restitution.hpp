// The COR of the adhesion-free, non-yielding Hertz contact with Tsuji damping, and the damping
// factor of a given COR (the key `restitution`, docs/model.md section 1.5). Kernel layer.
#pragma once

namespace microimpact {

// The COR e(alpha_d) of x'' = -x^1.5 - alpha_d x^0.25 x', x(0) = 0, x'(0) = 1: the equation of
// motion in units of the impact, the same for every v0, R, m and E. Fixed-step RK4, near x = 0
// in s = x^0.25 (where the damping term is smooth), elsewhere in time.
double hertz_tsuji_cor(double alpha_d);

// The alpha_d in [0, 2] whose COR is e, by bisection to 1e-12 relative (e(alpha_d) decreases);
// 0 for e = 1. For e in [hertz_tsuji_cor(2), 1] only (validate_material checks it).
double damping_for_restitution(double e);

}  // namespace microimpact
