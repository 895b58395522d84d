// A second, independent integration mode: adaptive Runge-Kutta (GSL gsl_odeiv2) per
// contact phase, with the branch switches and the outcome events located by a safeguarded
// Newton iteration on the step length. It is checked against the reference scheme by
// convergence, not bit for bit. How phases and events work: adaptive_integrator.cpp.
#pragma once

#include <cstdint>

#include "microimpact/core/impact_report.hpp"

namespace microimpact {

// GSL explicit embedded Runge-Kutta pairs usable here (all give an exact dydt_out, so one
// force evaluation per step is saved by reusing it as the next step's first stage).
enum class AdaptiveStepper {
    rk8pd,   // Prince-Dormand 8(9), 13 evaluations per step: the default, best at tight tolerance
    rkck,    // Cash-Karp 4(5), 6 per step
    rkf45,   // Runge-Kutta-Fehlberg 4(5), 6 per step
};

struct AdaptiveOptions {
    // Local error allowed per step in each state component (t, h, v, W_damping), relative to
    // the component's size plus its scale (t: Hertz contact time, h: min(a0, Hertz overlap
    // at v0), v: v0, W: E_in). 1e-6 already gives the COR to about 2e-7 on the paper curves;
    // see tools/convergence_study.cpp.
    double rel_tol = 1e-10;
    // Absolute part, as a fraction of the same scales; 0 means "the same as rel_tol".
    double abs_tol = 0.0;
    AdaptiveStepper stepper = AdaptiveStepper::rk8pd;
    // Accepted steps of one impact before it counts as unfinished (the case key max_steps).
    std::int64_t max_steps = 100000000;
};

// Same model (docs/model.md sections 3 and 4) as simulate_impact, with the damping evaluated
// at the true velocity (docs/model.md section 8). report.dt is 0; report.steps counts accepted
// steps (budget options.max_steps); report.force_evaluations counts force-law calls, including rejected steps
// and event location. A step-size collapse is reported as unfinished, like an exhausted
// budget. Throws std::invalid_argument for v0 <= 0 or tolerances or a budget out of range.
ImpactReport simulate_impact_adaptive(const Material& mat, double v0,
                                      const AdaptiveOptions& options = {});

}  // namespace microimpact
