#include "microimpact/core/reference_integrator.hpp"

#include <algorithm>
#include <cmath>

#include "finite.hpp"
#include "microimpact/core/run_error.hpp"
#include "reference_step.hpp"

namespace microimpact {
namespace {

// Fewer steps per Hertz contact time cannot resolve the contact; the upper bounds keep an
// impact within days (docs/model.md section 1.4).
constexpr std::int64_t min_n_hertz = 50;
constexpr std::int64_t max_resolution = 100000000;
constexpr std::int64_t max_budget = 1000000000000;
constexpr const char* resolution_text = "must be an integer <= 100000000: finer steps only cost time";
constexpr const char* budget_text = "must be an integer <= 1000000000000: a longer impact runs for days";

void require_at_least(const char* key, std::int64_t n, std::int64_t lowest) {
    if (!(n >= lowest)) throw RunParameterError(key, RunRule::integer_at_least, n, lowest);
}
void require_at_most(const char* key, std::int64_t n, std::int64_t highest, const char* text) {
    if (!(n <= highest)) throw RunParameterError(key, RunRule::count_bound, text, n);
}

}  // namespace

// Same rules, same order as validate_reference_options in legacy_fortran/core/impact.f90.
void validate_reference_options(const ReferenceOptions& o) {
    if (!(o.n_hertz >= min_n_hertz))
        throw RunParameterError("n_hertz", RunRule::steps_per_contact, o.n_hertz, min_n_hertz);
    require_at_most("n_hertz", o.n_hertz, max_resolution, resolution_text);
    require_at_least("n_gap", o.n_gap, 1);
    require_at_most("n_gap", o.n_gap, max_resolution, resolution_text);
    require_at_least("max_steps", o.max_steps, 1);
    require_at_most("max_steps", o.max_steps, max_budget, budget_text);
}

double reference_speed(const Material& mat, double v0) { return std::max(v0, mat.v_adh); }

double hertz_contact_time(const Material& mat, double v) {
    return 2.868 * std::pow((mat.m * mat.m) / (mat.R * mat.E_j * mat.E_j * v), 0.2);
}

// Operation order as time_step in legacy_fortran/core/impact.f90.
double time_step(const Material& mat, double v0, const ReferenceOptions& options) {
    const double v_ref = reference_speed(mat, v0);
    const double t_H = hertz_contact_time(mat, v_ref);
    return std::min(t_H / static_cast<double>(options.n_hertz),
                    mat.a0 / (static_cast<double>(options.n_gap) * v_ref));
}

// Velocity Verlet step for step as simulate_impact in legacy_fortran/core/impact.f90
// (reference_step.hpp: the same steps as a lane of simulate_in_lanes).
ImpactReport simulate_impact(const Material& mat, double v0, const ReferenceOptions& options, TraceSink* trace) {
    detail::ReferenceImpact s = detail::start_impact(mat, v0, options);
    if (trace) trace->record({0, 0.0, s.h, s.v, s.f.F, s.F_d, s.f.branch});
    for (;;) {
        const bool ended = detail::step_impact(s, mat, options);
        if (trace) trace->record({s.n, detail::step_time(s), s.h, s.v, s.f.F, s.F_d, s.f.branch});
        if (ended) break;
    }
    return detail::finish_impact(mat, s);
}

}  // namespace microimpact
