// The use cases run and reproduce of the application layer (cpp/study): the core's impacts,
// trace, oblique report, curves and thresholds bit for bit, with what they met as data, the
// refusals before any simulation, and the stop flag.
#define BOOST_TEST_MODULE study_run
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "microimpact/core/integrator.hpp"
#include "microimpact/core/oblique.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/parameter_error.hpp"
#include "microimpact/study/reproduce.hpp"
#include "microimpact/study/run.hpp"
#include "microimpact_test/study_support.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;
using namespace microimpact::test;

namespace {

// Every number of the report the outputs print, compared bit for bit.
void same_report(const ImpactReport& a, const ImpactReport& b) {
    BOOST_TEST((a.outcome == b.outcome));
    BOOST_TEST((a.cor == b.cor));
    BOOST_TEST(a.steps == b.steps);
    BOOST_TEST(a.hist.h_U == b.hist.h_U);
    BOOST_TEST(a.hist.F_HA == b.hist.F_HA);
    BOOST_TEST((a.contact_time == b.contact_time));
    BOOST_TEST((a.E_out == b.E_out));
    BOOST_TEST(a.W_damping == b.W_damping);
}

class Rows : public TraceSink {
public:
    void record(const TraceRow& row) override { rows.push_back(row); }
    std::vector<TraceRow> rows;
};

study::PaperCase paper(const std::string& name, std::int64_t n_points = 0) {
    Case c = paper_case(name);
    if (n_points > 0) c.grid.n_points = n_points;
    return {name, name + ".toml", c, material_of(c)};
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_run_is_the_cores_impact_with_either_integrator) {
    const Case c = paper_case("traj_pf500_d035_v1");
    const Material mat = material_of(c);
    for (const Integrator integrator : {Integrator::reference, Integrator::adaptive}) {
        const study::RunResult r = study::run(c, mat, {.v0 = 1.0, .integrator = integrator});
        same_report(r.report, simulate_with(integrator, mat, 1.0, c.reference));
        BOOST_TEST(!r.oblique);
        BOOST_TEST(r.diagnostics.empty());
    }
}

BOOST_AUTO_TEST_CASE(a_runs_trace_is_every_step_of_the_reference_impact) {
    const Case c = paper_case("traj_pf500_d000_v1");
    const Material mat = material_of(c);
    Rows expected;
    const ImpactReport rep = simulate_impact(mat, 1.0, c.reference, &expected);
    study::TraceRows rows;
    same_report(study::run(c, mat, {.v0 = 1.0, .trace = &rows}).report, rep);
    BOOST_REQUIRE(rows.rows.size() == expected.rows.size());
    BOOST_TEST(rows.rows.size() == static_cast<std::size_t>(rep.steps) + 1u);
    for (std::size_t i = 0; i < rows.rows.size(); ++i) {
        BOOST_TEST(rows.rows[i].h == expected.rows[i].h);
        BOOST_TEST(rows.rows[i].F == expected.rows[i].F);
    }
}

BOOST_AUTO_TEST_CASE(an_oblique_run_is_the_cores_oblique_impact) {
    Case c = paper_case("traj_pf500_d000_v1");
    c.oblique.impact_angle = 30.0;
    c.oblique.friction = 0.3;
    const Material mat = material_of(c);
    const study::RunResult r = study::run(c, mat, {.v0 = 1.0});
    const ObliqueReport expected = simulate_oblique_impact(c, mat, 1.0);
    BOOST_REQUIRE(r.oblique);
    same_report(r.report, expected.normal);
    BOOST_TEST(r.oblique->v_t_out == expected.v_t_out);
    BOOST_TEST(r.oblique->spin_out == expected.spin_out);
    BOOST_TEST(r.oblique->W.sliding == expected.W.sliding);
    study::TraceRows rows;
    BOOST_TEST(input_error_text([&] { study::run(c, mat, {.v0 = 1.0, .trace = &rows, .names = flags}); }) ==
               "--trace: not available for an oblique impact");
    BOOST_TEST(input_error_text([&] {
                   study::run(c, mat, {.v0 = 1.0, .integrator = Integrator::adaptive, .names = arguments});
               }) == "integrator: an oblique impact has the reference scheme only");
}

// The checks' warnings come first, then the impact's; a refusal comes before any simulation.
BOOST_AUTO_TEST_CASE(a_runs_checks_and_outcome_are_data) {
    Case c = paper_case("cor_pf150_d000");
    c.reference.max_steps = 2525;  // the least the check takes at 50 m/s: unfinished
    const Material mat = material_of(c);
    bool simulated = false;
    const study::RunResult r = study::run(c, mat, {.v0 = 50.0}, {}, [&] { simulated = true; });
    BOOST_TEST(simulated);
    BOOST_REQUIRE(r.diagnostics.size() == 2u);
    BOOST_TEST(r.diagnostics[0].text.find("overlap") != std::string::npos);
    BOOST_TEST(r.diagnostics[1].text.find("unfinished after max_steps = 2525") != std::string::npos);
    BOOST_TEST((r.diagnostics[1].kind == study::Diagnostic::Kind::warning));
    simulated = false;
    BOOST_CHECK_THROW(study::run(c, mat, {.v0 = 1e6, .v0_key = "--v0"}, {}, [&] { simulated = true; }),
                      ParameterError);
    BOOST_TEST(!simulated);
    const std::atomic<bool> stop{true};
    BOOST_CHECK_THROW(study::run(c, mat, {.v0 = 1.0}, {1, {}, &stop}), study::Stopped);
}

// A curve of reproduce is the sweep and the threshold search of the core; a trajectory the
// reference impact at the case's v0 with every step.
BOOST_AUTO_TEST_CASE(reproduce_is_the_cores_curves_and_trajectories) {
    const study::PaperCase curve = paper("cor_pf500_d035", 30);
    const study::PaperCase traj = paper("traj_pf500_d035_v1");
    std::size_t done = 0;
    const study::ReproduceResult r = study::reproduce(
        {{curve}, {traj}, [&](const study::CaseProgress& p) { done += p.stage == study::CaseProgress::Stage::done; }},
        {2});
    BOOST_TEST(done == 2u);
    const std::vector<ImpactReport> grid = run_sweep(curve.mat, velocity_grid(curve.c.grid), curve.c.reference, 1);
    BOOST_REQUIRE(r.curves.size() == 1u);
    BOOST_REQUIRE(r.curves[0].grid.size() == grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) same_report(r.curves[0].grid[i], grid[i]);
    const Thresholds expected = find_thresholds(curve.mat, curve.c.reference, grid_points(curve.mat, grid));
    BOOST_TEST((r.curves[0].thresholds.yield_velocity == expected.yield_velocity));
    BOOST_REQUIRE(r.curves[0].at_table_velocities[1]);
    same_report(*r.curves[0].at_table_velocities[1], simulate_impact(curve.mat, 10.0, curve.c.reference));
    BOOST_REQUIRE(r.trajectories.size() == 1u);
    same_report(r.trajectories[0].report, simulate_impact(traj.mat, *traj.c.v0, traj.c.reference));
    BOOST_TEST(r.trajectories[0].rows.size() == static_cast<std::size_t>(r.trajectories[0].report.steps) + 1u);
}

// A trajectory of the paper is a head-on impact: an oblique key is refused, naming the file,
// rather than silently ignored.
BOOST_AUTO_TEST_CASE(reproduce_refuses_an_oblique_trajectory) {
    study::PaperCase traj = paper("traj_pf500_d000_v1");
    traj.c.oblique.impact_angle = 30.0;
    const std::string text = input_error_text([&] { study::reproduce({{}, {traj}}, {1}); });
    BOOST_TEST(text.rfind("traj_pf500_d000_v1.toml: impact_angle: an oblique impact key", 0) == 0u, text);
}

// A curve whose threshold search stops (an unfinished impact) ends reproduce before its
// trajectories, the stop and the sweep's tally as data.
BOOST_AUTO_TEST_CASE(a_stopped_curve_is_data_and_stops_the_trajectories) {
    study::PaperCase curve = paper("cor_pf500_d035", 6);
    curve.c.reference.max_steps = 2525;  // the least the checks take: every impact unfinished
    const study::ReproduceResult r = study::reproduce({{curve}, {paper("traj_pf500_d035_v1")}}, {1});
    BOOST_REQUIRE(r.curves.size() == 1u);
    BOOST_TEST(!r.curves[0].failed_impact);
    BOOST_REQUIRE(r.curves[0].search_stopped_by);
    BOOST_TEST((r.curves[0].search_stopped_by->outcome == Outcome::unfinished));
    BOOST_REQUIRE(!r.curves[0].diagnostics.empty());
    BOOST_TEST(r.curves[0].diagnostics[0].text == "6 of 6 impacts unfinished within max_steps = 2525");
    BOOST_TEST(r.curves[0].warnings.size() == 1u);  // the overlap at 50 m/s
    BOOST_TEST(r.trajectories.empty());
}
