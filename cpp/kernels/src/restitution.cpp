#include "microimpact/kernels/restitution.hpp"

#include <cmath>

namespace microimpact {
namespace {

// The same steps in legacy_fortran/kernels/restitution.f90, operation for operation, so that
// both programs give the same bits. Halving them changes e by < 1e-13 relative for alpha_d <= 2.
constexpr int s_steps = 4000;       // RK4 steps in s = x^0.25 near the surface, in and out
constexpr double dt = 2.5e-4;       // RK4 time step in between
constexpr double s_switch = 0.5;    // x = 0.0625, reached for alpha_d <= 2 (x_max(2) = 0.52)
constexpr int max_time_steps = 1000000;  // alpha_d = 2 takes 24000; a contact that never ends: 0

// dv/ds with s = x^0.25: dx/dt = v, ds/dt = v / (4 s^3).
double dv_ds(double alpha_d, double s, double v) {
    return ((-4.0 * (s * s * s)) * ((s * s * s * s * s * s) + (alpha_d * s) * v)) / v;
}

double dv_dt(double alpha_d, double x, double v) { return -(x * std::sqrt(x)) - (alpha_d * std::sqrt(std::sqrt(x))) * v; }

// v at s0 + n h from v at s0, RK4 in s (h < 0 on the way out).
double rk4_in_s(double alpha_d, double s0, double h, double v) {
    for (int i = 0; i < s_steps; ++i) {
        const double s = s0 + static_cast<double>(i) * h;
        const double k1 = dv_ds(alpha_d, s, v);
        const double k2 = dv_ds(alpha_d, s + 0.5 * h, v + (0.5 * h) * k1);
        const double k3 = dv_ds(alpha_d, s + 0.5 * h, v + (0.5 * h) * k2);
        const double k4 = dv_ds(alpha_d, s + h, v + h * k3);
        v = v + (h / 6.0) * (((k1 + 2.0 * k2) + 2.0 * k3) + k4);
    }
    return v;
}

}  // namespace

double hertz_tsuji_cor(double alpha_d) {
    double v = rk4_in_s(alpha_d, 0.0, s_switch / static_cast<double>(s_steps), 1.0);
    const double x_switch = s_switch * s_switch * s_switch * s_switch;
    double x = x_switch;
    // In time until the particle is back inside s < s_switch, moving out.
    for (int n = 0; !(v < 0.0 && x < x_switch); ++n) {
        if (n == max_time_steps) return 0.0;
        constexpr double half = 0.5 * dt;
        const double k1x = v, k1v = dv_dt(alpha_d, x, v);
        const double k2x = v + half * k1v, k2v = dv_dt(alpha_d, x + half * k1x, v + half * k1v);
        const double k3x = v + half * k2v, k3v = dv_dt(alpha_d, x + half * k2x, v + half * k2v);
        const double k4x = v + dt * k3v, k4v = dv_dt(alpha_d, x + dt * k3x, v + dt * k3v);
        x = x + (dt / 6.0) * (((k1x + 2.0 * k2x) + 2.0 * k3x) + k4x);
        v = v + (dt / 6.0) * (((k1v + 2.0 * k2v) + 2.0 * k3v) + k4v);
    }
    const double s = std::sqrt(std::sqrt(x));
    return -rk4_in_s(alpha_d, s, -s / static_cast<double>(s_steps), v);
}

double damping_for_restitution(double e) {
    if (e >= 1.0) return 0.0;
    double lo = 0.0, hi = 2.0;  // e(lo) > e >= e(hi)
    while (hi - lo > 1e-12 * hi) {
        const double mid = 0.5 * (lo + hi);
        if (hertz_tsuji_cor(mid) > e) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace microimpact
