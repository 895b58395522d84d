// Pure Hertz impact (no adhesion, no damping, elastic) through the reference integrator,
// against the closed forms of the elastic collision.
#define BOOST_TEST_MODULE hertz
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

Material hertz_material() { return test::material_of(test::hertz_case()); }

// Closed forms, in long double. Energy conservation (1/2) m v^2 + (2/5) k_H h^2.5 = (1/2) m v0^2
// gives the largest overlap h_U = (5 m v0^2 / (4 k_H))^(2/5) and the speed
// v = v0 sqrt(1 - (h/h_U)^2.5), so the contact lasts
//   t_c = 2 (h_U / v0) int_0^1 dx / sqrt(1 - x^2.5)
//       = 2 (h_U / v0) (2/5) B(2/5, 1/2)          (u = x^2.5)
//       = 2 sqrt(pi) Gamma(7/5) / Gamma(9/10) (h_U / v0) = 2.94328 h_U / v0.
// With k_H = (4/3) E_j sqrt(R) this is 2.94328 (15/16)^(2/5) (m^2 / (R E_j^2 v0))^(1/5)
// = 2.86827 (...)^(1/5): the 2.868 of docs/model.md section 5, rounded by 9e-5.
struct HertzClosedForm {
    long double h_U, F_U, t_c;
};

HertzClosedForm closed_form(const Material& mat, double v0) {
    const long double m = mat.m, k_H = mat.k_H, v = v0;
    const long double h_U = std::pow(5.0L * m * v * v / (4.0L * k_H), 0.4L);
    const long double coefficient =
        2.0L * std::sqrt(std::numbers::pi_v<long double>) * std::tgamma(1.4L) / std::tgamma(0.9L);
    return {h_U, k_H * std::pow(h_U, 1.5L), coefficient * h_U / v};
}

const std::vector<double> velocities = {0.01, 0.1, 1.0, 10.0, 50.0};

}  // namespace

// Tolerances, from the default dt rule (dt <= t_H / 2000): the largest sampled overlap misses
// the true peak by at most (1/8) |a_U| dt^2 ~ (1/8) (pi / 2000)^2 h_U = 3e-7 h_U, and velocity
// Verlet's energy error is of the same order (dt / t_c)^2 while in contact; it does not
// accumulate (symplectic step) and returns to the exact energy once the force has vanished.
// Allowed: 3e-7 for h_U, 4.5e-7 for F_U = k_H h_U^1.5, 1e-8 for the COR. Measured: 1.03e-7,
// 1.55e-7 and 2.2e-10, the same at every v0 limited by t_H / n_hertz (the problem is
// self-similar in v0); 1e-8, 1.5e-8, 5e-10 at 50 m/s where a0 / (n_gap v0) gives a finer dt.
BOOST_DATA_TEST_CASE(largest_overlap_force_and_cor, bdata::make(velocities), v0) {
    const Material mat = hertz_material();
    const ImpactReport rep = simulate_impact(mat, v0);
    const HertzClosedForm hz = closed_form(mat, v0);
    BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound));
    const double err_h = static_cast<double>(std::fabs(rep.hist.h_U - hz.h_U) / hz.h_U);
    const double err_F = static_cast<double>(std::fabs(rep.hist.F_U - hz.F_U) / hz.F_U);
    const double err_cor = std::fabs(*rep.cor - 1.0);
    BOOST_TEST_MESSAGE("v0 = " << v0 << ": h_U rel. error " << err_h << ", F_U rel. error " << err_F
                               << ", |COR - 1| = " << err_cor << ", dt = " << rep.dt << " s");
    BOOST_TEST(err_h <= 3e-7, "v0 = " << v0 << ": h_U = " << rep.hist.h_U << " vs " << static_cast<double>(hz.h_U));
    BOOST_TEST(err_F <= 4.5e-7, "v0 = " << v0 << ": F_U = " << rep.hist.F_U << " vs " << static_cast<double>(hz.F_U));
    BOOST_TEST(err_cor <= 1e-8, "v0 = " << v0 << ": COR = " << *rep.cor);
    BOOST_TEST(!rep.hist.yielded);
    BOOST_TEST(rep.hist.h_A == 0.0);
    BOOST_TEST(rep.W_damping == 0.0);
}

// The contact time is reported at the first step with h <= h_A = 0 after moving out, so it
// lies between t_c and t_c + dt, up to the phase error of the scheme, ~ t_c (pi dt / t_c)^2 / 24
// = 2e-4 dt: allowed -0.01 dt .. 1.01 dt after the exact t_c, and 2 dt either side of the
// 2.868 formula (0.2 dt shorter). Measured: 0.81 dt after t_c (0.39 dt at 50 m/s), exactly
// 2001 steps of t_H / 2000 where that rule sets dt.
BOOST_DATA_TEST_CASE(contact_duration, bdata::make(velocities), v0) {
    const Material mat = hertz_material();
    const ImpactReport rep = simulate_impact(mat, v0);
    const HertzClosedForm hz = closed_form(mat, v0);
    BOOST_TEST_REQUIRE(rep.contact_time.has_value());
    const double t_formula = hertz_contact_time(mat, v0);
    const double off_exact = static_cast<double>((*rep.contact_time - hz.t_c) / rep.dt);
    const double off_formula = (*rep.contact_time - t_formula) / rep.dt;
    BOOST_TEST_MESSAGE("v0 = " << v0 << ": contact_time - t_c = " << off_exact << " dt, - t_H(2.868) = "
                               << off_formula << " dt");
    BOOST_TEST((off_exact >= -0.01 && off_exact <= 1.01), "v0 = " << v0 << ": contact_time = " << *rep.contact_time
                                                     << " s, exact t_c = " << static_cast<double>(hz.t_c));
    BOOST_TEST(std::fabs(off_formula) <= 2.0, "v0 = " << v0 << ": contact_time = " << *rep.contact_time
                                                       << " s, 2.868 formula " << t_formula);
    // The 2.868 coefficient is the exact 2.86827 rounded.
    BOOST_TEST(std::fabs(t_formula / hz.t_c - 1.0L) <= 1e-4L);
}
