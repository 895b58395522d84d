#include "microimpact/core/integrator.hpp"

#include <atomic>
#include <optional>
#include <utility>

#include "adaptive/phase_integrator.hpp"
#include "microimpact/core/parallel.hpp"
#include "microimpact/core/sweep.hpp"

namespace microimpact {

std::string_view to_string(Integrator integrator) {
    return integrator == Integrator::adaptive ? "adaptive" : "reference";
}

std::optional<Integrator> parse_integrator(std::string_view name) {
    if (name == "reference") return Integrator::reference;
    if (name == "adaptive") return Integrator::adaptive;
    return std::nullopt;
}

namespace {

// The adaptive mode's options of a case: its defaults with the case's step budget.
AdaptiveOptions adaptive_options(const ReferenceOptions& options) {
    AdaptiveOptions adaptive;
    adaptive.max_steps = options.max_steps;
    return adaptive;
}

// The adaptive impacts in lanes, default_lanes on each thread (docs/performance.md, "The
// adaptive integrator in lanes"); each report that of simulate_with, bit for bit.
std::vector<ImpactReport> adaptive_in_lanes(const Material& mat, const std::vector<double>& v0s,
                                            const ReferenceOptions& options, unsigned jobs) {
    std::vector<ImpactReport> reports(v0s.size());
    std::atomic<std::size_t> next{0};
    const unsigned threads = resolve_jobs(jobs, v0s.size());
    parallel_for(threads, threads, [&](std::size_t) {
        const ImpactFeed feed{[&]() -> std::optional<std::size_t> {
                                  const std::size_t i = next.fetch_add(1);
                                  return i < v0s.size() ? std::optional(i) : std::nullopt;
                              },
                              [&](std::size_t i) { return v0s[i]; },
                              [&](std::size_t i, ImpactReport&& r) { reports[i] = std::move(r); }};
        simulate_adaptive_in_lanes(mat, adaptive_options(options), default_lanes, feed);
    });
    return reports;
}

}  // namespace

ImpactReport simulate_with(Integrator integrator, const Material& mat, double v0, const ReferenceOptions& options) {
    if (integrator == Integrator::reference) return simulate_impact(mat, v0, options);
    return simulate_impact_adaptive(mat, v0, adaptive_options(options));
}

std::vector<ImpactReport> simulate_all(Integrator integrator, const Material& mat, const std::vector<double>& v0s,
                                       const ReferenceOptions& options, unsigned jobs) {
    if (integrator == Integrator::reference) return run_sweep(mat, v0s, options, jobs);
    return adaptive_in_lanes(mat, v0s, options, jobs);
}

ImpactFunction impact_function(Integrator integrator, const Material& mat, const ReferenceOptions& options) {
    return [integrator, mat, options](double v0) { return simulate_with(integrator, mat, v0, options); };
}

}  // namespace microimpact
