// microimpact sweep: the COR curve over the case's velocity grid, as the impact table (CSV).
#include <memory>
#include <string>

#include <unistd.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

struct SweepOptions {
    std::string case_path;
    std::string out_path;
    long long jobs = 0;
};

// The rows are written as the sweep hands them on, in grid order: nothing is kept, so a sweep
// of any size needs the memory of a few rows (core stream_sweep).
int sweep_command(const SweepOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    const LoadedCase lc = load_case(o.case_path);
    prepare_sweep(lc);
    // Rows on a terminal would run through the live bar on the same terminal.
    const bool rows_on_terminal = o.out_path.empty() && ::isatty(STDOUT_FILENO) != 0;
    ProgressDisplay progress(!rows_on_terminal);
    SweepSummary summary;
    const auto fill = [&](std::ostream& out) {
        write_provenance(out, {"sweep", o.case_path, lc.c}, lc.mat);
        write_impact_header(out);
        summary = sweep_with_progress(lc, jobs, progress, "sweep " + case_name(o.case_path),
                                      [&](std::size_t, const ImpactReport& r) { write_impact_row(out, r); });
    };
    if (!o.out_path.empty())
        write_file_atomically(o.out_path, fill);
    else
        write_standard_output(fill);
    fail_on_numerical_failures(lc, summary);
    return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& parent) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* cmd = parent.add_subcommand("sweep", "the COR curve over the case's velocity grid (CSV)");
    cmd->footer(help_footer(
        "One reference impact per velocity of the grid: n_points velocities log-spaced from v_min\n"
        "to v_max [m/s], both ends included (case keys). Output: CSV (docs/formats.md), comment\n"
        "lines with the case and its derived constants (E_star[Pa], k_H[N/m^1.5], ...), then the\n"
        "header v0[m/s],cor[-],outcome,yielded,h_U[m],...,W_adhesion[J] and one row per velocity;\n"
        "an empty field is null. The rows do not depend on --jobs; each is written as soon as it and\n"
        "all before it are done, so memory does not grow with n_points. A progress bar goes to\n"
        "stderr when it is a terminal (and the rows do not go to the same terminal)."));
    cmd->add_option("CASE", o->case_path, "case file")->required()->type_name("FILE");
    cmd->add_option("--out", o->out_path, "write the CSV to FILE, whole or not at all (default: stdout)")
        ->type_name("FILE");
    cmd->add_option("--jobs", o->jobs, "worker threads, 0 = all cores")->type_name("N")->capture_default_str();
    return {cmd, [o] { return sweep_command(*o); }};
}

}  // namespace microimpact
