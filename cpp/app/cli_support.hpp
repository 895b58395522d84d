// What the subcommands of `microimpact` share: loading a case, flags, standard output, help.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/kernels/material.hpp"
#include "progress.hpp"

#ifndef MICROIMPACT_VERSION
#define MICROIMPACT_VERSION "unknown"
#endif
#ifndef MICROIMPACT_DEFAULT_CASES_DIR
#define MICROIMPACT_DEFAULT_CASES_DIR "cases"
#endif

namespace microimpact {

// `microimpact reproduce` writes here unless told otherwise (scripts/reproduce.sh too).
inline constexpr const char* default_output_dir = "results";

// A case file, validated, with its derived constants.
struct LoadedCase {
    std::string path;
    Case c;
    Material mat;
};

// Read, validate and derive; every problem is an InputError naming the file.
LoadedCase load_case(const std::string& path);

// A sweep or a threshold search: the case, checked up to its fastest impact (v_max).
LoadedCase load_case_for_sweep(const std::string& path);

// The physical-range guard of docs/model.md section 1.4 as an InputError naming the file.
void check_velocity_of(const LoadedCase& lc, double v0, std::string_view key);

// The sweep over the case's grid with a progress bar named `label`, each report handed to
// `sink` in grid order as soon as it is ready (core stream_sweep: nothing is kept here);
// warns on stderr about unfinished impacts.
void sweep_with_progress(const LoadedCase& lc, unsigned jobs, ProgressDisplay& progress, const std::string& label,
                         const ReportSink& sink);

// --v0 as the Fortran reads V0: a finite number > 0, reported with the text as given.
double parse_v0(const std::string& text);

// --jobs: 0 = all cores, at most max_jobs.
unsigned parse_jobs(long long jobs);

// Standard output is an output like any other: a failed write is an OutputError.
void write_stdout(const std::string& text);

// A message on one line (newlines become blanks, trailing blanks go).
std::string one_line(std::string text);

// The file name without directory and extension.
std::string case_name(const std::string& path);

// Exit status, units and documentation, at the end of every help text.
std::string help_footer(std::string_view details);

}  // namespace microimpact
