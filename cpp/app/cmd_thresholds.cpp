// microimpact thresholds: every critical sticking velocity and the yield velocity of a case.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "case_figure.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

struct ThresholdsOptions {
    CaseArguments input;
    std::string out_path;
    std::string v0_list;
    std::string plot;
    bool json = false;
    std::string jobs = "0";  // text: a value beyond 64 bits gets study's message
};

std::string yield_text(const Thresholds& th, const LoadedCase& lc) {
    if (lc.mat.elastic) return "n/a (purely elastic: no yield_strength)";
    if (!th.yield_velocity) return "none (never yields on the grid)";
    if (*th.yield_velocity == 0.0) return "0 m/s (yields at any velocity)";
    return fmt::format("{:.10g} m/s", *th.yield_velocity);
}

std::string human_thresholds(const Thresholds& th, const LoadedCase& lc) {
    const std::vector<double> v = velocity_grid(lc.c.grid);
    const std::string grid = lc.v0_list.empty() ? fmt::format("{} grid", to_string(lc.c.grid.spacing))
                                                : "list of " + lc.v0_list;
    std::string s = fmt::format("thresholds of {}: {} velocities from {} to {} m/s ({}), located to {:g} relative\n",
                                lc.path, v.size(), v.front(), v.back(), grid, threshold_epsrel);
    s += fmt::format("yield velocity v_Y: {}\n", yield_text(th, lc));
    if (th.sticking.empty()) return s + "critical sticking velocities: none on the grid\n";
    s += "critical sticking velocities:\n";
    s += fmt::format("  {:<20}{:<10}{:<10}{}\n", "v0 [m/s]", "below", "above", "note");
    for (const StickingVelocity& sv : th.sticking) {
        std::string row = fmt::format("  {:<20.10g}{:<10}{:<10}{}", sv.v0, to_string(sv.below), to_string(sv.above),
                                      sv.coincides_with_yield ? "coincides with the yield (reported at v_Y)" : "");
        while (row.back() == ' ') row.pop_back();
        s += row + '\n';
    }
    return s;
}

// On stdout, or --out filled and returned to be published with the figure.
std::optional<PreparedOutput> write_thresholds(const ThresholdsOptions& o, const LoadedCase& lc, const Thresholds& th,
                                               const std::vector<ImpactWarning>& warnings) {
    const Provenance provenance{"thresholds", lc.path, lc.c, "reference", case_provenance(lc)};
    if (o.out_path.empty()) {
        write_stdout(o.json ? thresholds_json(th, warnings, &provenance) + "\n" : human_thresholds(th, lc));
        return std::nullopt;
    }
    return PreparedOutput(o.out_path, [&](std::ostream& out) {
        if (o.json) {
            out << thresholds_json(th, warnings, &provenance) << '\n';
            return;
        }
        write_provenance(out, provenance, lc.mat);
        write_thresholds_csv(out, th);
    });
}

int thresholds_command(const ThresholdsOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    LoadedCase lc = load_case(o.input);
    if (!o.v0_list.empty()) use_velocity_list(lc, o.v0_list);
    const std::vector<double> v0s = prepare_sweep(lc);
    const std::optional<CasePlot> plot = o.plot.empty() ? std::nullopt : std::optional(prepare_plot(o.plot));
    check_distinct_files(command_outputs(o.out_path, plot, true), command_inputs(lc));
    ProgressDisplay progress;
    const std::string label = "thresholds " + case_name(lc.path);
    std::vector<CorPoint> cor;  // for a figure
    const auto keep_cor = [&](std::size_t, const ImpactReport& rep) {
        if (plot) cor.push_back({rep.v0, rep.cor});
    };
    const auto bar = [&](std::size_t done, std::size_t total) { progress.bar(label, done, total); };
    const study::ThresholdsResult r = study::thresholds(lc.c, lc.mat, lc.c.grid, keep_cor, {jobs, bar}, [&] {
        progress.status(label + ": locating the thresholds ...");
    });
    progress.finish();
    warn(lc.path, r.sweep.diagnostics);
    fail_on_numerical_failures(lc, r.sweep.tally);  // a threshold never rests on a failed impact
    fail_on_search_stop(lc, r.search_stopped_by);
    const Thresholds& th = *r.thresholds;
    std::optional<PreparedOutput> table = write_thresholds(
        o, lc, th, o.json ? each_impact_warnings(lc.mat, v0s, lc.c.reference) : std::vector<ImpactWarning>{});
    if (plot) draw_case_figure(*plot, lc, "thresholds", cor, &th);
    if (table) table->publish();
    return 0;
}

}  // namespace

Command add_thresholds_command(CLI::App& parent) {
    auto o = std::make_shared<ThresholdsOptions>();
    CLI::App* cmd = parent.add_subcommand("thresholds", "critical sticking velocities and the yield velocity");
    cmd->footer(help_footer(
        "Runs the sweep, then locates every change between stick and rebound and the yield velocity\n"
        "v_Y [m/s] to 1e-6 relative: from the grid's brackets by false position on the continued COR\n"
        "and on the largest overlap (docs/model.md section 6.2). v_Y = 0: it yields at any velocity;\n"
        "no v_Y: it never yields on the grid. A sticking velocity that coincides with the\n"
        "yield (the pull-off jump of the \"tomas\" law) is reported at v_Y and flagged.\n"
        "The grid is the case's (log, linear or the list velocities, docs/model.md section 6.1) or,\n"
        "with --v0-list FILE, the velocities of FILE [m/s], one per line, ascending, or the v0 column\n"
        "of a COR data file (a header naming it: v0 [m/s], V, v_i, ...; any order, sorted, repeats\n"
        "dropped with a note); any grid will do: thresholds are bracketed by neighbouring points.\n"
        "Output: a readable table on stdout; --json: one JSON object {sticking_velocities, yield_velocity,\n"
        "sticking, impacts (how many the search ran, the sweep's not counted), warnings (every\n"
        "impact's: an overlap above 0.05 R, more than 1e7 steps; stderr\n"
        "gets their summary), provenance}; --out FILE: the CSV table\n"
        "kind,v0[m/s],coincides_with_yield,from,to (or the JSON, with --json) written to FILE\n"
        "instead. --plot FILE.png or FILE.svg: the COR curve drawn by\n"
        "gnuplot (exit status 1 without it) with v_Y (dotted line) and every v_c (triangle) marked,\n"
        "and beside it STEM.csv (v0 [m/s], COR [-]), STEM.marks.csv (the thresholds) and STEM.gp.\n"
        "A case that sticks at more than 3/4 of the grid velocities at which it yields gets one\n"
        "warning on stderr naming the keys to look at (docs/model.md section 6.3)."));
    add_case_arguments(cmd, o->input);
    cmd->add_flag("--json", o->json, "JSON instead of the table");
    cmd->add_option("--out", o->out_path, "write to FILE (CSV, or JSON with --json)")->type_name("FILE");
    cmd->add_option("--v0-list", o->v0_list, "the velocities of FILE [m/s], one per line or a data file's v0 column, instead of the case's grid")
        ->type_name("FILE");
    cmd->add_option("--plot", o->plot, "draw the COR curve and its thresholds into FILE.png or FILE.svg (gnuplot)")
        ->type_name("FILE");
    cmd->add_option("--jobs", o->jobs, "worker threads of the sweep, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();
    return {cmd, [o] { return thresholds_command(*o); }};
}

}  // namespace microimpact
