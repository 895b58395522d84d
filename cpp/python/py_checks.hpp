// The checks the command line makes before it simulates (cpp/app/cli_support.cpp:
// prepare_impact, prepare_sweep, parse_jobs), with the same rules of the core and the same
// words: a refusal is a ValueError, a warning a Notice.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "py_case.hpp"
#include "microimpact/core/integrator.hpp"

namespace microimpact::python {

// One impact at v0 (the argument or the key v0): the key's rule, the overlap guard and the
// scheme's limits (docs/model.md sections 1.4, 5.2); its warnings appended to `notices`.
void prepare_impact(const PyCase& pc, double v0, Notices& notices);

// The velocities of a sweep: the case's grid (guard at v_max), or the given ones (each by
// the rule of the key v0 and the guard); checked at every one, each kind of warning once.
std::vector<double> prepare_sweep(const PyCase& pc, const std::optional<std::vector<double>>& v0s, Notices& notices);

// "reference" or "adaptive".
Integrator integrator_argument(const std::string& name);

// jobs: 0 (all cores) to the command line's bound of --jobs.
unsigned parse_jobs(long long jobs);

}  // namespace microimpact::python
