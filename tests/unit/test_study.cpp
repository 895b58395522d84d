// The application layer (cpp/study, microimpact::study): its calls give the core's numbers,
// their diagnostics as data in the words both front ends print, their limits named in each
// front end's way, and they stop when told to.
#define BOOST_TEST_MODULE study
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "microimpact/core/sweep.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/study/check.hpp"
#include "microimpact/study/fit.hpp"
#include "microimpact/study/scatter.hpp"
#include "microimpact/study/sweep.hpp"
#include "microimpact_test/study_support.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;
using namespace microimpact::test;

namespace {

Case coarse(const std::string& name, std::int64_t n_points) {
    Case c = paper_case(name);
    c.grid.n_points = n_points;
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_jobs_limit_is_one_and_named_per_front_end) {
    BOOST_TEST(study::jobs_argument(0, flags) == 0u);
    BOOST_TEST(study::jobs_argument(study::max_jobs, arguments) == 1024u);
    BOOST_TEST(input_error_text([] { study::jobs_argument(1025, flags); }) ==
               "--jobs: must be an integer from 0 (all cores) to 1024 (got 1025)");
    BOOST_TEST(input_error_text([] { study::jobs_argument(-1, arguments); }) ==
               "jobs: must be an integer from 0 (all cores) to 1024 (got -1)");
}

// The sweep and the threshold search of study are the core's, number for number.
BOOST_AUTO_TEST_CASE(thresholds_are_the_cores) {
    const Case c = coarse("cor_pf500_d035", 40);
    const Material mat = material_of(c);
    const std::vector<double> v0s = velocity_grid(c.grid);
    const std::vector<ImpactReport> reports = run_sweep(mat, v0s, c.reference, 2);
    const Thresholds expected = find_thresholds(mat, c.reference, grid_points(mat, reports));
    std::vector<double> cor;
    const study::ThresholdsResult r = study::thresholds(
        c, mat, c.grid, [&](std::size_t, const ImpactReport& rep) { cor.push_back(rep.cor.value_or(-1.0)); }, {2});
    BOOST_REQUIRE(r.thresholds);
    BOOST_TEST(r.sweep.tally.points == v0s.size());
    BOOST_TEST(r.sweep.diagnostics.empty());
    BOOST_REQUIRE(r.thresholds->sticking.size() == expected.sticking.size());
    for (std::size_t i = 0; i < expected.sticking.size(); ++i)
        BOOST_TEST(r.thresholds->sticking[i].v0 == expected.sticking[i].v0);
    BOOST_TEST((r.thresholds->yield_velocity == expected.yield_velocity));
    BOOST_REQUIRE(cor.size() == reports.size());
    for (std::size_t i = 0; i < cor.size(); ++i) BOOST_TEST(cor[i] == reports[i].cor.value_or(-1.0));
}

// Impacts cut short by the step budget are counted and said once, as both front ends say it;
// the threshold search then has no unfinished point to rest on.
BOOST_AUTO_TEST_CASE(unfinished_impacts_are_tallied_as_data) {
    Case c = coarse("cor_pf500_d035", 6);
    c.reference.max_steps = 100;
    const Material mat = material_of(c);
    std::size_t handed_on = 0;
    const study::SweepResult r = study::sweep(c, mat, c.grid, [&](std::size_t, const ImpactReport&) { ++handed_on; }, {1});
    BOOST_TEST(handed_on == 6u);
    BOOST_TEST(r.tally.unfinished == 6u);
    BOOST_TEST(r.tally.failed == 0u);
    BOOST_REQUIRE(r.diagnostics.size() == 1u);
    BOOST_TEST((r.diagnostics[0].kind == study::Diagnostic::Kind::warning));
    BOOST_TEST(r.diagnostics[0].text == "6 of 6 impacts unfinished within max_steps = 100");
}

BOOST_AUTO_TEST_CASE(a_raised_stop_flag_ends_the_sweep) {
    const Case c = coarse("cor_pf500_d035", 20);
    const std::atomic<bool> stop{true};
    std::size_t handed_on = 0;
    const study::Work work{1, {}, &stop};
    BOOST_CHECK_THROW(study::sweep(c, material_of(c), c.grid, [&](std::size_t, const ImpactReport&) { ++handed_on; }, work),
                      study::Stopped);
    BOOST_TEST(handed_on == 0u);
}

// A COR curve is of head-on impacts: a sweep of an oblique case is refused by the core's rule.
BOOST_AUTO_TEST_CASE(a_sweep_refuses_an_oblique_case) {
    Case c = coarse("cor_pf500_d035", 10);
    c.oblique.impact_angle = 30.0;
    BOOST_CHECK_THROW(study::check_sweep(c, material_of(c)), ParameterError);
}

BOOST_AUTO_TEST_CASE(the_scatter_request_is_checked_once_for_both_front_ends) {
    const std::vector<std::string> twice{"damping=uniform:0.2:0.3", "damping=uniform:0.3:0.4"};
    BOOST_TEST(input_error_text([&] { study::vary_argument(twice, flags); }) ==
               "--vary damping=uniform:0.3:0.4: damping is varied twice");
    BOOST_TEST(input_error_text([&] { study::vary_argument(twice, arguments); }) ==
               "vary damping=uniform:0.3:0.4: damping is varied twice");
    BOOST_TEST(input_error_text([] { study::seed_argument(0, arguments); }).rfind("seed: ", 0) == 0u);
    BOOST_TEST(input_error_text([] { study::samples_argument(0, flags); }).rfind("--samples: ", 0) == 0u);
}

BOOST_AUTO_TEST_CASE(the_fits_counts_are_checked_once_for_both_front_ends) {
    BOOST_TEST(study::starts_argument(1000, flags) == 1000);
    BOOST_TEST(study::max_iterations_argument(1, arguments) == 1);
    BOOST_TEST(input_error_text([] { study::starts_argument(0, flags); }) ==
               "--starts: must be an integer from 1 to 1000 (got 0)");
    BOOST_TEST(input_error_text([] { study::starts_argument(5000000000LL, arguments); }) ==
               "starts: must be an integer from 1 to 1000 (got 5000000000)");
    BOOST_TEST(input_error_text([] { study::max_iterations_argument(0, flags); }) ==
               "--max-iterations: must be an integer from 1 to 100000 (got 0)");
    BOOST_TEST(input_error_text([] { study::max_iterations_argument(100001, arguments); }) ==
               "max_iterations: must be an integer from 1 to 100000 (got 100001)");
    BOOST_TEST(study::binned_sigma_argument("binned", flags));
    BOOST_TEST(!study::binned_sigma_argument("", arguments));
    BOOST_TEST(input_error_text([] { study::binned_sigma_argument("robust", arguments); }) ==
               "sigma: \"robust\": expected binned (without sigma: the data's sigma column, else one pooled estimate)");
}

// The seeds, and an integer given beyond 64 bits (shown as given), are refused with study's
// range for both front ends.
BOOST_AUTO_TEST_CASE(the_seeds_and_integers_beyond_64_bits_are_checked_once) {
    BOOST_TEST(study::fit_seed_argument(0, flags) == 0u);
    BOOST_TEST(input_error_text([] { study::fit_seed_argument(-3, arguments); }) ==
               "seed: must be an integer from 0 to 9223372036854775807 (got -3)");
    const study::GivenInteger huge{std::nullopt, "18446744073709551616"};
    BOOST_TEST(input_error_text([&] { study::fit_seed_argument(huge, flags); }) ==
               "--seed: must be an integer from 0 to 9223372036854775807 (got 18446744073709551616)");
    BOOST_TEST(input_error_text([&] { study::jobs_argument(huge, arguments); }) ==
               "jobs: must be an integer from 0 (all cores) to 1024 (got 18446744073709551616)");
    const std::string rule = "must be an integer from 1 to 4294967295 (gsl_rng_mt19937 uses 32 bits of the seed and "
                             "takes 0 as its default 4357; got ";
    BOOST_TEST(input_error_text([] { study::seed_argument(-1, arguments); }) == "seed: " + rule + "-1)");
    BOOST_TEST(input_error_text([&] { study::seed_argument(huge, flags); }) == "--seed: " + rule + huge.shown + ")");
}

// The free keys and their bounds: study's rules, named as each front end names its arguments.
BOOST_AUTO_TEST_CASE(the_free_keys_are_checked_once_for_both_front_ends) {
    const Case c = coarse("cor_pf500_d035", 10);
    BOOST_TEST(study::free_keys_argument(c, {"damping"}, {{"damping", 0.1, 0.5}}, flags).at(0).hi == 0.5);
    BOOST_TEST(input_error_text([&] { study::free_keys_argument(c, {"damping"}, {{"radius", 1e-7, 1e-6}}, flags); }) ==
               "--bounds: radius: not a free key (name it in --free)");
    BOOST_TEST(input_error_text([&] { study::free_keys_argument(c, {"damping"}, {{"radius", 1e-7, 1e-6}}, arguments); }) ==
               "bounds: radius: not a free key (name it in free)");
    const std::vector<study::KeyBounds> twice{{"damping", 0.1, 0.5}, {"damping", 0.2, 0.5}};
    BOOST_TEST(input_error_text([&] { study::free_keys_argument(c, {"damping"}, twice, flags); }) ==
               "--bounds: damping: given twice");
    BOOST_TEST(input_error_text([&] { study::free_keys_argument(c, {"damping", ""}, {}, arguments); }) ==
               "free: an empty key name (KEY[,KEY...])");
    BOOST_TEST(input_error_text([&] { study::free_keys_argument(c, {"damping", "damping"}, {}, arguments); }) ==
               "free: damping: given twice");
}

BOOST_AUTO_TEST_CASE(the_integrator_is_named_once_for_both_front_ends) {
    BOOST_TEST((study::integrator_argument("reference", flags) == Integrator::reference));
    BOOST_TEST(input_error_text([] { study::integrator_argument("rk4", flags); }) ==
               "--integrator: \"rk4\": expected reference or adaptive");
    BOOST_TEST(input_error_text([] { study::integrator_argument("rk4", arguments); }) ==
               "integrator: \"rk4\": expected reference or adaptive");
}
