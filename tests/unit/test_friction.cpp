// The tangential, rolling and twisting kernels against closed forms (docs/model.md section 13):
// Mindlin's stiffness 8 G* a, the onset of sliding at the Coulomb limit (with and without the
// adhesion term), the history rotation that keeps the magnitude, the rescaling of a shrinking
// contact, no energy lost over a closed elastic loop, and terms that are off touch nothing.
#define BOOST_TEST_MODULE friction
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "microimpact/kernels/friction.hpp"

using namespace microimpact;

namespace {

// Silica (E = 75 GPa, nu = 0.17, the project's default material) on itself.
FrictionLaw silica_law(double mu) {
    FrictionLaw law;
    law.G_star = effective_shear_modulus(75e9, 0.17, 75e9, 0.17);
    law.mu = mu;
    return law;
}

ContactState contact(double a, double F_c, double F_HA = 0.0) {
    return {{0.0, 0.0, 1.0}, a, 1.8e-15, 0.6e-6, F_c, 0.0, F_HA};
}

RelativeMotion slip(double vx) { return {{vx, 0.0, 0.0}, {}}; }

}  // namespace

BOOST_AUTO_TEST_CASE(mindlin_stiffness_is_8_G_star_a) {
    // Like spheres: G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)).
    const double G = 75e9 / (2.0 * 1.17);
    const double G_star = effective_shear_modulus(75e9, 0.17, 75e9, 0.17);
    BOOST_TEST(G_star == G / (2.0 * 1.83), boost::test_tools::tolerance(1e-15));
    // One small step from rest: F = -k_t v dt with k_t = 8 G* a.
    FrictionHistory hist;
    const double a = 20e-9, v = 1e-3, dt = 1e-12;
    hist.a = a;
    const FrictionForce f = friction_step(silica_law(10.0), contact(a, 1e-6), slip(v), dt, hist);
    BOOST_TEST(f.F_t[0] == -8.0 * G_star * a * v * dt, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(!f.sliding);
}

BOOST_AUTO_TEST_CASE(sliding_starts_at_the_coulomb_limit) {
    // A ramp at constant a: |F_t| = k_t v t until it reaches mu F_n0, then stays there.
    const double a = 20e-9, v = 1.0, dt = 1e-12, F_c = 1e-6, F_HA = 2e-7, mu = 0.3;
    for (bool adhesive : {true, false}) {
        FrictionLaw law = silica_law(mu);
        law.adhesive_limit = adhesive;
        const double limit = mu * (adhesive ? F_c + 2.0 * F_HA : F_c);
        const double k_t = mindlin_stiffness(law.G_star, a);
        const long onset = static_cast<long>(std::ceil(limit / (k_t * v * dt)));  // first step beyond the limit
        FrictionHistory hist;
        hist.a = a;
        for (long n = 1; n <= onset + 5; ++n) {
            const FrictionForce f = friction_step(law, contact(a, F_c, F_HA), slip(v), dt, hist);
            BOOST_TEST_INFO("step " << n << (adhesive ? " adhesive" : " without adhesion"));
            BOOST_TEST(f.sliding == (n >= onset));
            if (n < onset) BOOST_TEST(-f.F_t[0] == k_t * v * dt * static_cast<double>(n), boost::test_tools::tolerance(1e-13));
            else BOOST_TEST(-f.F_t[0] == limit, boost::test_tools::tolerance(1e-14));
        }
        // The spring is reset to the limit: one step back unloads it elastically.
        const FrictionForce back = friction_step(law, contact(a, F_c, F_HA), slip(-v), dt, hist);
        BOOST_TEST(!back.sliding);
        BOOST_TEST(-back.F_t[0] == limit - k_t * v * dt, boost::test_tools::tolerance(1e-12));
    }
}

BOOST_AUTO_TEST_CASE(history_rotation_keeps_the_magnitude) {
    const Vec3 xi{3e-9, -1e-9, 2e-9};
    const double s = 1.0 / std::sqrt(3.0);
    const Vec3 n{s, s, s};
    const Vec3 r = rotate_into_plane(xi, n);
    BOOST_TEST(norm(r) == norm(xi), boost::test_tools::tolerance(1e-15));
    BOOST_TEST(std::fabs(dot(r, n)) < 1e-15 * norm(xi));
    // Already in the plane: unchanged; along n: nothing is left.
    const Vec3 flat = rotate_into_plane(Vec3{1e-9, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0});
    BOOST_TEST(flat[0] == 1e-9);
    BOOST_TEST(norm(rotate_into_plane(Vec3{0.0, 0.0, 1e-9}, Vec3{0.0, 0.0, 1.0})) == 0.0);
}

BOOST_AUTO_TEST_CASE(a_shrinking_contact_rescales_the_history) {
    // xi -> xi a/a_old, k_t -> k_t a/a_old: the force falls with (a/a_old)^2 and the released
    // energy is 1/2 k_old xi^2 (1 - (a/a_old)^3).
    FrictionLaw law = silica_law(10.0);
    FrictionHistory hist;
    const double a_old = 40e-9, a = 10e-9, xi = 1e-10;
    hist.a = a_old;
    hist.xi_t = {xi, 0.0, 0.0};
    const FrictionForce f = friction_step(law, contact(a, 1e-6), slip(0.0), 1e-12, hist);
    const double k_old = mindlin_stiffness(law.G_star, a_old);
    BOOST_TEST(hist.xi_t[0] == xi * 0.25, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(-f.F_t[0] == k_old * xi / 16.0, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(f.work.t_spring == 0.5 * k_old * xi * xi * (1.0 - 1.0 / 64.0), boost::test_tools::tolerance(1e-14));
    // A growing contact keeps the displacement (a stiffer spring); no area releases everything.
    friction_step(law, contact(2.0 * a, 1e-6), slip(0.0), 1e-12, hist);
    BOOST_TEST(hist.xi_t[0] == xi * 0.25, boost::test_tools::tolerance(1e-15));
    const double stored = 0.5 * mindlin_stiffness(law.G_star, 2.0 * a) * hist.xi_t[0] * hist.xi_t[0];
    const FrictionForce gone = friction_step(law, contact(0.0, 0.0), slip(1.0), 1e-12, hist);
    BOOST_TEST(norm(hist.xi_t) == 0.0);
    BOOST_TEST(gone.work.t_spring == stored, boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(a_closed_elastic_loop_loses_no_energy) {
    // Out and back at constant a below the limit, no dashpot: the spring returns what it took
    // (its force is linear in xi, so the trapezoidal work is exact). With a dashpot it takes
    // eta v^2 per unit time; with sliding the slider takes the rest.
    for (double alpha_t : {0.0, 0.5}) {
        FrictionLaw law = silica_law(10.0);
        law.alpha_t = alpha_t;
        FrictionHistory hist;
        const double a = 20e-9, v = 1e-3, dt = 1e-12;
        hist.a = a;
        const double eta = alpha_t * std::sqrt(1.8e-15 * mindlin_stiffness(law.G_star, a));
        double work = 0.0, dissipated = 0.0, F_spring_before = 0.0;
        for (int n = 0; n < 400; ++n) {
            const double vx = n < 200 ? v : -v;
            const FrictionForce f = friction_step(law, contact(a, 1e-6), slip(vx), dt, hist);
            // Work taken from the bodies: the spring's at both ends of the step, the dashpot's.
            const double F_spring = f.F_t[0] + eta * vx;
            work += -0.5 * (F_spring_before + F_spring) * vx * dt + eta * vx * vx * dt;
            F_spring_before = F_spring;
            dissipated += f.work.t_damping + f.work.sliding + f.work.t_spring;
            BOOST_TEST(!f.sliding);
        }
        BOOST_TEST(std::fabs(hist.xi_t[0]) < 1e-24);
        BOOST_TEST(dissipated == eta * v * v * 400 * dt, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(std::fabs(work - dissipated) <= 1e-12 * 0.5 * mindlin_stiffness(law.G_star, a) * (200 * v * dt) * (200 * v * dt));
    }
}

BOOST_AUTO_TEST_CASE(rolling_and_twisting_resist_relative_spin) {
    // Rolling (k_roll, mu_roll) and twisting (Marshall: 0.5 k_t a^2, limit 2/3 a mu F_n0) from
    // rest under a constant relative spin: the first step's torque is the spring's, and the
    // torques' power is negative (they oppose the spin).
    FrictionLaw law = silica_law(0.3);
    law.rolling = true;
    law.k_roll = 50.0;
    law.mu_roll = 0.01;
    law.twisting = true;
    FrictionHistory hist;
    const double a = 20e-9, dt = 1e-12, w = 1e5;
    hist.a = a;
    const ContactState c = contact(a, 1e-6);
    const FrictionForce f = friction_step(law, c, RelativeMotion{{}, {w, 0.0, w}}, dt, hist);
    // v_roll = R (w x n) = R w (-y): F_roll = -k_roll v_roll dt along +y.
    BOOST_TEST(f.F_roll[1] == law.k_roll * c.R * w * dt, boost::test_tools::tolerance(1e-14));
    const double k_twist = 0.5 * mindlin_stiffness(law.G_star, a) * a * a;
    BOOST_TEST(f.M_twist == -k_twist * w * dt, boost::test_tools::tolerance(1e-14));
    const Vec3 torque = c.R * cross(c.n, f.F_roll) + f.M_twist * c.n;
    BOOST_TEST(dot(torque, Vec3{w, 0.0, w}) < 0.0);
    // Far beyond the limits: the torques saturate at mu_roll F_n0 R and 2/3 a mu F_n0.
    for (int n = 0; n < 300000; ++n) friction_step(law, c, RelativeMotion{{}, {w, 0.0, w}}, dt, hist);
    const FrictionForce s = friction_step(law, c, RelativeMotion{{}, {w, 0.0, w}}, dt, hist);
    BOOST_TEST(norm(s.F_roll) == law.mu_roll * 1e-6, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(-s.M_twist == (2.0 / 3.0) * a * 0.3 * 1e-6, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(s.work.rolling > 0.0);
    BOOST_TEST(s.work.twisting > 0.0);
}

BOOST_AUTO_TEST_CASE(a_term_that_is_off_leaves_its_history_alone) {
    // Rolling and twisting off: friction_step neither turns nor rescales their springs (they stay
    // zero in a run; a spring left by an earlier pair_coeff with the term on keeps its value)
    // and they take no work, also when the contact area goes to zero.
    const FrictionLaw law = silica_law(0.3);
    FrictionHistory hist;
    hist.a = 20e-9;
    hist.xi_roll = {1e-10, 0.0, 1e-10};
    hist.xi_twist = 1e-3;
    const ContactState tilted{{0.6, 0.0, 0.8}, 10e-9, 1.8e-15, 0.6e-6, 1e-6, 0.0, 0.0};
    const FrictionForce f = friction_step(law, tilted, slip(1e-3), 1e-12, hist);
    BOOST_TEST(hist.xi_roll[0] == 1e-10);
    BOOST_TEST(hist.xi_roll[2] == 1e-10);
    BOOST_TEST(hist.xi_twist == 1e-3);
    BOOST_TEST(f.work.rolling == 0.0);
    BOOST_TEST(f.work.twisting == 0.0);
    const FrictionForce gone = friction_step(law, contact(0.0, 0.0), slip(1.0), 1e-12, hist);
    BOOST_TEST(gone.work.rolling == 0.0);
    BOOST_TEST(hist.xi_roll[0] == 1e-10);
}
