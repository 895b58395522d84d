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

// Called after each finished impact with (done, total); may be empty.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// One reference impact per velocity, results in grid order. jobs = 0 means all cores.
std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    const ReferenceOptions& options = {}, unsigned jobs = 1,
                                    const Progress& progress = {});

}  // namespace microimpact
