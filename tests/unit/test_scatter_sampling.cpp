// The samples of a scatter (core scatter.hpp, docs/model.md section 11.1): the drawn values
// follow the distribution asked for, within their standard errors; invalid draws are
// truncated at the rate the distribution puts outside the valid range, or the run is refused;
// the same seed gives the same samples, another seed others; the text form reads back.
#define BOOST_TEST_MODULE scatter_sampling
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include <gsl/gsl_cdf.h>

#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/run_error.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;

namespace {

// The paper's silica sphere with a short grid: the pre-run checks of each draw stay cheap.
Case cheap_case() {
    Case c;
    c.material.yield_strength = 500e6;
    c.grid = {0.1, 1.0, 2};
    return c;
}

// The first refusal a RejectedDrawsError holds, as the E it was thrown as (a copy).
template <typename E>
E first_refusal(const RejectedDrawsError& e) {
    try {
        std::rethrow_exception(e.first);
    } catch (const E& first) {
        BOOST_TEST(std::string(e.what()).ends_with(first.what()));  // the message names it
        return first;
    }
}

struct Moments {
    double mean, sd;
    std::size_t n;
};
Moments moments(const std::vector<double>& x) {
    double sum = 0.0, sq = 0.0;
    for (const double v : x) sum += v;
    const double mean = sum / static_cast<double>(x.size());
    for (const double v : x) sq += (v - mean) * (v - mean);
    return {mean, std::sqrt(sq / static_cast<double>(x.size() - 1)), x.size()};
}

// The sample mean and sd of `x` against the distribution's: the mean's standard error is
// sd / sqrt(n), the sd's about sd / sqrt(2 (n - 1)) (normal; for the uniform the sd's
// error is smaller, sd sqrt(0.8 / (4 n))). Four standard errors: a false alarm in about
// 1 in 16 000 runs, and the draws are fixed by the seed anyway.
void check_moments(const std::vector<double>& x, double mean, double sd, const std::string& what) {
    const Moments m = moments(x);
    const double n = static_cast<double>(m.n);
    const double z_mean = (m.mean - mean) / (sd / std::sqrt(n));
    const double z_sd = (m.sd - sd) / (sd / std::sqrt(2.0 * (n - 1.0)));
    BOOST_TEST_MESSAGE(what << ": mean " << m.mean << " (z = " << z_mean << "), sd " << m.sd << " (z = " << z_sd << ")");
    BOOST_TEST(std::abs(z_mean) < 4.0, what << ": sample mean " << m.mean << " vs " << mean);
    BOOST_TEST(std::abs(z_sd) < 4.0, what << ": sample sd " << m.sd << " vs " << sd);
}

std::vector<double> column(const Draws& d, std::size_t i) {
    std::vector<double> x;
    for (const std::vector<double>& v : d.values) x.push_back(v[i]);
    return x;
}

constexpr std::int64_t many = 20000;

}  // namespace

// Three keys at once, one per distribution; each column is checked on its own.
BOOST_AUTO_TEST_CASE(drawn_values_follow_the_distributions) {
    const std::vector<Variation> vary = {parse_variation("damping=normal:0.3:0.05"),
                                         parse_variation("yield_strength=lognormal:500e6:0.3"),
                                         parse_variation("young=uniform:60e9:90e9")};
    const Draws d = draw_samples(cheap_case(), vary, many, 7);
    BOOST_TEST(d.values.size() == static_cast<std::size_t>(many));
    BOOST_TEST(d.rejected == 0);  // every range is more than 6 sd inside the valid one
    check_moments(column(d, 0), 0.3, 0.05, "normal:0.3:0.05");
    std::vector<double> log_p_f = column(d, 1);
    for (double& x : log_p_f) x = std::log(x);
    check_moments(log_p_f, std::log(500e6), 0.3, "ln of lognormal:500e6:0.3");
    const std::vector<double> young = column(d, 2);
    check_moments(young, 75e9, 30e9 / std::sqrt(12.0), "uniform:60e9:90e9");
    for (const double x : young) BOOST_TEST((x >= 60e9 && x < 90e9));
}

// A distribution with a little mass outside the valid range: the draws there are rejected
// and drawn again, at the rate the distribution puts there. yield_strength must make
// kappa_p = p_vdW / p_f < 2/3, i.e. p_f > 1.5 p_vdW (67.5 MPa for the paper's data).
BOOST_AUTO_TEST_CASE(invalid_draws_are_truncated_at_their_rate) {
    const Case c = cheap_case();
    const double p_min = 1.5 * derive_material(c.material).p_vdW;
    const Variation v = parse_variation("yield_strength=normal:200e6:48e6");
    const Draws d = draw_samples(c, {v}, 500, 3);
    BOOST_TEST(d.draws == rejection_pilot_draws);  // 500 samples: the pilot decides the count
    const double p = gsl_cdf_gaussian_P(p_min - v.a, v.b);
    const double expected = p * static_cast<double>(d.draws), se = std::sqrt(expected * (1.0 - p));
    BOOST_TEST_MESSAGE("rejected " << d.rejected << " of " << d.draws << ", expected " << expected << " +- " << se);
    BOOST_TEST(d.rejected > 0);
    BOOST_TEST(std::abs(static_cast<double>(d.rejected) - expected) < 4.0 * se);
    for (const std::vector<double>& x : d.values) BOOST_TEST(x[0] > p_min);
    BOOST_TEST(d.values.size() == 500u);
}

// More than 1 % outside the valid range: refused, naming the first rule broken.
BOOST_AUTO_TEST_CASE(too_many_invalid_draws_refuse_the_run) {
    // P(p_f < 67.5 MPa) = 9 % here.
    try {
        draw_samples(cheap_case(), {parse_variation("yield_strength=normal:200e6:100e6")}, 100, 1);
        BOOST_FAIL("no RejectedDrawsError");
    } catch (const RejectedDrawsError& e) {
        BOOST_TEST_MESSAGE(e.what());
        BOOST_TEST(first_refusal<ParameterError>(e).key == "yield_strength");
        BOOST_TEST(static_cast<double>(e.rejected) > max_rejected_fraction * static_cast<double>(e.draws));
    }
    // Every draw invalid: mass with density given (the two exclude each other).
    Case c = cheap_case();
    c.material.density = 2000.0;
    BOOST_CHECK_THROW(draw_samples(c, {parse_variation("mass=uniform:1e-15:2e-15")}, 10, 1), RejectedDrawsError);
}

// A draw refused by a rule of the core (a RunParameterError) is held as thrown, its rule kept:
// heavier spheres take more steps (the gap's time step a0/(n_gap v0) is the smaller), beyond a
// max_steps that just holds the nominal sphere's impacts.
BOOST_AUTO_TEST_CASE(a_draw_refused_by_a_core_rule_keeps_its_rule) {
    Case c = cheap_case();
    c.reference.n_gap = 100000;
    const Material mat = test::material_of(c);
    c.reference.max_steps = 1;
    for (const double v0 : velocity_grid(c.grid)) {
        const ImpactEstimate est = estimate_impact(mat, v0, c.reference);
        BOOST_REQUIRE(est.dt < est.t_H / static_cast<double>(c.reference.n_hertz));  // the gap's step
        c.reference.max_steps = std::max(c.reference.max_steps, static_cast<std::int64_t>(std::ceil(est.steps_min)));
    }
    BOOST_REQUIRE(!sample_problem(c, velocity_grid(c.grid)));
    const std::string m = shortest(mat.m);
    try {
        draw_samples(c, {parse_variation("mass=uniform:" + m + ":" + shortest(1.5 * mat.m))}, 10, 1);
        BOOST_FAIL("no RejectedDrawsError");
    } catch (const RejectedDrawsError& e) {
        BOOST_TEST_MESSAGE(e.what());
        const RunParameterError first = first_refusal<RunParameterError>(e);
        BOOST_TEST((first.run_rule == RunRule::step_budget));
        BOOST_TEST(first.key == "max_steps");
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_samples_other_seed_others) {
    const std::vector<Variation> vary = {parse_variation("damping=uniform:0.1:0.5"),
                                         parse_variation("radius=lognormal:0.6e-6:0.1")};
    const Draws a = draw_samples(cheap_case(), vary, 50, 11), b = draw_samples(cheap_case(), vary, 50, 11);
    const Draws other = draw_samples(cheap_case(), vary, 50, 12);
    BOOST_TEST(a.values == b.values);
    BOOST_TEST(a.values != other.values);
    // Sample k does not depend on how many samples follow it.
    const Draws fewer = draw_samples(cheap_case(), vary, 20, 11);
    BOOST_TEST((std::vector(a.values.begin(), a.values.begin() + 20) == fewer.values));
}

// SD 0 is a fixed value, exactly the mean. SIGMA 0 is exp(ln MEDIAN) (gsl_ran_lognormal):
// the rounding of ln M, half an ulp of ln M, becomes a relative error of exp, plus exp's own
// rounding: 4.3 eps measured for M = 5e8, within the bound of 9 eps.
BOOST_AUTO_TEST_CASE(zero_spread_gives_the_nominal_value) {
    const Draws d = draw_samples(cheap_case(), {parse_variation("damping=normal:0.35:0"),
                                                parse_variation("yield_strength=lognormal:5e8:0")}, 5, 1);
    const double ln_m = std::log(5e8), ulp_ln_m = std::nextafter(ln_m, 100.0) - ln_m;
    for (const std::vector<double>& x : d.values) {
        BOOST_TEST(x[0] == 0.35);
        BOOST_TEST(test::error_in_eps(x[1], 5e8) <= 0.5L * ulp_ln_m / test::eps + 1.0L);
    }
}

BOOST_AUTO_TEST_CASE(text_form_reads_back) {
    for (const char* text : {"damping=normal:0.3:0.05", "yield_strength=lognormal:5e+08:0.3", "young=uniform:6e+10:9e+10",
                             "radius=normal:+6e-7:1e-8"}) {
        const Variation v = parse_variation(text);
        const Variation back = parse_variation(to_string(v));
        BOOST_TEST(back.key == v.key);
        BOOST_TEST((back.distribution == v.distribution));
        BOOST_TEST(back.a == v.a);
        BOOST_TEST(back.b == v.b);
    }
    BOOST_TEST(to_string(parse_variation("yield_strength=lognormal:500e6:0.3")) == "yield_strength=lognormal:5e+08:0.3");
}

// Each bad request is refused with its reason (the command-line tests check the messages).
BOOST_AUTO_TEST_CASE(bad_requests_are_refused) {
    for (const char* text : {"damping", "=normal:0:1", "damping=gauss:0:1", "damping=normal:0.1", "damping=normal:0:1:2",
                             "damping=normal:x:1", "damping=normal:0.1:-0.01", "yield_strength=lognormal:0:0.3",
                             "yield_strength=lognormal:5e8:-1", "damping=uniform:0.5:0.5", "damping=uniform:0.5:0.1",
                             "damping=normal:inf:0.1", "radius_um=normal:1:0.1", "adhesion_law=normal:1:0.1",
                             "n_points=normal:10:1", "v_max=normal:50:1", "v0=normal:1:0.1"})
        BOOST_CHECK_THROW(parse_variation(text), ScatterError);
    BOOST_CHECK_THROW(validate_seed(0), ScatterError);
    BOOST_CHECK_THROW(validate_seed(max_seed + 1), ScatterError);
    BOOST_CHECK_NO_THROW(validate_seed(max_seed));
    BOOST_CHECK_THROW(validate_samples(0, 10), ScatterError);
    BOOST_CHECK_THROW(validate_samples(max_scatter_samples + 1, 1), ScatterError);
    BOOST_CHECK_THROW(validate_samples(1000000, 101), ScatterError);
    const Variation d = parse_variation("damping=uniform:0.1:0.2");
    BOOST_CHECK_THROW(draw_samples(cheap_case(), {d, d}, 10, 1), ScatterError);
}
