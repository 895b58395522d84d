// Outcomes of one impact (docs/model.md section 4): stick, rebound, unfinished, and the sweep grid.
#define BOOST_TEST_MODULE outcomes
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <vector>

#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

using test::eps;

Material elastic(double alpha_d) {
    Case c;
    c.material.damping = alpha_d;
    return test::material_of(c);
}

// W_tail = F_HA a0^2 (1/a0 - 1/(a0 + s_c)) = F_H0 a0 (1 - 1/10) for s_c = 9 a0 and an
// unyielded contact: 5e-9 N * 0.336e-9 m * 0.9 = 1.512e-18 J.
constexpr double W_tail_default = 1.512e-18;

void check_no_rebound_fields(const ImpactReport& rep) {
    BOOST_TEST(!rep.E_out.has_value());
    BOOST_TEST(!rep.W_contact.has_value());
    BOOST_TEST(!rep.W_contact_closed_form.has_value());
    BOOST_TEST(!rep.W_plastic.has_value());
    BOOST_TEST(!rep.W_adhesion.has_value());
}

}  // namespace

// fig2: elastic, alpha_d = 0.15, v0 = 0.03 m/s sticks.
BOOST_AUTO_TEST_CASE(damped_slow_impact_sticks) {
    const Material mat = elastic(0.15);
    const ImpactReport rep = simulate_impact(mat, 0.03);
    BOOST_TEST((rep.outcome == Outcome::stick));
    BOOST_TEST_REQUIRE(rep.cor.has_value());
    BOOST_TEST(*rep.cor == 0.0);
    BOOST_TEST(rep.W_damping > 0.0);
    BOOST_TEST(rep.steps < ReferenceOptions{}.max_steps);
    check_no_rebound_fields(rep);
}

// Undamped elastic at 0.01 m/s: E_in = 0.5 * 1.8e-15 kg * (0.01 m/s)^2 = 9e-20 J is below
// W_tail = 1.512e-18 J, so the particle cannot leave the tail: bound (a stick without rest).
BOOST_AUTO_TEST_CASE(undamped_slow_impact_is_bound) {
    const Material mat = elastic(0.0);
    const ImpactReport rep = simulate_impact(mat, 0.01);
    BOOST_TEST(rep.E_in < W_tail_default);
    BOOST_TEST((rep.outcome == Outcome::stick));
    BOOST_TEST_REQUIRE(rep.cor.has_value());
    BOOST_TEST(*rep.cor == 0.0);
    BOOST_TEST(rep.W_damping == 0.0);
    BOOST_TEST(!rep.hist.yielded);
    check_no_rebound_fields(rep);
}

// Fast undamped elastic impacts rebound, and since only the conservative tail takes energy,
// COR = sqrt(1 - W_tail / E_in) (E_in = m v0^2 / 2). The scheme's error is that of the
// tail cut-off step, below tail_eps F_H0 v0 dt / E_in (1e-7 at 1 m/s): allowed 1e-7;
// measured 1.1e-8 (1 m/s), 4e-9 (10 m/s), 6e-10 (50 m/s).
const std::vector<double> fast = {1.0, 10.0, 50.0};

BOOST_DATA_TEST_CASE(fast_impact_rebounds, bdata::make(fast), v0) {
    const Material mat = elastic(0.0);
    const ImpactReport rep = simulate_impact(mat, v0);
    BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound));
    BOOST_TEST_REQUIRE(rep.cor.has_value());
    const double E_in = 0.5 * 1.8e-15 * v0 * v0;
    const double expected = std::sqrt(1.0 - W_tail_default / E_in);
    BOOST_TEST_MESSAGE("v0 = " << v0 << ": COR " << *rep.cor << ", sqrt(1 - W_tail/E_in) = " << expected
                               << ", difference " << *rep.cor - expected);
    BOOST_TEST(std::fabs(*rep.cor - expected) <= 1e-7);
    BOOST_TEST((rep.E_out.has_value() && rep.W_contact.has_value()));
    BOOST_TEST(rep.contact_time.has_value());
    BOOST_TEST(rep.steps < ReferenceOptions{}.max_steps);
}

// A yielding particle rebounds fast too, with a COR well below 1.
BOOST_AUTO_TEST_CASE(fast_plastic_impact_rebounds) {
    Case c;
    c.material.yield_strength = 500e6;
    const ImpactReport rep = simulate_impact(test::material_of(c), 50.0);
    BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound));
    BOOST_TEST(rep.hist.yielded);
    BOOST_TEST((*rep.cor > 0.0 && *rep.cor < 0.9));
}

// Out of steps: unfinished, COR and every rebound-only field null, steps == max_steps.
BOOST_AUTO_TEST_CASE(unfinished_when_out_of_steps) {
    Case c;
    c.reference.max_steps = 100;
    const Material mat = test::material_of(c);
    const ImpactReport rep = simulate_impact(mat, 1.0, c.reference);
    BOOST_TEST((rep.outcome == Outcome::unfinished));
    BOOST_TEST(!rep.cor.has_value());
    BOOST_TEST(rep.steps == 100);
    BOOST_TEST(rep.force_evaluations == 101);
    BOOST_TEST(!rep.contact_time.has_value());
    check_no_rebound_fields(rep);
    BOOST_TEST(rep.E_in == 0.5 * mat.m * 1.0 * 1.0);
}

// The sweep grid: v_i = v_min (v_max / v_min)^(i / (n - 1)), log-spaced, both ends exact.
struct Grid {
    double v_min, v_max;
    std::int64_t n;
};
std::ostream& operator<<(std::ostream& os, const Grid& g) {
    return os << g.v_min << " .. " << g.v_max << " m/s, " << g.n << " points";
}

const std::vector<Grid> grids = {{0.01, 50.0, 120}, {0.01, 50.0, 30}, {0.005, 50.0, 9}, {0.3, 7.0, 2}, {1e-3, 1e3, 7}};

BOOST_DATA_TEST_CASE(velocity_grid_log_spaced, bdata::make(grids), g) {
    const std::vector<double> v = velocity_grid({g.v_min, g.v_max, g.n});
    BOOST_TEST_REQUIRE(v.size() == static_cast<std::size_t>(g.n));
    BOOST_TEST(v.front() == g.v_min);
    BOOST_TEST(v.back() == g.v_max);
    // Against exp of a linear function of i in long double; ratios of neighbours constant.
    const long double log_ratio = std::log(static_cast<long double>(g.v_max) / g.v_min);
    const long double step = std::exp(log_ratio / (g.n - 1));
    double worst = 0.0, worst_ratio = 0.0;
    for (std::int64_t i = 0; i < g.n; ++i) {
        const long double want = g.v_min * std::exp(log_ratio * i / (g.n - 1));
        const double err = static_cast<double>(std::fabs(v[i] - want) / want) / eps;
        worst = std::max(worst, err);
        BOOST_TEST(err <= 4.0, g << ": v[" << i << "] = " << v[i] << " vs " << static_cast<double>(want));
        if (i > 0) {
            const double r = static_cast<double>(std::fabs(static_cast<long double>(v[i]) / v[i - 1] - step) / step) / eps;
            worst_ratio = std::max(worst_ratio, r);
            BOOST_TEST(r <= 8.0, g << ": v[" << i << "] / v[" << i - 1 << "] off by " << r << " eps");
        }
    }
    BOOST_TEST_MESSAGE(g << ": worst point " << worst << " eps, worst ratio " << worst_ratio << " eps");
}
