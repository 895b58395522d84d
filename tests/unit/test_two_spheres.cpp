// Two spheres (docs/model.md section 7): a head-on impact is the one-coordinate problem with
// the effective radius and mass. Two equal spheres give what one sphere of R/2 and m/2 gives on
// a plane; a plane and a fixed body are exactly the particle's own R and m; Hertz closed forms
// hold with the effective values.
#define BOOST_TEST_MODULE two_spheres
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "microimpact/core/reference_integrator.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;

namespace {

MaterialParameters pair_of(double R1, double m1, double R2, double m2) {
    MaterialParameters p;
    p.radius = R1;
    p.mass = m1;
    p.radius2 = R2;
    p.mass2 = m2;
    return p;
}

bool same_report(const ImpactReport& a, const ImpactReport& b) {
    return a.outcome == b.outcome && a.cor == b.cor && a.steps == b.steps && a.hist.h_U == b.hist.h_U &&
           a.hist.h_A == b.hist.h_A && a.E_in == b.E_in && a.W_damping == b.W_damping;
}

}  // namespace

// Without radius2 and mass2 the effective values are the particle's, to the bit (the paper).
BOOST_AUTO_TEST_CASE(plane_and_fixed_body_keep_the_particle) {
    MaterialParameters p;
    p.radius = 0.7e-6;
    p.mass = 2.1e-15;
    const Material mat = derive_material(p);
    BOOST_TEST(mat.R == 0.7e-6);
    BOOST_TEST(mat.m == 2.1e-15);
    p.radius2 = 3e-6;  // a sphere, fixed
    BOOST_TEST(derive_material(p).m == 2.1e-15);
}

// Two equal spheres: R = R1/2, m = m1/2 (within one rounding of R1 R2/(R1 + R2)), and the
// impact is the one of a single sphere with those values on a plane, bit for bit.
BOOST_AUTO_TEST_CASE(equal_spheres_are_half_a_sphere_on_a_plane) {
    const double R = 0.6e-6, m = 1.8e-15;
    MaterialParameters two = pair_of(R, m, R, m);
    two.yield_strength = 500e6;
    two.damping = 0.35;
    const Material pair = derive_material(two);
    BOOST_TEST(test::error_in_eps(pair.R, 0.5 * R) <= 1.0);
    BOOST_TEST(test::error_in_eps(pair.m, 0.5 * m) <= 1.0);

    MaterialParameters one = two;
    one.radius = pair.R;
    one.mass = pair.m;
    one.radius2.reset();
    one.mass2.reset();
    const Material single = derive_material(one);
    for (const double v0 : {0.05, 1.0, 20.0}) {
        const ImpactReport a = simulate_impact(pair, v0), b = simulate_impact(single, v0);
        BOOST_TEST(same_report(a, b), "v0 = " << v0);
    }
}

// Hertz with the effective values, R2 = 10 R1 and m2 = 50 m1, no adhesion, undamped, elastic:
// h_U = (5 m v0^2 / (4 k_H))^(2/5), contact time 2.94328 h_U / v0, COR 1 (test_hertz.cpp's
// closed forms; k_H = (2/3) E* sqrt(R) with the effective R).
BOOST_AUTO_TEST_CASE(hertz_with_effective_values) {
    const double R1 = 0.6e-6, m1 = 1.8e-15;
    MaterialParameters p = pair_of(R1, m1, 10.0 * R1, 50.0 * m1);
    p.adhesion_force = 0.0;
    const Material mat = derive_material(p);
    const long double R = 10.0L * R1 / 11.0L, m = 50.0L * m1 / 51.0L;
    BOOST_TEST(test::relative_error(mat.R, R) <= 4 * test::eps);
    BOOST_TEST(test::relative_error(mat.m, m) <= 4 * test::eps);
    const long double k_H = (2.0L / 3.0L) * mat.E_star * std::sqrt(R);
    const double v0 = 1.0;
    const ImpactReport rep = simulate_impact(mat, v0);
    const long double h_U = std::pow(5.0L * m * v0 * v0 / (4.0L * k_H), 0.4L);
    const long double t_c = 2.0L * std::sqrt(std::numbers::pi_v<long double>) * std::tgamma(1.4L) /
                            std::tgamma(0.9L) * h_U / v0;
    BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound));
    BOOST_TEST_MESSAGE("h_U error " << static_cast<double>(test::relative_error(rep.hist.h_U, h_U))
                                    << ", COR - 1 = " << *rep.cor - 1.0);
    BOOST_TEST(test::relative_error(rep.hist.h_U, h_U) <= 3e-7L);  // as test_hertz.cpp
    BOOST_TEST(std::fabs(*rep.cor - 1.0) <= 1e-8);
    // The contact time of the scheme ends at the first step past h = 0: within a step.
    BOOST_TEST(std::fabs(*rep.contact_time - t_c) <= 2.0L * rep.dt + 1e-3L * t_c);
}

// A density gives m = density (4/3) pi R^3 for either body.
BOOST_AUTO_TEST_CASE(mass_from_density) {
    MaterialParameters p;
    p.density = 2000.0;
    p.radius2 = 20e-6;
    p.density2 = 2000.0;
    const Material mat = derive_material(p);
    const long double m1 = 2000.0L * (4.0L / 3.0L) * std::numbers::pi_v<long double> * std::pow(0.6e-6L, 3);
    const long double m2 = 2000.0L * (4.0L / 3.0L) * std::numbers::pi_v<long double> * std::pow(20e-6L, 3);
    BOOST_TEST(test::relative_error(mat.m, m1 * m2 / (m1 + m2)) <= 8 * test::eps);
}
