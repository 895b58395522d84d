#include "microimpact/core/sweep.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "microimpact/core/parallel.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

void validate_grid(const VelocityGrid& g) {
    if (!(g.n_points >= 2)) throw ParameterError("n_points", Rule::integer_at_least, g.n_points, 2);
    for (const auto& [key, v] : {std::pair{"v_min", g.v_min}, std::pair{"v_max", g.v_max}})
        if (!(v > 0.0 && v <= std::numeric_limits<double>::max())) throw ParameterError(key, Rule::positive, v);
    if (!(g.v_max > g.v_min)) throw ParameterError("v_max", Rule::greater_than_v_min, g.v_max, g.v_min);
}

// Operation order as velocity_grid in legacy_fortran/core/sweep.f90.
std::vector<double> velocity_grid(const VelocityGrid& g) {
    const std::int64_t n = g.n_points;
    std::vector<double> v(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i)
        v[static_cast<std::size_t>(i)] =
            g.v_min * std::pow(g.v_max / g.v_min, static_cast<double>(i) / static_cast<double>(n - 1));
    v.back() = g.v_max;
    return v;
}

std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    const ReferenceOptions& options, unsigned jobs, const Progress& progress) {
    std::vector<ImpactReport> reports(v0s.size());
    std::size_t done = 0;
    std::mutex progress_mutex;
    parallel_for(v0s.size(), jobs, [&](std::size_t i) {
        reports[i] = simulate_impact(mat, v0s[i], options);
        if (progress) {
            const std::lock_guard lock(progress_mutex);
            progress(++done, v0s.size());
        }
    });
    return reports;
}

}  // namespace microimpact
