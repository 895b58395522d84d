// microimpact sweep: the COR curve over the case's velocity grid, as the impact table (CSV) or
// one JSON document, and optionally its figure.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

#include "case_figure.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

struct SweepOptions {
    CaseArguments input;
    std::string out_path;
    std::string v0_list;
    std::string plot;
    bool json = false;
    std::string jobs = "0";  // text: a value beyond 64 bits gets study's message
};

// What `sweep --plot` prints without --out, in place of the table: the table is long, the
// figure's numbers are beside it.
std::string plot_summary(const CasePlot& plot, const LoadedCase& lc, const std::vector<CorPoint>& points) {
    const std::filesystem::path stem = plot.image.parent_path() / plot.image.stem();
    return fmt::format("sweep of {}: {} impacts, v0 from {} to {} m/s\n"
                       "figure: {}, its numbers (v0, COR) in {}.csv, its gnuplot script in {}.gp\n"
                       "the whole table: give --out FILE\n",
                       lc.path, points.size(), points.front().v0, points.back().v0, plot.image.string(),
                       stem.string(), stem.string());
}

// The rows (or JSON reports) are written as the sweep hands them on, in grid order: nothing
// is kept but, with --plot, each point's v0 and COR, so a sweep of any size needs the memory
// of a few rows (core stream_sweep).
int sweep_command(const SweepOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    LoadedCase lc = load_case(o.input);
    if (!o.v0_list.empty()) use_velocity_list(lc, o.v0_list);
    const std::vector<double> v0s = prepare_sweep(lc);
    // With --plot the table goes to --out only; stdout, terminal or not, gets plot_summary.
    if (!o.plot.empty() && o.out_path.empty() && o.json)
        throw InputError("--json: with --plot the table goes only to --out FILE (stdout gets a summary): give --out");
    const std::optional<CasePlot> plot = o.plot.empty() ? std::nullopt : std::optional(prepare_plot(o.plot));
    check_distinct_files(command_outputs(o.out_path, plot, false), command_inputs(lc));
    const bool table_on_stdout = o.out_path.empty() && !plot;
    // Rows on a terminal would run through the live bar on the same terminal.
    const bool rows_on_terminal = table_on_stdout && ::isatty(STDOUT_FILENO) != 0;
    ProgressDisplay progress(!rows_on_terminal);
    study::SweepTally summary;
    std::vector<CorPoint> points;
    const Provenance provenance{"sweep", lc.path, lc.c, "reference", case_provenance(lc)};
    const auto keep_point = [&](const ImpactReport& r) {
        if (plot) points.push_back({r.v0, r.cor});
    };
    const std::string label = "sweep " + case_name(lc.path);
    const auto fill = [&](std::ostream& out) {
        points.clear();  // a retried fill starts over
        if (o.json) write_sweep_json_head(out, provenance, each_impact_warnings(lc.mat, v0s, lc.c.reference));
        else {
            write_provenance(out, provenance, lc.mat);
            write_impact_header(out);
        }
        summary = sweep_with_progress(lc, jobs, progress, label, [&](std::size_t i, const ImpactReport& r) {
            if (o.json) write_sweep_json_report(out, r, i);
            else write_impact_row(out, r);
            out.flush();  // seen by `tail -f` or a pipe as it comes
            keep_point(r);
        });
        if (o.json) write_sweep_json_tail(out, summary.points);
    };
    // With a figure, the table is published with it, once gnuplot has drawn it.
    std::optional<PreparedOutput> table;
    if (!o.out_path.empty())
        table.emplace(o.out_path, fill);
    else if (table_on_stdout)
        write_standard_output(fill);
    else
        summary = sweep_with_progress(lc, jobs, progress, label, [&](std::size_t, const ImpactReport& r) { keep_point(r); });
    if (plot) draw_case_figure(*plot, lc, "sweep", points, nullptr);
    if (table) table->publish();
    if (plot && o.out_path.empty()) write_stdout(plot_summary(*plot, lc, points));
    fail_on_numerical_failures(lc, summary);
    return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& parent) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* cmd = parent.add_subcommand("sweep", "the COR curve over the case's velocity grid (CSV or JSON)");
    cmd->footer(help_footer(
        "One reference impact per velocity of the grid [m/s] (case keys, docs/model.md section 6.1):\n"
        "n_points velocities from v_min to v_max, both ends included, log-spaced (grid = \"log\", the\n"
        "default) or evenly spaced (grid = \"linear\"); or the list velocities = [v1, v2, ...]; or,\n"
        "with --v0-list FILE, the velocities of FILE, one per line in m/s (# comments allowed),\n"
        "ascending, or the v0 column of a COR data file (a header naming it: v0 [m/s], V, v_i, ...;\n"
        "any order, sorted, repeats dropped with a note), which replace the case's grid.\n"
        "Output: CSV (docs/formats.md), comment lines with the case and its derived constants\n"
        "(E_star[Pa], k_H[N/m^1.5], ...), then the header v0[m/s],cor[-],outcome,yielded,h_U[m],...,\n"
        "W_adhesion[J] and one row per velocity; an empty field is null. --json: one JSON document\n"
        "{\"provenance\": {...}, \"warnings\": [...], \"reports\": [{...}, ...]}: every impact's warning\n"
        "(an overlap above 0.05 R, more than 1e7 steps; stderr gets their summary), then the members\n"
        "of `run --json` per velocity, null for a missing or non-finite number. The rows do not\n"
        "depend on --jobs; each is written (and flushed, to a pipe too) as soon as it and all before\n"
        "it are done, so memory does not grow with the grid.\n"
        "--plot FILE.png or FILE.svg: the COR curve drawn by gnuplot (exit status 1 without it),\n"
        "with STEM.csv (the plotted v0 [m/s] and COR [-], the table's numbers) and STEM.gp beside it;\n"
        "these and the --out file appear together once gnuplot has drawn, or none of them; without\n"
        "--out the table is not written and stdout gets a three-line summary instead (whether or\n"
        "not it is a terminal; --json then needs --out). Two outputs on one file, or an output on\n"
        "an input, are refused before the sweep.\n"
        "A progress bar goes to stderr when it is a terminal (and the rows do not go to the same\n"
        "terminal). A case that sticks at more than 3/4 of the grid velocities at which it yields\n"
        "gets one warning on stderr naming the keys to look at (docs/model.md section 6.3)."));
    add_case_arguments(cmd, o->input);
    cmd->add_option("--out", o->out_path, "write the CSV (or JSON) to FILE, whole or not at all (default: stdout)")
        ->type_name("FILE");
    cmd->add_flag("--json", o->json, "one JSON document instead of the CSV");
    cmd->add_option("--v0-list", o->v0_list, "the velocities of FILE [m/s], one per line or a data file's v0 column, instead of the case's grid")
        ->type_name("FILE");
    cmd->add_option("--plot", o->plot, "draw the COR curve into FILE.png or FILE.svg (gnuplot)")->type_name("FILE");
    cmd->add_option("--jobs", o->jobs, "worker threads, 0 = all cores")->type_name("N")->capture_default_str();
    return {cmd, [o] { return sweep_command(*o); }};
}

}  // namespace microimpact
