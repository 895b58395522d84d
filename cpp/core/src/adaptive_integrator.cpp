// The adaptive, event-located integration mode.
//
// Equations: dh/dt = v, m dv/dt = -F(h, v, history), dW/dt = F_d v (W = W_damping), with the
// contact law of contact_law.hpp and the damping at the true velocity v (no predictor).
//
// Phases. The force is smooth inside a contact branch but not across a branch switch, so
// the impact is integrated phase by phase, each with a right-hand side that is one formula:
//
//   loading    branch A, from h = 0, v = v0 (jump in: F_c = -F_H0 at once). The history is
//              the loading curve itself (h_U = h), so the force depends on (h, v) only: it
//              is evaluated with advance_history(h) of the initial history, which also
//              continues it smoothly past the turning point inside a step.
//              Events: h = h_Y (yield: F_rep turns from Hertz to linear, continuous in value
//              and slope only, so the phase restarts there and no step straddles it);
//              v = 0 (turning point). h_U is the overlap there; the history becomes
//              advance_history(h_U) and stays frozen for the rest of the impact.
//   unloading  branch B with the frozen history; the particle moves outward (v < 0) from
//              the first step on. Events: h = h_A (enter the tail; its time is the contact
//              time) or v = 0 from below (stick).
//   tail       branch C with the frozen history; past the cut-off s = s_c the tail formula is
//              continued so that a step crossing the cut-off stays smooth.
//              Events: s = h_A - h = s_c (free: rebound with the velocity there, which free
//              flight keeps) or v = 0 from below (stick).
// A particle that moves inward again after having moved out is stuck (docs/model.md section 4.1),
// so re-contact is never integrated: every impact is loading, then unloading, then tail.
//
// Independent variable. The force has weak singularities where a contact branch begins or
// ends: F ~ d^1.5 and F_d ~ d^0.25 v with d = h on A and d = h - h_A on B, d = 0 at t = 0 and
// at the tail entry. Stepping in t there costs many small and rejected steps, so the state
// Y = (t, h, v, W) is integrated in a variable x that makes the solution smooth:
//   loading: t = x^4 (h ~ v0 t, so d^0.25 ~ x) up to t = 0.03 t_H, then t;
//   unloading, last part: x = (h - h_A)^(1/4), integrated down to x = 0, i.e. exactly to the
//     tail entry; used only when the particle is about to reach h_A at a speed that stays
//     well away from 0 (dt/dx = 4 x^3 / v), otherwise, or if it fails, the phase goes on in t;
//   elsewhere: x = t.
//
// Steps: GSL's explicit embedded Runge-Kutta pairs (gsl_odeiv2_step_apply) with GSL's step
// size control (gsl_odeiv2_control_scaled_new / hadjust), driven by a loop of our own so that
// steps, rejections and force evaluations are counted and an event can end a step; the step
// size does not grow right after a rejection. After each accepted step every event function g
// of the phase (each written to fire when g goes from < 0 to >= 0) is tested at both ends. If
// one changed sign, the event inside the step is found by a Newton iteration on the step
// length, started from the root of the cubic Hermite interpolant of g and safeguarded by
// bisection; each iterate is one Runge-Kutta step from the start of the accepted step (so no
// less accurate than the accepted step), and dg/dx is known from the state. The earliest
// event of the step wins; the state there starts the next phase, or ends the impact.
//
// Lanes: every function that takes trial steps is a coroutine (adaptive/task.hpp). Alone
// (simulate_impact_adaptive) each trial step is GSL's at once; in lanes (adaptive_lanes.cpp,
// the scatter's and fit's impacts) it waits until the driver has taken the lanes' trial steps
// together in the lane-wise rk8pd step (adaptive/rk8pd_lanes.hpp) and their step-size
// controls side by side (adaptive/step_control.hpp), both of which give GSL's bits.
//
// Counting: report.steps are the accepted steps (the step that holds an event counts once),
// bounded by options.max_steps; report.force_evaluations are all evaluations of the force law
// (contact_force, or the continued tail formula), including those of rejected steps, of
// event location and of abandoned attempts.
#include "microimpact/core/adaptive_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "adaptive/phase_integrator.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {
namespace {

using namespace adaptive;
using Result = PhaseIntegrator::Result;

void check_arguments(double v0, const AdaptiveOptions& options) {
    if (!(std::isfinite(v0) && v0 > 0.0))
        throw std::invalid_argument("adaptive integrator: v0 = " + shortest(v0) + " must be > 0");
    if (!(std::isfinite(options.rel_tol) && options.rel_tol > 0.0 && options.rel_tol < 1.0))
        throw std::invalid_argument("adaptive integrator: rel_tol = " + shortest(options.rel_tol) +
                                    " must be in (0, 1)");
    if (!(std::isfinite(options.abs_tol) && options.abs_tol >= 0.0 && options.abs_tol < 1.0))
        throw std::invalid_argument("adaptive integrator: abs_tol = " + shortest(options.abs_tol) +
                                    " must be in [0, 1)");
    if (!(options.max_steps >= 1))
        throw std::invalid_argument("adaptive integrator: max_steps = " + std::to_string(options.max_steps) +
                                    " must be >= 1");
}

// Loading, in t = x^4 from x = 0, up to the turning point; the first trial step is a tenth of
// the contact time's x. False if the integration failed (unfinished).
Task<bool> integrate_loading(const Material& mat, double v0, PhaseIntegrator& in, ContactHistory& hist) {
    const ContactHistory virgin = initial_history(mat);
    static constexpr std::array<Event, 2> loading_events{Event::yield, Event::turning_point};
    static constexpr std::array<Event, 1> yielded_loading_events{Event::turning_point};
    Event fired{};
    const double t_H = hertz_contact_time(mat, reference_speed(mat, v0));
    hist = advance_history(mat, 0.0, virgin);
    if (!in.enter(Phase::loading, hist, Clock::quartic_time, 0.1 * std::sqrt(std::sqrt(t_H)))) co_return false;
    for (bool yielded = false;;) {
        // An elastic particle has no yield point to watch for.
        const Result r = co_await in.advance(yielded || mat.elastic ? std::span<const Event>(yielded_loading_events)
                                                                    : std::span<const Event>(loading_events),
                                             std::nullopt, fired);
        // h grows monotonically while loading: the history so far is that of the current h
        // (settled: the unloading phase needs its pull-off).
        hist = settled(mat, advance_history(mat, in.now().Y[ih], virgin));
        if (r == Result::failed) co_return false;
        if (r == Result::event && fired == Event::turning_point) co_return true;
        // The yield point: F_rep turns from Hertz to linear (continuous in value and slope
        // only); a fresh start there keeps every step on one side of it.
        if (r == Result::event) yielded = true;
        const bool leave_quartic =
            in.clock() == Clock::quartic_time && in.now().Y[it] >= quartic_time_span * t_H;
        if (r == Result::event || leave_quartic) {
            const bool ok = leave_quartic
                                ? in.enter(Phase::loading, hist, Clock::time, in.next_step_in_time())
                                : in.enter(Phase::loading, hist, in.clock(), in.next_step());
            if (!ok) co_return false;
        }
    }
}

// The last part of unloading in x = (h - h_A)^(1/4), down to x = 0 (the tail entry). False,
// with the integrator back at `saved`, where v came too close to 0 for that clock.
Task<bool> land_on_tail_entry(PhaseIntegrator& in, const ContactHistory& hist) {
    static constexpr std::array<Event, 0> no_events{};
    Event fired{};
    const Point saved = in.now();
    const double H_saved = in.next_step();
    // First trial step: the step in t mapped by dx/dt = v / (4 x^3), at most to x = 0.
    const double x0 = std::sqrt(std::sqrt(saved.Y[ih] - hist.h_A));
    const double H_x = H_saved * saved.Y[iv] / (4.0 * (x0 * x0 * x0));
    bool landed = in.enter(Phase::unloading, hist, Clock::quartic_gap, std::max(H_x, -x0));
    while (landed && in.now().x != 0.0)
        landed = co_await in.advance(no_events, 0.0, fired) == Result::stepped && in.now().Y[iv] < 0.0;
    if (!landed) in.restore(saved, H_saved);  // go on in t
    co_return landed;
}

// Unloading, in t, the last part in x = (h - h_A)^(1/4) when that is safe: to the tail
// entry (nothing: go on) or to a stick or a failure (that outcome).
Task<std::optional<Outcome>> integrate_unloading(PhaseIntegrator& in, const ContactHistory& hist) {
    static constexpr std::array<Event, 2> unloading_events{Event::tail_entry, Event::stick};
    Event fired{};
    if (!in.enter(Phase::unloading, hist, Clock::time, in.next_step_in_time())) co_return Outcome::unfinished;
    bool gap_clock = true;
    for (;;) {
        if (gap_clock && in.about_to_enter_tail()) {
            if (co_await land_on_tail_entry(in, hist)) co_return std::nullopt;
            gap_clock = false;
            continue;
        }
        const Result r = co_await in.advance(unloading_events, std::nullopt, fired);
        if (r == Result::failed) co_return Outcome::unfinished;
        if (r == Result::event && fired == Event::stick) co_return Outcome::stick;
        if (r == Result::event) co_return std::nullopt;
    }
}

// The tail, in t; first trial step: a tenth of the time to cross it or to stop in it.
Task<Outcome> integrate_tail(const Material& mat, PhaseIntegrator& in, const ContactHistory& hist) {
    static constexpr std::array<Event, 2> tail_events{Event::free, Event::stick};
    Event fired{};
    if (!(mat.s_c > 0.0)) co_return Outcome::rebound;  // tail_eps = 1: no tail, free at once
    const double v = -in.now().Y[iv];
    const double H_tail = 0.1 * std::min(mat.s_c / v, v * mat.m / hist.F_HA);
    if (!in.enter(Phase::tail, hist, Clock::time, H_tail)) co_return Outcome::unfinished;
    for (;;) {
        const Result r = co_await in.advance(tail_events, std::nullopt, fired);
        if (r == Result::failed) co_return Outcome::unfinished;
        if (r == Result::event) co_return fired == Event::free ? Outcome::rebound : Outcome::stick;
    }
}

// The phases in order; returns the outcome, leaving the stop in `in` and the history in hist.
Task<Outcome> integrate(const Material& mat, double v0, PhaseIntegrator& in, ContactHistory& hist,
                        std::optional<double>& contact_time) {
    if (!co_await integrate_loading(mat, v0, in, hist)) co_return Outcome::unfinished;
    if (const std::optional<Outcome> stop = co_await integrate_unloading(in, hist)) co_return *stop;
    contact_time = in.now().Y[it];
    co_return co_await integrate_tail(mat, in, hist);
}

ImpactReport checked_start(double v0, const AdaptiveOptions& options) {
    check_arguments(v0, options);
    ImpactReport rep;
    rep.v0 = v0;
    rep.dt = 0.0;
    return rep;
}

}  // namespace

namespace adaptive {

ImpactRun::ImpactRun(const Material& mat, double v0, const AdaptiveOptions& options, TrialSlot* slot)
    : mat(mat), rep(checked_start(v0, options)), in(mat, v0, options, slot),
      task(integrate(mat, v0, in, rep.hist, rep.contact_time)) {}

ImpactReport ImpactRun::finish() {
    rep.outcome = task.result();
    rep.steps = in.steps();
    rep.force_evaluations = in.evaluations();
    rep.W_damping = in.now().Y[iw];
    rep.h_stop = in.now().Y[ih];
    finish_report(mat, in.now().Y[iv], rep);
    return rep;
}

}  // namespace adaptive

ImpactReport simulate_impact_adaptive(const Material& mat, double v0, const AdaptiveOptions& options) {
    ImpactRun run(mat, v0, options, nullptr);
    run.task.start();  // alone, no trial step waits: the whole impact
    return run.finish();
}

}  // namespace microimpact
