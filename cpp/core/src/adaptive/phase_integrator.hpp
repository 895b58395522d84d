// The machinery of the adaptive mode (adaptive_integrator.cpp says how it works): the state
// Y = (t, h, v, W_damping), the phases and clocks, the events, and PhaseIntegrator, which
// takes accepted Runge-Kutta steps in one phase and locates the events inside them. Its steps
// are coroutines (task.hpp) whose trial steps are GSL's, or, for an impact in lanes, wait
// for the lanes' step (rk8pd_lanes.hpp, the same bits).
// Internal to the core library.
#pragma once

#include <array>
#include <coroutine>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>

#include <gsl/gsl_odeiv2.h>

#include "microimpact/core/reference_integrator.hpp"
#include "phase_rhs.hpp"
#include "rk8pd_lanes.hpp"
#include "step_control.hpp"
#include "task.hpp"

namespace microimpact::adaptive {

const gsl_odeiv2_step_type* step_type(AdaptiveStepper stepper);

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
double hermite_root(double g0, double D0, double g1, double D1);

class PhaseIntegrator {
public:
    // With a slot (rk8pd only), the trial steps wait there for the lanes; without, GSL's.
    PhaseIntegrator(const Material& mat, double v0, const AdaptiveOptions& options, TrialSlot* slot = nullptr);

    PhaseIntegrator(const PhaseIntegrator&) = delete;
    PhaseIntegrator& operator=(const PhaseIntegrator&) = delete;

    // Go on from the current state with a new phase and clock; H is the first trial step in
    // the new x. False if the force law fails there.
    bool enter(Phase phase, const ContactHistory& hist, Clock clock, double H);

    // Back to a saved point (and its step) of the same phase, in time.
    void restore(const Point& p, double H);

    enum class Result { stepped, event, failed };

    // One accepted step, not beyond x_end if given (landing on it exactly), then the
    // earliest of `events` inside it: the current point is then the event.
    Task<Result> advance(std::span<const Event> events, std::optional<double> x_end, Event& fired);

    // In the unloading phase: is the particle about to reach h_A fast enough that the last
    // part is best integrated in x = (h - h_A)^(1/4)? It must arrive within about two trial
    // steps and, by a constant-deceleration estimate, keep at least half its speed.
    bool about_to_enter_tail() const;

    const Point& now() const { return now_; }
    double next_step() const { return H_; }
    Clock clock() const { return sys_.clock; }
    // The next trial step as a step in t: dt = (dt/dx) dx.
    double next_step_in_time() const { return now_.G[it] * H_; }
    std::int64_t steps() const { return steps_; }
    std::int64_t evaluations() const { return sys_.evaluations; }

private:
    // g of each event and its derivative dg/dx from the state's derivative.
    double g(Event e, const Vec& Y) const;
    static double dg(Event e, const Vec& G);
    // |g| below which the event counts as located: the integration's own absolute error
    // level in the component that g measures, or its rounding level if that is larger.
    double g_tolerance(Event e, const Vec& Y) const;

    // One Runge-Kutta step of length H from `from` (co_await: false if the force law failed):
    // GSL's at once, or, in lanes, the lanes' step once the driver has taken it, with the
    // lanes' step-size control if `controlled` (its result in the slot).
    struct Trial {
        PhaseIntegrator& in;
        const Point& from;
        double H;
        Point& to;
        Vec& err;
        bool controlled;
        bool ok = false;
        bool await_ready();
        void await_suspend(std::coroutine_handle<> h) { in.slot_->waiting = h; }
        bool await_resume();
    };
    Trial trial(const Point& from, double H, Point& to, Vec& err, bool controlled = false) {
        return {*this, from, H, to, err, controlled};
    }
    bool gsl_trial(const Point& from, double H, Point& to, Vec& err);

    // Advance now_ by one accepted step, whose length goes to H.
    Task<bool> accepted_step(std::optional<double> x_end, double& H);

    // The point of event e inside the step of length H from `start` to `end`, which is past
    // the event: Newton on the fraction s of the step, kept inside the bracket [lo, hi] by
    // bisection. Ends at the first iterate with |g| within tolerance, or at the closest one
    // when the step fraction cannot be resolved further.
    Task<Point> locate(Event e, const Point& start, const Point& end, double H);

    const Material& mat_;
    PhaseSystem sys_;
    gsl_odeiv2_system gsys_{};
    TrialSlot* slot_;
    std::unique_ptr<gsl_odeiv2_step, StepDeleter> step_;           // none in lanes
    std::unique_ptr<gsl_odeiv2_control, ControlDeleter> control_;  // none in lanes
    StepControl lane_control_{};  // control_'s rule, for the lanes (step_control.hpp)
    std::int64_t max_steps_;
    Vec scale_{};
    double rel_tol_ = 0.0;
    Point now_{};
    double H_ = 0.0;     // next trial step in x
    bool grow_ = true;   // false right after a rejection: the next step may not grow
    std::int64_t steps_ = 0;
};

// One adaptive impact under way (adaptive_integrator.cpp): its integrator, its report so far
// and the coroutine of its phases, not yet started. It stays in place: the coroutine refers to
// its members. Throws std::invalid_argument for arguments out of range.
struct ImpactRun {
    ImpactRun(const Material& mat, double v0, const AdaptiveOptions& options, TrialSlot* slot);
    ImpactRun(const ImpactRun&) = delete;
    ImpactRun& operator=(const ImpactRun&) = delete;

    // The report, once the task is done.
    ImpactReport finish();

    const Material& mat;
    ImpactReport rep;
    PhaseIntegrator in;
    Task<Outcome> task;
};

}  // namespace microimpact::adaptive

namespace microimpact {

// The feed's impacts, `lanes` (1 to max_lanes) at a time on this thread, their trial steps
// side by side (adaptive_lanes.cpp): each report is simulate_impact_adaptive's bit for bit.
// Only rk8pd has a lane-wise step: with another stepper the impacts run one after another.
// Throws std::invalid_argument for lanes out of range or arguments simulate_impact_adaptive
// refuses.
void simulate_adaptive_in_lanes(const Material& mat, const AdaptiveOptions& options, unsigned lanes,
                                const ImpactFeed& feed);

}  // namespace microimpact
