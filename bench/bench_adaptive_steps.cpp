// The adaptive integrator's steps in lanes (docs/performance.md, "The adaptive integrator in
// lanes"). Measured on the loading phase of 4 impacts of cor_pf500_d035 (the adaptive mode's
// right-hand side, adaptive/phase_rhs.hpp: dh/dt = v, m dv/dt = -F, dW/dt = F_d v, the force law
// of contact_law.hpp, in x = t), with a fixed step of t_H/500, each impact restarted every 20
// steps so that it stays in contact:
//   adaptive_steps/L: whole GSL rk8pd steps (gsl_odeiv2_step_apply) of L impacts in turn
//                     (L = 1: one after another), the one-impact path's step;
//   adaptive_lanes/L: the lane-wise rk8pd step (adaptive/rk8pd_lanes.hpp, the same bits) of L
//                     impacts at once, the batched path's step;
//   adaptive_rhs/L:   the force evaluations alone, each on the one before, L side by side:
//                     the most a lane-wise step could gain from the force law.
// Registered by bench_impact.cpp.
#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "../cpp/core/src/adaptive/rk8pd_lanes.hpp"  // internal to the core library
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/case_file.hpp"

namespace {

using namespace microimpact;
using State = std::array<double, 4>;  // t, h, v, W_damping

// The loading phase in x = t, as the adaptive mode integrates it past its start.
adaptive::PhaseSystem loading(const Material& mat) {
    return {mat, adaptive::Phase::loading, adaptive::Clock::time, initial_history(mat), 0};
}

struct Impact {
    State start, Y, G, G_next, err;
    double H;
};

std::vector<Impact> impacts(const Material& mat, unsigned n) {
    std::vector<Impact> v(n);
    for (unsigned k = 0; k < n; ++k) {
        const double v0 = 0.5 + 0.3 * k, t_H = hertz_contact_time(mat, v0), t0 = 1e-3 * t_H;
        v[k].start = {t0, v0 * t0, v0, 0.0};
        v[k].H = 2e-3 * t_H;
    }
    return v;
}

void adaptive_steps(benchmark::State& state, const Material& mat, unsigned lanes) {
    std::vector<Impact> lane = impacts(mat, lanes);
    adaptive::PhaseSystem phase = loading(mat);
    gsl_odeiv2_system sys{&adaptive::rhs, nullptr, 4, &phase};
    std::vector<gsl_odeiv2_step*> step;
    for (unsigned k = 0; k < lanes; ++k) step.push_back(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4));
    std::int64_t steps = 0;
    for (auto _ : state) {
        for (Impact& l : lane) {
            l.Y = l.start;
            adaptive::rhs(l.Y[0], l.Y.data(), l.G.data(), &phase);
        }
        for (int n = 0; n < 20; ++n)
            for (unsigned k = 0; k < lanes; ++k) {
                Impact& l = lane[k];
                gsl_odeiv2_step_apply(step[k], l.Y[0], l.H, l.Y.data(), l.err.data(), l.G.data(), l.G_next.data(),
                                      &sys);
                l.G = l.G_next;
            }
        benchmark::DoNotOptimize(lane.data());
        steps += 20 * lanes;
    }
    for (gsl_odeiv2_step* s : step) gsl_odeiv2_step_free(s);
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

template <unsigned L>
void adaptive_lanes(benchmark::State& state, const Material& mat) {
    std::vector<Impact> lane = impacts(mat, L);
    std::vector<adaptive::PhaseSystem> phase(L, loading(mat));
    std::array<adaptive::StepLane, L> step;
    std::array<adaptive::StepLane*, L> steps;
    for (unsigned k = 0; k < L; ++k) steps[k] = &step[k];
    std::int64_t n_steps = 0;
    for (auto _ : state) {
        for (unsigned k = 0; k < L; ++k) {
            step[k] = {&phase[k], lane[k].start[0], lane[k].H, lane[k].start, {}, {}, false};
            adaptive::rhs(step[k].x, step[k].Y.data(), step[k].G.data(), &phase[k]);
        }
        for (int n = 0; n < 20; ++n) {
            adaptive::rk8pd_lanes<L>(steps);
            for (adaptive::StepLane& q : step) q.x += q.H;
        }
        benchmark::DoNotOptimize(step.data());
        n_steps += 20 * L;
    }
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(n_steps), benchmark::Counter::kIsRate);
}

void adaptive_rhs(benchmark::State& state, const Material& mat, unsigned lanes) {
    std::vector<Impact> lane = impacts(mat, lanes);
    adaptive::PhaseSystem phase = loading(mat);
    std::int64_t evaluations = 0;
    for (auto _ : state) {
        for (Impact& l : lane) l.Y = l.start;
        for (int n = 0; n < 240; ++n)
            for (Impact& l : lane) {
                adaptive::rhs(l.Y[0], l.Y.data(), l.G.data(), &phase);
                for (std::size_t i = 0; i < 4; ++i) l.Y[i] = l.start[i] + l.H * (1e-3 * l.G[i]);
            }
        benchmark::DoNotOptimize(lane.data());
        evaluations += 240 * lanes;
    }
    state.counters["evals/s"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}

}  // namespace

void register_adaptive_step_benchmarks() {
    const Case c = read_case_file(std::string(MICROIMPACT_CASES_DIR) + "/cor_pf500_d035.toml");
    static const Material mat = derive_material(c.material);
    for (const unsigned lanes : {1u, 2u, 4u}) {
        benchmark::RegisterBenchmark(("adaptive_steps/" + std::to_string(lanes)).c_str(),
                                     [=](benchmark::State& s) { adaptive_steps(s, mat, lanes); });
        benchmark::RegisterBenchmark(("adaptive_rhs/" + std::to_string(lanes)).c_str(),
                                     [=](benchmark::State& s) { adaptive_rhs(s, mat, lanes); });
    }
    benchmark::RegisterBenchmark("adaptive_lanes/1", [](benchmark::State& s) { adaptive_lanes<1>(s, mat); });
    benchmark::RegisterBenchmark("adaptive_lanes/2", [](benchmark::State& s) { adaptive_lanes<2>(s, mat); });
    benchmark::RegisterBenchmark("adaptive_lanes/4", [](benchmark::State& s) { adaptive_lanes<4>(s, mat); });
}
