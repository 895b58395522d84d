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

// One impact per velocity, default_lanes at a time on each thread: the reference scheme's
// lanes or the adaptive mode's (docs/performance.md, "Lanes", "The adaptive integrator in
// lanes"); each report that of simulate_with, bit for bit. Throws the error of the
// lowest-index impact that fails, whatever the threads' timing: after an error the threads
// stop, and the impacts not finished are run again one at a time in index order up to the
// first that throws (each impact's error is a function of its arguments alone).
std::vector<ImpactReport> all_in_lanes(Integrator integrator, const Material& mat, const std::vector<double>& v0s,
                                       const ReferenceOptions& options, unsigned jobs) {
    std::vector<ImpactReport> reports(v0s.size());
    std::vector<char> finished(v0s.size(), 0);  // one writer per element
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stopped{false};
    const ImpactFeed feed{[&]() -> std::optional<std::size_t> {
                              const std::size_t i = stopped ? v0s.size() : next.fetch_add(1);
                              return i < v0s.size() ? std::optional(i) : std::nullopt;
                          },
                          [&](std::size_t i) { return v0s[i]; },
                          [&](std::size_t i, ImpactReport&& r) {
                              reports[i] = std::move(r);
                              finished[i] = 1;
                          }};
    const unsigned threads = resolve_jobs(jobs, v0s.size());
    try {
        parallel_for(threads, threads, [&](std::size_t) {
            try {
                if (integrator == Integrator::reference)
                    simulate_in_lanes(mat, options, default_lanes, feed);
                else
                    simulate_adaptive_in_lanes(mat, adaptive_options(options), default_lanes, feed);
            } catch (...) {
                stopped = true;
                throw;
            }
        });
    } catch (...) {
        for (std::size_t i = 0; i < v0s.size(); ++i)
            if (!finished[i]) simulate_with(integrator, mat, v0s[i], options);  // throws the first error
        throw;  // none of the impacts fails alone
    }
    return reports;
}

}  // namespace

ImpactReport simulate_with(Integrator integrator, const Material& mat, double v0, const ReferenceOptions& options) {
    if (integrator == Integrator::reference) return simulate_impact(mat, v0, options);
    return simulate_impact_adaptive(mat, v0, adaptive_options(options));
}

std::vector<ImpactReport> simulate_all(Integrator integrator, const Material& mat, const std::vector<double>& v0s,
                                       const ReferenceOptions& options, unsigned jobs) {
    return all_in_lanes(integrator, mat, v0s, options, jobs);
}

ImpactFunction impact_function(Integrator integrator, const Material& mat, const ReferenceOptions& options) {
    return [integrator, mat, options](double v0) { return simulate_with(integrator, mat, v0, options); };
}

}  // namespace microimpact
