// Impacts per second per core with each integrator on the paper's COR curves: one whole
// sweep of every cases/cor_*.toml over its grid on one thread (`curve/<integrator>/<case>`,
// one impact after another; `batch/<integrator>/cor_pf500_d035`, the same impacts through
// simulate_all, the scatter's and fit's path: in lanes), and one sample of a scatter (the curve and its threshold search, `scatter_sample/...`),
// the unit of work of `microimpact scatter`. Registered by bench_impact.cpp's main.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "microimpact/core/integrator.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/case_file.hpp"

namespace {

using namespace microimpact;

std::vector<std::filesystem::path> paper_curves() {
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(MICROIMPACT_CASES_DIR))
        if (e.path().filename().string().starts_with("cor_") && e.path().extension() == ".toml")
            paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    return paths;
}

void curve(benchmark::State& state, const Case& c, Integrator integrator) {
    const Material mat = derive_material(c.material);
    const std::vector<double> v0s = velocity_grid(c.grid);
    std::int64_t impacts = 0, evaluations = 0;
    for (auto _ : state)
        for (const double v0 : v0s) {
            const ImpactReport rep = simulate_with(integrator, mat, v0, c.reference);
            benchmark::DoNotOptimize(rep.cor);
            ++impacts;
            evaluations += rep.force_evaluations;
        }
    state.counters["impacts/s"] = benchmark::Counter(static_cast<double>(impacts), benchmark::Counter::kIsRate);
    state.counters["evals/impact"] = static_cast<double>(evaluations) / static_cast<double>(impacts);
}

void batch(benchmark::State& state, const Case& c, Integrator integrator) {
    const Material mat = derive_material(c.material);
    const std::vector<double> v0s = velocity_grid(c.grid);
    for (auto _ : state) benchmark::DoNotOptimize(simulate_all(integrator, mat, v0s, c.reference, 1).data());
    state.counters["impacts/s"] = benchmark::Counter(static_cast<double>(state.iterations() * v0s.size()),
                                                     benchmark::Counter::kIsRate);
}

// The nominal case of the scatter of docs/scatter.md: 60 velocities, its curve and thresholds.
void scatter_sample(benchmark::State& state, const Case& c, Integrator integrator) {
    const std::vector<double> v0s = velocity_grid(c.grid);
    for (auto _ : state) {
        const SampleResult r = simulate_sample(c, v0s, integrator);
        benchmark::DoNotOptimize(r.thresholds.rebound_onset);
    }
    state.counters["samples/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

void register_curve_benchmarks() {
    for (const Integrator integrator : {Integrator::reference, Integrator::adaptive}) {
        const std::string name(to_string(integrator));
        for (const std::filesystem::path& path : paper_curves()) {
            const Case c = read_case_file(path.string());
            benchmark::RegisterBenchmark(("curve/" + name + "/" + path.stem().string()).c_str(),
                                         [=](benchmark::State& s) { curve(s, c, integrator); })
                ->Unit(benchmark::kMillisecond);
        }
        Case c = read_case_file(std::string(MICROIMPACT_CASES_DIR) + "/cor_pf500_d035.toml");
        benchmark::RegisterBenchmark(("batch/" + name + "/cor_pf500_d035").c_str(),
                                     [=](benchmark::State& s) { batch(s, c, integrator); })
            ->Unit(benchmark::kMillisecond);
        c.grid.n_points = 60;
        benchmark::RegisterBenchmark(("scatter_sample/" + name + "/cor_pf500_d035/60").c_str(),
                                     [=](benchmark::State& s) { scatter_sample(s, c, integrator); })
            ->Unit(benchmark::kMillisecond);
    }
}
