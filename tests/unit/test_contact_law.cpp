// The force law of docs/model.md section 3: branch selection, continuity at Y, U and A, the
// pull-off jump of the "tomas" law at Y, the tail cut-off and the Tsuji damping term.
#define BOOST_TEST_MODULE contact_law
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <vector>

#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/kernels/pull_off.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace microimpact {
std::ostream& operator<<(std::ostream& os, AdhesionLaw law) { return os << to_string(law); }
std::ostream& operator<<(std::ostream& os, Branch b) { return os << to_string(b); }
}  // namespace microimpact

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double inf = std::numeric_limits<double>::infinity();

Material material(std::optional<double> p_f, AdhesionLaw law = AdhesionLaw::tomas, double alpha_d = 0.0) {
    Case c;
    c.material.yield_strength = p_f;
    c.material.adhesion_law = law;
    c.material.damping = alpha_d;
    return test::material_of(c);
}

// The history after loading from rest straight to h_U (one branch-A evaluation).
// The history after a load to h_U, with its pull-off (settled), as unloading sees it.
ContactHistory loaded_to(const Material& mat, double h_U) {
    return settled(mat, advance_history(mat, h_U, initial_history(mat)));
}

// The last overlap of the tail: the gap h_A - h is below s_c there and reaches it one double
// further out, where the particle is free.
double last_tail_point(const Material& mat, const ContactHistory& hist) {
    double h = hist.h_A - mat.s_c;
    while (hist.h_A - h >= mat.s_c) h = std::nextafter(h, inf);
    while (!(hist.h_A - std::nextafter(h, -inf) >= mat.s_c)) h = std::nextafter(h, -inf);
    return h;
}

}  // namespace

// Jump in: at h = 0 the adhesion acts at once on branch A, F_c = -F_H0, no damping (d = 0).
BOOST_AUTO_TEST_CASE(jump_in_at_start) {
    const Material mat = material(500e6, AdhesionLaw::tomas, 0.35);
    const ContactHistory hist = advance_history(mat, 0.0, initial_history(mat));
    const ContactForce f = contact_force(mat, 0.0, 1.0, hist);
    BOOST_TEST(f.branch == Branch::A);
    BOOST_TEST(f.F_c == -mat.F_H0);
    BOOST_TEST(f.F_d == 0.0);
    BOOST_TEST(hist.F_HA == mat.F_H0);
    BOOST_TEST(hist.h_A == 0.0);
    BOOST_TEST(!hist.yielded);
}

// Loading through Y: Hertz at h_Y itself, the plastic line one double above it. Both have
// value F_Y and slope 1.5 F_Y / h_Y there, so the repulsion may differ only by rounding.
const std::vector<AdhesionLaw> both_laws = {AdhesionLaw::tomas, AdhesionLaw::plastic_core};
const std::vector<double> paper_strengths = {150e6, 300e6, 500e6};

BOOST_DATA_TEST_CASE(repulsion_continuous_at_Y, bdata::make(paper_strengths) * bdata::make(both_laws), p_f, law) {
    const Material mat = material(p_f, law);
    const ContactHistory below = loaded_to(mat, mat.h_Y);
    const ContactHistory above = loaded_to(mat, std::nextafter(mat.h_Y, inf));
    BOOST_TEST(!below.yielded);
    BOOST_TEST(above.yielded);
    const double jump = std::fabs(above.F_U - below.F_U) / mat.F_Y / eps;
    BOOST_TEST_MESSAGE("p_f = " << p_f << ", " << law << ": F_rep jump at Y " << jump << " eps");
    BOOST_TEST(jump <= 4.0);
    // F_c = F_rep - F_H0 on branch A, evaluated with the advanced history.
    const ContactForce fb = contact_force(mat, mat.h_Y, 0.0, below);
    BOOST_TEST(fb.branch == Branch::A);
    BOOST_TEST(fb.F_c == below.F_U - mat.F_H0);
}

// Unloading curve B: passes through U, k_H (h_U - h_A)^1.5 - F_HA == F_U - F_H0, and reaches
// -F_HA at A, where the tail C takes over with the same value. Checked in long double from
// the history's doubles. The rounding: about six operations in F_HA, the sum, k_H division
// and pow(., 2/3) that make h_U - h_A, raised to 1.5 (which multiplies their relative error
// by 1.5), plus the rounding of h_A itself, amplified by |h_A| / (h_U - h_A) when the two are
// close: allow 12 eps of F_U + F_HA times 1 + |h_A| / (h_U - h_A) (worst measured 8.8 eps).
struct LoadCase {
    std::optional<double> p_f;
    AdhesionLaw law;
    double h_U_over_h_Y;   // for an elastic case: h_U in units of the 500 MPa h_Y
};
std::ostream& operator<<(std::ostream& os, const LoadCase& c) {
    return os << "p_f = " << (c.p_f ? *c.p_f : 0.0) << ", " << c.law << ", h_U/h_Y = " << c.h_U_over_h_Y;
}

const std::vector<LoadCase> load_cases = [] {
    std::vector<LoadCase> v = {{std::nullopt, AdhesionLaw::tomas, 0.5}, {std::nullopt, AdhesionLaw::tomas, 20.0}};
    for (double p_f : {150e6, 500e6})
        for (AdhesionLaw law : {AdhesionLaw::tomas, AdhesionLaw::plastic_core})
            for (double r : {0.5, 1.001, 2.0, 10.0, 100.0}) v.push_back({p_f, law, r});
    return v;
}();

double h_scale(const Material& mat) { return mat.elastic ? material(500e6).h_Y : mat.h_Y; }

BOOST_DATA_TEST_CASE(unloading_passes_through_U_and_A, bdata::make(load_cases), lc) {
    const Material mat = material(lc.p_f, lc.law);
    const double h_U = lc.h_U_over_h_Y * h_scale(mat);
    const ContactHistory hist = loaded_to(mat, h_U);
    BOOST_TEST(hist.h_U == h_U);
    BOOST_TEST(hist.yielded == (!mat.elastic && h_U > mat.h_Y));

    const long double X = static_cast<long double>(hist.h_U) - hist.h_A;
    const long double lhs = mat.k_H * X * std::sqrt(X) - hist.F_HA;
    const long double rhs = static_cast<long double>(hist.F_U) - mat.F_H0;
    const double scale = hist.F_U + hist.F_HA;
    const double err = static_cast<double>(std::fabs(lhs - rhs)) / scale / eps;
    const double amplification = 1.0 + std::fabs(hist.h_A) / static_cast<double>(X);
    BOOST_TEST_MESSAGE(lc << ": B through U within " << err << " eps of F_U + F_HA (amplification "
                          << amplification << ")");
    BOOST_TEST(err <= 12.0 * amplification);

    // At U: A gives F_U - F_H0 exactly; one double below, B continues it.
    const ContactForce at_U = contact_force(mat, h_U, 0.0, hist);
    BOOST_TEST(at_U.branch == Branch::A);
    BOOST_TEST(at_U.F_c == hist.F_U - mat.F_H0);
    const ContactForce below_U = contact_force(mat, std::nextafter(h_U, -inf), 0.0, hist);
    BOOST_TEST(below_U.branch == Branch::B);
    const double err_U = std::fabs(below_U.F_c - at_U.F_c) / scale / eps;
    BOOST_TEST(err_U <= 12.0 * amplification + 2.0, lc << ": F_c jumps at U by " << err_U << " eps");

    // At A: B just above h_A tends to -F_HA, C at h_A is exactly -F_HA.
    const ContactForce above_A = contact_force(mat, std::nextafter(hist.h_A, inf), 0.0, hist);
    BOOST_TEST(above_A.branch == Branch::B);
    BOOST_TEST(std::fabs(above_A.F_c + hist.F_HA) <= eps * hist.F_HA,
               lc << ": B at h_A+ = " << above_A.F_c << ", -F_HA = " << -hist.F_HA);
    const ContactForce at_A = contact_force(mat, hist.h_A, 0.0, hist);
    BOOST_TEST(at_A.branch == Branch::C);
    BOOST_TEST(at_A.F_c == -hist.F_HA);

    // Unloading does not move the history.
    const ContactHistory after = advance_history(mat, 0.5 * (hist.h_A + h_U), hist);
    BOOST_TEST((after.h_U == hist.h_U && after.F_U == hist.F_U && after.F_HA == hist.F_HA &&
                after.h_A == hist.h_A && after.yielded == hist.yielded));
}

// The "tomas" pull-off at the first yielded step: F_HA = F_H0 + kappa F_Y with
// kappa_A = 1 - h_Y/(3 h_Y) = 2/3, kappa = kappa_p / (2/3 - kappa_p); at h_Y itself F_HA = F_H0.
// The jump kappa F_Y is several times F_H0 (4.9 F_H0 at 500 MPa): a genuine discontinuity.
BOOST_DATA_TEST_CASE(tomas_pull_off_jumps_at_Y, bdata::make(paper_strengths), p_f) {
    const Material mat = material(p_f, AdhesionLaw::tomas);
    const ContactHistory below = loaded_to(mat, mat.h_Y);
    BOOST_TEST(below.F_HA == mat.F_H0);
    BOOST_TEST(below.h_A == 0.0);
    const ContactHistory above = loaded_to(mat, std::nextafter(mat.h_Y, inf));
    const long double kappa = static_cast<long double>(mat.kappa_p) / (2.0L / 3.0L - mat.kappa_p);
    const long double jump = kappa * mat.F_Y;
    const long double got = static_cast<long double>(above.F_HA) - mat.F_H0;
    const double err = static_cast<double>(std::fabs(got - jump) / jump) / eps;
    BOOST_TEST_MESSAGE("p_f = " << p_f << ": pull-off jump " << static_cast<double>(jump / mat.F_H0)
                                << " F_H0, error " << err << " eps");
    BOOST_TEST(err <= 16.0);
    BOOST_TEST(above.F_HA > 1.5 * mat.F_H0);
}

// "plastic-core": F_HA = F_H0 + kappa_p/(1 - kappa_p) (F_U - F_Y) starts from F_H0 at Y.
BOOST_DATA_TEST_CASE(plastic_core_pull_off_continuous_at_Y, bdata::make(paper_strengths), p_f) {
    const Material mat = material(p_f, AdhesionLaw::plastic_core);
    const ContactHistory above = loaded_to(mat, std::nextafter(mat.h_Y, inf));
    BOOST_TEST(above.yielded);
    const double jump = std::fabs(above.F_HA - mat.F_H0) / mat.F_Y / eps;
    BOOST_TEST_MESSAGE("p_f = " << p_f << ": plastic-core pull-off jump at Y " << jump << " eps of F_Y");
    BOOST_TEST(jump <= 4.0);
}

// Just above yield the "tomas" unloading curve reaches -F_HA in the gap: with h_U -> h_Y+,
// F_U - F_H0 + F_HA -> (1 + kappa) F_Y = F_Y (2/3) / (2/3 - kappa_p), and since
// F_Y = k_H h_Y^1.5,  h_A -> h_Y (1 - ((2/3) / (2/3 - kappa_p))^(2/3))  < 0
// (-0.49 h_Y at 150 MPa, -0.10 h_Y at 500 MPa). It must not be clamped to 0, and B extends
// into the gap down to it. The library's h_A carries the rounding of kappa (amplified by
// (2/3) / (2/3 - kappa_p), 1.8 at 150 MPa) and of the pow: allow 16 eps of h_Y (worst 9.2).
BOOST_DATA_TEST_CASE(h_A_negative_just_above_yield, bdata::make(paper_strengths), p_f) {
    const Material mat = material(p_f, AdhesionLaw::tomas);
    const ContactHistory hist = loaded_to(mat, std::nextafter(mat.h_Y, inf));
    const long double ratio = (2.0L / 3.0L) / (2.0L / 3.0L - mat.kappa_p);
    const long double h_A = mat.h_Y * (1.0L - std::pow(ratio, 2.0L / 3.0L));
    const double err = static_cast<double>(std::fabs(hist.h_A - h_A)) / mat.h_Y / eps;
    BOOST_TEST_MESSAGE("p_f = " << p_f << ": h_A = " << hist.h_A / mat.h_Y << " h_Y, error " << err
                                << " eps of h_Y");
    BOOST_TEST(hist.h_A < 0.0);
    BOOST_TEST(err <= 16.0);
    const ContactForce in_gap = contact_force(mat, 0.5 * hist.h_A, -0.1, hist);
    BOOST_TEST(in_gap.branch == Branch::B);
    BOOST_TEST(in_gap.F_c < 0.0);
    BOOST_TEST(contact_force(mat, hist.h_A, -0.1, hist).branch == Branch::C);
}

// Tail: at gap s = h_A - h, F_c = -F_HA (a0 / (a0 + s))^2; at the last point inside s_c
// (= 9 a0 for tail_eps = 0.01) that is -tail_eps F_HA (to 4 eps; measured 1.5); from s_c on
// the particle is free.
BOOST_DATA_TEST_CASE(tail_cut_off, bdata::make(load_cases), lc) {
    const Material mat = material(lc.p_f, lc.law);
    const ContactHistory hist = loaded_to(mat, lc.h_U_over_h_Y * h_scale(mat));
    const double h_in = last_tail_point(mat, hist);
    const ContactForce inside = contact_force(mat, h_in, -1.0, hist);
    BOOST_TEST(inside.branch == Branch::C);
    const double err = std::fabs(inside.F_c + mat.tail_eps * hist.F_HA) / (mat.tail_eps * hist.F_HA) / eps;
    BOOST_TEST_MESSAGE(lc << ": F_c at s_c- within " << err << " eps of -tail_eps F_HA");
    BOOST_TEST(err <= 4.0, lc << ": F_c at s_c- = " << inside.F_c << " vs " << -mat.tail_eps * hist.F_HA
                              << " (" << err << " eps)");
    const ContactForce beyond = contact_force(mat, std::nextafter(h_in, -inf), -1.0, hist);
    BOOST_TEST(beyond.branch == Branch::free);
    BOOST_TEST((beyond.F == 0.0 && beyond.F_c == 0.0 && beyond.F_d == 0.0));
    BOOST_TEST(contact_force(mat, hist.h_A - 2.0 * mat.s_c, -1.0, hist).branch == Branch::free);
    // One a0 into the tail the force has fallen to a quarter.
    const ContactForce mid = contact_force(mat, hist.h_A - mat.a0, -1.0, hist);
    BOOST_TEST(mid.branch == Branch::C);
    BOOST_TEST(std::fabs(mid.F_c + 0.25 * hist.F_HA) <= 4.0 * eps * hist.F_HA);
}

// Tsuji damping F_d = alpha_d sqrt(m k_H) d^0.25 v*, d = h on A and h - h_A on B: it has the
// sign of v* (opposes the motion) and is zero on the tail and in free flight. Positions are
// relative to a history loaded to h_U = 3 h_Y (500 MPa).
enum class Where { A_beyond_U, B_mid, B_above_A, B_below_U, C_at_A, C_one_a0, free };

struct DampingCase {
    Where where;
    double v;
};
const char* name(Where w) {
    switch (w) {
        case Where::A_beyond_U: return "A (4 h_Y)";
        case Where::B_mid: return "B (mid)";
        case Where::B_above_A: return "B (h_A+)";
        case Where::B_below_U: return "B (h_U-)";
        case Where::C_at_A: return "C (h_A)";
        case Where::C_one_a0: return "C (h_A - a0)";
        case Where::free: break;
    }
    return "free (h_A - 2 s_c)";
}
std::ostream& operator<<(std::ostream& os, const DampingCase& c) { return os << name(c.where) << ", v* = " << c.v; }

const std::vector<DampingCase> damping_cases = {
    {Where::A_beyond_U, 0.7}, {Where::A_beyond_U, 1e-3}, {Where::B_mid, -0.7}, {Where::B_mid, 0.7},
    {Where::B_above_A, -0.7}, {Where::B_below_U, -2.0}, {Where::C_at_A, -0.7}, {Where::C_one_a0, -0.7},
    {Where::C_one_a0, 0.3}, {Where::free, -0.7}, {Where::free, 0.7},
};

BOOST_DATA_TEST_CASE(damping_sign_and_branch, bdata::make(damping_cases), dc) {
    const double alpha_d = 0.35;
    const Material mat = material(500e6, AdhesionLaw::tomas, alpha_d);
    ContactHistory hist = loaded_to(mat, 3.0 * mat.h_Y);
    double h = 0.0;
    Branch expected = Branch::free;
    switch (dc.where) {
        case Where::A_beyond_U:
            h = 4.0 * mat.h_Y, expected = Branch::A;
            hist = advance_history(mat, h, hist);
            break;
        case Where::B_mid: h = 0.5 * (hist.h_A + hist.h_U), expected = Branch::B; break;
        case Where::B_above_A: h = std::nextafter(hist.h_A, inf), expected = Branch::B; break;
        case Where::B_below_U: h = std::nextafter(hist.h_U, -inf), expected = Branch::B; break;
        case Where::C_at_A: h = hist.h_A, expected = Branch::C; break;
        case Where::C_one_a0: h = hist.h_A - mat.a0, expected = Branch::C; break;
        case Where::free: h = hist.h_A - 2.0 * mat.s_c, expected = Branch::free; break;
    }
    const ContactForce f = contact_force(mat, h, dc.v, hist);
    BOOST_TEST(f.branch == expected);
    BOOST_TEST(f.F == f.F_c + f.F_d);
    if (expected == Branch::C || expected == Branch::free) {
        BOOST_TEST(f.F_d == 0.0);
        return;
    }
    const long double d = expected == Branch::A ? static_cast<long double>(h)
                                                : static_cast<long double>(h) - hist.h_A;
    const long double want = alpha_d * std::sqrt(static_cast<long double>(mat.m) * mat.k_H) *
                             std::pow(d, 0.25L) * dc.v;
    BOOST_TEST((f.F_d > 0.0) == (dc.v > 0.0));
    const double err = static_cast<double>(std::fabs(f.F_d - want) / std::fabs(want)) / eps;
    BOOST_TEST_MESSAGE(dc << ": F_d error " << err << " eps");
    BOOST_TEST(err <= 6.0, dc << ": F_d = " << f.F_d << " vs " << static_cast<double>(want));
}

// Without damping there is no damping force anywhere.
const std::vector<double> velocities = {-2.0, -0.7, 0.7, 2.0};

BOOST_DATA_TEST_CASE(no_damping_without_alpha_d, bdata::make(velocities), v) {
    const Material mat = material(500e6, AdhesionLaw::tomas, 0.0);
    const ContactHistory hist = loaded_to(mat, 3.0 * mat.h_Y);
    for (double h : {4.0 * mat.h_Y, 0.5 * (hist.h_A + hist.h_U), hist.h_A - mat.a0}) {
        const ContactHistory at = advance_history(mat, h, hist);
        BOOST_TEST(contact_force(mat, h, v, at).F_d == 0.0, "h = " << h);
    }
}

// The pull-off of a yielded load is computed when unloading starts, with the same numbers as
// when it was computed at every loading step: the first advance below h_U settles it.
BOOST_AUTO_TEST_CASE(pull_off_settles_when_unloading_starts) {
    const Material mat = material(500e6);
    const ContactHistory loading = advance_history(mat, 3.0 * mat.h_Y, initial_history(mat));
    BOOST_TEST(loading.pull_off_pending);
    const ContactHistory unloading = advance_history(mat, 2.9 * mat.h_Y, loading);
    BOOST_TEST(!unloading.pull_off_pending);
    BOOST_TEST(unloading.F_HA == pull_off_force(mat, loading.h_U, loading.F_U));
    BOOST_TEST(unloading.h_A == unloading_end(mat, loading.h_U, loading.F_U, unloading.F_HA));
    const ContactHistory s = settled(mat, loading);
    BOOST_TEST((s.F_HA == unloading.F_HA && s.h_A == unloading.h_A && s.h_U == loading.h_U));
    // Never yielded: nothing pending, F_HA = F_H0 and h_A = 0 at once.
    const ContactHistory elastic = advance_history(mat, 0.5 * mat.h_Y, initial_history(mat));
    BOOST_TEST(!elastic.pull_off_pending);
    BOOST_TEST((elastic.F_HA == mat.F_H0 && elastic.h_A == 0.0));
}
