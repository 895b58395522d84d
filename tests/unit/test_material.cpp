// Derived constants of docs/model.md section 1, recomputed independently: in long double from
// algebraically different forms, and against literal values worked out by hand.
#define BOOST_TEST_MODULE material
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace microimpact {
std::ostream& operator<<(std::ostream& os, AdhesionLaw law) { return os << to_string(law); }
}  // namespace microimpact

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr long double pi_l = std::numbers::pi_v<long double>;

// |got - want| / |want| in units of the double machine epsilon.
double rel_eps(long double got, long double want) {
    return static_cast<double>(std::fabs(got - want) / std::fabs(want)) / eps;
}

Case plastic(double p_f, AdhesionLaw law = AdhesionLaw::tomas) {
    Case c;
    c.material.yield_strength = p_f;
    c.material.adhesion_law = law;
    return c;
}

}  // namespace

// Identical silica (nu = 0.17, E = 75 GPa): E* = 2 / (2 (1 - nu^2) / E) = E / (1 - nu^2)
// = 75e9 / 0.9711 = 77.232004942848316...e9 Pa (long division: 0.9711 * 77.232 = 74.99999...).
BOOST_AUTO_TEST_CASE(effective_modulus_identical_silica) {
    const Case c;
    const Material mat = test::material_of(c);
    const long double nu = c.material.poisson;
    const long double expected = static_cast<long double>(c.material.young) / (1.0L - nu * nu);
    BOOST_TEST_MESSAGE("E* = " << mat.E_star << " Pa, error " << rel_eps(mat.E_star, expected) << " eps");
    BOOST_TEST(rel_eps(mat.E_star, expected) <= 4.0);
    BOOST_TEST(rel_eps(mat.E_star, 77.232004942848316e9L) <= 4.0);
    BOOST_TEST(std::round(mat.E_star / 1e7) == 7723.0);  // "77.23 GPa"
    BOOST_TEST(rel_eps(mat.E_j, expected / 2.0L) <= 4.0);
}

// A different substrate: E* = 2 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2), here written as
// 2 E1 E2 / (E2 (1 - nu1^2) + E1 (1 - nu2^2)).
BOOST_AUTO_TEST_CASE(effective_modulus_other_substrate) {
    Case c;
    c.material.substrate_young = 400e9;
    c.material.substrate_poisson = 0.3;
    const Material mat = test::material_of(c);
    const long double E1 = c.material.young, E2 = c.material.substrate_young, n1 = c.material.poisson, n2 = c.material.substrate_poisson;
    const long double expected = 2.0L * E1 * E2 / (E2 * (1.0L - n1 * n1) + E1 * (1.0L - n2 * n2));
    BOOST_TEST_MESSAGE("E* (E2 = 400 GPa, nu2 = 0.3) error " << rel_eps(mat.E_star, expected) << " eps");
    BOOST_TEST(rel_eps(mat.E_star, expected) <= 4.0);
}

// docs/model.md section 1.1: the substrate takes the particle's elastic constants unless given, also when
// the particle's are overridden (the case reader applies that rule).
BOOST_AUTO_TEST_CASE(substrate_defaults_to_particle) {
    const Case defaults;
    BOOST_TEST(defaults.material.substrate_young == defaults.material.young);
    BOOST_TEST(defaults.material.substrate_poisson == defaults.material.poisson);
    BOOST_TEST(defaults.material.young == 75e9);
    BOOST_TEST(defaults.material.poisson == 0.17);

    // young = 100 GPa, poisson = 0.25 for both: E* = E / (1 - nu^2) = 100e9 / 0.9375
    // = 106.66666666666667e9 Pa.
    const Case c = parse_case("young = 100e9\npoisson = 0.25\n", "substrate.toml");
    BOOST_TEST(c.material.substrate_young == 100e9);
    BOOST_TEST(c.material.substrate_poisson == 0.25);
    BOOST_TEST(rel_eps(test::material_of(c).E_star, 106.66666666666667e9L) <= 4.0);

    // Given explicitly, the substrate keeps its own value.
    const Case d = parse_case("young = 100e9\nsubstrate_young = 75e9\n", "substrate.toml");
    BOOST_TEST(d.material.substrate_young == 75e9);
    BOOST_TEST(d.material.substrate_poisson == 0.17);
}

// k_H = (2/3) E* sqrt(R): 2/3 * 77.232004942848316e9 * sqrt(0.6e-6)
// = 51.488003295232211e9 * 7.7459666924148338e-4 = 3.9882435858381391e7 N/m^1.5.
BOOST_AUTO_TEST_CASE(hertz_coefficient) {
    const Case c;
    const Material mat = test::material_of(c);
    const long double E_star = static_cast<long double>(c.material.young) /
                               (1.0L - static_cast<long double>(c.material.poisson) * c.material.poisson);
    const long double expected = 2.0L * E_star * std::sqrt(static_cast<long double>(c.material.radius)) / 3.0L;
    BOOST_TEST_MESSAGE("k_H = " << mat.k_H << ", error " << rel_eps(mat.k_H, expected) << " eps");
    BOOST_TEST(rel_eps(mat.k_H, expected) <= 6.0);
    BOOST_TEST(rel_eps(mat.k_H, 3.9882435858381391e7L) <= 4.0);
}

// Yield point for the paper's three strengths. Literals (h_Y = R (pi p_f / E*)^2,
// F_Y = k_H h_Y^1.5), worked out to 17 digits:
//   p_f = 150 MPa: h_Y = 2.2337722701595746e-11 m, F_Y = 4.2105615322355487e-9 N
//   p_f = 300 MPa: h_Y = 8.9350890806382984e-11 m, F_Y = 3.3684492257884390e-8 N
//   p_f = 500 MPa: h_Y = 2.4819691890661940e-10 m, F_Y = 1.5594672341613143e-7 N
struct YieldCase {
    double p_f, h_Y, F_Y;
};
std::ostream& operator<<(std::ostream& os, const YieldCase& y) { return os << "p_f = " << y.p_f << " Pa"; }

const std::vector<YieldCase> yield_cases = {
    {150e6, 2.2337722701595746e-11, 4.2105615322355487e-9},
    {300e6, 8.9350890806382984e-11, 3.3684492257884390e-8},
    {500e6, 2.4819691890661940e-10, 1.5594672341613143e-7},
};

BOOST_DATA_TEST_CASE(yield_point, bdata::make(yield_cases), y) {
    const Case c = plastic(y.p_f);
    const Material mat = test::material_of(c);
    BOOST_TEST(!mat.elastic);
    const long double E_star = static_cast<long double>(c.material.young) /
                               (1.0L - static_cast<long double>(c.material.poisson) * c.material.poisson);
    const long double R = c.material.radius;
    const long double k_H = 2.0L * E_star * std::sqrt(R) / 3.0L;
    const long double h_Y = R * pi_l * pi_l * y.p_f * y.p_f / (E_star * E_star);
    const long double F_Y = k_H * std::pow(h_Y, 1.5L);
    BOOST_TEST_MESSAGE(y << ": h_Y error " << rel_eps(mat.h_Y, h_Y) << " eps, F_Y error "
                         << rel_eps(mat.F_Y, F_Y) << " eps");
    BOOST_TEST(rel_eps(mat.h_Y, h_Y) <= 8.0, y << ": h_Y = " << mat.h_Y << " vs " << h_Y);
    BOOST_TEST(rel_eps(mat.F_Y, F_Y) <= 12.0, y << ": F_Y = " << mat.F_Y << " vs " << F_Y);
    BOOST_TEST(rel_eps(mat.h_Y, y.h_Y) <= 4.0, y << ": h_Y = " << mat.h_Y << " vs literal " << y.h_Y);
    BOOST_TEST(rel_eps(mat.F_Y, y.F_Y) <= 4.0, y << ": F_Y = " << mat.F_Y << " vs literal " << y.F_Y);

    // Continuity at Y: the plastic repulsion pi R p_f (h - h_Y/3) at h_Y is (2/3) pi R p_f h_Y,
    // which must equal the Hertz force there (both computed from the library's doubles).
    const long double F_Y_plastic = 2.0L * pi_l * mat.R * mat.p_f * mat.h_Y / 3.0L;
    BOOST_TEST_MESSAGE(y << ": F_Y vs (2/3) pi R p_f h_Y: " << rel_eps(mat.F_Y, F_Y_plastic) << " eps");
    BOOST_TEST(rel_eps(mat.F_Y, F_Y_plastic) <= 8.0, y << ": F_Y = " << mat.F_Y << " vs " << F_Y_plastic);
    BOOST_TEST(rel_eps(mat.k_P, pi_l * mat.R * mat.p_f) <= 2.0);
}

// p_vdW = C_H / (6 pi a0^3) = 3.216e-20 / (6 pi 3.7933056e-29) = 4.4977683578805726e7 Pa;
// kappa_p = p_vdW / p_f (0.089955367157611451 at 500 MPa);
// gamma = C_H / (24 pi a0^2) = 3.216e-20 / (24 pi 1.12896e-19) = 3.7781254206196809e-3 J/m^2.
BOOST_AUTO_TEST_CASE(van_der_waals_constants) {
    const Case c = plastic(500e6);
    const Material mat = test::material_of(c);
    const long double a0 = c.material.a0, C_H = c.material.hamaker;
    const long double p_vdW = C_H / (6.0L * pi_l * a0 * a0 * a0);
    const long double gamma = C_H / (24.0L * pi_l * a0 * a0);
    BOOST_TEST_MESSAGE("p_vdW error " << rel_eps(mat.p_vdW, p_vdW) << " eps, kappa_p error "
                       << rel_eps(mat.kappa_p, p_vdW / 500e6L) << " eps, gamma error "
                       << rel_eps(mat.gamma, gamma) << " eps");
    BOOST_TEST(rel_eps(mat.p_vdW, p_vdW) <= 8.0);
    BOOST_TEST(rel_eps(mat.p_vdW, 4.4977683578805726e7L) <= 4.0);
    BOOST_TEST(rel_eps(mat.kappa_p, p_vdW / 500e6L) <= 10.0);
    BOOST_TEST(rel_eps(mat.kappa_p, 0.089955367157611451L) <= 4.0);
    BOOST_TEST(rel_eps(mat.gamma, gamma) <= 8.0);
    BOOST_TEST(rel_eps(mat.gamma, 3.7781254206196809e-3L) <= 4.0);
}

// s_c = a0 (1/sqrt(tail_eps) - 1): 9 a0 for 0.01, 0 for 1 (no tail), 3 a0 for 1/16.
struct TailCase {
    double tail_eps, s_c_over_a0;
};
std::ostream& operator<<(std::ostream& os, const TailCase& t) { return os << "tail_eps = " << t.tail_eps; }

const std::vector<TailCase> tail_cases = {{0.01, 9.0}, {1.0, 0.0}, {0.0625, 3.0}};

BOOST_DATA_TEST_CASE(tail_cut_off, bdata::make(tail_cases), tail) {
    Case c;
    c.material.tail_eps = tail.tail_eps;
    const Material mat = test::material_of(c);
    const double expected = tail.s_c_over_a0 * c.material.a0;
    BOOST_TEST(std::fabs(mat.s_c - expected) <= 2.0 * eps * c.material.a0 * tail.s_c_over_a0,
               tail << ": s_c = " << mat.s_c << " vs " << expected);
}

// Tsuji coefficient alpha_d sqrt(m k_H).
BOOST_AUTO_TEST_CASE(damping_coefficient) {
    Case c;
    c.material.damping = 0.35;
    const Material mat = test::material_of(c);
    const long double expected = 0.35L * std::sqrt(static_cast<long double>(default_mass) * mat.k_H);
    BOOST_TEST(rel_eps(mat.damp_coef, expected) <= 4.0);
}

// Without p_f the sphere never yields, at any overlap: the elastic case is a flag, not
// h_Y = +inf, so that no compiler option can turn it plastic (docs/model.md section 1.2).
BOOST_AUTO_TEST_CASE(elastic_case_never_yields) {
    const Material mat = test::material_of(Case{});
    BOOST_TEST(mat.elastic);
    BOOST_TEST(mat.k_P == 0.0);
    for (const double h : {1e-12, 1e-9, 1e-7, 0.5 * mat.R}) {
        const ContactHistory hist = advance_history(mat, h, initial_history(mat));
        BOOST_TEST(!hist.yielded, "h = " << h);
        BOOST_TEST(hist.F_U == mat.k_H * (h * std::sqrt(h)), "h = " << h);
        BOOST_TEST(hist.F_HA == mat.F_H0);
    }
}

// kappa_p < 2/3 for tomas and < 1 for plastic-core, else a ParameterError naming the key and
// the rule, which the I/O layer turns into one line naming the file.
// p_vdW = 44.98 MPa, so tomas needs p_f > 67.47 MPa and plastic-core p_f > 44.98 MPa.
struct KappaCase {
    double p_f;
    AdhesionLaw law;
    bool valid;
};
std::ostream& operator<<(std::ostream& os, const KappaCase& k) {
    return os << "p_f = " << k.p_f << " Pa, " << to_string(k.law);
}

const std::vector<KappaCase> kappa_cases = {
    {70e6, AdhesionLaw::tomas, true},          // kappa_p = 0.643
    {60e6, AdhesionLaw::tomas, false},         // 0.750
    {46e6, AdhesionLaw::tomas, false},         // 0.978
    {60e6, AdhesionLaw::plastic_core, true},   // 0.750
    {46e6, AdhesionLaw::plastic_core, true},   // 0.978
    {44e6, AdhesionLaw::plastic_core, false},  // 1.022
    {1e6, AdhesionLaw::plastic_core, false},   // 45
};

BOOST_DATA_TEST_CASE(kappa_limits, bdata::make(kappa_cases), k) {
    const Case c = plastic(k.p_f, k.law);
    if (k.valid) {
        BOOST_CHECK_NO_THROW(test::material_of(c));
        return;
    }
    try {
        test::material_of(c);
        BOOST_ERROR(k << ": no ParameterError");
    } catch (const ParameterError& e) {
        BOOST_TEST(e.key == "yield_strength");
        BOOST_TEST((e.rule == (k.law == AdhesionLaw::tomas ? Rule::kappa_tomas : Rule::kappa_plastic_core)));
        const std::string what = message(e, "limits.toml");
        BOOST_TEST_MESSAGE(k << ": " << what);
        BOOST_TEST(what.find("limits.toml") != std::string::npos, k << ": " << what);
        BOOST_TEST(what.find("yield_strength") != std::string::npos, k << ": " << what);
        BOOST_TEST(what.find('\n') == std::string::npos, k << ": message is not one line");
    }
}

// Right at the limits: p_f = p_vdW / limit, nudged by 1e-9 relative either way.
const std::vector<AdhesionLaw> both_laws = {AdhesionLaw::tomas, AdhesionLaw::plastic_core};

BOOST_DATA_TEST_CASE(kappa_limits_sharp, bdata::make(both_laws), law) {
    const double p_vdW = test::material_of(Case{}).p_vdW;
    const double limit = law == AdhesionLaw::tomas ? 2.0 / 3.0 : 1.0;
    BOOST_CHECK_NO_THROW(test::material_of(plastic(p_vdW / limit * (1.0 + 1e-9), law)));
    BOOST_CHECK_THROW(test::material_of(plastic(p_vdW / limit * (1.0 - 1e-9), law)), ParameterError);
}
