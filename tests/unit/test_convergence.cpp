// Convergence of the reference scheme (velocity Verlet, docs/model.md section 5) when dt is halved:
// n_hertz and n_gap scaled by 2, 4, 8 (and more). Halving n_hertz halves dt exactly (division
// by a power of two), so step n at scale k and step 2n at scale 2k are the same time.
//
// The observed order p = log2(|x_k - x_2k| / |x_2k - x_4k|) uses successive differences: for
// an error C dt^p they shrink by exactly 2^p per halving. (Errors against the finest run are
// biased: with four levels, the last ratio of a second-order scheme is 5, not 4.)
#define BOOST_TEST_MODULE convergence
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <vector>

#include "microimpact/kernels/material.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact_test/support.hpp"

namespace bdata = boost::unit_test::data;
using namespace microimpact;

namespace {

// The state at one step of the trajectory.
class StepProbe : public TraceSink {
public:
    explicit StepProbe(std::int64_t step) : step_(step) {}
    void record(const TraceRow& row) override {
        if (row.step == step_) h = row.h, v = row.v, seen = true;
    }
    double h = 0.0, v = 0.0;
    bool seen = false;
private:
    std::int64_t step_;
};

struct Run {
    double h, v;            // at the probed time
    std::optional<double> cor;
};

// No adhesion, elastic, damping alpha_d; dt scaled down by k; state at step n1 * k.
Run run(double alpha_d, int k, std::int64_t n1, double v0 = 1.0) {
    Case c;
    c.material.adhesion_force = 0.0;
    c.material.damping = alpha_d;
    c.reference.n_hertz *= k;
    c.reference.n_gap *= k;
    const Material mat = test::material_of(c);
    StepProbe probe(n1 * k);
    const ImpactReport rep = simulate_impact(mat, v0, c.reference, &probe);
    BOOST_TEST_REQUIRE(probe.seen);
    return {probe.h, probe.v, rep.cor};
}

double order(double x1, double x2, double x4) { return std::log2(std::fabs(x1 - x2) / std::fabs(x2 - x4)); }

// A probe: the step (at the default dt, of about 2000 in contact) and which quantity.
struct Probe {
    std::int64_t n1;
    bool velocity;
};
std::ostream& operator<<(std::ostream& os, const Probe& p) {
    return os << (p.velocity ? "v" : "h") << " at step " << p.n1 << " of the default dt";
}

}  // namespace

// Undamped Hertz without adhesion: F = k_H h^1.5 is smooth enough (the start of contact
// contributes a local error of order dt^2.5 only), so the state at a fixed time inside the
// contact converges at order 2. Probes in the loading (step 700) and unloading (1500) phase.
// (v at step 1500 is left out: its dt^2 coefficient nearly vanishes there, so higher orders
// show through, ratios 6..9.) Measured: 2.00 for every probe and halving.
const std::vector<Probe> smooth_probes = {{700, false}, {700, true}, {1500, false}};

BOOST_DATA_TEST_CASE(second_order_on_smooth_contact, bdata::make(smooth_probes), probe) {
    std::vector<double> x;
    for (int k : {1, 2, 4, 8, 16}) {
        const Run r = run(0.0, k, probe.n1);
        x.push_back(probe.velocity ? r.v : r.h);
    }
    for (std::size_t i = 0; i + 2 < x.size(); ++i) {
        const double p = order(x[i], x[i + 1], x[i + 2]);
        BOOST_TEST_MESSAGE("undamped, " << probe << ": observed order " << p << " (dt / " << (1 << i) << ")");
        BOOST_TEST((p >= 1.7 && p <= 2.3), probe << ", halvings from dt / " << (1 << i) << ": order " << p);
    }
}

// With Tsuji damping the order drops to 1.25, and this is the model, not a defect of the
// code: F_d = c d^0.25 v* rises like t^0.25 from the start of contact, and the trapezoid
// that velocity Verlet applies to the first step misses int_0^dt c (v0 t)^0.25 v0 dt =
// 0.8 c v0^1.25 dt^1.25 by 0.3 c v0^1.25 dt^1.25 (the following steps add terms of the same
// order). The end of contact does the same, at a phase that depends on dt. Checked on
// alpha_d = 0.35, v0 = 1: observed order in [1.1, 1.45]; measured 1.21 .. 1.25 (ratio 2.3 .. 2.4).
const std::vector<Probe> damped_probes = {{700, false}, {700, true}, {1500, false}, {1500, true}};

BOOST_DATA_TEST_CASE(tsuji_damping_limits_the_order, bdata::make(damped_probes), probe) {
    std::vector<double> x;
    for (int k : {1, 2, 4, 8}) {
        const Run r = run(0.35, k, probe.n1);
        x.push_back(probe.velocity ? r.v : r.h);
    }
    for (std::size_t i = 0; i + 2 < x.size(); ++i) {
        const double p = order(x[i], x[i + 1], x[i + 2]);
        BOOST_TEST_MESSAGE("alpha_d = 0.35, " << probe << ": observed order " << p << " (dt / " << (1 << i) << ")");
        BOOST_TEST((p >= 1.1 && p <= 1.45), probe << ", halvings from dt / " << (1 << i) << ": order " << p);
    }
}

// The COR itself (alpha_d = 0.35, v0 = 1, no adhesion) against a run with dt / 128: the
// exit-phase term makes successive differences irregular (5.8e-6, 1.0e-5, 2.2e-6), so no
// order is asserted per halving; over three halvings the error must shrink at least 8x
// (measured 14.6x, order 1.29) and at the default dt stay within 3e-5 (measured 2.0e-5
// relative), the accuracy behind docs/model.md's 1e-4 statement on the COR.
BOOST_AUTO_TEST_CASE(damped_cor_converges) {
    const double reference = *run(0.35, 128, 1).cor;
    std::vector<double> err;
    for (int k : {1, 2, 4, 8}) {
        err.push_back(std::fabs(*run(0.35, k, 1).cor - reference) / reference);
        BOOST_TEST_MESSAGE("alpha_d = 0.35: COR error at dt / " << k << ": " << err.back());
    }
    BOOST_TEST_MESSAGE("overall order over three halvings: " << std::log2(err[0] / err[3]) / 3.0);
    BOOST_TEST(err[0] <= 3e-5);
    BOOST_TEST(err[3] <= err[0] / 8.0);
}
