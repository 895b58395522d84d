// The two integration modes by name, and one impact of a case with either: what run, fit and
// scatter choose between with --integrator.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "microimpact/core/adaptive_integrator.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/thresholds.hpp"

namespace microimpact {

enum class Integrator {
    reference,  // the fixed-step scheme of docs/model.md section 5, bit for bit the Fortran's
    adaptive,   // GSL Runge-Kutta per contact phase (adaptive_integrator.hpp)
};

std::string_view to_string(Integrator integrator);
// "reference" or "adaptive", else nothing.
std::optional<Integrator> parse_integrator(std::string_view name);

// One impact at v0: the reference scheme with `options`, or the adaptive mode at its default
// tolerances with the same step budget (options.max_steps).
ImpactReport simulate_with(Integrator integrator, const Material& mat, double v0, const ReferenceOptions& options);

// One impact per velocity, reports in the order of v0s, on `jobs` threads (0: all cores),
// several impacts per thread at once with either integrator (docs/performance.md, "Lanes",
// "The adaptive integrator in lanes"). Each report is simulate_with's bit for bit. If impacts
// fail, the error is that of the lowest-index one, whatever the threads' timing. What scatter
// samples and fit evaluations run their velocities through.
std::vector<ImpactReport> simulate_all(Integrator integrator, const Material& mat, const std::vector<double>& v0s,
                                       const ReferenceOptions& options, unsigned jobs);

// The same as a function of v0 (for find_thresholds); `mat` and `options` are copied.
ImpactFunction impact_function(Integrator integrator, const Material& mat, const ReferenceOptions& options);

}  // namespace microimpact
