// The impacts of scatter samples and fit evaluations run several at a time (simulate_all: the
// reference scheme in lanes, docs/performance.md "Lanes", the adaptive mode in lanes with its
// lane-wise rk8pd step, "The adaptive integrator in lanes"): every report, every COR of a
// sample and of a fit evaluation is that of the one-impact path simulate_with (for the
// adaptive mode: GSL's step), bit for bit, with either integrator, on the paper curves; the
// adaptive lanes really run side by side.
#define BOOST_TEST_MODULE batched_impacts
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <bit>
#include <limits>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../../cpp/core/src/adaptive/phase_integrator.hpp"  // simulate_adaptive_in_lanes: internal
#include "../../cpp/fit/src/fit/fit_detail.hpp"               // FitModel: internal to the fit
#include "microimpact/core/integrator.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/fit_support.hpp"
#include "microimpact_test/same_report.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;
BOOST_TEST_DONT_PRINT_LOG_VALUE(Integrator)

namespace {

const std::vector<Integrator> integrators = {Integrator::reference, Integrator::adaptive};

// A COR of a sample (NaN where none) equal to the bit.
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// The reports of simulate_adaptive_in_lanes on v0s, in input order, and the order they ended.
std::vector<ImpactReport> adaptive_in_lanes(const Material& mat, const std::vector<double>& v0s,
                                            const AdaptiveOptions& options, unsigned lanes,
                                            std::vector<std::size_t>& ended) {
    std::vector<ImpactReport> reports(v0s.size());
    std::size_t next = 0;
    const ImpactFeed feed{[&]() { return next < v0s.size() ? std::optional(next++) : std::nullopt; },
                          [&](std::size_t i) { return v0s[i]; },
                          [&](std::size_t i, ImpactReport&& r) {
                              reports[i] = std::move(r);
                              ended.push_back(i);
                          }};
    simulate_adaptive_in_lanes(mat, options, lanes, feed);
    return reports;
}

}  // namespace

BOOST_DATA_TEST_CASE(simulate_all_is_simulate_with_bit_for_bit, bdata::make(integrators) * bdata::make({1u, 2u}),
                     integrator, jobs) {
    for (const std::string& name : test::paper_curves()) {
        BOOST_TEST_CONTEXT(name << ", " << to_string(integrator) << ", jobs " << jobs) {
            const Case c = test::paper_case(name);
            const Material mat = test::material_of(c);
            const std::vector<double> v0s = velocity_grid(c.grid);
            const std::vector<ImpactReport> all = simulate_all(integrator, mat, v0s, c.reference, jobs);
            BOOST_TEST_REQUIRE(all.size() == v0s.size());
            for (std::size_t i = 0; i < v0s.size(); ++i)
                test::check_identical(simulate_with(integrator, mat, v0s[i], c.reference), all[i], i);
        }
    }
}

// Two adaptive impacts fail (v0 < 0) among good ones, on 2 threads: the error is always the
// lower-index one's, as it is alone (before, it was the error of whichever thread came first in
// parallel_for's order, either impact's). The reference scheme refuses only its options, the
// same for every impact.
BOOST_AUTO_TEST_CASE(simulate_all_throws_the_lowest_index_error) {
    const Integrator integrator = Integrator::adaptive;
    const Case c = test::paper_case("cor_pf500_d035");
    const Material mat = test::material_of(c);
    std::vector<double> v0s = velocity_grid(c.grid);  // 120: both threads under way at 60
    v0s[60] = -1.0;
    v0s[61] = -2.0;
    std::string alone;
    try {
        simulate_with(integrator, mat, v0s[60], c.reference);
    } catch (const std::exception& e) {
        alone = e.what();
    }
    BOOST_TEST_REQUIRE(!alone.empty());
    for (int round = 0; round < 40; ++round) {
        std::string thrown;
        try {
            simulate_all(integrator, mat, v0s, c.reference, 2);
        } catch (const std::exception& e) {
            thrown = e.what();
        }
        BOOST_TEST(thrown == alone, "round " << round << ": " << thrown);
    }
}

// 1 to 4 lanes, also with a step budget that leaves impacts unfinished (in mid-phase).
BOOST_DATA_TEST_CASE(adaptive_lanes_are_one_impact_at_a_time_bit_for_bit,
                     bdata::make({1u, 2u, 3u, 4u}) * bdata::make({std::int64_t{100000000}, std::int64_t{40}}), lanes,
                     max_steps) {
    AdaptiveOptions options;
    options.max_steps = max_steps;
    for (const std::string& name : test::paper_curves()) {
        BOOST_TEST_CONTEXT(name << ", " << lanes << " lanes, max_steps " << max_steps) {
            const Case c = test::paper_case(name);
            const Material mat = test::material_of(c);
            const std::vector<double> v0s = velocity_grid(c.grid);
            std::vector<std::size_t> ended;
            const std::vector<ImpactReport> all = adaptive_in_lanes(mat, v0s, options, lanes, ended);
            BOOST_TEST_REQUIRE(ended.size() == v0s.size());
            for (std::size_t i = 0; i < v0s.size(); ++i)
                test::check_identical(simulate_impact_adaptive(mat, v0s[i], options), all[i], i);
        }
    }
}

// The slowest impact of a curve started first, in lane 0, then fast ones: in lanes side by
// side the fast ones end first (one impact after another, the slow one would).
BOOST_AUTO_TEST_CASE(adaptive_lanes_run_side_by_side) {
    const Case c = test::paper_case("cor_pf500_d035");
    const Material mat = test::material_of(c);
    const std::vector<double> grid = velocity_grid(c.grid);
    std::size_t slow = 0, fast = 0;
    std::vector<std::int64_t> steps;
    for (const double v0 : grid) steps.push_back(simulate_impact_adaptive(mat, v0).steps);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (steps[i] > steps[slow]) slow = i;
        if (steps[i] < steps[fast]) fast = i;
    }
    BOOST_TEST_REQUIRE(steps[slow] > 2 * steps[fast]);
    const std::vector<double> v0s = {grid[slow], grid[fast], grid[fast], grid[fast]};
    std::vector<std::size_t> ended;
    adaptive_in_lanes(mat, v0s, {}, 4, ended);
    BOOST_TEST(ended == (std::vector<std::size_t>{1, 2, 3, 0}), boost::test_tools::per_element());
}

BOOST_DATA_TEST_CASE(scatter_sample_is_its_impacts_one_at_a_time, bdata::make(integrators), integrator) {
    for (const char* name : {"cor_pf500_d035", "cor_elastic_d000", "cor_pf300_d000_plastic_core"}) {
        BOOST_TEST_CONTEXT(name << ", " << to_string(integrator)) {
            const Case c = test::paper_case(name);
            const Material mat = test::material_of(c);
            const std::vector<double> v0s = velocity_grid(c.grid);
            const SampleResult s = simulate_sample(c, v0s, integrator);
            BOOST_TEST_REQUIRE(s.impacts.size() == v0s.size());
            for (std::size_t i = 0; i < v0s.size(); ++i) {
                const ImpactReport r = simulate_with(integrator, mat, v0s[i], c.reference);
                BOOST_TEST((s.impacts[i].outcome == r.outcome), "v0 = " << v0s[i]);
                BOOST_TEST(same_bits(s.impacts[i].cor, r.cor.value_or(std::numeric_limits<double>::quiet_NaN())),
                           "v0 = " << v0s[i]);
            }
        }
    }
}

// Three parameter vectors in one batch, as the fit's Jacobian evaluates them: every COR of
// each the impact's of its case, one at a time.
BOOST_DATA_TEST_CASE(fit_evaluation_is_its_impacts_one_at_a_time, bdata::make(integrators), integrator) {
    const Case c = test::material_case(500e6, 0.35);
    const std::vector<double> v0s = test::log_grid(0.1, 5.0, 12);
    const std::vector<FreeKey> keys = {default_free_key(c, "yield_strength"), default_free_key(c, "damping")};
    FitOptions o = test::two_jobs();
    o.integrator = integrator;
    fit_detail::FitModel model(c, {v0s, std::vector<double>(v0s.size(), 0.5), {}}, keys, o);
    const auto s = [&](double p_f, double damping) {
        return std::vector<double>{model.maps()[0].s_of(p_f), model.maps()[1].s_of(damping)};
    };
    const std::vector<std::vector<double>> batch = {s(500e6, 0.35), s(700e6, 0.35), s(500e6, 0.2)};
    const std::vector<fit_detail::Evaluation> e = model.evaluate(batch);
    for (std::size_t b = 0; b < batch.size(); ++b) {
        BOOST_TEST_REQUIRE(e[b].valid, e[b].reason);
        const Case t = fit_detail::with_values(c, model.maps(), batch[b]);
        const Material mat = test::material_of(t);
        for (std::size_t i = 0; i < v0s.size(); ++i) {
            const ImpactReport r = simulate_with(integrator, mat, v0s[i], t.reference);
            BOOST_TEST(same_bits(e[b].cor[i], *r.cor), "vector " << b << ", v0 = " << v0s[i]);
            BOOST_TEST((e[b].outcome[i] == r.outcome), "vector " << b << ", v0 = " << v0s[i]);
        }
    }
}
