// The reference scheme of MODEL.md section 5: fixed-step velocity Verlet, operation for
// operation the same as legacy_fortran/src/impact.f90, so that both agree to the bit.
#pragma once

#include <cstdint>

#include "microimpact/impact.hpp"

namespace microimpact {

// dt = min(t_H / n_hertz, a0 / (n_gap v0)), t_H the Hertz contact duration (Johnson modulus).
double time_step(const Material& mat, double v0);

// t_H = 2.868 (m^2 / (R Ej^2 v0))^(1/5).
double hertz_contact_time(const Material& mat, double v0);

// One step of a trajectory dump: n = 0 is the initial state.
struct TraceRow {
    std::int64_t step;
    double t, h, v, F, F_d;
    Branch branch;
};

// Receives every step; a plain interface so that the hot loop pays one null test without it.
class TraceSink {
public:
    virtual ~TraceSink() = default;
    virtual void record(const TraceRow& row) = 0;
};

ImpactReport simulate_impact(const Material& mat, double v0, TraceSink* trace = nullptr);

}  // namespace microimpact
