// The energy budget of docs/model.md section 4: the simulated contact work against its closed
// form on every rebound of every paper curve, the damping work, the closed form against an
// independent quadrature of the force loop, and the speed lost in the detachment tail.
#define BOOST_TEST_MODULE energy
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <vector>

#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

using test::eps;

// The paper's curves: cases/cor_*.toml, by name.
using Curve = std::string;
const std::vector<Curve> paper_curves = test::paper_curves();
Case curve_case(const Curve& curve) { return test::paper_case(curve); }
bool undamped(const Curve& curve) { return curve_case(curve).material.damping == 0.0; }

// Composite 5-point Gauss-Legendre in long double over [a, b] with n panels.
long double integrate(const std::function<long double(long double)>& f, long double a, long double b, int n) {
    static constexpr std::array<long double, 5> x = {
        0.0L, 0.538469310105683091036314420700208805L, -0.538469310105683091036314420700208805L,
        0.906179845938663992797626878299392965L, -0.906179845938663992797626878299392965L};
    static constexpr std::array<long double, 5> w = {
        0.568888888888888888888888888888888889L, 0.478628670499366468087197091811715303L,
        0.478628670499366468087197091811715303L, 0.236926885056189087514264040719917363L,
        0.236926885056189087514264040719917363L};
    const long double H = (b - a) / n;
    long double sum = 0.0L;
    for (int i = 0; i < n; ++i) {
        const long double mid = a + (i + 0.5L) * H;
        for (std::size_t k = 0; k < x.size(); ++k) sum += w[k] * f(mid + 0.5L * H * x[k]);
    }
    return 0.5L * H * sum;
}

}  // namespace

// Every rebound of the default 120-point sweep: |W_contact - W_contact_closed_form| <= 1e-5 E_in
// (docs/model.md section 4.2, with the default dt rule); the damping work is never negative, and exactly zero
// without damping. Measured worst case over all 11 curves: 1.5e-6 E_in (cor_pf500_d000).
BOOST_DATA_TEST_CASE(energy_budget_closes, bdata::make(paper_curves), curve) {
    const Case c = curve_case(curve);
    const Material mat = test::material_of(c);
    const std::vector<ImpactReport> reports = run_sweep(mat, velocity_grid(c.grid), c.reference, 2);
    double worst = 0.0, worst_v0 = 0.0;
    int rebounds = 0;
    for (const ImpactReport& rep : reports) {
        BOOST_TEST(rep.W_damping >= 0.0, curve << ", v0 = " << rep.v0 << ": W_damping = " << rep.W_damping);
        if (c.material.damping == 0.0) BOOST_TEST(rep.W_damping == 0.0, curve << ", v0 = " << rep.v0);
        BOOST_TEST(rep.E_in == 0.5 * mat.m * rep.v0 * rep.v0);
        if (rep.outcome != Outcome::rebound) {
            BOOST_TEST((!rep.E_out && !rep.W_contact && !rep.W_contact_closed_form && !rep.W_plastic &&
                        !rep.W_adhesion), curve << ", v0 = " << rep.v0 << ": energy fields set without rebound");
            continue;
        }
        ++rebounds;
        BOOST_TEST_REQUIRE((rep.E_out && rep.W_contact && rep.W_contact_closed_form && rep.W_plastic &&
                            rep.W_adhesion));
        const double err = std::fabs(*rep.W_contact - *rep.W_contact_closed_form) / rep.E_in;
        if (err > worst) worst = err, worst_v0 = rep.v0;
        BOOST_TEST(err <= 1e-5, curve << ", v0 = " << rep.v0 << ": W_contact = " << *rep.W_contact
                                      << ", closed form " << *rep.W_contact_closed_form << " (" << err
                                      << " E_in)");
        BOOST_TEST(*rep.W_contact_closed_form == *rep.W_plastic + *rep.W_adhesion);
        if (!rep.hist.yielded) BOOST_TEST(*rep.W_plastic == 0.0);
        const double v_out = *rep.cor * rep.v0;
        BOOST_TEST(std::fabs(*rep.E_out - 0.5 * mat.m * v_out * v_out) <= 4.0 * eps * *rep.E_out,
                   curve << ", v0 = " << rep.v0 << ": E_out = " << *rep.E_out);
    }
    BOOST_TEST_MESSAGE(curve << ": " << rebounds << " rebounds of " << reports.size()
                             << ", worst |W_contact - closed form| = " << worst << " E_in at v0 = " << worst_v0);
    BOOST_TEST(rebounds > 0);
}

// The closed form against a quadrature of the force loop it stands for: the contact work is
//   W = int_0^h_U F_A dh  -  int_h_A^h_U F_B dh  -  int_(h_A - s_c)^h_A F_C dh
// (in along A, out along B and the tail C), with the branch forces written out here:
//   F_A = F_rep - F_H0,  F_rep = k_H h^1.5 up to h_Y, pi R p_f (h - h_Y/3) above;
//   F_B = k_H (h - h_A)^1.5 - F_HA;  F_C = -F_HA (a0 / (a0 + h_A - h))^2.
// The history (h_U, F_U, F_HA, h_A) is the library's, checked in test_contact_law.
// The Hertz pieces are integrated in u = sqrt(h) (resp. sqrt(h - h_A)), where they are
// polynomials, so Gauss-Legendre is exact up to rounding; the tail is smooth. What remains
// is the closed form's own rounding: W_plastic is a difference of two terms of size
// F_U h_U / 2. Allowed: 4 eps of S = (F_U + F_HA + F_H0) (h_U + |h_A| + s_c); measured worst
// 0.15 eps (pf500 plastic-core, h_U = 30 h_Y).
struct LoopCase {
    Curve curve;
    double h_U_over_h_Y;   // elastic curves: h_U in units of the 500 MPa h_Y
};
std::ostream& operator<<(std::ostream& os, const LoopCase& c) {
    return os << c.curve << ", h_U/h_Y = " << c.h_U_over_h_Y;
}

const std::vector<LoopCase> loop_cases = [] {
    std::vector<LoopCase> v;
    for (const Curve& curve : paper_curves)
        if (undamped(curve))
            for (double r : {0.3, 1.001, 3.0, 30.0}) v.push_back({curve, r});
    return v;
}();

BOOST_DATA_TEST_CASE(closed_form_matches_loop_quadrature, bdata::make(loop_cases), lc) {
    const Material mat = test::material_of(curve_case(lc.curve));
    const double h_scale = mat.elastic ? test::material_of(curve_case("cor_pf500_d000")).h_Y : mat.h_Y;
    const ContactHistory hist = advance_history(mat, lc.h_U_over_h_Y * h_scale, initial_history(mat));
    const long double k_H = mat.k_H, h_Y = mat.h_Y, k_P = std::numbers::pi_v<long double> * mat.R * mat.p_f;
    const long double h_U = hist.h_U, h_A = hist.h_A, F_HA = hist.F_HA, F_H0 = mat.F_H0, a0 = mat.a0;
    const int n = 200;

    // int_a^b k_H (h - h0)^1.5 dh with h - h0 = u^2: int k_H u^3 2u du over sqrt(a - h0) .. sqrt(b - h0).
    auto hertz_work = [&](long double h0, long double a, long double b) {
        return integrate([&](long double u) { return 2.0L * k_H * u * u * u * u; },
                         std::sqrt(a - h0), std::sqrt(b - h0), n);
    };
    long double W = -F_H0 * h_U;
    if (mat.elastic || h_U <= h_Y) {
        W += hertz_work(0.0L, 0.0L, h_U);
    } else {
        W += hertz_work(0.0L, 0.0L, h_Y);
        W += integrate([&](long double h) { return k_P * (h - h_Y / 3.0L); }, h_Y, h_U, n);
    }
    W -= hertz_work(h_A, h_A, h_U) - F_HA * (h_U - h_A);
    W -= integrate([&](long double h) {
        const long double q = a0 / (a0 + (h_A - h));
        return -F_HA * q * q;
    }, h_A - mat.s_c, h_A, n);

    const ClosedFormWork w = closed_form_work(mat, hist);
    const long double closed = static_cast<long double>(w.W_plastic) + w.W_adhesion;
    const long double S = (static_cast<long double>(hist.F_U) + F_HA + F_H0) * (h_U + std::fabs(h_A) + mat.s_c);
    const double err = static_cast<double>(std::fabs(closed - W) / S) / eps;
    BOOST_TEST_MESSAGE(lc << ": closed form " << static_cast<double>(closed) << " J vs quadrature "
                          << static_cast<double>(W) << " J, difference " << err << " eps of S");
    BOOST_TEST(err <= 4.0);
    if (!hist.yielded) BOOST_TEST(w.W_plastic == 0.0);
}

// Speed lost in the tail. Once the particle is at gap s = h_A - h (first step with h <= h_A
// after moving out, velocity v_A), the conservative tail takes the rest of
// F_HA a0^2 (1/(a0 + s) - 1/(a0 + s_c)), so v_out^2 = v_A^2 - 2 W_rest / m (W_rest = W_tail at
// s = 0). The scheme integrates the tail with dt <= a0 / (n_gap v0): its O(dt^2) error is
// small, but the force jumps from -tail_eps F_HA to 0 at s_c, which the step that crosses it
// sees only in part: up to tail_eps F_HA |v| dt of energy (0.5e-3 W_tail at most, as
// |v| dt <= a0 / 20). Allowed: that bound plus 1e-6 of W_rest for the smooth part. Measured:
// 0.15 .. 0.62 of the bound, i.e. 3.6e-6 (0.1 m/s) to 3.5e-4 (50 m/s) of W_rest.
struct TailCase {
    Curve curve;
    double v0;
};
std::ostream& operator<<(std::ostream& os, const TailCase& c) { return os << c.curve << ", v0 = " << c.v0; }

const std::vector<TailCase> tail_cases = {
    {"cor_elastic_d000", 0.1}, {"cor_elastic_d000", 1.0}, {"cor_elastic_d000", 10.0},
    {"cor_elastic_d000", 50.0}, {"cor_elastic_d035", 1.0}, {"cor_pf500_d000", 1.0},
    {"cor_pf500_d035", 1.0}, {"cor_pf500_d035", 20.0}, {"cor_pf150_d000", 5.0},
    {"cor_pf300_d000_plastic_core", 1.0},
};

// Remembers the first step at or beyond A after the first outward move, and the last step.
class TailProbe : public TraceSink {
public:
    explicit TailProbe(double h_A) : h_A_(h_A) {}
    void record(const TraceRow& row) override {
        if (row.v < 0.0) moved_out_ = true;
        if (moved_out_ && !at_A && row.h <= h_A_) at_A = row;
        last = row;
    }
    std::optional<TraceRow> at_A;
    TraceRow last{};
private:
    double h_A_;
    bool moved_out_ = false;
};

BOOST_DATA_TEST_CASE(tail_exit_speed, bdata::make(tail_cases), tc) {
    const Case c = curve_case(tc.curve);
    const Material mat = test::material_of(c);
    const ImpactReport rep = simulate_impact(mat, tc.v0, c.reference);
    BOOST_TEST_REQUIRE((rep.outcome == Outcome::rebound), tc << ": outcome " << to_string(rep.outcome));
    // After the particle has moved out the history no longer changes, so the final h_A is
    // the one of the tail; a second, identical run records the trajectory against it.
    TailProbe probe(rep.hist.h_A);
    const ImpactReport again = simulate_impact(mat, tc.v0, c.reference, &probe);
    BOOST_TEST_REQUIRE(again.steps == rep.steps);
    BOOST_TEST_REQUIRE(probe.at_A.has_value());
    BOOST_TEST(probe.at_A->t == *rep.contact_time);
    BOOST_TEST(-probe.last.v == *rep.cor * tc.v0);

    const long double a0 = mat.a0, s_c = mat.s_c, F_HA = rep.hist.F_HA, m = mat.m;
    const long double s = static_cast<long double>(rep.hist.h_A) - probe.at_A->h;
    const long double W_rest = F_HA * a0 * a0 * (1.0L / (a0 + s) - 1.0L / (a0 + s_c));
    const long double v_A = probe.at_A->v, v_out = probe.last.v;
    const long double expected_sq = v_A * v_A - 2.0L * W_rest / m;
    const long double energy_error = 0.5L * m * std::fabs(v_out * v_out - expected_sq);
    const long double bound = mat.tail_eps * F_HA * std::fabs(v_out) * rep.dt + 1e-6L * W_rest;
    BOOST_TEST_MESSAGE(tc << ": s_A = " << static_cast<double>(s / a0) << " a0, W_rest = "
                          << static_cast<double>(W_rest) << " J, energy error "
                          << static_cast<double>(energy_error / W_rest) << " W_rest = "
                          << static_cast<double>(energy_error / bound) << " of the bound");
    BOOST_TEST(energy_error <= bound, tc << ": v_out = " << static_cast<double>(v_out) << ", closed form "
                                         << static_cast<double>(std::sqrt(expected_sq)));
}
