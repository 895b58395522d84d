// A second, independent integration mode: adaptive Runge-Kutta (GSL gsl_odeiv2) per
// contact phase, with the branch switches and the outcome events located by bisection.
// It is checked against the reference scheme by convergence, not bit for bit.
#pragma once

#include "microimpact/impact.hpp"

namespace microimpact {

struct AdaptiveOptions {
    double rel_tol = 1e-10;   // local error control of gsl_odeiv2
    double abs_tol = 0.0;     // scaled per state component internally when 0
};

// Same model (MODEL.md sections 3 and 4) as simulate_impact, with the damping evaluated at
// the true velocity. report.dt is 0; report.force_evaluations counts force-law calls.
ImpactReport simulate_impact_adaptive(const Material& mat, double v0,
                                      const AdaptiveOptions& options = {});

}  // namespace microimpact
