// run_sweep is deterministic: any number of worker threads gives the serial reports, bit for
// bit and in grid order, and the progress callback counts every impact once. stream_sweep
// hands the same reports on in grid order, holds no more than its window, and stops when
// its sink fails.
#define BOOST_TEST_MODULE sweep_parallel
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "microimpact/kernels/material.hpp"
#include "microimpact/core/parallel.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

// cor_pf500_d035: yielding, damped, with sticks and rebounds on the default grid. A small
// max_steps turns the slowest impacts into unfinished ones, so all three outcomes appear.
const Material mat = test::material_of(test::paper_case("cor_pf500_d035"));
ReferenceOptions budget(std::int64_t max_steps) {
    ReferenceOptions o;
    o.max_steps = max_steps;
    return o;
}

// Equal to the bit: every field compared with ==, optionals both empty or both equal.
bool same(const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || *a == *b);
}

void check_identical(const ImpactReport& a, const ImpactReport& b, std::size_t i) {
    BOOST_TEST_CONTEXT("grid point " << i << ", v0 = " << a.v0) {
        BOOST_TEST(a.v0 == b.v0);
        BOOST_TEST((a.outcome == b.outcome));
        BOOST_TEST(same(a.cor, b.cor));
        BOOST_TEST(a.hist.h_U == b.hist.h_U);
        BOOST_TEST(a.hist.F_U == b.hist.F_U);
        BOOST_TEST(a.hist.F_HA == b.hist.F_HA);
        BOOST_TEST(a.hist.h_A == b.hist.h_A);
        BOOST_TEST(a.hist.yielded == b.hist.yielded);
        BOOST_TEST(same(a.contact_time, b.contact_time));
        BOOST_TEST(a.steps == b.steps);
        BOOST_TEST(a.force_evaluations == b.force_evaluations);
        BOOST_TEST(a.dt == b.dt);
        BOOST_TEST(a.E_in == b.E_in);
        BOOST_TEST(a.W_damping == b.W_damping);
        BOOST_TEST(same(a.E_out, b.E_out));
        BOOST_TEST(same(a.W_contact, b.W_contact));
        BOOST_TEST(same(a.W_contact_closed_form, b.W_contact_closed_form));
        BOOST_TEST(same(a.W_plastic, b.W_plastic));
        BOOST_TEST(same(a.W_adhesion, b.W_adhesion));
    }
}

const std::vector<unsigned> job_counts = {4, 2, 0, 200};

}  // namespace

BOOST_DATA_TEST_CASE(parallel_sweep_is_bit_identical, bdata::make(job_counts), jobs) {
    const Case defaults;
    const std::vector<double> v0s = velocity_grid(defaults.grid);
    const std::vector<ImpactReport> serial = run_sweep(mat, v0s, budget(20000), 1);
    const std::vector<ImpactReport> parallel = run_sweep(mat, v0s, budget(20000), jobs);
    BOOST_TEST_REQUIRE(serial.size() == v0s.size());
    BOOST_TEST_REQUIRE(parallel.size() == v0s.size());
    int counts[3] = {0, 0, 0};
    for (std::size_t i = 0; i < v0s.size(); ++i) {
        BOOST_TEST(serial[i].v0 == v0s[i]);
        check_identical(serial[i], parallel[i], i);
        ++counts[static_cast<int>(serial[i].outcome)];
    }
    BOOST_TEST_MESSAGE("jobs = " << jobs << ": " << counts[0] << " rebound, " << counts[1] << " stick, "
                                 << counts[2] << " unfinished");
    BOOST_TEST(counts[static_cast<int>(Outcome::rebound)] > 0);
    BOOST_TEST(counts[static_cast<int>(Outcome::stick)] > 0);
    BOOST_TEST(counts[static_cast<int>(Outcome::unfinished)] > 0);
}

// Progress: called once per impact with done = 1, 2, ..., n and total = n.
BOOST_DATA_TEST_CASE(progress_counts_every_impact, bdata::make(job_counts), jobs) {
    const std::vector<double> v0s = velocity_grid({0.1, 10.0, 17});
    std::vector<std::size_t> done_seen;
    bool totals_ok = true;
    run_sweep(mat, v0s, {}, jobs, [&](std::size_t done, std::size_t total) {
        done_seen.push_back(done);
        totals_ok = totals_ok && total == v0s.size();
    });
    BOOST_TEST(totals_ok);
    BOOST_TEST_REQUIRE(done_seen.size() == v0s.size());
    for (std::size_t i = 0; i < done_seen.size(); ++i) BOOST_TEST(done_seen[i] == i + 1);
}

// The streamed sweep: the reports of run_sweep, in grid order, for any number of threads.
BOOST_DATA_TEST_CASE(streamed_sweep_is_bit_identical, bdata::make(job_counts), jobs) {
    const Case defaults;
    const std::vector<double> v0s = velocity_grid(defaults.grid);
    for (std::size_t i = 0; i < v0s.size(); ++i)
        BOOST_TEST(grid_velocity(defaults.grid, static_cast<std::int64_t>(i)) == v0s[i]);
    const std::vector<ImpactReport> serial = run_sweep(mat, v0s, budget(20000), 1);
    std::vector<ImpactReport> streamed;
    bool in_order = true;
    stream_sweep(mat, defaults.grid, budget(20000), jobs, [&](std::size_t i, const ImpactReport& r) {
        in_order = in_order && i == streamed.size();
        streamed.push_back(r);
    });
    BOOST_TEST(in_order);
    BOOST_TEST_REQUIRE(streamed.size() == serial.size());
    for (std::size_t i = 0; i < serial.size(); ++i) check_identical(serial[i], streamed[i], i);
}

// Finished but not yet handed on: never more than the window (64 per thread).
BOOST_DATA_TEST_CASE(streamed_sweep_holds_at_most_its_window, bdata::make(job_counts), jobs) {
    const VelocityGrid grid{0.5, 1.0, 2000};
    ReferenceOptions cheap;
    cheap.n_hertz = 50;
    std::size_t finished = 0, handed_on = 0, most_held = 0;
    stream_sweep(
        mat, grid, cheap, jobs, [&](std::size_t, const ImpactReport&) { ++handed_on; },
        [&](std::size_t done, std::size_t) {
            finished = done;
            most_held = std::max(most_held, finished - handed_on);
        });
    BOOST_TEST(handed_on == 2000u);
    BOOST_TEST(most_held <= sweep_window_per_job * resolve_jobs(jobs, 2000));
}

// A failing sink (a full disk) stops the sweep: its exception comes out, nothing more is
// handed on, and the impacts not yet started are never run.
BOOST_DATA_TEST_CASE(failing_sink_stops_the_sweep, bdata::make(job_counts), jobs) {
    const VelocityGrid grid{0.5, 1.0, 5000};
    ReferenceOptions cheap;
    cheap.n_hertz = 50;
    std::size_t handed_on = 0, finished = 0;
    const auto sink = [&](std::size_t i, const ImpactReport&) {
        if (i == 5) throw std::runtime_error("disk full");
        ++handed_on;
    };
    BOOST_CHECK_THROW(stream_sweep(mat, grid, cheap, jobs, sink, [&](std::size_t done, std::size_t) { finished = done; }),
                      std::runtime_error);
    BOOST_TEST(handed_on == 5u);
    BOOST_TEST(finished <= 6 + (sweep_window_per_job + 1) * resolve_jobs(jobs, 5000));
}
