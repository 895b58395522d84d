#include "microimpact/sweep.hpp"

#include <cmath>
#include <mutex>

#include "microimpact/parallel.hpp"
#include "microimpact/reference_integrator.hpp"

namespace microimpact {

std::vector<double> velocity_grid(double v_min, double v_max, std::int64_t n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i)
        v[static_cast<std::size_t>(i)] =
            v_min * std::pow(v_max / v_min, static_cast<double>(i) / static_cast<double>(n - 1));
    v.back() = v_max;
    return v;
}

std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    unsigned jobs, const Progress& progress) {
    std::vector<ImpactReport> reports(v0s.size());
    std::size_t done = 0;
    std::mutex progress_mutex;
    parallel_for(v0s.size(), jobs, [&](std::size_t i) {
        reports[i] = simulate_impact(mat, v0s[i]);
        if (progress) {
            const std::lock_guard lock(progress_mutex);
            progress(++done, v0s.size());
        }
    });
    return reports;
}

}  // namespace microimpact
