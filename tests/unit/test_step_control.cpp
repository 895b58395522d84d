// The lanes' step-size control (cpp/core/src/adaptive/step_control.hpp) against GSL's
// gsl_odeiv2_control_hadjust of the scaled control that the one-impact path calls: on random
// (y, yerr, dydt, h) over 20 decades of the error ratio r and on r at and next to every
// boundary of the rule (r = 1.1 and 0.5, the clamps at 0.2, 4.9 and 1, h unchanged),
// with zero, NaN and infinite errors, for the orders of rk8pd, rkck and rkf45, the result
// and the new step are GSL's bit for bit; in lanes, each lane's too. A changed constant of the
// rule (0.9, 1.1, 0.5, 0.2, 4.9, 1) changes the result on these points.
#define BOOST_TEST_MODULE step_control
#include <boost/test/unit_test.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gsl/gsl_odeiv2.h>

#include "../../cpp/core/src/adaptive/step_control.hpp"  // internal to the core library

using namespace microimpact::adaptive;
using microimpact::max_lanes;

namespace {

struct Sample {
    Vec y, yerr, dydt;
    double h;
};

// The ratio r of a sample of `c` whose largest ratio is in component `i`: its error is r D_i.
Sample with_ratio(const StepControl& c, double r, std::size_t i, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Sample s;
    for (std::size_t j = 0; j < dim; ++j) {
        s.y[j] = c.scale_abs[j] * std::pow(10.0, 3.0 * u(rng));
        s.dydt[j] = c.scale_abs[j] * std::pow(10.0, 6.0 * u(rng));
    }
    s.h = std::pow(10.0, -8.0 + 4.0 * u(rng)) * (u(rng) < -0.8 ? -1.0 : 1.0);
    for (std::size_t j = 0; j < dim; ++j) {
        const double D = c.eps_rel * (c.a_y * std::fabs(s.y[j]) + c.a_dydt * std::fabs(s.h * s.dydt[j])) +
                         c.eps_abs * c.scale_abs[j];
        s.yerr[j] = (j == i ? r : 1e-3 * r * std::fabs(u(rng))) * D * (u(rng) < 0.0 ? -1.0 : 1.0);
    }
    return s;
}

// The ratios next to each boundary of the rule for order q: 1.1 and 0.5, where the decrease
// reaches 0.2 ((0.9 / 0.2)^q), the increase 4.9 ((0.9 / 4.9)^(q + 1)) and 1 (0.9^(q + 1)).
std::vector<double> edge_ratios(unsigned q) {
    std::vector<double> edges;
    for (const double r0 : {1.1, 0.5, std::pow(0.9 / 0.2, q), std::pow(0.9 / 4.9, q + 1.0), std::pow(0.9, q + 1.0),
                            1.0, 0.0, std::numeric_limits<double>::infinity()}) {
        double r = r0;
        for (int k = 0; k < 40; ++k) r = std::nextafter(r, 0.0);
        for (int k = 0; k < 80; ++k, r = std::nextafter(r, 1e300)) edges.push_back(r);
        edges.push_back(r0 * 1.001);
        edges.push_back(r0 * 0.999);
    }
    return edges;
}

struct Gsl {
    std::unique_ptr<gsl_odeiv2_step, void (*)(gsl_odeiv2_step*)> step;
    std::unique_ptr<gsl_odeiv2_control, void (*)(gsl_odeiv2_control*)> control;
};

Gsl gsl_of(const gsl_odeiv2_step_type* type, const StepControl& c) {
    return {{gsl_odeiv2_step_alloc(type, dim), gsl_odeiv2_step_free},
            {gsl_odeiv2_control_scaled_new(c.eps_abs, c.eps_rel, c.a_y, c.a_dydt, c.scale_abs.data(), dim),
             gsl_odeiv2_control_free}};
}

// Ours against GSL's on one sample; counts the results seen.
void check(Gsl& gsl, const StepControl& c, Sample s, std::array<int, 3>& seen) {
    double h_gsl = s.h, h_ours = s.h;
    const int r_gsl =
        gsl_odeiv2_control_hadjust(gsl.control.get(), gsl.step.get(), s.y.data(), s.yerr.data(), s.dydt.data(), &h_gsl);
    const int r_ours = hadjust(c, s.y, s.yerr, s.dydt, h_ours);
    BOOST_TEST(r_ours == r_gsl);
    BOOST_TEST(std::bit_cast<std::uint64_t>(h_ours) == std::bit_cast<std::uint64_t>(h_gsl),
               "order " << c.order << ", h " << s.h << ", result " << r_gsl << ": " << h_ours << " against GSL's " << h_gsl);
    ++seen[r_gsl + 1];
}

}  // namespace

BOOST_AUTO_TEST_CASE(hadjust_is_gsl_bit_for_bit) {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // The adaptive mode's control (a_y = 1, a_dydt = 0) and one with every term in use.
    const Vec scale = {3.1e-9, 2.7e-10, 1.3, 4.4e-16};
    for (const auto& [a_y, a_dydt] : {std::pair{1.0, 0.0}, std::pair{0.7, 0.3}})
        for (const gsl_odeiv2_step_type* type : {gsl_odeiv2_step_rk8pd, gsl_odeiv2_step_rkck, gsl_odeiv2_step_rkf45}) {
            StepControl c{1e-10, 1e-9, a_y, a_dydt, scale, 0};
            Gsl gsl = gsl_of(type, c);
            c.order = gsl_odeiv2_step_order(gsl.step.get());
            std::array<int, 3> seen{};  // dec, nil, inc
            for (int n = 0; n < 20000; ++n)
                check(gsl, c, with_ratio(c, std::pow(10.0, -12.0 + 20.0 * u(rng)), rng() % dim, rng), seen);
            for (const double r : edge_ratios(c.order))
                for (std::size_t i = 0; i < dim; ++i) check(gsl, c, with_ratio(c, r, i, rng), seen);
            Sample odd = with_ratio(c, 0.7, 0, rng);
            for (const double e : {0.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
                odd.yerr.fill(e);
                check(gsl, c, odd, seen);
                odd.yerr[2] = 3.0 * scale[2];  // one number among them
                check(gsl, c, odd, seen);
            }
            BOOST_TEST_MESSAGE("order " << c.order << ": " << seen[0] << " decreases, " << seen[1] << " unchanged, "
                                        << seen[2] << " increases");
            BOOST_TEST(seen[0] > 500);
            BOOST_TEST(seen[1] > 500);
            BOOST_TEST(seen[2] > 500);
        }
}

// The lanes' control takes rk8pd's order from the lane-wise step, not from a GSL step.
BOOST_AUTO_TEST_CASE(rk8pd_order_is_gsl_s) {
    gsl_odeiv2_step* step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, dim);
    BOOST_TEST(rk8pd::order == gsl_odeiv2_step_order(step));
    gsl_odeiv2_step_free(step);
}

BOOST_AUTO_TEST_CASE(lanes_are_each_lane_alone) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const StepControl c{0.0, 1e-9, 1.0, 0.0, {1e-9, 1e-10, 1.0, 1e-16}, 8};
    for (unsigned n = 1; n <= max_lanes; ++n)
        for (int round = 0; round < 500; ++round) {
            std::array<TrialSlot, max_lanes> slot;
            std::array<TrialSlot*, max_lanes> lanes{};
            for (unsigned k = 0; k < n; ++k) {
                const Sample s = with_ratio(c, std::pow(10.0, -9.0 + 14.0 * u(rng)), rng() % dim, rng);
                slot[k].step = {nullptr, 0.0, s.h, s.y, s.dydt, s.yerr, rng() % 5 != 0};
                slot[k].control = rng() % 4 != 0 ? &c : nullptr;  // an event's location: none
                slot[k].H_new = -1.0;
                lanes[k] = &slot[k];
            }
            hadjust_lanes({lanes.data(), n});
            for (unsigned k = 0; k < n; ++k) {
                const TrialSlot& q = slot[k];
                double h = q.step.H;
                const int r = hadjust(c, q.step.Y, q.step.err, q.step.G, h);
                if (q.control && q.step.ok) {
                    BOOST_TEST(q.adjust == r);
                    BOOST_TEST(std::bit_cast<std::uint64_t>(q.H_new) == std::bit_cast<std::uint64_t>(h));
                } else {
                    BOOST_TEST(q.H_new == -1.0);  // untouched
                }
            }
        }
}
