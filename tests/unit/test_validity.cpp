// Never a wrong number (docs/model.md sections 4.3, 5.1 and 5.2): the validity checks of a
// finished impact, the checks before an impact runs, and the time-step floor v_ref.
#define BOOST_TEST_MODULE validity
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/run_error.hpp"
#include "microimpact/kernels/parameter_error.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;

namespace {

// A rebound report whose numbers are made up: the checks look at nothing else.
ImpactReport rebound(double E_in, double E_out, double W_damping) {
    ImpactReport r;
    r.v0 = 1.0;
    r.outcome = Outcome::rebound;
    r.cor = std::sqrt(E_out / E_in);
    r.E_in = E_in;
    r.E_out = E_out;
    r.W_damping = W_damping;
    r.W_contact = E_in - E_out - W_damping;
    r.W_contact_closed_form = r.W_plastic = r.W_adhesion = 0.0;
    return r;
}

RunRule refusal_of(const MaterialParameters& p, double v0, const ReferenceOptions& o = {}) {
    try {
        check_impact(derive_material(p), v0, o);
    } catch (const RunParameterError& e) {
        BOOST_TEST(!e.rule);  // the core's rule, not one of the kernels'
        return e.run_rule;
    }
    BOOST_FAIL("no refusal");
    return RunRule::integer_at_least;
}

}  // namespace

// E_out may exceed E_in by the scheme's error up to 1e-4 E_in, not more.
BOOST_AUTO_TEST_CASE(energy_gain_beyond_the_scheme_error_fails) {
    ImpactReport ok = rebound(1.0, 1.0 + 0.99e-4, 0.0);
    check_validity(ok);
    BOOST_TEST((ok.outcome == Outcome::rebound));
    BOOST_TEST(ok.cor.has_value());

    ImpactReport bad = rebound(1.0, 1.0 + 1.01e-4, 0.0);
    check_validity(bad);
    BOOST_TEST((bad.outcome == Outcome::failed));
    BOOST_TEST((bad.failure == Failure::energy_gain));
    BOOST_TEST(bad.failure_value == 1.0 + 1.01e-4);
    BOOST_TEST(!bad.cor.has_value());  // never printed as a COR
    BOOST_TEST(!bad.E_out.has_value());
    BOOST_TEST(!bad.W_contact.has_value());
}

// Negative damping work beyond rounding (1e-10 E_in) fails; rounding does not.
BOOST_AUTO_TEST_CASE(negative_damping_work_fails) {
    ImpactReport ok = rebound(1.0, 0.5, -0.9e-10);
    check_validity(ok);
    BOOST_TEST((ok.outcome == Outcome::rebound));

    ImpactReport bad = rebound(1.0, 0.5, -1.1e-10);
    check_validity(bad);
    BOOST_TEST((bad.outcome == Outcome::failed));
    BOOST_TEST((bad.failure == Failure::negative_damping_work));
}

// Any non-finite number fails, in any outcome.
BOOST_AUTO_TEST_CASE(non_finite_numbers_fail) {
    ImpactReport r = rebound(1.0, 0.5, 0.0);
    r.hist.h_A = std::numeric_limits<double>::quiet_NaN();
    check_validity(r);
    BOOST_TEST((r.failure == Failure::non_finite));

    ImpactReport s;
    s.outcome = Outcome::stick;
    s.cor = 0.0;
    s.E_in = 1.0;
    s.W_damping = std::numeric_limits<double>::infinity();
    check_validity(s);
    BOOST_TEST((s.outcome == Outcome::failed));
    BOOST_TEST(!s.cor.has_value());
}

// The reference scheme stops at the first non-finite state instead of running to max_steps.
BOOST_AUTO_TEST_CASE(scheme_stops_at_a_non_finite_state) {
    MaterialParameters p;
    p.mass = 1e-320;  // refused by validate_material; here the scheme's own guard is tested
    const Material mat = derive_material(p);
    const ImpactReport r = simulate_impact(mat, 1.0);
    BOOST_TEST((r.outcome == Outcome::failed));
    BOOST_TEST((r.failure == Failure::non_finite));
    BOOST_TEST(r.steps < 10);
}

// Below v_adh = sqrt(1.2 F_H0 h_eq / m) the time step is that of v_adh; above, unchanged.
// For the paper's data v_adh = 0.00914 m/s.
BOOST_AUTO_TEST_CASE(time_step_floor_is_the_adhesion_speed) {
    const Material mat = test::material_of(Case{});
    const double h_eq = std::pow(mat.F_H0 / mat.k_H, 2.0 / 3.0);
    BOOST_TEST(mat.h_eq == h_eq);
    BOOST_TEST(mat.v_adh == std::sqrt(1.2 * mat.F_H0 * h_eq / mat.m));
    BOOST_TEST(std::fabs(mat.v_adh - 0.00914) < 0.00001);
    const ReferenceOptions o;
    BOOST_TEST(time_step(mat, 1e-20, o) == time_step(mat, mat.v_adh, o));
    BOOST_TEST(time_step(mat, 0.01, o) < time_step(mat, mat.v_adh, o));
    // 0.6 F_H0 h_eq = E_kin: the energy of the adhesion well of branch A without yield.
    const double well = mat.F_H0 * h_eq - 0.4 * mat.k_H * h_eq * h_eq * std::sqrt(h_eq);
    BOOST_TEST(std::fabs(0.5 * mat.m * mat.v_adh * mat.v_adh - well) <= 1e-14 * well);
    // Without adhesion there is no floor.
    BOOST_TEST(test::material_of(test::hertz_case()).v_adh == 0.0);
}

// The damping's share of a step, sigma = alpha_d sqrt(k_H/m) h^0.25 dt, is 3.2904 alpha_d /
// n_hertz for a t_H-limited step on a Hertz contact: the powers of m, k_H and v0 cancel
// (docs/model.md section 5.2). Independent closed form in long double.
BOOST_AUTO_TEST_CASE(damping_share_of_a_step_closed_form) {
    MaterialParameters p = test::hertz_case().material;
    p.damping = 1.0;
    const Material mat = derive_material(p);
    const ImpactEstimate e = estimate_impact(mat, 1.0, ReferenceOptions{});
    const long double constant = 2.868L * std::pow(16.0L / 9.0L, 0.2L) * std::pow(1.25L, 0.1L);
    BOOST_TEST_MESSAGE("sigma = " << e.sigma << ", 3.2904 / 2000 = " << static_cast<double>(constant / 2000.0L));
    BOOST_TEST(std::fabs(e.sigma - constant / 2000.0L) <= 1e-12L * constant / 2000.0L);
    BOOST_TEST(std::fabs(constant - 3.2904L) < 1e-4L);
}

// The scheme's limits are refused before running, each naming its rule.
BOOST_AUTO_TEST_CASE(scheme_limits_refused) {
    MaterialParameters p;
    p.damping = 400.0;  // sigma = 0.66 > 0.5; far beyond the key's range, which validate_material guards
    BOOST_TEST((refusal_of(p, 1.0) == RunRule::damping_stability));

    ReferenceOptions o;
    o.max_steps = 100;  // half a contact time is 1000 steps
    BOOST_TEST((refusal_of(MaterialParameters{}, 1.0, o) == RunRule::step_budget));
    o.max_steps = 1000;
    BOOST_CHECK_NO_THROW(check_impact(test::material_of(Case{}), 1.0, o));

    MaterialParameters tiny;
    tiny.mass = 1e-300;  // m^2 underflows: t_H = 0, dt = 0
    BOOST_TEST((refusal_of(tiny, 1.0) == RunRule::time_step));
}

// Legal but suspicious: overlaps above 5 % of R, more than 1e7 steps.
BOOST_AUTO_TEST_CASE(warnings_of_suspicious_impacts) {
    const Material pf500 = test::material_of(test::paper_case("cor_pf500_d000"));
    BOOST_TEST(impact_warnings(pf500, 1.0, ReferenceOptions{}).empty());
    const std::vector<ImpactWarning> fast = impact_warnings(pf500, 50.0, ReferenceOptions{});
    BOOST_TEST_REQUIRE(fast.size() == 1u);
    BOOST_TEST((fast[0].kind == WarningKind::large_overlap));
    BOOST_TEST(fast[0].value > 0.05 * pf500.R);

    ReferenceOptions fine;
    fine.n_hertz = 10000000;
    const std::vector<ImpactWarning> slow = impact_warnings(pf500, 1.0, fine);
    BOOST_TEST_REQUIRE(slow.size() == 1u);
    BOOST_TEST((slow[0].kind == WarningKind::many_steps));
    BOOST_TEST(slow[0].value == 2e7);
}

// A sweep's warnings: one summary of each kind, how many of its impacts and the worst of them;
// the summaries of several sweeps (reproduce) add up; the detail of sweep --json, per impact.
BOOST_AUTO_TEST_CASE(sweep_warnings_are_one_summary) {
    const Material pf500 = test::material_of(test::paper_case("cor_pf500_d000"));
    const std::vector<double> v0s{1.0, 30.0, 50.0, 40.0};
    std::vector<ImpactWarning> summary = sweep_warnings(pf500, v0s, ReferenceOptions{});
    BOOST_TEST_REQUIRE(summary.size() == 1u);
    BOOST_TEST((summary[0].kind == WarningKind::large_overlap));
    BOOST_TEST(summary[0].count == 3u);
    BOOST_TEST(summary[0].v0 == 50.0);
    BOOST_TEST(summary[0].value == impact_warnings(pf500, 50.0, ReferenceOptions{})[0].value);

    add_warnings(summary, sweep_warnings(pf500, {45.0, 48.0}, ReferenceOptions{}));
    BOOST_TEST_REQUIRE(summary.size() == 1u);
    BOOST_TEST(summary[0].count == 5u);
    BOOST_TEST(summary[0].v0 == 50.0);

    const std::vector<ImpactWarning> each = each_impact_warnings(pf500, v0s, ReferenceOptions{});
    BOOST_TEST_REQUIRE(each.size() == 3u);
    BOOST_TEST(each[0].v0 == 30.0);
    BOOST_TEST(each[2].v0 == 40.0);
    BOOST_TEST(each[0].count == 0u);  // one impact each
}

// The ranges of docs/model.md section 1.4: the paper's cases pass, a value just outside fails.
BOOST_AUTO_TEST_CASE(valid_ranges) {
    for (const std::string& name : test::paper_curves()) BOOST_CHECK_NO_THROW(validate_case(test::paper_case(name)));
    MaterialParameters p;
    p.damping = 2.0;
    BOOST_CHECK_NO_THROW(validate_material(p));
    p.damping = std::nextafter(2.0, 3.0);
    BOOST_CHECK_THROW(validate_material(p), ParameterError);
    MaterialParameters q;
    q.density = 2000.0;
    BOOST_CHECK_NO_THROW(validate_material(q));
    q.mass = 1.8e-15;
    BOOST_CHECK_THROW(validate_material(q), ParameterError);  // both given
}
