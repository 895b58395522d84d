#include "microimpact/core/impact_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "microimpact/core/run_error.hpp"

namespace microimpact {

// Operation order as estimate_impact in legacy_fortran/core/impact_checks.f90.
ImpactEstimate estimate_impact(const Material& mat, double v0, const ReferenceOptions& options) {
    ImpactEstimate e{};
    e.v_ref = reference_speed(mat, v0);
    e.t_H = hertz_contact_time(mat, e.v_ref);
    e.dt = time_step(mat, v0, options);
    e.h_max = std::max(overlap_estimate(mat, e.v_ref), mat.h_eq);
    e.sigma = mat.damp_coef * std::sqrt(std::sqrt(e.h_max)) * e.dt / mat.m;
    e.steps_min = 0.5 * e.t_H / e.dt;
    e.steps = 2.0 * e.t_H / e.dt;
    return e;
}

// Same checks, same order as check_impact in legacy_fortran/core/impact_checks.f90.
void check_impact(const Material& mat, double v0, const ReferenceOptions& options) {
    const ImpactEstimate e = estimate_impact(mat, v0, options);
    if (!(e.dt >= std::numeric_limits<double>::min() && e.dt <= std::numeric_limits<double>::max()))
        throw RunParameterError("n_hertz", RunRule::time_step, v0, 0.0, e.dt);
    if (!(e.sigma <= damping_stability_limit))
        throw RunParameterError("damping", RunRule::damping_stability, v0, damping_stability_limit, e.sigma);
    const double needed = std::ceil(e.steps_min);
    if (!(static_cast<double>(options.max_steps) >= needed))
        throw RunParameterError("max_steps", RunRule::step_budget, v0, options.max_steps,
                                static_cast<std::int64_t>(needed));
}

std::vector<ImpactWarning> impact_warnings(const Material& mat, double v0, const ReferenceOptions& options) {
    std::vector<ImpactWarning> w;
    const ImpactEstimate e = estimate_impact(mat, v0, options);
    const double h = std::max(overlap_estimate(mat, v0), mat.h_eq);
    if (h > hertz_overlap_limit * mat.R) w.push_back({WarningKind::large_overlap, v0, h, hertz_overlap_limit * mat.R});
    if (e.steps > many_steps) w.push_back({WarningKind::many_steps, v0, e.steps, many_steps});
    return w;
}

void check_sweep(const Material& mat, const std::vector<double>& v0s, const ReferenceOptions& options) {
    for (const double v0 : v0s) check_impact(mat, v0, options);
}

void add_warnings(std::vector<ImpactWarning>& summary, const std::vector<ImpactWarning>& more) {
    for (const ImpactWarning& w : more) {
        const std::size_t n = std::max<std::size_t>(w.count, 1);
        const auto same = std::find_if(summary.begin(), summary.end(), [&](const ImpactWarning& x) { return x.kind == w.kind; });
        if (same == summary.end()) {
            summary.push_back(w);
            summary.back().count = n;
            continue;
        }
        const std::size_t total = same->count + n;
        if (w.value / w.limit > same->value / same->limit) *same = w;
        same->count = total;
    }
    std::sort(summary.begin(), summary.end(), [](const ImpactWarning& a, const ImpactWarning& b) { return a.kind < b.kind; });
}

std::vector<ImpactWarning> sweep_warnings(const Material& mat, const std::vector<double>& v0s,
                                          const ReferenceOptions& options) {
    std::vector<ImpactWarning> summary;
    for (const double v0 : v0s) add_warnings(summary, impact_warnings(mat, v0, options));
    return summary;
}

std::vector<ImpactWarning> each_impact_warnings(const Material& mat, const std::vector<double>& v0s,
                                                const ReferenceOptions& options) {
    std::vector<ImpactWarning> all;
    for (const double v0 : v0s)
        for (const ImpactWarning& w : impact_warnings(mat, v0, options)) all.push_back(w);
    return all;
}

}  // namespace microimpact
