// Hertz + Tsuji damping without adhesion, elastic: the COR is independent of the impact
// velocity and set by alpha_d alone (docs/model.md section 3 D). Its value comes from an
// independent integration of the dimensionless equation of motion.
#define BOOST_TEST_MODULE tsuji
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

Material tsuji_material(double alpha_d) {
    Case c = test::hertz_case();
    c.material.damping = alpha_d;
    return test::material_of(c);
}

// Without adhesion h_A = 0 and branches A and B coincide (d = h), so in contact
//   m h'' = -(k_H h^1.5 + alpha_d sqrt(m k_H) h^0.25 h').
// With h = L x and t = T tau:
//   (m L / T^2) x'' = -(k_H L^1.5 x^1.5 + alpha_d sqrt(m k_H) (L^1.25 / T) x^0.25 x')
//   x'' = -((k_H L^0.5 T^2 / m) x^1.5 + alpha_d (sqrt(m k_H) L^0.25 T / m) x^0.25 x').
// T = sqrt(m / (k_H L^0.5)) makes the first coefficient 1, and then the second is
// c = sqrt(m k_H) L^0.25 sqrt(m / (k_H L^0.5)) / m = 1 for any L. Choosing L so that
// x'(0) = v0 T / L = 1, i.e. L = (m v0^2 / k_H)^(2/5), leaves
//   x'' = -(x^1.5 + alpha_d x^0.25 x'),  x(0) = 0, x'(0) = 1,  free flight once x <= 0,
// and COR = -x' after the contact: a function of alpha_d alone, whatever m, k_H and v0.
//
// Classical RK4 in long double with step H; the exit velocity is x' after the first step
// that ends with x <= 0 (the force is zero from x = 0 on, so x' is constant after it).
// x^0.25 is not smooth where the contact begins and ends, so RK4 converges there only at
// about order 1.3, not 4: with H = 1e-5 (3.2e5 steps) the value is good to ~1e-8, which is
// checked below and is 10^4 times finer than the tolerance of the comparison.
long double dimensionless_cor(long double alpha_d, long double H) {
    auto accel = [alpha_d](long double x, long double u) {
        if (x <= 0.0L) return 0.0L;
        return -(x * std::sqrt(x) + alpha_d * std::sqrt(std::sqrt(x)) * u);
    };
    long double x = 0.0L, u = 1.0L;
    for (long n = 0; n < 100000000; ++n) {
        const long double k1x = u, k1u = accel(x, u);
        const long double k2x = u + 0.5L * H * k1u, k2u = accel(x + 0.5L * H * k1x, k2x);
        const long double k3x = u + 0.5L * H * k2u, k3u = accel(x + 0.5L * H * k2x, k3x);
        const long double k4x = u + H * k3u, k4u = accel(x + H * k3x, k4x);
        x += H / 6.0L * (k1x + 2.0L * k2x + 2.0L * k3x + k4x);
        u += H / 6.0L * (k1u + 2.0L * k2u + 2.0L * k3u + k4u);
        if (x <= 0.0L && u < 0.0L) return -u;
    }
    return -1.0L;  // never left: fails every check below
}

// Four decades of impact velocity, two points per decade.
const std::vector<double> velocities = velocity_grid({0.005, 50.0, 9});
const std::vector<double> alphas = {0.15, 0.35};

}  // namespace

// The reference value itself: halving H from 2e-5 to 1e-5 changes it by 1.0e-9 (0.15) and
// 1.4e-8 (0.35) relative; allowed 1e-7, a thousandth of the comparison's 1e-4.
BOOST_DATA_TEST_CASE(reference_cor_converged, bdata::make(alphas), alpha_d) {
    const long double coarse = dimensionless_cor(alpha_d, 2e-5L);
    const long double fine = dimensionless_cor(alpha_d, 1e-5L);
    const double change = static_cast<double>(std::fabs(coarse - fine) / fine);
    BOOST_TEST_MESSAGE("alpha_d = " << alpha_d << ": reference COR " << static_cast<double>(fine)
                                    << ", change on halving H " << change);
    BOOST_TEST(change <= 1e-7);
    BOOST_TEST((fine > 0.0L && fine < 1.0L));
}

// The simulated COR: independent of v0 to 1e-4 relative (docs/model.md section 3.4) and equal to the
// reference to 1e-4. Up to about 15 m/s dt = t_H / 2000 and the discrete problem is
// self-similar: the same COR to 12 digits (0.809612, 0.607834; 2.0e-5 above the reference).
// Above, a0 / (n_gap v0) sets dt, the exit from contact falls at another phase of the step,
// and since d^0.25 v* is not smooth at d = 0 that phase dominates the error: measured worst
// deviation 2.6e-5 (0.15) and 6.7e-5 (0.35), near 16 m/s, also on a 400-point sweep 10..50 m/s.
BOOST_DATA_TEST_CASE(cor_set_by_alpha_d_alone, bdata::make(alphas), alpha_d) {
    const Material mat = tsuji_material(alpha_d);
    const double reference = static_cast<double>(dimensionless_cor(alpha_d, 1e-5L));
    double lo = 2.0, hi = -1.0, worst = 0.0, worst_v0 = 0.0;
    for (double v0 : velocities) {
        const ImpactReport rep = simulate_impact(mat, v0);
        BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound), "alpha_d = " << alpha_d << ", v0 = " << v0);
        const double cor = *rep.cor;
        lo = std::min(lo, cor);
        hi = std::max(hi, cor);
        const double err = std::fabs(cor - reference) / reference;
        if (err > worst) worst = err, worst_v0 = v0;
        BOOST_TEST(err <= 1e-4, "alpha_d = " << alpha_d << ", v0 = " << v0 << ": COR " << cor
                                              << " vs reference " << reference);
        BOOST_TEST(rep.W_damping > 0.0);
    }
    const double spread = (hi - lo) / lo;
    BOOST_TEST_MESSAGE("alpha_d = " << alpha_d << ": COR " << lo << " .. " << hi << " over v0 = "
                                    << velocities.front() << " .. " << velocities.back() << " m/s, spread "
                                    << spread << ", worst deviation from reference " << worst
                                    << " at v0 = " << worst_v0);
    BOOST_TEST(spread <= 1e-4, "alpha_d = " << alpha_d << ": COR from " << lo << " to " << hi);
}
