// Velocity sweeps (docs/model.md section 6.1): the log-spaced grid and the COR curve over it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "microimpact/core/reference_integrator.hpp"

namespace microimpact {

// The case keys v_min, v_max [m/s] and n_points.
struct VelocityGrid {
    double v_min = 0.01;
    double v_max = 50.0;
    std::int64_t n_points = 120;
};

// The rules of docs/model.md section 1.4 for the grid; throws ParameterError.
inline constexpr std::int64_t max_grid_points = 1000000;
void validate_grid(const VelocityGrid& g);

// An impact velocity (v_min, v_max, v0): finite, > 0 and >= min_speed.
inline constexpr double min_speed = 1e-100;
void validate_speed(const char* key, double v);

// v_i = v_min (v_max/v_min)^(i/(n-1)), i = 0 .. n-1, both ends exact.
std::vector<double> velocity_grid(const VelocityGrid& g);
// The same v_i, one at a time (the same double as velocity_grid(g)[i]).
double grid_velocity(const VelocityGrid& g, std::int64_t i);

// Called after each finished impact with (done, total); may be empty.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// One reference impact per velocity, results in grid order. jobs = 0 means all cores.
std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    const ReferenceOptions& options = {}, unsigned jobs = 1,
                                    const Progress& progress = {});

// Receives the report of grid point i, in grid order (i = 0, 1, ...), one call at a time.
using ReportSink = std::function<void(std::size_t i, const ImpactReport& report)>;

// Reports finished ahead of an earlier one wait at most this many per worker thread.
inline constexpr std::size_t sweep_window_per_job = 64;

// The sweep over the grid, streamed: each report goes to `sink` as soon as it and every
// report before it are done, so the order, and the results, are the same for any jobs
// (0 = all cores). A worker does not start point i before point i - window has been handed
// on (window = sweep_window_per_job x threads), so at most `window` reports are held at any
// time, whatever the size of the grid. An exception of `sink` or of an impact stops the
// sweep (impacts under way finish, no new one starts) and is rethrown.
void stream_sweep(const Material& mat, const VelocityGrid& grid, const ReferenceOptions& options,
                  unsigned jobs, const ReportSink& sink, const Progress& progress = {});

}  // namespace microimpact
