#include "microimpact/reference_integrator.hpp"

#include <algorithm>
#include <cmath>

namespace microimpact {

double hertz_contact_time(const Material& mat, double v0) {
    return 2.868 * std::pow((mat.m * mat.m) / (mat.R * mat.E_j * mat.E_j * v0), 0.2);
}

double time_step(const Material& mat, double v0) {
    const double t_H = hertz_contact_time(mat, v0);
    return std::min(t_H / static_cast<double>(mat.n_hertz),
                    mat.a0 / (static_cast<double>(mat.n_gap) * v0));
}

// Velocity Verlet step for step as legacy_fortran/src/impact.f90, simulate_impact: the
// same expressions in the same order, so the two agree to the bit.
ImpactReport simulate_impact(const Material& mat, double v0, TraceSink* trace) {
    ImpactReport rep;
    rep.v0 = v0;
    const double dt = time_step(mat, v0);
    rep.dt = dt;

    double h = 0.0;
    double v = v0;
    // Jump in: the adhesion acts from h = 0 on.
    ContactHistory hist = advance_history(mat, h, initial_history(mat));
    ContactForce f = contact_force(mat, h, v, hist);
    double a = -f.F / mat.m;
    double F_d = f.F_d;
    if (trace) trace->record({0, 0.0, h, v, f.F, f.F_d, f.branch});

    double W_damping = 0.0;
    bool moved_out = false;
    std::int64_t n = 0;
    for (;;) {
        const double h_new = h + v * dt + 0.5 * a * dt * dt;
        const double v_star = v + a * dt;
        hist = advance_history(mat, h_new, hist);
        f = contact_force(mat, h_new, v_star, hist);
        const double a_new = -f.F / mat.m;
        const double v_new = v + 0.5 * (a + a_new) * dt;
        // Trapezoidal work of the damping force over the step (each term >= 0).
        W_damping = W_damping + (0.5 * (F_d + f.F_d)) * (0.5 * (v + v_new)) * dt;
        n = n + 1;
        const double t = static_cast<double>(n) * dt;
        h = h_new;
        v = v_new;
        a = a_new;
        F_d = f.F_d;
        if (trace) trace->record({n, t, h, v, f.F, F_d, f.branch});

        if (v < 0.0) moved_out = true;
        if (moved_out && !rep.contact_time && h <= hist.h_A) rep.contact_time = t;
        if (moved_out && v > 0.0) {
            rep.outcome = Outcome::stick;
            break;
        }
        if (v < 0.0 && hist.h_A - h >= mat.s_c) {
            rep.outcome = Outcome::rebound;
            break;
        }
        if (n == mat.max_steps) break;  // unfinished
    }
    rep.hist = hist;
    rep.steps = n;
    rep.force_evaluations = n + 1;
    rep.W_damping = W_damping;
    finish_report(mat, v, rep);
    return rep;
}

}  // namespace microimpact
