#include "reproduce.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fidelity_report.hpp"
#include "figure_scripts.hpp"
#include "gnuplot.hpp"
#include "microimpact/core/parallel.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/staged_directory.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/reproduce.hpp"
#include "paper_figures.hpp"
#include "paper_results.hpp"
#include "progress.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

// Each file read and validated (load_case), for study and for the outputs.
std::vector<LoadedCase> load_cases(const std::vector<CaseFile>& files, std::vector<study::PaperCase>& paper) {
    std::vector<LoadedCase> loaded;
    for (const CaseFile& f : files) {
        loaded.push_back(load_case({f.path.string()}));
        paper.push_back({f.name, loaded.back().path, loaded.back().c, loaded.back().mat});
    }
    return loaded;
}

// The progress lines of the cases: the live status, and one finished line per case.
void show(ProgressDisplay& progress, std::size_t total, const study::CaseProgress& p) {
    using Stage = study::CaseProgress::Stage;
    switch (p.stage) {
    case Stage::started: return progress.item_status(total, p.name + ": started");
    case Stage::impacts: return progress.item_status(total, fmt::format("{}: {}/{} impacts", p.name, p.done, p.total));
    case Stage::searching: return progress.item_status(total, p.name + ": threshold search");
    case Stage::done: break;
    }
    if (p.impact)
        progress.item_done(total, fmt::format("{}: 1 impact ({}), {} steps, {:.1f} s", p.name,
                                              to_string(p.impact->outcome), p.impact->steps, p.seconds));
    else
        progress.item_done(total, fmt::format("{}: {} impacts, {:.1f} s", p.name, p.total, p.seconds));
}

// A failed impact or a stopped threshold search of a curve, as sweep and thresholds end
// (exit 3, or 1 for an unfinished impact of the search); the first curve's in name order.
void fail_on_stopped_curves(const std::map<std::string, Curve>& curves) {
    for (const auto& [name, curve] : curves) {
        if (curve.failed_impact) fail_on_numerical_failures(curve.lc, {*curve.failed_impact});
        fail_on_search_stop(curve.lc, curve.search_stopped_by);
    }
}

// A failed trajectory (exit 3) or an unfinished one (exit 1, as an unfinished impact of a
// threshold search), the first in name order: the set is not written.
void fail_on_stopped_trajectories(const std::map<std::string, Trajectory>& trajectories) {
    for (const auto& [name, traj] : trajectories) {
        const std::optional<study::TrajectoryStop> stop = study::trajectory_stop(traj, traj.lc.c);
        if (!stop) continue;
        const std::string text = traj.lc.path + ": " + stop->text;
        if (stop->failed) throw NumericalFailure(text);
        throw std::runtime_error(text);
    }
}

void write_curve(const Curve& curve, const fs::path& curves_dir) {
    const LoadedCase& lc = curve.lc;
    write_file_atomically(curves_dir / (curve.file.name + ".csv"), [&](std::ostream& out) {
        write_provenance(out, {"reproduce", lc.path, lc.c}, lc.mat);
        write_impact_csv(out, curve.grid);
    });
    write_file_atomically(curves_dir / (curve.file.name + ".thresholds.csv"), [&](std::ostream& out) {
        write_provenance(out, {"reproduce", lc.path, lc.c}, lc.mat);
        write_thresholds_csv(out, curve.thresholds);
    });
}

void write_trajectory(const Trajectory& traj, const fs::path& traj_dir) {
    const LoadedCase& lc = traj.lc;
    write_file_atomically(traj_dir / (traj.file.name + ".trace.csv"), [&](std::ostream& out) {
        write_provenance(out, {"reproduce", lc.path, lc.c}, lc.mat);
        CsvTraceWriter writer(out);
        for (const TraceRow& row : traj.rows) writer.record(row);
    });
    write_file_atomically(traj_dir / (traj.file.name + ".csv"), [&](std::ostream& out) {
        write_provenance(out, {"reproduce", lc.path, lc.c}, lc.mat);
        write_impact_csv(out, {traj.report});
    });
}

// What study computed, by case name, with the loaded case the outputs name.
struct Computed {
    std::map<std::string, Curve> curves;
    std::map<std::string, Trajectory> trajectories;
};

Computed compute(const std::vector<CaseFile>& cor_files, const std::vector<CaseFile>& traj_files,
                 const ReproduceOptions& options, ProgressDisplay& progress) {
    study::ReproduceRequest req;
    const std::vector<LoadedCase> cor = load_cases(cor_files, req.curves);
    const std::vector<LoadedCase> traj = load_cases(traj_files, req.trajectories);
    const std::size_t total = cor_files.size() + traj_files.size();
    req.progress = [&](const study::CaseProgress& p) { show(progress, total, p); };
    study::ReproduceResult r = study::reproduce(req, {options.jobs});
    Computed computed;
    for (std::size_t i = 0; i < r.curves.size(); ++i)
        computed.curves.emplace(cor_files[i].name, Curve{{std::move(r.curves[i])}, cor_files[i], cor[i]});
    for (std::size_t i = 0; i < r.trajectories.size(); ++i)
        computed.trajectories.emplace(traj_files[i].name,
                                      Trajectory{{std::move(r.trajectories[i])}, traj_files[i], traj[i]});
    return computed;
}

// The curve whose sweep has the worst warning of the summary `worst`.
std::string curve_of(const std::map<std::string, Curve>& curves, const ImpactWarning& worst) {
    for (const auto& [name, curve] : curves)
        for (const ImpactWarning& w : curve.warnings)
            if (w.kind == worst.kind && w.v0 == worst.v0 && w.value == worst.value) return name;
    return "?";  // unreachable: the summary's worst is one curve's
}

// One warning of each kind for the whole command, not one per curve: how many impacts of all
// the sweeps, the worst of them and its curve.
void warn_about_sweeps(const std::map<std::string, Curve>& curves, const fs::path& cases_dir) {
    std::vector<ImpactWarning> summary;
    for (const auto& entry : curves) add_warnings(summary, entry.second.warnings);
    for (const ImpactWarning& w : summary)
        warn(cases_dir.string(), fmt::format("the sweeps of its {} cor_*.toml cases (the worst in {}): {}",
                                             curves.size(), curve_of(curves, w), warning_text(w)));
}

void write_summaries(const std::map<std::string, Curve>& curves, const fs::path& out_dir) {
    std::vector<Curve> ordered;
    for (const auto& entry : curves) ordered.push_back(entry.second);
    write_file_atomically(out_dir / "thresholds.csv",
                          [&](std::ostream& out) { write_thresholds_summary_csv(out, ordered); });
    write_file_atomically(out_dir / "thresholds.md",
                          [&](std::ostream& out) { write_thresholds_summary_md(out, ordered); });
}

// The tables of every curve and trajectory (a failed curve or a failed or unfinished
// trajectory ends the command first), and the warnings they met: the checks' and each
// sweep's tally (unfinished impacts, sticks after yield), as `sweep` says them.
void write_tables(const Computed& computed, const fs::path& cases_dir, const fs::path& staged) {
    fail_on_stopped_curves(computed.curves);
    fail_on_stopped_trajectories(computed.trajectories);
    warn_about_sweeps(computed.curves, cases_dir);
    for (const auto& [name, curve] : computed.curves) warn_diagnostics(curve.lc, curve.diagnostics);
    for (const auto& [name, traj] : computed.trajectories) warn_diagnostics(traj.lc, traj.diagnostics);
    for (const auto& [name, curve] : computed.curves) write_curve(curve, staged / "curves");
    for (const auto& [name, traj] : computed.trajectories) write_trajectory(traj, staged / "trajectories");
    write_summaries(computed.curves, staged);
}

}  // namespace

void reproduce(const ReproduceOptions& options) {
    const fs::path cases_dir = options.cases_dir.empty() ? fs::path(MICROIMPACT_DEFAULT_CASES_DIR) : options.cases_dir;
    const fs::path out_dir = options.out_dir.empty() ? fs::path(default_output_dir) : options.out_dir;
    const study::PaperCaseFiles files = study::paper_case_files(cases_dir);
    const std::vector<CaseFile>& cor_files = files.curves;
    const std::vector<CaseFile>& traj_files = files.trajectories;
    // Before an expensive run, not after it.
    const fs::path gnuplot = options.figures ? require_gnuplot() : fs::path();

    const bool one_at_a_time = resolve_jobs(options.jobs, cor_files.size()) == 1;
    ProgressDisplay progress(options.progress, one_at_a_time);
    // DIR's new set, made complete beside it before it takes DIR's place. A report is always a
    // member: an old one is not carried into a set it was not made from.
    StagedDirectory set(out_dir, {"curves", "trajectories", "figures", "thresholds.csv", "thresholds.md", "report"});
    const fs::path staged = set.path();
    const fs::path figures_dir = staged / "figures";
    set.within([&] {
        for (const fs::path& d : {staged / "curves", staged / "trajectories", figures_dir}) make_output_directory(d);
        const Computed computed = compute(cor_files, traj_files, options, progress);
        write_tables(computed, cases_dir, staged);
        const std::vector<std::string> drawn =
            write_paper_figures(computed.curves, computed.trajectories, cases_dir, figures_dir);
        if (options.figures) draw_figures(gnuplot, figures_dir, drawn, options.jobs, options.progress);
        if (options.report) {
            write_fidelity_report({computed.curves, computed.trajectories, staged, options.fortran, options.figures,
                                   options.jobs});
            if (options.progress) std::cerr << "report: the Fortran reference run and compared\n";
        }
    });
    set.publish();
}

}  // namespace microimpact
