// The Python module's side of study's checks (cpp/study: the same calls as the command line's):
// a refusal is a ValueError in the command line's words, a warning a Notice.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "py_case.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/integrator.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::python {

// Python names an argument as it is: jobs, samples, vary.
inline constexpr study::ArgumentNames argument_names{""};

// Study's diagnostics as Notices about the case.
void add_notices(const PyCase& pc, const study::Diagnostics& found, Notices& notices);

// The warnings of a sweep's checks as Notices about the case.
void add_warnings(const PyCase& pc, const std::vector<ImpactWarning>& warnings, Notices& notices);

// None, or (kind, text) of what stopped a threshold search: "failure" (a failed impact of the
// sweep or of the search) where the command line exits 3, "unfinished" where it exits 1.
py::object search_error(const PyCase& pc, const std::optional<ImpactReport>& first_failed,
                        const std::optional<ImpactReport>& search_stopped_by);

// The velocities of a sweep: the case's grid (study check_sweep), or the given ones (study
// check_sweep_at); its warnings appended to `notices`.
std::vector<double> prepare_sweep(const PyCase& pc, const std::optional<std::vector<double>>& v0s, Notices& notices);

// What `microimpact check` checks (study check_case).
Notices check_case(const PyCase& pc);

// "reference" or "adaptive": study's rule and words.
Integrator integrator_argument(const std::string& name);

// A Python int as study takes an integer argument (its digits when beyond 64 bits).
study::GivenInteger given_integer(const py::int_& n);

// jobs: study's rule (0, all cores, to max_jobs).
unsigned parse_jobs(const py::int_& jobs);

}  // namespace microimpact::python
