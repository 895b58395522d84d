// microimpact thresholds: every critical sticking velocity and the yield velocity of a case.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

struct ThresholdsOptions {
    std::string case_path;
    std::string out_path;
    bool json = false;
    long long jobs = 0;
};

std::string yield_text(const Thresholds& th, const LoadedCase& lc) {
    if (lc.mat.elastic) return "n/a (purely elastic: no yield_strength)";
    if (!th.yield_velocity) return "none (never yields on the grid)";
    if (*th.yield_velocity == 0.0) return "0 m/s (yields at any velocity)";
    return fmt::format("{:.10g} m/s", *th.yield_velocity);
}

std::string human_thresholds(const Thresholds& th, const LoadedCase& lc) {
    std::string s = fmt::format("thresholds of {}: {} velocities from {} to {} m/s, located to {:g} relative\n",
                                lc.path, lc.c.grid.n_points, lc.c.grid.v_min, lc.c.grid.v_max, threshold_epsrel);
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

int thresholds_command(const ThresholdsOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    const LoadedCase lc = load_case(o.case_path);
    prepare_sweep(lc);
    ProgressDisplay progress;
    const std::string label = "thresholds " + case_name(o.case_path);
    // What the search needs of each point, 16 bytes, not its report.
    std::vector<GridPoint> points;
    points.reserve(static_cast<std::size_t>(lc.c.grid.n_points));
    const SweepSummary summary = sweep_with_progress(
        lc, jobs, progress, label, [&](std::size_t, const ImpactReport& r) { points.push_back(grid_point(r)); });
    // A threshold never rests on a failed impact (docs/model.md section 6.2).
    fail_on_numerical_failures(lc, summary);
    progress.status(label + ": locating the thresholds by bisection ...");
    const Thresholds th = locate_thresholds(lc, points);
    progress.finish();

    const Provenance provenance{"thresholds", o.case_path, lc.c};
    if (o.out_path.empty()) {
        write_stdout(o.json ? thresholds_json(th, &provenance) + "\n" : human_thresholds(th, lc));
        return 0;
    }
    write_file_atomically(o.out_path, [&](std::ostream& out) {
        if (o.json) {
            out << thresholds_json(th, &provenance) << '\n';
            return;
        }
        write_provenance(out, provenance, lc.mat);
        write_thresholds_csv(out, th);
    });
    return 0;
}

}  // namespace

Command add_thresholds_command(CLI::App& parent) {
    auto o = std::make_shared<ThresholdsOptions>();
    CLI::App* cmd = parent.add_subcommand("thresholds", "critical sticking velocities and the yield velocity");
    cmd->footer(help_footer(
        "Runs the sweep, then locates every change between stick and rebound and the yield velocity\n"
        "v_Y [m/s] by GSL bisection to 1e-6 relative (docs/model.md section 6). v_Y = 0: it yields at\n"
        "any velocity; no v_Y: it never yields on the grid. A sticking velocity that coincides with the\n"
        "yield (the pull-off jump of the \"tomas\" law) is reported at v_Y and flagged.\n"
        "Output: a readable table on stdout; --json: one JSON object {sticking_velocities, yield_velocity,\n"
        "sticking}; --out FILE: the CSV table kind,v0[m/s],coincides_with_yield,from,to (or the JSON,\n"
        "with --json) written to FILE instead."));
    cmd->add_option("CASE", o->case_path, "case file")->required()->type_name("FILE");
    cmd->add_flag("--json", o->json, "JSON instead of the table");
    cmd->add_option("--out", o->out_path, "write to FILE (CSV, or JSON with --json)")->type_name("FILE");
    cmd->add_option("--jobs", o->jobs, "worker threads of the sweep, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();
    return {cmd, [o] { return thresholds_command(*o); }};
}

}  // namespace microimpact
