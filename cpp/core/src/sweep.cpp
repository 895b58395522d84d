#include "microimpact/core/sweep.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "microimpact/core/parallel.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

// Same rules, same order as validate_grid in legacy_fortran/core/sweep.f90.
void validate_grid(const VelocityGrid& g) {
    if (!(g.n_points >= 2)) throw ParameterError("n_points", Rule::integer_at_least, g.n_points, 2);
    if (!(g.n_points <= max_grid_points))
        throw ParameterError("n_points", Rule::count_bound, "must be an integer <= 1000000: a longer sweep runs for days",
                             0.0, g.n_points);
    for (const auto& [key, v] : {std::pair{"v_min", g.v_min}, std::pair{"v_max", g.v_max}}) validate_speed(key, v);
    if (!(g.v_max > g.v_min)) throw ParameterError("v_max", Rule::greater_than_v_min, g.v_max, g.v_min);
}

void validate_speed(const char* key, double v) {
    if (!(v > 0.0 && v <= std::numeric_limits<double>::max())) throw ParameterError(key, Rule::positive, v);
    if (!(v >= min_speed))
        throw ParameterError(key, Rule::bound, "must be >= 1e-100 m/s: below, E_in = m v0^2/2 leaves the range of doubles",
                             v);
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
