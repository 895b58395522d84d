// The right-hand side of the adaptive mode: the state Y = (t, h, v, W_damping), the phases
// and clocks, and dY/dx of one phase in its clock (adaptive_integrator.cpp says how they work).
// Internal to the core library.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <gsl/gsl_errno.h>

#include "microimpact/core/adaptive_integrator.hpp"
#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/kernels/detachment_tail.hpp"

namespace microimpact::adaptive {

constexpr std::size_t dim = 4;
constexpr std::size_t it = 0, ih = 1, iv = 2, iw = 3;  // Y = (t, h, v, W_damping)
using Vec = std::array<double, dim>;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr int max_rejections = 100;          // in a row, before giving up (unfinished)
constexpr int max_location_iterations = 60;  // Newton + bisection on one event
// Loading leaves t = x^4 for t itself at this fraction of the Hertz contact time: past the
// start the solution is smooth in t, where the step size need not shrink as x grows.
constexpr double quartic_time_span = 0.03;

enum class Phase { loading, unloading, tail };
enum class Clock { time, quartic_time, quartic_gap };  // x = t, t = x^4, h - h_A = x^4

// What the right-hand side needs: one phase's force law, the clock, the evaluation counter.
struct PhaseSystem {
    const Material& mat;
    Phase phase;
    Clock clock;
    ContactHistory hist;  // frozen on unloading and tail; unused on loading
    std::int64_t evaluations;
};

inline ContactForce phase_force(PhaseSystem& sys, double h, double v) {
    ++sys.evaluations;
    const Material& mat = sys.mat;
    switch (sys.phase) {
        case Phase::loading:
            // Branch A: h_U = h, so the force is that of the loading curve at h.
            return contact_force(mat, h, v, advance_history(mat, h, initial_history(mat)));
        case Phase::unloading: break;
        case Phase::tail:
            if (sys.hist.h_A - h >= mat.s_c) {
                // Past the cut-off: the tail formula continued (no damping, as in the tail).
                const double F_c = tail_force(mat, sys.hist.F_HA, sys.hist.h_A - h);
                return {F_c, F_c, 0.0, Branch::C};
            }
            break;
    }
    return contact_force(mat, h, v, sys.hist);
}

// dY/dx of the phase in its clock; GSL_EBADFUNC if not finite. Inline: the lane-wise step
// (rk8pd_lanes.hpp) runs the lanes' evaluations side by side.
inline int rhs(double x, const double Y[], double dY[], void* params) {
    PhaseSystem& sys = *static_cast<PhaseSystem*>(params);
    const double x4 = (x * x) * (x * x);
    const double h = sys.clock == Clock::quartic_gap ? sys.hist.h_A + x4 : Y[ih];
    const double v = Y[iv];
    const ContactForce f = phase_force(sys, h, v);
    const double a = -f.F / sys.mat.m;
    const double w = 4.0 * x * x * x;  // dt/dx (quartic_time) or dh/dx (quartic_gap)
    switch (sys.clock) {
        case Clock::time:
            dY[it] = 1.0;
            dY[ih] = v;
            dY[iv] = a;
            dY[iw] = f.F_d * v;
            break;
        case Clock::quartic_time:
            dY[it] = w;
            dY[ih] = w * v;
            dY[iv] = w * a;
            dY[iw] = w * (f.F_d * v);
            break;
        case Clock::quartic_gap:  // dt/dx = (dh/dx) / v
            dY[it] = w / v;
            dY[ih] = w;
            dY[iv] = w * a / v;
            dY[iw] = w * f.F_d;
            break;
    }
    for (std::size_t i = 0; i < dim; ++i)
        if (!std::isfinite(dY[i])) return GSL_EBADFUNC;
    return GSL_SUCCESS;
}

}  // namespace microimpact::adaptive
