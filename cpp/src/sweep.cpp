#include "microimpact/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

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

// Impacts are independent: workers take the next index from a shared counter and write
// their own slot, so the result is in grid order and identical to a serial run.
std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    unsigned jobs, const Progress& progress) {
    std::vector<ImpactReport> reports(v0s.size());
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, v0s.size())));

    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex progress_mutex;
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < v0s.size();) {
            reports[i] = simulate_impact(mat, v0s[i]);
            if (progress) {
                const std::lock_guard lock(progress_mutex);
                progress(++done, v0s.size());
            }
        }
    };
    if (jobs == 1) {
        work();
        return reports;
    }
    std::vector<std::jthread> workers;
    for (unsigned j = 0; j < jobs; ++j) workers.emplace_back(work);
    return (workers.clear(), reports);
}

}  // namespace microimpact
