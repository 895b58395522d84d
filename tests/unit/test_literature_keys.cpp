// The literature's keys (docs/model.md section 1.5) against their closed forms, recomputed in
// long double: E_star = 2 effective_modulus; the pull-offs 2 pi R w, (3/2) pi R w and
// 4 pi R gamma for a plane and for two spheres; the Hamaker constant 24 pi a0^2 gamma and the
// gamma it gives back; restitution = e giving the COR e at every velocity; and the paper's
// inputs unchanged, bit for bit, without them.
#define BOOST_TEST_MODULE literature_keys
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "microimpact/core/adaptive_integrator.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/kernels/restitution.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;
using microimpact::test::case_refusal;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr long double pi_l = std::numbers::pi_v<long double>;

double rel_eps(long double got, long double want) {
    return static_cast<double>(std::fabs(got - want) / std::fabs(want)) / eps;
}

Material derived(const std::string& text) { return derive_material(parse_case(text, "x.toml").material); }

}  // namespace

BOOST_AUTO_TEST_CASE(effective_modulus_is_half_of_E_star) {
    for (const double E : {2.5e6, 38.6e9, 1e13}) {
        const Material mat = derived("effective_modulus = " + std::to_string(E));
        BOOST_TEST(mat.E_star == 2.0 * E);  // exact: a factor 2
        BOOST_TEST(mat.E_j == E);
        BOOST_TEST(rel_eps(mat.k_H, (2.0L / 3.0L) * 2.0L * E * std::sqrt(0.6e-6L)) <= 4.0);
    }
    // Johnson's E*_J of the paper's silica on silica gives the paper's E_star to rounding.
    const long double E_j = 1.0L / (2.0L * (1.0L - 0.17L * 0.17L) / 75e9L);
    const Material from_moduli = derived("");
    BOOST_TEST(rel_eps(from_moduli.E_star, 2.0L * E_j) <= 4.0);
}

BOOST_AUTO_TEST_CASE(pull_offs_are_the_closed_forms) {
    const long double gamma = 0.004L, w = 2.0L * gamma;
    for (const char* two : {"", "radius2 = 1.2e-6\n"}) {
        const long double R = *two ? 0.6e-6L * 1.2e-6L / (0.6e-6L + 1.2e-6L) : 0.6e-6L;
        const std::string energy = std::string(two) + "surface_energy = 0.004\n";
        BOOST_TEST_INFO(two);
        BOOST_TEST(rel_eps(derived(energy + "pull_off = \"dmt\"").F_H0, 2.0L * pi_l * R * w) <= 4.0);
        BOOST_TEST(rel_eps(derived(energy + "pull_off = \"jkr\"").F_H0, 1.5L * pi_l * R * w) <= 4.0);
        BOOST_TEST(rel_eps(derived(energy + "pull_off = \"tomas\"").F_H0, 4.0L * pi_l * R * gamma) <= 8.0);
        // Tomas's pull-off with C_H = 24 pi a0^2 gamma is the DMT value.
        BOOST_TEST(rel_eps(derived(energy + "pull_off = \"tomas\"").F_H0,
                           derived(energy + "pull_off = \"dmt\"").F_H0) <= 8.0);
        // The work of adhesion is twice the surface energy.
        const std::string adhesion = std::string(two) + "work_of_adhesion = 0.008\n";
        BOOST_TEST(rel_eps(derived(adhesion + "pull_off = \"dmt\"").F_H0, 2.0L * pi_l * R * w) <= 4.0);
        BOOST_TEST(rel_eps(derived(adhesion + "pull_off = \"jkr\"").F_H0, 1.5L * pi_l * R * w) <= 4.0);
    }
}

BOOST_AUTO_TEST_CASE(hamaker_from_the_surface_energy_unless_given) {
    const long double a0 = 0.336e-9L, gamma = 0.004L;
    const Material implied = derived("surface_energy = 0.004\npull_off = \"jkr\"\nyield_strength = 500e6");
    BOOST_TEST(rel_eps(implied.gamma, gamma) <= 8.0);  // the reported gamma is the input's
    BOOST_TEST(rel_eps(implied.p_vdW, 24.0L * pi_l * a0 * a0 * gamma / (6.0L * pi_l * a0 * a0 * a0)) <= 8.0);
    BOOST_TEST(rel_eps(implied.kappa_p, 4.0L * gamma / a0 / 500e6L) <= 8.0);
    // A given hamaker stays the input of p_vdW and gamma.
    const Material given = derived("surface_energy = 0.004\npull_off = \"jkr\"\nhamaker = 3.216e-20");
    BOOST_TEST(given.gamma == derived("").gamma);
    BOOST_TEST(given.p_vdW == derived("").p_vdW);
}

BOOST_AUTO_TEST_CASE(paper_inputs_keep_their_bits) {
    const Material paper = derived("young = 75e9\npoisson = 0.17\nadhesion_force = 5e-9\nhamaker = 3.216e-20");
    const Material defaults = derived("");
    BOOST_TEST(paper.E_star == defaults.E_star);
    BOOST_TEST(paper.F_H0 == 5e-9);
    BOOST_TEST(defaults.F_H0 == 5e-9);
    BOOST_TEST(paper.gamma == defaults.gamma);
}

BOOST_AUTO_TEST_CASE(alternatives_exclude_the_keys_they_set) {
    const std::string modulus = "x.toml: effective_modulus: cannot be given together with ";
    const std::string replaces = ": E_star = 2 effective_modulus replaces young, poisson, substrate_young and substrate_poisson";
    for (const std::string key : {"young", "poisson", "substrate_young", "substrate_poisson"})
        BOOST_TEST(case_refusal("effective_modulus = 40e9\n" + key + " = 0.3") == modulus + key + replaces);
    BOOST_TEST(case_refusal("surface_energy = 0.004\npull_off = \"dmt\"\nadhesion_force = 1e-9") ==
               "x.toml: surface_energy: cannot be given together with adhesion_force: the pull_off rule sets "
               "adhesion_force from it");
    BOOST_TEST(case_refusal("surface_energy = 0.004\nwork_of_adhesion = 0.008\npull_off = \"dmt\"") ==
               "x.toml: work_of_adhesion: cannot be given together with surface_energy: w = 2 gamma");
    BOOST_TEST(case_refusal("pull_off = \"tomas\"") == "x.toml: pull_off: needs surface_energy or work_of_adhesion");
    BOOST_TEST(case_refusal("work_of_adhesion = 0.008") ==
               "x.toml: work_of_adhesion: needs pull_off (\"dmt\", \"jkr\" or \"tomas\")");
    // What the alternatives leave alone stays free: hamaker with a surface energy, a0, mass.
    BOOST_TEST(case_refusal("surface_energy = 0.004\npull_off = \"dmt\"\nhamaker = 1e-20\neffective_modulus = 1e9") == "");
}

BOOST_AUTO_TEST_CASE(replaced_keys_are_named) {
    MaterialParameters p;
    BOOST_TEST(replacing_key(p, "young").empty());
    p.effective_modulus = 1e9;
    p.work_of_adhesion = 0.01;
    BOOST_TEST(replacing_key(p, "substrate_young") == "effective_modulus");
    BOOST_TEST(replacing_key(p, "adhesion_force") == "work_of_adhesion");
    BOOST_TEST(replacing_key(p, "hamaker").empty());
}

// e(alpha_d) of the dimensionless Hertz-Tsuji contact: 1 without damping (energy kept to
// rounding), the values of docs/model.md section 3.4 (0.21 at 1, 0.0019 at 2), decreasing;
// and its inverse to 1e-12 relative in alpha_d.
BOOST_AUTO_TEST_CASE(restitution_of_the_damping_and_back) {
    BOOST_TEST(std::fabs(hertz_tsuji_cor(0.0) - 1.0) <= 1e-14);
    BOOST_TEST(std::fabs(hertz_tsuji_cor(1.0) - 0.20787957635076) <= 1e-12);
    BOOST_TEST(std::fabs(hertz_tsuji_cor(2.0) - 0.0018674427317) <= 1e-12);
    double before = 1.0;
    for (double alpha_d = 0.05; alpha_d <= 2.0; alpha_d += 0.05) {
        const double e = hertz_tsuji_cor(alpha_d);
        BOOST_TEST(e < before);
        before = e;
    }
    BOOST_TEST(damping_for_restitution(1.0) == 0.0);
    for (const double alpha_d : {1e-3, 0.15, 0.35, 1.0, 1.9}) {
        const double found = damping_for_restitution(hertz_tsuji_cor(alpha_d));
        BOOST_TEST_INFO("alpha_d = " << alpha_d);
        BOOST_TEST(std::fabs(found - alpha_d) <= 2e-12 * alpha_d);
    }
}

// An adhesion-free elastic case with restitution = e rebounds with the COR e at every velocity,
// four decades of v0: to 1e-4 relative with the reference scheme (its error for the Tsuji contact,
// measured 6.7e-5 at worst: docs/model.md section 3.4, unit.tsuji) and to 1e-7 with the adaptive
// integrator at rel_tol = 1e-10 (its error on this contact is below 1e-8).
BOOST_AUTO_TEST_CASE(restitution_is_the_cor_at_every_velocity) {
    for (const char* e_text : {"0.9", "0.6", "0.25"}) {
        const double e = std::stod(e_text);
        const Material mat = derived(std::string("adhesion_force = 0\nrestitution = ") + e_text);
        BOOST_TEST_INFO("restitution = " << e_text << ", alpha_d = " << mat.alpha_d);
        BOOST_TEST(mat.alpha_d == damping_for_restitution(e));
        for (const double v0 : velocity_grid({0.005, 50.0, 5})) {
            BOOST_TEST_INFO("v0 = " << v0);
            const ImpactReport ref = simulate_impact(mat, v0);
            BOOST_TEST_REQUIRE((ref.outcome == Outcome::rebound));
            BOOST_TEST(std::fabs(*ref.cor - e) <= 1e-4 * e);
            const ImpactReport adaptive = simulate_impact_adaptive(mat, v0);
            BOOST_TEST_REQUIRE((adaptive.outcome == Outcome::rebound));
            BOOST_TEST(std::fabs(*adaptive.cor - e) <= 1e-7 * e);
        }
    }
}

BOOST_AUTO_TEST_CASE(restitution_refusals) {
    BOOST_TEST(case_refusal("restitution = 0.5\ndamping = 0.2") ==
               "x.toml: restitution: cannot be given together with damping: it sets damping to the alpha_d of that COR");
    BOOST_TEST(case_refusal("restitution = 0").find("x.toml: restitution: must be in (0, 1] (got") == 0);
    BOOST_TEST(case_refusal("restitution = 1.5").find("x.toml: restitution: must be in (0, 1] (got") == 0);
    BOOST_TEST(case_refusal("restitution = 0.001").find("x.toml: restitution: must be >= 0.001867442731708021, the COR of damping = 2") == 0);
    BOOST_TEST(case_refusal("restitution = 0.0018675") == "");
    BOOST_TEST(case_refusal("restitution = 1") == "");
    BOOST_TEST(derived("restitution = 1").alpha_d == 0.0);
}
