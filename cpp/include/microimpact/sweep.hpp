// Velocity sweeps (MODEL.md section 6): the log-spaced grid and the COR curve over it.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "microimpact/impact.hpp"

namespace microimpact {

// v_i = v_min (v_max/v_min)^(i/(n-1)), i = 0 .. n-1, both ends exact.
std::vector<double> velocity_grid(double v_min, double v_max, std::int64_t n);

// Called after each finished impact with (done, total); may be empty.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// One reference impact per velocity, results in grid order. jobs = 0 means all cores.
std::vector<ImpactReport> run_sweep(const Material& mat, const std::vector<double>& v0s,
                                    unsigned jobs = 1, const Progress& progress = {});

}  // namespace microimpact
