// The pre-run checks of an impact and of a sweep (docs/model.md sections 1.4 and 5.2) and the
// use case check: everything run, sweep and thresholds refuse before simulating. A refusal is
// the core's ParameterError about the case (the front end names where the key came from); the
// warnings come back as the core's ImpactWarnings (their text: io warning_text).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::study {

// One impact at v0 (given by `key`): a speed (core validate_speed), then at its normal speed
// (v0 itself for a head-on impact) the physical-range guard and the scheme's limits.
std::vector<ImpactWarning> check_impact(const Case& c, const Material& mat, double v0, std::string_view key);

// The name of a grid's largest velocity, its last: v_max, or velocities[N] for a list.
std::string last_velocity_key(const VelocityGrid& grid, std::size_t n);

// A sweep (a COR curve is of head-on impacts: an oblique case is refused) at the velocities
// v0s, the guard at the largest, the last, named `key`; each kind of warning once, a summary.
std::vector<ImpactWarning> check_sweep(const Case& c, const Material& mat, const std::vector<double>& v0s,
                                       std::string_view key);
// The same over the case's own grid (v0s: its velocities, if wanted).
std::vector<ImpactWarning> check_sweep(const Case& c, const Material& mat, std::vector<double>* v0s = nullptr);
// The same at velocities given one by one (Python's v0=[...]): each by the rule of the key v0
// and the guard.
std::vector<ImpactWarning> check_sweep_at(const Case& c, const Material& mat, const std::vector<double>& v0s);

// The use case check: a sweep over the grid (not for an oblique case, which is for run only)
// and, with a v0 key, an impact at its normal speed, as run makes it. The warnings go to
// `found`; those found before a refusal stay there.
void check_case(const Case& c, const Material& mat, Diagnostics& found);

}  // namespace microimpact::study
