// The adaptive, event-located mode (simulate_impact_adaptive) against the reference scheme and
// against closed forms: the paper curves agree away from thresholds, the energy budget closes,
// pure Hertz is reproduced exactly, and the reference COR converges to the adaptive one.
// The expected values come from the case files, from closed forms or from the reference
// scheme, never from the adaptive mode itself.
#define BOOST_TEST_MODULE adaptive
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "microimpact/core/adaptive_integrator.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/detachment_tail.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
namespace fs = std::filesystem;
using namespace microimpact;

namespace {

using test::paper_curves;

Material curve_material(const std::string& name) { return test::material_of(test::paper_case(name)); }

std::string outcome_name(Outcome o) { return std::string(to_string(o)); }

// About 8 velocities per curve spread over its grid (every 15th of the 120 points), each
// with the reference reports of it and of its two grid neighbours.
struct Sample {
    double v0;
    ImpactReport ref, ref_below, ref_above;
};
std::vector<Sample> samples(const Case& c, const Material& mat) {
    const std::vector<double> grid = velocity_grid(c.grid);
    std::vector<Sample> out;
    for (std::size_t i = 7; i + 1 < grid.size(); i += 15)
        out.push_back({grid[i], simulate_impact(mat, grid[i], c.reference),
                       simulate_impact(mat, grid[i - 1], c.reference), simulate_impact(mat, grid[i + 1], c.reference)});
    return out;
}

// Away from thresholds: the reference outcome and yield state are those of both grid
// neighbours (no critical sticking velocity and no yield velocity in between).
bool away_from_thresholds(const Sample& s) {
    for (const ImpactReport* n : {&s.ref_below, &s.ref_above})
        if (n->outcome != s.ref.outcome || n->hist.yielded != s.ref.hist.yielded) return false;
    return true;
}

}  // namespace

// (a) The COR of both modes agrees to 1e-4 on every paper curve away from thresholds. Points
// next to a critical sticking velocity are left out: there the COR rises from 0 with an
// infinite slope, and the reference's small shift of that velocity becomes a large COR
// difference (up to 3e-4 at the first rebounding grid point). Measured on the 84 points
// compared: at most 3.5e-5 on the damped curves (where the reference's d^0.25 start and end
// of contact limit it to order 1.25), 1.1e-6 on the undamped ones.
BOOST_DATA_TEST_CASE(cor_agrees_with_reference_on_paper_curves, bdata::make(paper_curves()), name) {
    const Case c = test::paper_case(name);
    const Material mat = test::material_of(c);
    int compared = 0, rebounds = 0;
    for (const Sample& s : samples(c, mat)) {
        if (!away_from_thresholds(s)) {
            BOOST_TEST_MESSAGE(name << ": v0 = " << s.v0 << " next to a threshold, skipped");
            continue;
        }
        const ImpactReport a = simulate_impact_adaptive(mat, s.v0);
        BOOST_TEST((a.outcome == s.ref.outcome), name << ", v0 = " << s.v0 << ": adaptive "
                   << outcome_name(a.outcome) << ", reference " << outcome_name(s.ref.outcome));
        BOOST_TEST((a.hist.yielded == s.ref.hist.yielded), name << ", v0 = " << s.v0 << ": yielded differs");
        if (a.outcome != s.ref.outcome || !a.cor || !s.ref.cor) continue;
        ++compared;
        if (a.outcome == Outcome::rebound) ++rebounds;
        const double diff = std::fabs(*a.cor - *s.ref.cor);
        BOOST_TEST_MESSAGE(name << ": v0 = " << s.v0 << " " << outcome_name(a.outcome)
                           << " |COR_adaptive - COR_reference| = " << diff);
        BOOST_TEST(diff <= 1e-4, name << ", v0 = " << s.v0 << ": COR adaptive " << *a.cor
                   << ", reference " << *s.ref.cor << ", difference " << diff);
    }
    // Not vacuous: most samples are compared, and some of them rebound.
    BOOST_TEST(compared >= 6, name << ": only " << compared << " points compared");
    BOOST_TEST(rebounds >= 3, name << ": only " << rebounds << " rebounds compared");
}

// (b) The energy budget closes: W_contact = E_in - E_out - W_damping (W_damping integrated as
// a state component) equals the loop area of branches A, B, C for the reached history.
// Measured: at most 2e-11 E_in at the default tolerance.
BOOST_DATA_TEST_CASE(energy_budget_closes, bdata::make(paper_curves()), name) {
    const Case c = test::paper_case(name);
    const Material mat = test::material_of(c);
    int rebounds = 0;
    for (const double v0 : velocity_grid({c.grid.v_min, c.grid.v_max, 25})) {
        const ImpactReport a = simulate_impact_adaptive(mat, v0);
        BOOST_TEST((a.W_damping >= 0.0), name << ", v0 = " << v0 << ": W_damping " << a.W_damping);
        if (c.material.damping == 0.0) BOOST_TEST(a.W_damping == 0.0, name << ", v0 = " << v0);
        if (a.outcome != Outcome::rebound) continue;
        ++rebounds;
        const double gap = std::fabs(*a.W_contact - *a.W_contact_closed_form) / a.E_in;
        BOOST_TEST(gap <= 1e-8, name << ", v0 = " << v0 << ": |W_contact - W_contact_closed_form| = "
                   << gap << " E_in (W_contact " << *a.W_contact << " J, closed form "
                   << *a.W_contact_closed_form << " J)");
    }
    BOOST_TEST(rebounds >= 5, name << ": only " << rebounds << " rebounds");
}

// (c) Pure Hertz (no adhesion, no damping, elastic): the impact is conservative, so COR = 1;
// the largest overlap is h_max = (5 m v0^2 / (4 k_H))^(2/5) and the contact lasts
// t_c = 2 (h_max / v0) int_0^1 (1 - x^2.5)^-0.5 dx = (4/5) B(2/5, 1/2) h_max / v0.
const std::vector<double> hertz_velocities = {1e-3, 0.01, 0.3, 1.0, 10.0, 50.0, 300.0};

BOOST_DATA_TEST_CASE(pure_hertz_is_exact, bdata::make(hertz_velocities), v0) {
    Case c;
    c.material.adhesion_force = 0.0;
    const Material mat = test::material_of(c);
    const ImpactReport a = simulate_impact_adaptive(mat, v0);
    BOOST_TEST_REQUIRE((a.outcome == Outcome::rebound), "v0 = " << v0 << ": " << outcome_name(a.outcome));
    const double h_max = std::pow(5.0 * mat.m * v0 * v0 / (4.0 * mat.k_H), 0.4);
    const double t_c = 0.8 * std::beta(0.4, 0.5) * h_max / v0;
    BOOST_TEST(std::fabs(*a.cor - 1.0) <= 1e-8, "v0 = " << v0 << ": COR " << *a.cor);
    BOOST_TEST(std::fabs(a.hist.h_U / h_max - 1.0) <= 1e-8,
               "v0 = " << v0 << ": h_U " << a.hist.h_U << " m, closed form " << h_max << " m");
    BOOST_TEST_REQUIRE(a.contact_time.has_value(), "v0 = " << v0);
    BOOST_TEST(std::fabs(*a.contact_time / t_c - 1.0) <= 1e-8,
               "v0 = " << v0 << ": contact time " << *a.contact_time << " s, closed form " << t_c << " s");
    BOOST_TEST(!a.hist.yielded);
}

// Without adhesion and yield the COR of a damped Hertz contact is set by alpha_d alone
// (docs/model.md section 3 D): the equation of motion scales out v0.
BOOST_AUTO_TEST_CASE(damped_hertz_cor_is_independent_of_v0) {
    Case c;
    c.material.adhesion_force = 0.0;
    c.material.damping = 0.35;
    const Material mat = test::material_of(c);
    const double cor_1 = *simulate_impact_adaptive(mat, 1.0).cor;
    for (const double v0 : {1e-3, 0.05, 10.0, 50.0}) {
        const ImpactReport a = simulate_impact_adaptive(mat, v0);
        BOOST_TEST_REQUIRE((a.outcome == Outcome::rebound), "v0 = " << v0);
        BOOST_TEST(std::fabs(*a.cor - cor_1) <= 1e-9 * cor_1,
                   "v0 = " << v0 << ": COR " << *a.cor << ", at 1 m/s " << cor_1);
        BOOST_TEST((a.W_damping > 0.0), "v0 = " << v0);
    }
}

// Without the detachment tail (tail_eps = 1) the undamped elastic adhesive contact is
// conservative (the pull-off is released where the jump-in happened, at h = 0): COR = 1. The
// reference scheme is only first order here, the force jumping by F_H0 at the exit.
BOOST_AUTO_TEST_CASE(no_tail_no_loss) {
    Case c;
    c.material.tail_eps = 1.0;
    const Material mat = test::material_of(c);
    for (const double v0 : {0.01, 0.1, 1.0, 50.0}) {
        const ImpactReport a = simulate_impact_adaptive(mat, v0);
        BOOST_TEST_REQUIRE((a.outcome == Outcome::rebound), "v0 = " << v0);
        BOOST_TEST(std::fabs(*a.cor - 1.0) <= 1e-8, "v0 = " << v0 << ": COR " << *a.cor);
    }
}

// (d) The reference COR approaches the adaptive one as n_hertz and n_gap are doubled. Case:
// elastic, alpha_d = 0.35 (cases/cor_elastic_d035.toml's data), 12 velocities from 0.5 to 5
// m/s. The damping makes the reference scheme order 1.25, not 2: F_d = c d^0.25 v* rises like
// t^0.25 at the start of contact and falls like that at its end, where velocity Verlet's
// trapezoid misses a term of order dt^1.25 (see test_convergence.cpp), so the error ratio per
// halving is about 2^1.25 = 2.4, not 4. At one velocity the end-of-contact term depends on
// where the step grid falls and the ratios scatter (measured 1.2 .. 4.5 at 1 m/s), so the
// ratio is taken of the mean error over the velocities: measured 2.51, 2.05, 2.01, 2.16.
// Bounds: [1.8, 3.2] (order 0.85 .. 1.7), and 8x smaller error after four halvings.
BOOST_AUTO_TEST_CASE(reference_converges_to_adaptive) {
    Case c;
    c.material.damping = 0.35;
    std::vector<double> v0s;
    for (int i = 0; i < 12; ++i) v0s.push_back(0.5 * std::pow(10.0, i / 11.0));
    AdaptiveOptions tight;
    tight.rel_tol = 1e-13;
    std::vector<double> converged;
    for (const double v0 : v0s) converged.push_back(*simulate_impact_adaptive(test::material_of(c), v0, tight).cor);

    std::vector<double> mean_error;
    for (const int k : {1, 2, 4, 8, 16}) {
        Case ck = c;
        ck.reference.n_hertz *= k;
        ck.reference.n_gap *= k;
        const Material mat = test::material_of(ck);
        double sum = 0.0;
        for (std::size_t i = 0; i < v0s.size(); ++i) {
            const ImpactReport r = simulate_impact(mat, v0s[i], ck.reference);
            BOOST_TEST_REQUIRE((r.outcome == Outcome::rebound), "dt / " << k << ", v0 = " << v0s[i]);
            sum += *r.cor - converged[i];
        }
        mean_error.push_back(sum / static_cast<double>(v0s.size()));
        BOOST_TEST_MESSAGE("alpha_d = 0.35: mean COR error of the reference at dt / " << k << ": "
                           << mean_error.back());
    }
    for (std::size_t i = 0; i + 1 < mean_error.size(); ++i) {
        const double ratio = mean_error[i] / mean_error[i + 1];
        BOOST_TEST_MESSAGE("error ratio dt / " << (1 << i) << " to dt / " << (2 << i) << ": " << ratio);
        BOOST_TEST((ratio >= 1.8 && ratio <= 3.2), "halving dt / " << (1 << i) << ": error ratio " << ratio);
    }
    BOOST_TEST(std::fabs(mean_error.back()) <= std::fabs(mean_error.front()) / 8.0);
}

// The adaptive mode reaches what the reference reaches only with far smaller steps: at
// rel_tol 1e-6 its COR is within 1e-6 of the converged value (rel_tol 1e-13), with at least
// 10 times fewer force evaluations than the reference at its default dt. (The full study,
// with more cases and the reference at dt / 8, is cpp/tools/convergence_study.cpp.)
// Measured on these points: errors up to 1.7e-7, 11.8 .. 78 times fewer evaluations; the
// tightest are p_f = 500 MPa and elastic undamped at 1 m/s (11.8x, 12.0x), whose reference
// needs fewest steps.
struct Point {
    const char* name;
    double v0;
};
std::ostream& operator<<(std::ostream& os, const Point& p) { return os << p.name << " at " << p.v0 << " m/s"; }
const std::vector<Point> efficiency_points = {
    {"cor_elastic_d000", 0.05}, {"cor_elastic_d000", 1.0},  {"cor_elastic_d035", 1.0},
    {"cor_elastic_d035", 50.0}, {"cor_pf500_d000", 1.0},    {"cor_pf500_d000", 50.0},
    {"cor_pf500_d035", 1.0},    {"cor_pf150_d000", 50.0},   {"cor_pf300_d000_plastic_core", 1.0}};

BOOST_DATA_TEST_CASE(adaptive_is_cheaper_at_equal_accuracy, bdata::make(efficiency_points), p) {
    const Material mat = curve_material(p.name);
    AdaptiveOptions tight, loose;
    tight.rel_tol = 1e-13;
    loose.rel_tol = 1e-6;
    const ImpactReport conv = simulate_impact_adaptive(mat, p.v0, tight);
    const ImpactReport a = simulate_impact_adaptive(mat, p.v0, loose);
    const ImpactReport r = simulate_impact(mat, p.v0);
    BOOST_TEST_REQUIRE((conv.outcome == Outcome::rebound && a.outcome == Outcome::rebound), p);
    const double err = std::fabs(*a.cor - *conv.cor);
    const double ratio = static_cast<double>(r.force_evaluations) / static_cast<double>(a.force_evaluations);
    BOOST_TEST_MESSAGE(p << ": COR error " << err << " with " << a.force_evaluations
                       << " evaluations; reference " << r.force_evaluations << " (" << ratio << "x)");
    BOOST_TEST(err <= 1e-6, p << ": |COR(rel_tol 1e-6) - COR(converged)| = " << err);
    BOOST_TEST(ratio >= 10.0, p << ": " << a.force_evaluations << " evaluations against "
               << r.force_evaluations << " of the reference: only " << ratio << "x");
}

// The lower-order GSL pairs give the same COR (measured: within 1.4e-9 at rel_tol 1e-10).
BOOST_AUTO_TEST_CASE(other_steppers_agree) {
    const Material mat = curve_material("cor_pf500_d035");
    AdaptiveOptions o;
    o.rel_tol = 1e-13;
    const double converged = *simulate_impact_adaptive(mat, 1.0, o).cor;
    for (const AdaptiveStepper s : {AdaptiveStepper::rkck, AdaptiveStepper::rkf45}) {
        o.stepper = s;
        o.rel_tol = 1e-10;
        const ImpactReport a = simulate_impact_adaptive(mat, 1.0, o);
        BOOST_TEST_REQUIRE((a.outcome == Outcome::rebound));
        BOOST_TEST_MESSAGE("stepper " << static_cast<int>(s) << ": COR error " << std::fabs(*a.cor - converged));
        BOOST_TEST(std::fabs(*a.cor - converged) <= 1e-7, "stepper " << static_cast<int>(s) << ": COR "
                   << *a.cor << ", rk8pd converged " << converged);
    }
}

// The budget: options.max_steps accepted steps, then unfinished with a null COR.
BOOST_AUTO_TEST_CASE(step_budget_gives_unfinished) {
    AdaptiveOptions o;
    o.max_steps = 8;
    const ImpactReport a = simulate_impact_adaptive(test::material_of(Case{}), 1.0, o);
    BOOST_TEST((a.outcome == Outcome::unfinished));
    BOOST_TEST(!a.cor.has_value());
    BOOST_TEST(!a.W_contact.has_value());
    BOOST_TEST(a.steps == 8);
    BOOST_TEST(a.force_evaluations > a.steps);
    BOOST_TEST(a.dt == 0.0);
}

// Stick: COR exactly 0, no rebound energies; the damped elastic particle at 0.03 m/s sticks
// (the reference agrees, cases/cor_elastic_d035.toml).
BOOST_AUTO_TEST_CASE(stick_reports_zero) {
    const Material mat = curve_material("cor_elastic_d035");
    const ImpactReport r = simulate_impact(mat, 0.03);
    const ImpactReport a = simulate_impact_adaptive(mat, 0.03);
    BOOST_TEST_REQUIRE((r.outcome == Outcome::stick));
    BOOST_TEST((a.outcome == Outcome::stick), "adaptive: " << outcome_name(a.outcome));
    BOOST_TEST(a.cor.value_or(-1.0) == 0.0);
    BOOST_TEST(!a.E_out.has_value());
    BOOST_TEST(a.W_damping > 0.0);
}

// Slow escapes just above the critical sticking velocity: without yield and damping the only
// loss is the tail work, so v_c = sqrt(2 tail_work(F_H0) / m) and the COR above it is
// sqrt(1 - (v_c/v0)^2), which goes to 0 continuously (about sqrt(2 eps) at v_c (1 + eps)).
// Such a particle passes the tail's cut-off and would turn back within one step of the
// tail formula continued; the adaptive mode once missed the escape there and reported a
// stick up to 8e-5 above v_c, a jump of the COR from 0 to 0.012.
BOOST_AUTO_TEST_CASE(slow_escape_just_above_the_critical_velocity) {
    const Material mat = test::material_of(Case{});  // elastic, undamped, with adhesion
    const double v_c = std::sqrt(2.0 * tail_work(mat, mat.F_H0) / mat.m);
    for (const double e : {1e-4, 1e-6, 1e-8}) {
        const double v0 = v_c * (1.0 + e);
        const double expected = std::sqrt(1.0 - (v_c / v0) * (v_c / v0));
        const ImpactReport a = simulate_impact_adaptive(mat, v0);
        BOOST_TEST_REQUIRE((a.outcome == Outcome::rebound), "v_c (1 + " << e << "): " << outcome_name(a.outcome));
        // The COR's error is the energy error (about 1e-12 E_in) over 2 COR^2 E_in.
        BOOST_TEST(std::abs(*a.cor - expected) <= 1e-3 * expected, "v_c (1 + " << e << "): " << *a.cor << " vs " << expected);
        const ImpactReport below = simulate_impact_adaptive(mat, v_c * (1.0 - e));
        BOOST_TEST((below.outcome == Outcome::stick), "v_c (1 - " << e << "): " << outcome_name(below.outcome));
    }
}

BOOST_AUTO_TEST_CASE(bad_arguments_throw) {
    const Material mat = test::material_of(Case{});
    BOOST_CHECK_THROW(simulate_impact_adaptive(mat, 0.0), std::invalid_argument);
    BOOST_CHECK_THROW(simulate_impact_adaptive(mat, -1.0), std::invalid_argument);
    BOOST_CHECK_THROW(simulate_impact_adaptive(mat, std::nan("")), std::invalid_argument);
    AdaptiveOptions o;
    o.rel_tol = 0.0;
    BOOST_CHECK_THROW(simulate_impact_adaptive(mat, 1.0, o), std::invalid_argument);
    o.rel_tol = 1e-8;
    o.abs_tol = -1.0;
    BOOST_CHECK_THROW(simulate_impact_adaptive(mat, 1.0, o), std::invalid_argument);
}
