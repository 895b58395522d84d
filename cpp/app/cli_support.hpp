// What the subcommands of `microimpact` share: loading a case, flags, standard output, help.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/study/run.hpp"
#include "microimpact/study/study.hpp"
#include "microimpact/study/sweep.hpp"
#include "progress.hpp"

#include <CLI/CLI.hpp>

#ifndef MICROIMPACT_VERSION
#define MICROIMPACT_VERSION "unknown"
#endif
#ifndef MICROIMPACT_DEFAULT_CASES_DIR
#define MICROIMPACT_DEFAULT_CASES_DIR "cases"
#endif

namespace microimpact {

// `microimpact reproduce` writes here unless told otherwise (scripts/reproduce.sh too).
inline constexpr const char* default_output_dir = "results";

// A result that is a numerical failure (docs/model.md section 4.3): the command wrote what it
// could, marked, and exits with status 3.
class NumericalFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
inline constexpr int exit_numerical_failure = 3;
// A fit whose solver stopped before it converged: the best point found is reported, not an
// optimum (docs/model.md section 12.3).
inline constexpr int exit_not_converged = 4;

// The command line names an argument as its flag: --jobs.
inline constexpr study::ArgumentNames flag_names{"--"};
using study::one_line;

// A case file, validated, with its derived constants.
struct LoadedCase {
    std::string path;           // as messages name it: <stdin> for `-`
    Case c;
    Material mat;
    std::string v0_list = {};   // the file whose velocities replaced the case's grid (--v0-list), if any
    std::vector<CaseSetting> sets = {};  // the values given by --set, in order
    std::vector<CaseSetting> settings = {};  // every value, the file's with the sets in their place (fit's fitted.toml)
    std::string file = {};      // CASE as given (- for standard input)
};

// CASE and --set KEY=VALUE (repeatable), the arguments of every command that reads a case.
struct CaseArguments {
    std::string path;
    std::vector<std::string> sets = {};
};
void add_case_arguments(CLI::App* cmd, CaseArguments& args, const std::string& what = "case file");

// Read (`-`: standard input), apply the --set values as lines of the file, validate and derive;
// every problem is an InputError naming the file or the --set. The note on a default mass with
// another radius goes to stderr.
LoadedCase load_case(const CaseArguments& args);

// A case with oblique impact keys refused by a command that simulates head-on impacts only.
void refuse_oblique_case(const LoadedCase& lc);

// One impact (study run): its refusals (the physical-range guard and the scheme's limits,
// docs/model.md sections 1.4 and 5.2) as InputErrors naming the file or the --set; its
// warnings are the result's diagnostics. `simulating` as study run's.
study::RunResult run_impact(const LoadedCase& lc, const study::RunRequest& req,
                            const std::function<void()>& simulating = {});

// `microimpact check` (study check_case): a refusal as an InputError naming the file, the
// warnings on stderr (also those found before a refusal).
void check_case(const LoadedCase& lc);

// --v0-list FILE: the velocities of FILE (io/velocity_list.hpp) replace the case's grid, checked
// as the key velocities is, and by the guard at the largest, the messages naming FILE:LINE.
void use_velocity_list(LoadedCase& lc, const std::string& path);

// What the provenance adds for --set and --v0-list: `# set: --set KEY=VALUE ...`, "set":
// ["KEY=VALUE", ...]; `# v0_list: FILE`, "v0_list": FILE (nothing without them); then `more`.
std::vector<ProvenanceItem> case_provenance(const LoadedCase& lc, std::vector<ProvenanceItem> more = {});

// The velocities of a sweep or threshold search, checked the same way at every one of them
// (the guard at the largest, v_max or the list's last); each kind of warning once, a summary
// (core sweep_warnings), on stderr.
std::vector<double> prepare_sweep(const LoadedCase& lc);

// The sweep over the case's grid (checked by prepare_sweep; study sweep) with a progress bar
// named `label`, each report handed to `sink` in grid order as soon as it is ready (nothing is
// kept here); its diagnostics (unfinished and failed impacts, the stick warning) on stderr.
study::SweepTally sweep_with_progress(const LoadedCase& lc, unsigned jobs, ProgressDisplay& progress,
                                      const std::string& label, const ReportSink& sink);

// Study's diagnostics (warnings and failures alike) on stderr as warnings about `path`.
void warn(const std::string& path, const study::Diagnostics& found);

// The impact that stopped a threshold search (if any): a NumericalFailure when it failed,
// else (unfinished, exit 1) a runtime_error, its message naming the case.
void fail_on_search_stop(const LoadedCase& lc, const std::optional<ImpactReport>& stopped_by);

// Study's warnings (not its failures) on stderr; a NumericalFailure for its first failure
// (after the outputs are written); both, in this order.
void warn_diagnostics(const LoadedCase& lc, const study::Diagnostics& found);
void fail_on_failure(const LoadedCase& lc, const study::Diagnostics& found);
void report_diagnostics(const LoadedCase& lc, const study::Diagnostics& found);

// Throws NumericalFailure when a report failed (after the outputs are written).
void fail_on_numerical_failures(const LoadedCase& lc, const std::vector<ImpactReport>& reports);
void fail_on_numerical_failures(const LoadedCase& lc, const study::SweepTally& tally);

// "microimpact: warning: PATH: TEXT" (and note) on stderr.
void warn(const std::string& path, const std::string& text);
void note(const std::string& path, const std::string& text);

// --v0 as the Fortran reads V0: a number of the case-file language (number_value); its range
// is study's (check_impact).
double parse_v0(const std::string& text);

// An integer flag's text as study takes it: its value, or, when it is no integer of 64 bits,
// the text (an integer's digits as they are, other text in quotes) for study's message.
study::GivenInteger integer_text(const std::string& text);

// --jobs: 0 = all cores, at most study's max_jobs.
unsigned parse_jobs(const std::string& jobs);

// A directory for outputs, created with its parents if needed; an OutputError otherwise.
void make_output_directory(const std::filesystem::path& dir);

// A file a command reads or writes, as the messages name it ("--out a.csv", "the case file
// x.toml"), and its path.
struct NamedFile {
    std::string what;
    std::filesystem::path path;
};

// The case file among a command's inputs (none for standard input), for check_distinct_files.
std::vector<NamedFile> case_file_input(const std::string& path);

// Before any work: an InputError when two outputs are one file or an output is an input, as
// the file system decides it (output_path.hpp: after `.`, `..` and links, the same inode
// where a file exists). Outputs written in place (a device, /dev/stdout) replace nothing.
void check_distinct_files(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs);

// The files `names` that a command writes into the directory `dir` (--out DIR), as NamedFiles.
std::vector<NamedFile> directory_outputs(const std::string& dir, const std::vector<std::string>& names);

// Standard output is an output like any other: a failed write is an OutputError.
void write_stdout(const std::string& text);

// The file name without directory and extension.
std::string case_name(const std::string& path);

// Exit status, units and documentation, at the end of every help text.
std::string help_footer(std::string_view details);

}  // namespace microimpact
