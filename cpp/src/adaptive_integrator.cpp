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
// A particle that moves inward again after having moved out is stuck (MODEL.md section 4),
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
// Counting: report.steps are the accepted steps (the step that holds an event counts once),
// bounded by mat.max_steps; report.force_evaluations are all evaluations of the force law
// (contact_force, or the continued tail formula), including those of rejected steps, of
// event location and of abandoned attempts.
#include "microimpact/adaptive_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "microimpact/detachment_tail.hpp"
#include "microimpact/reference_integrator.hpp"

namespace microimpact {
namespace {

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

ContactForce phase_force(PhaseSystem& sys, double h, double v) {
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

int rhs(double x, const double Y[], double dY[], void* params) {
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

const gsl_odeiv2_step_type* step_type(AdaptiveStepper stepper) {
    switch (stepper) {
        case AdaptiveStepper::rkck: return gsl_odeiv2_step_rkck;
        case AdaptiveStepper::rkf45: return gsl_odeiv2_step_rkf45;
        case AdaptiveStepper::rk8pd: break;
    }
    return gsl_odeiv2_step_rk8pd;
}

struct StepDeleter {
    void operator()(gsl_odeiv2_step* s) const { gsl_odeiv2_step_free(s); }
};
struct ControlDeleter {
    void operator()(gsl_odeiv2_control* c) const { gsl_odeiv2_control_free(c); }
};

// The events; each g fires when it goes from < 0 to >= 0.
enum class Event { yield, turning_point, tail_entry, free, stick };

// A point of the trajectory: the independent variable, the state and its derivative dY/dx.
struct Point {
    double x;
    Vec Y;
    Vec G;
};

// Root s in (0, 1) of the cubic Hermite interpolant with p(0) = g0 < 0 <= p(1) = g1 and
// slopes D0, D1 per unit s: the first guess of an event inside a step, no evaluations.
double hermite_root(double g0, double D0, double g1, double D1) {
    const auto p = [&](double s) {
        const double s2 = s * s, s3 = s2 * s;
        return (2.0 * s3 - 3.0 * s2 + 1.0) * g0 + (s3 - 2.0 * s2 + s) * D0 +
               (3.0 * s2 - 2.0 * s3) * g1 + (s3 - s2) * D1;
    };
    const auto dp = [&](double s) {
        const double s2 = s * s;
        return (6.0 * s2 - 6.0 * s) * (g0 - g1) + (3.0 * s2 - 4.0 * s + 1.0) * D0 +
               (3.0 * s2 - 2.0 * s) * D1;
    };
    double lo = 0.0, hi = 1.0;
    double s = g0 / (g0 - g1);  // secant
    for (int i = 0; i < 100; ++i) {
        const double ps = p(s);
        (ps >= 0.0 ? hi : lo) = s;
        double next = s - ps / dp(s);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - s) <= 4.0 * eps) return next;
        s = next;
    }
    return s;
}

class PhaseIntegrator {
public:
    PhaseIntegrator(const Material& mat, double v0, const AdaptiveOptions& options)
        : mat_(mat), sys_{mat, Phase::loading, Clock::quartic_time, initial_history(mat), 0} {
        // Scales of t, h, v, W; the tolerances are relative to them (see AdaptiveOptions).
        const double t_H = hertz_contact_time(mat, v0);
        const double h_hertz = std::pow(5.0 * mat.m * v0 * v0 / (4.0 * mat.k_H), 0.4);
        scale_ = {t_H, std::min(mat.a0, h_hertz), v0, 0.5 * mat.m * v0 * v0};
        rel_tol_ = options.rel_tol;
        const double abs_tol = options.abs_tol > 0.0 ? options.abs_tol : options.rel_tol;
        step_.reset(gsl_odeiv2_step_alloc(step_type(options.stepper), dim));
        control_.reset(gsl_odeiv2_control_scaled_new(abs_tol, options.rel_tol, 1.0, 0.0,
                                                     scale_.data(), dim));
        if (!step_ || !control_) throw std::bad_alloc();
        gsys_ = {&rhs, nullptr, dim, &sys_};
        now_.Y = {0.0, 0.0, v0, 0.0};
    }

    PhaseIntegrator(const PhaseIntegrator&) = delete;
    PhaseIntegrator& operator=(const PhaseIntegrator&) = delete;

    // Go on from the current state with a new phase and clock; H is the first trial step in
    // the new x. False if the force law fails there.
    bool enter(Phase phase, const ContactHistory& hist, Clock clock, double H) {
        sys_.phase = phase;
        sys_.hist = hist;
        sys_.clock = clock;
        switch (clock) {
            case Clock::time: now_.x = now_.Y[it]; break;
            case Clock::quartic_time: now_.x = std::sqrt(std::sqrt(now_.Y[it])); break;
            case Clock::quartic_gap:
                now_.x = std::sqrt(std::sqrt(std::max(now_.Y[ih] - hist.h_A, 0.0)));
                break;
        }
        H_ = H;
        grow_ = true;
        gsl_odeiv2_step_reset(step_.get());
        return rhs(now_.x, now_.Y.data(), now_.G.data(), &sys_) == GSL_SUCCESS;
    }

    // Back to a saved point (and its step) of the same phase, in time.
    void restore(const Point& p, double H) {
        sys_.clock = Clock::time;
        now_ = p;
        H_ = H;
        grow_ = false;
    }

    enum class Result { stepped, event, failed };

    // One accepted step, not beyond x_end if given (landing on it exactly), then the
    // earliest of `events` inside it: the current point is then the event.
    Result advance(std::span<const Event> events, std::optional<double> x_end, Event& fired) {
        if (steps_ >= mat_.max_steps) return Result::failed;
        const Point start = now_;
        double H = 0.0;
        if (!accepted_step(x_end, H)) return Result::failed;
        std::optional<Event> first;
        Point first_point{};
        for (const Event e : events) {
            if (!(g(e, start.Y) < 0.0 && g(e, now_.Y) >= 0.0)) continue;
            const Point p = locate(e, start, H);
            if (!first || p.Y[it] < first_point.Y[it]) {
                first = e;
                first_point = p;
            }
        }
        if (!first) return Result::stepped;
        now_ = first_point;
        fired = *first;
        return Result::event;
    }

    // In the unloading phase: is the particle about to reach h_A fast enough that the last
    // part is best integrated in x = (h - h_A)^(1/4)? It must arrive within about two trial
    // steps and, by a constant-deceleration estimate, keep at least half its speed.
    bool about_to_enter_tail() const {
        const double d = now_.Y[ih] - sys_.hist.h_A;
        const double v = now_.Y[iv];
        if (!(sys_.clock == Clock::time && v < 0.0 && d > 0.0)) return false;
        if (d / -v > 2.0 * H_) return false;
        const double v_A2 = v * v - 2.0 * std::max(now_.G[iv], 0.0) * d;
        return v_A2 >= 0.25 * (v * v);
    }

    const Point& now() const { return now_; }
    double next_step() const { return H_; }
    Clock clock() const { return sys_.clock; }
    // The next trial step as a step in t: dt = (dt/dx) dx.
    double next_step_in_time() const { return now_.G[it] * H_; }
    std::int64_t steps() const { return steps_; }
    std::int64_t evaluations() const { return sys_.evaluations; }

private:
    // g of each event and its derivative dg/dx from the state's derivative.
    double g(Event e, const Vec& Y) const {
        switch (e) {
            case Event::yield: return Y[ih] - mat_.h_Y;
            case Event::turning_point: return -Y[iv];
            case Event::tail_entry: return sys_.hist.h_A - Y[ih];
            case Event::free: return (sys_.hist.h_A - Y[ih]) - mat_.s_c;
            case Event::stick: break;
        }
        return Y[iv];
    }
    static double dg(Event e, const Vec& G) {
        switch (e) {
            case Event::yield: return G[ih];
            case Event::turning_point: return -G[iv];
            case Event::tail_entry:
            case Event::free: return -G[ih];
            case Event::stick: break;
        }
        return G[iv];
    }
    // |g| below which the event counts as located: the integration's own absolute error
    // level in the component that g measures, or its rounding level if that is larger.
    double g_tolerance(Event e, const Vec& Y) const {
        const bool on_h = e == Event::yield || e == Event::tail_entry || e == Event::free;
        const std::size_t i = on_h ? ih : iv;
        return std::max(rel_tol_ * scale_[i], 8.0 * eps * std::abs(Y[i]));
    }

    // One Runge-Kutta step of length H from `from`; false if the force law failed.
    bool trial(const Point& from, double H, Point& to, Vec& err) {
        to.x = from.x + H;
        to.Y = from.Y;
        const int status = gsl_odeiv2_step_apply(step_.get(), from.x, H, to.Y.data(), err.data(),
                                                 from.G.data(), to.G.data(), &gsys_);
        if (status != GSL_SUCCESS) return false;
        for (std::size_t i = 0; i < dim; ++i)
            if (!std::isfinite(to.Y[i]) || !std::isfinite(err[i])) return false;
        return true;
    }

    // Advance now_ by one accepted step, whose length goes to H.
    bool accepted_step(std::optional<double> x_end, double& H) {
        for (int rejections = 0; rejections < max_rejections; ++rejections) {
            bool landing = false;
            if (x_end && std::abs(*x_end - now_.x) <= std::abs(H_)) {
                H_ = *x_end - now_.x;
                landing = true;
            }
            if (!(now_.x + H_ != now_.x)) return false;  // step below the resolution of x
            Point next;
            Vec err;
            if (!trial(now_, H_, next, err)) {
                // The gap clock breaks down where v reaches 0: no point in shrinking.
                if (sys_.clock == Clock::quartic_gap) return false;
                H_ *= 0.25;
                grow_ = false;
                continue;
            }
            double H_new = H_;
            const int adjust = gsl_odeiv2_control_hadjust(control_.get(), step_.get(),
                                                          next.Y.data(), err.data(),
                                                          next.G.data(), &H_new);
            if (adjust == GSL_ODEIV_HADJ_DEC) {
                H_ = H_new;
                grow_ = false;
                continue;
            }
            H = H_;
            if (adjust == GSL_ODEIV_HADJ_INC && grow_) H_ = H_new;
            if (landing) {
                next.x = *x_end;
                if (sys_.clock == Clock::quartic_gap) next.Y[ih] = sys_.hist.h_A;  // x = 0
            }
            grow_ = true;
            now_ = next;
            ++steps_;
            return true;
        }
        return false;
    }

    // The point of event e inside the accepted step of length H from `start`, whose end
    // (now_) is past the event: Newton on the fraction s of the step, kept inside the
    // bracket [lo, hi] by bisection. Ends at the first iterate with |g| within tolerance, or
    // at the closest one when the step fraction cannot be resolved further.
    Point locate(Event e, const Point& start, double H) {
        double lo = 0.0, hi = 1.0;
        Point closest = now_;
        double g_closest = g(e, now_.Y);
        double s = hermite_root(g(e, start.Y), H * dg(e, start.G), g_closest, H * dg(e, now_.G));
        for (int i = 0; i < max_location_iterations; ++i) {
            Point p;
            Vec err;
            if (!trial(start, s * H, p, err)) {
                hi = s;  // cannot happen inside an accepted step; shrink and go on
                s = 0.5 * (lo + hi);
                continue;
            }
            const double gp = g(e, p.Y);
            (gp >= 0.0 ? hi : lo) = s;
            if (std::abs(gp) <= std::abs(g_closest)) {
                closest = p;
                g_closest = gp;
            }
            if (std::abs(gp) <= g_tolerance(e, p.Y)) break;
            double next = s - gp / (H * dg(e, p.G));
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            if (std::abs((next - s) * H) <= 4.0 * eps * std::abs(p.x)) break;
            s = next;
        }
        return closest;
    }

    const Material& mat_;
    PhaseSystem sys_;
    gsl_odeiv2_system gsys_{};
    std::unique_ptr<gsl_odeiv2_step, StepDeleter> step_;
    std::unique_ptr<gsl_odeiv2_control, ControlDeleter> control_;
    Vec scale_{};
    double rel_tol_ = 0.0;
    Point now_{};
    double H_ = 0.0;     // next trial step in x
    bool grow_ = true;   // false right after a rejection: the next step may not grow
    std::int64_t steps_ = 0;
};

void check_arguments(double v0, const AdaptiveOptions& options) {
    if (!(std::isfinite(v0) && v0 > 0.0))
        throw std::invalid_argument(fmt::format("adaptive integrator: v0 = {} must be > 0", v0));
    if (!(std::isfinite(options.rel_tol) && options.rel_tol > 0.0 && options.rel_tol < 1.0))
        throw std::invalid_argument(
            fmt::format("adaptive integrator: rel_tol = {} must be in (0, 1)", options.rel_tol));
    if (!(std::isfinite(options.abs_tol) && options.abs_tol >= 0.0 && options.abs_tol < 1.0))
        throw std::invalid_argument(
            fmt::format("adaptive integrator: abs_tol = {} must be in [0, 1)", options.abs_tol));
}

// The phases in order; returns the outcome, leaving the stop in `in` and the history in hist.
Outcome integrate(const Material& mat, double v0, PhaseIntegrator& in, ContactHistory& hist,
                  std::optional<double>& contact_time) {
    using Result = PhaseIntegrator::Result;
    const ContactHistory virgin = initial_history(mat);
    constexpr std::array<Event, 2> loading_events{Event::yield, Event::turning_point};
    constexpr std::array<Event, 1> yielded_loading_events{Event::turning_point};
    constexpr std::array<Event, 2> unloading_events{Event::tail_entry, Event::stick};
    constexpr std::array<Event, 2> tail_events{Event::free, Event::stick};
    constexpr std::array<Event, 0> no_events{};
    Event fired{};

    // Loading, in t = x^4 from x = 0; the first trial step is a tenth of the contact time's x.
    const double t_H = hertz_contact_time(mat, v0);
    hist = advance_history(mat, 0.0, virgin);
    if (!in.enter(Phase::loading, hist, Clock::quartic_time, 0.1 * std::sqrt(std::sqrt(t_H))))
        return Outcome::unfinished;
    for (bool yielded = false;;) {
        const Result r = in.advance(yielded ? std::span<const Event>(yielded_loading_events)
                                            : std::span<const Event>(loading_events),
                                    std::nullopt, fired);
        // h grows monotonically while loading: the history so far is that of the current h.
        hist = advance_history(mat, in.now().Y[ih], virgin);
        if (r == Result::failed) return Outcome::unfinished;
        if (r == Result::event && fired == Event::turning_point) break;
        // The yield point: F_rep turns from Hertz to linear (continuous in value and slope
        // only); a fresh start there keeps every step on one side of it.
        if (r == Result::event) yielded = true;
        const bool leave_quartic =
            in.clock() == Clock::quartic_time && in.now().Y[it] >= quartic_time_span * t_H;
        if (r == Result::event || leave_quartic) {
            const bool ok = leave_quartic
                                ? in.enter(Phase::loading, hist, Clock::time, in.next_step_in_time())
                                : in.enter(Phase::loading, hist, in.clock(), in.next_step());
            if (!ok) return Outcome::unfinished;
        }
    }

    // Unloading, in t, the last part in x = (h - h_A)^(1/4) when that is safe.
    if (!in.enter(Phase::unloading, hist, Clock::time, in.next_step_in_time()))
        return Outcome::unfinished;
    bool gap_clock = true;
    for (;;) {
        if (gap_clock && in.about_to_enter_tail()) {
            const Point saved = in.now();
            const double H_saved = in.next_step();
            // First trial step: the step in t mapped by dx/dt = v / (4 x^3), at most to x = 0.
            const double x0 = std::sqrt(std::sqrt(saved.Y[ih] - hist.h_A));
            const double H_x = H_saved * saved.Y[iv] / (4.0 * (x0 * x0 * x0));
            bool landed = in.enter(Phase::unloading, hist, Clock::quartic_gap, std::max(H_x, -x0));
            while (landed && in.now().x != 0.0)
                landed = in.advance(no_events, 0.0, fired) == Result::stepped &&
                         in.now().Y[iv] < 0.0;
            if (landed) break;
            in.restore(saved, H_saved);  // v came too close to 0: go on in t
            gap_clock = false;
            continue;
        }
        const Result r = in.advance(unloading_events, std::nullopt, fired);
        if (r == Result::failed) return Outcome::unfinished;
        if (r == Result::event && fired == Event::stick) return Outcome::stick;
        if (r == Result::event) break;
    }
    contact_time = in.now().Y[it];
    if (!(mat.s_c > 0.0)) return Outcome::rebound;  // tail_eps = 1: no tail, free at once

    // Tail, in t; first trial step: a tenth of the time to cross it or to stop in it.
    const double v = -in.now().Y[iv];
    const double H_tail = 0.1 * std::min(mat.s_c / v, v * mat.m / hist.F_HA);
    if (!in.enter(Phase::tail, hist, Clock::time, H_tail)) return Outcome::unfinished;
    for (;;) {
        const Result r = in.advance(tail_events, std::nullopt, fired);
        if (r == Result::failed) return Outcome::unfinished;
        if (r == Result::event) return fired == Event::free ? Outcome::rebound : Outcome::stick;
    }
}

}  // namespace

ImpactReport simulate_impact_adaptive(const Material& mat, double v0, const AdaptiveOptions& options) {
    check_arguments(v0, options);
    ImpactReport rep;
    rep.v0 = v0;
    rep.dt = 0.0;
    PhaseIntegrator in(mat, v0, options);
    rep.outcome = integrate(mat, v0, in, rep.hist, rep.contact_time);
    rep.steps = in.steps();
    rep.force_evaluations = in.evaluations();
    rep.W_damping = in.now().Y[iw];
    finish_report(mat, in.now().Y[iv], rep);
    return rep;
}

}  // namespace microimpact
