// The lane-wise rk8pd step (cpp/core/src/adaptive/rk8pd_lanes.hpp) against GSL's
// gsl_odeiv2_step_apply(rk8pd), the step of the one-impact path: on states of every phase and
// clock of the paper curves' materials and on random ones, in 1, 2 and 4 lanes that mix
// phases, clocks and materials, the solution, the error estimate, the derivative at the end,
// the success and the number of force evaluations are GSL's, bit for bit. One changed
// coefficient or one sum in another order changes bits on these states.
#define BOOST_TEST_MODULE rk8pd_lanes
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gsl/gsl_odeiv2.h>

#include "../../cpp/core/src/adaptive/rk8pd_lanes.hpp"  // internal to the core library
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact_test/support.hpp"

using namespace microimpact;
using namespace microimpact::adaptive;

namespace {

enum class Kind { loading_quartic, loading, unloading, unloading_gap, tail, random };

struct Sample {
    std::unique_ptr<PhaseSystem> sys;
    double x, H;
    Vec Y, G;
    std::string what;
};

// Anywhere, in any phase, a third with steps of up to 1e300 t_H, where the force overflows
// inside the step (it fails), a third in the gap clock at a speed near 0.
void random_state(Sample& s, const ContactHistory& frozen, double t_H, double h, double v0, double W,
                  std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    PhaseSystem& sys = *s.sys;
    sys.phase = static_cast<Phase>(rng() % 3);
    sys.hist = frozen;
    s.Y = {t_H * u(rng), h, v0 * (4.0 * u(rng) - 2.0), W};
    s.H = t_H * std::pow(10.0, -3.0 + 3.5 * u(rng));
    s.x = s.Y[it];
    if (const auto third = rng() % 3; third == 0) {
        s.H = t_H * std::pow(10.0, 300.0 * u(rng));
        return;
    } else if (third == 1) {
        return;
    }
    sys.phase = Phase::unloading;
    sys.clock = Clock::quartic_gap;
    s.Y[ih] = frozen.h_A + (frozen.h_U - frozen.h_A) * u(rng);
    s.Y[iv] = -std::pow(10.0, -300.0 + 20.0 * u(rng));
    s.x = std::sqrt(std::sqrt(s.Y[ih] - frozen.h_A));
    s.H = -s.x * u(rng);
}

// A state of phase `kind` of an impact at v0 of mat: sizes from the Hertz contact.
Sample make_sample(const Material& mat, double v0, Kind kind, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double v_ref = reference_speed(mat, v0), t_H = hertz_contact_time(mat, v_ref);
    const double h_max = std::pow(5.0 * mat.m * v_ref * v_ref / (4.0 * mat.k_H), 0.4);
    const ContactHistory frozen = settled(mat, advance_history(mat, h_max * (0.2 + 0.8 * u(rng)), initial_history(mat)));
    const double H_t = t_H * std::pow(10.0, -4.0 + 3.0 * u(rng)), W = -0.01 * u(rng) * mat.m * v0 * v0;
    Sample s;
    s.sys = std::make_unique<PhaseSystem>(PhaseSystem{mat, Phase::loading, Clock::time, initial_history(mat), 0});
    PhaseSystem& sys = *s.sys;
    switch (kind) {
        case Kind::loading_quartic: {
            const double t = 0.03 * t_H * u(rng);
            sys.clock = Clock::quartic_time;
            s.x = std::sqrt(std::sqrt(t));
            s.H = s.x * std::pow(10.0, -3.0 + 3.0 * u(rng));
            s.Y = {t, v0 * t * (0.9 + 0.1 * u(rng)), v0 * (0.5 + 0.5 * u(rng)), W};
            break;
        }
        case Kind::loading:
            s.Y = {t_H * (0.03 + u(rng)), h_max * u(rng), v0 * (1.5 * u(rng) - 0.5), W};
            break;
        case Kind::unloading:
        case Kind::unloading_gap:
            sys.phase = Phase::unloading;
            sys.hist = frozen;
            s.Y = {t_H * u(rng), frozen.h_A + (frozen.h_U - frozen.h_A) * u(rng), -v0 * u(rng), W};
            if (kind == Kind::unloading) break;
            sys.clock = Clock::quartic_gap;
            s.x = std::sqrt(std::sqrt(s.Y[ih] - frozen.h_A));
            s.H = -s.x * (0.01 + 0.99 * u(rng));
            return s;
        case Kind::tail:
            sys.phase = Phase::tail;
            sys.hist = frozen;
            s.Y = {t_H * u(rng), frozen.h_A - 1.5 * mat.s_c * u(rng), -v0 * u(rng), W};
            break;
        case Kind::random: random_state(s, frozen, t_H, h_max * (1.3 * u(rng) - 0.1), v0, W, rng); return s;
    }
    if (sys.clock == Clock::time) {
        s.x = s.Y[it];
        s.H = H_t;
    }
    return s;
}

// Every paper curve's material, velocities of its grid, every kind of state, shuffled.
std::vector<Sample> samples() {
    std::mt19937_64 rng(20261222);
    std::vector<Sample> all;
    static std::vector<Material> mats;  // the systems refer to them
    mats.reserve(32);
    for (const std::string& name : test::paper_curves()) {
        const Case c = test::paper_case(name);
        mats.push_back(test::material_of(c));
        const std::vector<double> v0s = velocity_grid(c.grid);
        for (int n = 0; n < 400; ++n) {
            Sample s = make_sample(mats.back(), v0s[rng() % v0s.size()], static_cast<Kind>(n % 6), rng);
            s.what = name + " sample " + std::to_string(n);
            if (rhs(s.x, s.Y.data(), s.G.data(), s.sys.get()) == GSL_SUCCESS) all.push_back(std::move(s));
        }
    }
    std::shuffle(all.begin(), all.end(), rng);
    return all;
}

bool same_bits(const Vec& a, const Vec& b) {
    for (std::size_t i = 0; i < dim; ++i)
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    return true;
}

}  // namespace

BOOST_AUTO_TEST_CASE(lane_wise_step_is_gsl_rk8pd_bit_for_bit) {
    const std::vector<Sample> all = samples();
    gsl_odeiv2_step* gsl = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, dim);
    for (const std::size_t L : {1u, 2u, 4u}) {
        int ok = 0, failed = 0;
        for (std::size_t first = 0; first + L <= all.size(); first += L) {
            std::vector<StepLane> lane;
            std::vector<PhaseSystem> sys_lanes, sys_gsl;
            for (std::size_t l = first; l < first + L; ++l) {
                sys_lanes.push_back(*all[l].sys);
                sys_gsl.push_back(*all[l].sys);
            }
            for (std::size_t l = 0; l < L; ++l) {
                const Sample& s = all[first + l];
                lane.push_back({&sys_lanes[l], s.x, s.H, s.Y, s.G, {}, false});
            }
            std::vector<StepLane*> ptr;
            for (StepLane& q : lane) ptr.push_back(&q);
            rk8pd_step(ptr);
            for (std::size_t l = 0; l < L; ++l) {
                const Sample& s = all[first + l];
                BOOST_TEST_CONTEXT(s.what << ", " << L << " lanes") {
                    gsl_odeiv2_system gsys{&rhs, nullptr, dim, &sys_gsl[l]};
                    Vec Y = s.Y, err{}, G{};
                    const int status =
                        gsl_odeiv2_step_apply(gsl, s.x, s.H, Y.data(), err.data(), s.G.data(), G.data(), &gsys);
                    BOOST_TEST(lane[l].ok == (status == GSL_SUCCESS));
                    BOOST_TEST(sys_lanes[l].evaluations == sys_gsl[l].evaluations);
                    if (status != GSL_SUCCESS || !lane[l].ok) {
                        ++failed;
                        continue;
                    }
                    ++ok;
                    BOOST_TEST(same_bits(lane[l].Y, Y));
                    BOOST_TEST(same_bits(lane[l].err, err));
                    BOOST_TEST(same_bits(lane[l].G, G));
                }
            }
        }
        BOOST_TEST_MESSAGE(L << " lanes: " << ok << " steps compared, " << failed << " failing in both");
        BOOST_TEST(ok > 3000);
        BOOST_TEST(failed > 50);  // the failure path is compared too
    }
    gsl_odeiv2_step_free(gsl);
}
