#include "microimpact/core/sweep.hpp"

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "microimpact/core/parallel.hpp"
#include "microimpact/core/run_error.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

std::string_view to_string(GridSpacing s) {
    switch (s) {
        case GridSpacing::log: return "log";
        case GridSpacing::linear: return "linear";
        case GridSpacing::list: return "list";
    }
    return "?";
}

VelocityGrid list_grid(std::vector<double> velocities) {
    VelocityGrid g;
    g.spacing = GridSpacing::list;
    g.n_points = static_cast<std::int64_t>(velocities.size());
    if (!velocities.empty()) {
        g.v_min = velocities.front();
        g.v_max = velocities.back();
    }
    g.velocities = std::move(velocities);
    return g;
}

std::size_t grid_size(const VelocityGrid& g) {
    return g.spacing == GridSpacing::list ? g.velocities.size() : static_cast<std::size_t>(g.n_points);
}

void validate_velocity_count(const std::string& key, std::size_t n) {
    const auto count = static_cast<std::int64_t>(n);
    if (n < 2) throw RunParameterError(key, RunRule::count_bound, "must hold at least 2 velocities", count);
    if (count > max_grid_points)
        throw RunParameterError(key, RunRule::count_bound,
                                "must hold at most 1000000 velocities: a longer sweep runs for days", count);
}

void validate_list_velocity(const std::string& key, double v, std::optional<double> previous) {
    validate_speed(key.c_str(), v);
    if (previous && !(v > *previous)) throw RunParameterError(key, RunRule::ascending, v, *previous);
}

// Same rules, same order as validate_grid in legacy_fortran/core/sweep.f90.
void validate_grid(const VelocityGrid& g) {
    if (g.spacing == GridSpacing::list) {
        validate_velocity_count("velocities", g.velocities.size());
        for (std::size_t i = 0; i < g.velocities.size(); ++i)
            validate_list_velocity("velocities[" + std::to_string(i + 1) + "]", g.velocities[i],
                                   i > 0 ? std::optional(g.velocities[i - 1]) : std::nullopt);
        return;
    }
    if (!(g.n_points >= 2)) throw RunParameterError("n_points", RunRule::integer_at_least, g.n_points, 2);
    if (!(g.n_points <= max_grid_points))
        throw RunParameterError("n_points", RunRule::count_bound,
                                "must be an integer <= 1000000: a longer sweep runs for days", g.n_points);
    for (const auto& [key, v] : {std::pair{"v_min", g.v_min}, std::pair{"v_max", g.v_max}}) validate_speed(key, v);
    if (!(g.v_max > g.v_min)) throw RunParameterError("v_max", RunRule::greater_than_v_min, g.v_max, g.v_min);
}

void validate_speed(const char* key, double v) {
    if (!(v > 0.0 && v <= std::numeric_limits<double>::max())) throw ParameterError(key, Rule::positive, v);
    if (!(v >= min_speed))
        throw ParameterError(key, Rule::bound, "must be >= 1e-100 m/s: below, E_in = m v0^2/2 leaves the range of doubles",
                             v);
}

// Operation order as velocity_grid in legacy_fortran/core/sweep.f90 (docs/model.md section 6.1).
double grid_velocity(const VelocityGrid& g, std::int64_t i) {
    if (g.spacing == GridSpacing::list) return g.velocities.at(static_cast<std::size_t>(i));
    const std::int64_t n = g.n_points;
    if (i == n - 1) return g.v_max;
    const double x = static_cast<double>(i), last = static_cast<double>(n - 1);
    if (g.spacing == GridSpacing::linear) return g.v_min + ((g.v_max - g.v_min) * x) / last;
    return g.v_min * std::pow(g.v_max / g.v_min, x / last);
}

std::vector<double> velocity_grid(const VelocityGrid& g) {
    if (g.spacing == GridSpacing::list) return g.velocities;
    std::vector<double> v(grid_size(g));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = grid_velocity(g, static_cast<std::int64_t>(i));
    return v;
}

namespace {

// The points of one thread. A thread never waits for room while it has impacts under way (the
// one it would wait for may be one of them): without room now, the point is kept for later,
// its lane ends, and the thread waits once all its lanes have ended.
void thread_in_lanes(const Material& mat, std::size_t n, const ReferenceOptions& options, const SweepTasks& tasks,
                     unsigned lanes, std::atomic<std::size_t>& next, const std::atomic<bool>& stopped) {
    std::optional<std::size_t> kept;
    const ImpactFeed feed{[&]() -> std::optional<std::size_t> {
                              if (stopped) return std::nullopt;
                              const std::size_t i = kept ? *kept : next.fetch_add(1);
                              kept.reset();
                              if (i >= n) return std::nullopt;
                              if (tasks.may_start && !tasks.may_start(i, false)) kept = i;
                              return kept ? std::nullopt : std::optional(i);
                          },
                          tasks.v0, tasks.done};
    do simulate_in_lanes(mat, options, lanes, feed);
    while (kept && !stopped && tasks.may_start(*kept, true));
}

}  // namespace

void sweep_in_lanes(const Material& mat, std::size_t n, const ReferenceOptions& options, unsigned jobs,
                    const SweepTasks& tasks, unsigned lanes) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stopped{false};
    const unsigned threads = resolve_jobs(jobs, n);
    parallel_for(threads, threads, [&](std::size_t) {
        try {
            thread_in_lanes(mat, n, options, tasks, lanes, next, stopped);
        } catch (...) {
            stopped = true;
            if (tasks.on_error) tasks.on_error();
            throw;
        }
    });
}

std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    const ReferenceOptions& options, unsigned jobs, const Progress& progress,
                                    unsigned lanes) {
    std::vector<ImpactReport> reports(v0s.size());
    std::size_t done = 0;
    std::mutex progress_mutex;
    const auto keep = [&](std::size_t i, ImpactReport&& r) {
        reports[i] = std::move(r);
        if (progress) {
            const std::lock_guard lock(progress_mutex);
            progress(++done, v0s.size());
        }
    };
    sweep_in_lanes(mat, v0s.size(), options, jobs, {[&](std::size_t i) { return v0s[i]; }, {}, keep, {}}, lanes);
    return reports;
}

namespace {

// The reports of a streamed sweep, handed on in grid order: a ring of `window` slots holds
// the ones finished ahead of an earlier one.
class OrderedHandOver {
public:
    OrderedHandOver(std::size_t n, std::size_t window, const ReportSink& sink, const Progress& progress)
        : n_(n), slots_(window), sink_(sink), progress_(progress) {}

    // Whether point i may start: at once, or (wait) once there is room; false when the sweep
    // has been stopped.
    bool room_for(std::size_t i, bool wait) {
        std::unique_lock lock(mutex_);
        const auto room = [&] { return !stopped_ && i < next_ + slots_.size(); };
        if (wait) room_.wait(lock, [&] { return stopped_ || room(); });
        return room();
    }

    void finished(std::size_t i, ImpactReport&& report) {
        const std::lock_guard lock(mutex_);
        if (stopped_) return;
        slots_[i % slots_.size()] = std::move(report);
        if (progress_) progress_(++done_, n_);
        try {
            while (next_ < n_) {
                std::optional<ImpactReport>& slot = slots_[next_ % slots_.size()];
                if (!slot) break;
                sink_(next_, *slot);
                slot.reset();
                ++next_;
            }
        } catch (...) {
            stop_locked();
            throw;
        }
        room_.notify_all();
    }

    void stop() {
        const std::lock_guard lock(mutex_);
        stop_locked();
    }

private:
    void stop_locked() {
        stopped_ = true;
        room_.notify_all();
    }
    const std::size_t n_;
    std::vector<std::optional<ImpactReport>> slots_;
    const ReportSink& sink_;
    const Progress& progress_;
    std::size_t next_ = 0, done_ = 0;
    bool stopped_ = false;
    std::mutex mutex_;
    std::condition_variable room_;
};

}  // namespace

void stream_sweep(const Material& mat, const VelocityGrid& grid, const ReferenceOptions& options,
                  unsigned jobs, const ReportSink& sink, const Progress& progress, unsigned lanes) {
    const std::size_t n = grid_size(grid);
    OrderedHandOver hand_over(n, sweep_window_per_job * resolve_jobs(jobs, n), sink, progress);
    const SweepTasks tasks{[&](std::size_t i) { return grid_velocity(grid, static_cast<std::int64_t>(i)); },
                           [&](std::size_t i, bool wait) { return hand_over.room_for(i, wait); },
                           [&](std::size_t i, ImpactReport&& r) { hand_over.finished(i, std::move(r)); },
                           [&] { hand_over.stop(); }};
    sweep_in_lanes(mat, n, options, jobs, tasks, lanes);
}

}  // namespace microimpact
