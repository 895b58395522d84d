#include "phase_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gsl/gsl_errno.h>

#include "microimpact/core/reference_integrator.hpp"

namespace microimpact::adaptive {

const gsl_odeiv2_step_type* step_type(AdaptiveStepper stepper) {
    switch (stepper) {
        case AdaptiveStepper::rkck: return gsl_odeiv2_step_rkck;
        case AdaptiveStepper::rkf45: return gsl_odeiv2_step_rkf45;
        case AdaptiveStepper::rk8pd: break;
    }
    return gsl_odeiv2_step_rk8pd;
}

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

PhaseIntegrator::PhaseIntegrator(const Material& mat, double v0, const AdaptiveOptions& options, TrialSlot* slot)
    : mat_(mat), sys_{mat, Phase::loading, Clock::quartic_time, initial_history(mat), 0},
      slot_(options.stepper == AdaptiveStepper::rk8pd ? slot : nullptr), max_steps_(options.max_steps) {
    // Scales of t, h, v, W; the tolerances are relative to them (see AdaptiveOptions). Below
    // the adhesion speed the motion is set by adhesion, not by v0 (docs/model.md section 5).
    const double v_ref = reference_speed(mat, v0);
    const double t_H = hertz_contact_time(mat, v_ref);
    const double h_hertz = std::pow(5.0 * mat.m * v_ref * v_ref / (4.0 * mat.k_H), 0.4);
    scale_ = {t_H, std::min(mat.a0, h_hertz), v_ref, 0.5 * mat.m * v_ref * v_ref};
    rel_tol_ = options.rel_tol;
    const double abs_tol = options.abs_tol > 0.0 ? options.abs_tol : options.rel_tol;
    gsys_ = {&rhs, nullptr, dim, &sys_};
    now_.Y = {0.0, 0.0, v0, 0.0};
    // In lanes the steps and their control are the lanes': no GSL objects to allocate.
    lane_control_ = {abs_tol, options.rel_tol, 1.0, 0.0, scale_, rk8pd::order};
    if (slot_) return;
    step_.reset(gsl_odeiv2_step_alloc(step_type(options.stepper), dim));
    control_.reset(gsl_odeiv2_control_scaled_new(abs_tol, options.rel_tol, 1.0, 0.0,
                                                 scale_.data(), dim));
    if (!step_ || !control_) throw std::bad_alloc();
}

// Go on from the current state with a new phase and clock; H is the first trial step in
// the new x. False if the force law fails there.
bool PhaseIntegrator::enter(Phase phase, const ContactHistory& hist, Clock clock, double H) {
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
    if (step_) gsl_odeiv2_step_reset(step_.get());
    return rhs(now_.x, now_.Y.data(), now_.G.data(), &sys_) == GSL_SUCCESS;
}

// Back to a saved point (and its step) of the same phase, in time.
void PhaseIntegrator::restore(const Point& p, double H) {
    sys_.clock = Clock::time;
    now_ = p;
    H_ = H;
    grow_ = false;
}

// One accepted step, not beyond x_end if given (landing on it exactly), then the
// earliest of `events` inside it: the current point is then the event.
Task<PhaseIntegrator::Result> PhaseIntegrator::advance(std::span<const Event> events, std::optional<double> x_end,
                                                       Event& fired) {
    if (steps_ >= max_steps_) co_return Result::failed;
    const Point start = now_;
    double H = 0.0;
    if (!co_await accepted_step(x_end, H)) co_return Result::failed;
    std::optional<Event> first;
    Point first_point{};
    for (const Event e : events) {
        if (!(g(e, start.Y) < 0.0 && g(e, now_.Y) >= 0.0)) continue;
        const Point p = co_await locate(e, start, now_, H);
        if (!first || p.Y[it] < first_point.Y[it]) {
            first = e;
            first_point = p;
        }
    }
    if (!first) co_return Result::stepped;
    // An event can fire and unfire inside one step: a slow particle passes the tail's cut-off
    // and turns back before the step ends, so `free` is negative at both ends and only `stick`
    // is seen. Every other event is tested at the first one's point too; one that has fired
    // by then fired earlier (the particle moves one way up to the first event: one crossing).
    for (const Event e : events) {
        if (e == *first || !(g(e, start.Y) < 0.0 && g(e, first_point.Y) >= 0.0)) continue;
        first_point = co_await locate(e, start, first_point, first_point.x - start.x);
        first = e;
    }
    now_ = first_point;
    fired = *first;
    co_return Result::event;
}

// In the unloading phase: is the particle about to reach h_A fast enough that the last
// part is best integrated in x = (h - h_A)^(1/4)? It must arrive within about two trial
// steps and, by a constant-deceleration estimate, keep at least half its speed.
bool PhaseIntegrator::about_to_enter_tail() const {
    const double d = now_.Y[ih] - sys_.hist.h_A;
    const double v = now_.Y[iv];
    if (!(sys_.clock == Clock::time && v < 0.0 && d > 0.0)) return false;
    if (d / -v > 2.0 * H_) return false;
    const double v_A2 = v * v - 2.0 * std::max(now_.G[iv], 0.0) * d;
    return v_A2 >= 0.25 * (v * v);
}

// g of each event and its derivative dg/dx from the state's derivative.
double PhaseIntegrator::g(Event e, const Vec& Y) const {
    switch (e) {
        case Event::yield: return Y[ih] - mat_.h_Y;
        case Event::turning_point: return -Y[iv];
        case Event::tail_entry: return sys_.hist.h_A - Y[ih];
        case Event::free: return (sys_.hist.h_A - Y[ih]) - mat_.s_c;
        case Event::stick: break;
    }
    return Y[iv];
}

double PhaseIntegrator::dg(Event e, const Vec& G) {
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
double PhaseIntegrator::g_tolerance(Event e, const Vec& Y) const {
    const bool on_h = e == Event::yield || e == Event::tail_entry || e == Event::free;
    const std::size_t i = on_h ? ih : iv;
    return std::max(rel_tol_ * scale_[i], 8.0 * eps * std::abs(Y[i]));
}

namespace {

// A trial step that ends with numbers only (the solution and its error estimate).
bool finite_step(const Vec& Y, const Vec& err) {
    for (std::size_t i = 0; i < dim; ++i)
        if (!std::isfinite(Y[i]) || !std::isfinite(err[i])) return false;
    return true;
}

}  // namespace

// One GSL Runge-Kutta step of length H from `from`; false if the force law failed.
bool PhaseIntegrator::gsl_trial(const Point& from, double H, Point& to, Vec& err) {
    to.x = from.x + H;
    to.Y = from.Y;
    const int status = gsl_odeiv2_step_apply(step_.get(), from.x, H, to.Y.data(), err.data(),
                                             from.G.data(), to.G.data(), &gsys_);
    return status == GSL_SUCCESS && finite_step(to.Y, err);
}

// Alone: GSL's step now, no wait. In lanes: the step goes to the slot and the coroutine waits.
bool PhaseIntegrator::Trial::await_ready() {
    if (!in.slot_) {
        ok = in.gsl_trial(from, H, to, err);
        return true;
    }
    in.slot_->step = {&in.sys_, from.x, H, from.Y, from.G, {}, false};
    in.slot_->control = controlled ? &in.lane_control_ : nullptr;
    return false;
}

bool PhaseIntegrator::Trial::await_resume() {
    if (!in.slot_) return ok;
    const StepLane& step = in.slot_->step;
    to = {from.x + H, step.Y, step.G};
    err = step.err;
    return step.ok && finite_step(to.Y, err);
}

// Advance now_ by one accepted step, whose length goes to H.
Task<bool> PhaseIntegrator::accepted_step(std::optional<double> x_end, double& H) {
    for (int rejections = 0; rejections < max_rejections; ++rejections) {
        bool landing = false;
        if (x_end && std::abs(*x_end - now_.x) <= std::abs(H_)) {
            H_ = *x_end - now_.x;
            landing = true;
        }
        if (!(now_.x + H_ != now_.x)) co_return false;  // step below the resolution of x
        Point next;
        Vec err;
        if (!co_await trial(now_, H_, next, err, true)) {
            // The gap clock breaks down where v reaches 0: no point in shrinking.
            if (sys_.clock == Clock::quartic_gap) co_return false;
            H_ *= 0.25;
            grow_ = false;
            continue;
        }
        double H_new = H_;
        int adjust = GSL_ODEIV_HADJ_NIL;
        if (slot_) {  // the lanes' control, GSL's bits (step_control.hpp)
            H_new = slot_->H_new;
            adjust = slot_->adjust;
        } else {
            adjust = gsl_odeiv2_control_hadjust(control_.get(), step_.get(), next.Y.data(), err.data(),
                                                next.G.data(), &H_new);
        }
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
        co_return true;
    }
    co_return false;
}

// The point of event e inside the step of length H from `start` to `end`, which is past the
// event: Newton on the fraction s of the step, kept inside the bracket [lo, hi] by
// bisection. Ends at the first iterate with |g| within tolerance, or at the closest one
// when the step fraction cannot be resolved further.
Task<Point> PhaseIntegrator::locate(Event e, const Point& start, const Point& end, double H) {
    double lo = 0.0, hi = 1.0;
    Point closest = end;
    double g_closest = g(e, end.Y);
    double s = hermite_root(g(e, start.Y), H * dg(e, start.G), g_closest, H * dg(e, end.G));
    for (int i = 0; i < max_location_iterations; ++i) {
        Point p;
        Vec err;
        if (!co_await trial(start, s * H, p, err)) {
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
    co_return closest;
}

}  // namespace microimpact::adaptive
