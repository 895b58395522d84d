// The step-size control of the impacts in lanes, side by side: GSL's scaled control
// (gsl_odeiv2_control_scaled_new, applied by gsl_odeiv2_control_hadjust, which the one-impact
// path calls), the same IEEE operations in the same order, so that each lane gets GSL's bits
// (tests/unit/test_step_control.cpp checks it against GSL). GSL's rule, for a step of order q:
//   D_i = eps_rel (a_y |y_i| + a_dydt |h y'_i|) + eps_abs s_i,  r = max_i |yerr_i| / |D_i|
//   (the maximum from DBL_MIN, a NaN ratio skipped);
//   r > 1.1: h <- max(0.9 / r^(1/q), 0.2) h, decrease;
//   r < 0.5: h <- max(min(0.9 / r^(1/(q+1)), 4.9), 1) h, increase;  otherwise h unchanged
// (the increase's bound is 4.9 in GSL 2.7's code: found by testing against it).
// The lanes' error ratios are computed in one loop, then their factors (one std::pow each), so
// that the lanes' independent chains stand side by side as in the lane-wise step.
// Internal to the core library.
#pragma once

#include <array>
#include <cfloat>
#include <cmath>
#include <coroutine>
#include <span>

#include <gsl/gsl_odeiv2.h>

#include "microimpact/core/reference_integrator.hpp"
#include "rk8pd_lanes.hpp"

namespace microimpact::adaptive {

// The scaled control's parameters (gsl_odeiv2_control_scaled_new's) and the step's order.
struct StepControl {
    double eps_abs, eps_rel, a_y, a_dydt;
    Vec scale_abs;
    unsigned order;
};

// r: the largest ratio of the error estimate to the allowed error, as GSL forms it.
inline double error_ratio(const StepControl& c, const Vec& y, const Vec& yerr, const Vec& dydt, double h) {
    double rmax = DBL_MIN;
    for (std::size_t i = 0; i < dim; ++i) {
        const double D0 = c.eps_rel * (c.a_y * std::fabs(y[i]) + c.a_dydt * std::fabs(h * dydt[i])) +
                          c.eps_abs * c.scale_abs[i];
        const double r = std::fabs(yerr[i]) / std::fabs(D0);
        rmax = r > rmax ? r : rmax;  // GSL_MAX_DBL
    }
    return rmax;
}

// h adjusted for the ratio r; GSL's result: GSL_ODEIV_HADJ_DEC, _INC or _NIL.
inline int adjust_step(double rmax, unsigned order, double& h) {
    constexpr double S = 0.9;  // GSL's safety factor
    const double h_old = h;
    if (rmax > 1.1) {
        double r = S / std::pow(rmax, 1.0 / order);
        if (r < 0.2) r = 0.2;
        h = r * h_old;
        return GSL_ODEIV_HADJ_DEC;
    }
    if (rmax < 0.5) {
        double r = S / std::pow(rmax, 1.0 / (order + 1.0));
        if (r > 4.9) r = 4.9;
        if (r < 1.0) r = 1.0;  // no decrease from S < 1
        h = r * h_old;
        return GSL_ODEIV_HADJ_INC;
    }
    return GSL_ODEIV_HADJ_NIL;
}

// gsl_odeiv2_control_hadjust of the scaled control, for one impact.
inline int hadjust(const StepControl& c, const Vec& y, const Vec& yerr, const Vec& dydt, double& h) {
    return adjust_step(error_ratio(c, y, yerr, dydt, h), c.order, h);
}

// Where the trial step of an impact in lanes waits: the step to take (then its result), the
// control an accepted step's trial wants (none for an event's location) with its result, and
// the coroutine to go on with once the driver has taken both.
struct TrialSlot {
    StepLane step{};
    const StepControl* control = nullptr;
    double H_new = 0.0;
    int adjust = GSL_ODEIV_HADJ_NIL;
    std::coroutine_handle<> waiting;
};

// The control of each lane that wants it and whose step succeeded: the ratios first, then
// the new steps.
inline void hadjust_lanes(std::span<TrialSlot* const> lanes) {
    std::array<double, max_lanes> rmax{};
    for (std::size_t k = 0; k < lanes.size(); ++k) {
        const TrialSlot& q = *lanes[k];
        if (q.control && q.step.ok) rmax[k] = error_ratio(*q.control, q.step.Y, q.step.err, q.step.G, q.step.H);
    }
    for (std::size_t k = 0; k < lanes.size(); ++k) {
        TrialSlot& q = *lanes[k];
        if (!(q.control && q.step.ok)) continue;
        q.H_new = q.step.H;
        q.adjust = adjust_step(rmax[k], q.control->order, q.H_new);
    }
}

}  // namespace microimpact::adaptive
