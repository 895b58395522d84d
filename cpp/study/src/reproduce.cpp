#include "microimpact/study/reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "microimpact/core/oblique.hpp"
#include "microimpact/core/parallel.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/study/check.hpp"
#include "microimpact/study/run.hpp"
#include "microimpact/study/sweep.hpp"

namespace microimpact::study {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void say(const ReproduceRequest& req, const CaseProgress& p) {
    if (req.progress) req.progress(p);
}

// A refusal of the case, named by its file.
template <typename F>
auto checked(const PaperCase& pc, F&& check) {
    try {
        return check();
    } catch (const ParameterError& e) {
        throw input_error(e, pc.source);
    }
}

// The single impacts of the thresholds table, none outside the case's physical range.
void impacts_at_table_velocities(const PaperCase& pc, PaperCurve& curve) {
    for (std::size_t i = 0; i < table_velocities.size(); ++i) {
        try {
            curve.at_table_velocities[i] = run(pc.c, pc.mat, {.v0 = table_velocities[i]}).report;
        } catch (const ParameterError&) {
            // A case of larger particles, say, refused there: no COR rather than a wrong one.
        }
    }
}

// The sweep (serial: the curves run side by side), the threshold search unless an impact
// failed, and the table's impacts.
PaperCurve paper_curve(const PaperCase& pc, const ReproduceRequest& req, const Work& work) {
    const auto start = std::chrono::steady_clock::now();
    say(req, {pc.name, CaseProgress::Stage::started});
    PaperCurve curve;
    curve.warnings = checked(pc, [&] { return check_sweep(pc.c, pc.mat); });
    const Work serial{1, [&](std::size_t done, std::size_t n) {
                          say(req, {pc.name, CaseProgress::Stage::impacts, done, n});
                      }, work.stop};
    const ReportSink keep = [&](std::size_t, const ImpactReport& r) { curve.grid.push_back(r); };
    const ThresholdsResult found = thresholds(pc.c, pc.mat, pc.c.grid, keep, serial, [&] {
        say(req, {pc.name, CaseProgress::Stage::searching});
    });
    curve.diagnostics = found.sweep.diagnostics;
    curve.failed_impact = found.sweep.tally.first_failed;
    curve.search_stopped_by = found.search_stopped_by;
    if (!found.thresholds) return curve;
    curve.thresholds = *found.thresholds;
    impacts_at_table_velocities(pc, curve);
    curve.seconds = seconds_since(start);
    say(req, {pc.name, CaseProgress::Stage::done, curve.grid.size(), curve.grid.size(), curve.seconds});
    return curve;
}

PaperTrajectory paper_trajectory(const PaperCase& pc, const ReproduceRequest& req, const Work& work) {
    const auto start = std::chrono::steady_clock::now();
    say(req, {pc.name, CaseProgress::Stage::started});
    if (!pc.c.v0)
        throw InputError(fmt::format("{}: v0: not set (a trajectory case needs its impact velocity)", pc.source));
    // A trajectory of the paper is a head-on impact (only run simulates oblique ones).
    checked(pc, [&] { refuse_oblique(pc.c.oblique); });
    PaperTrajectory traj;
    TraceRows rows;
    RunResult r = checked(pc, [&] { return run(pc.c, pc.mat, {.v0 = *pc.c.v0, .trace = &rows}, work); });
    traj.report = r.report;
    traj.rows = std::move(rows.rows);
    traj.diagnostics = std::move(r.diagnostics);
    traj.seconds = seconds_since(start);
    say(req, {pc.name, CaseProgress::Stage::done, 1, 1, traj.seconds, &traj.report});
    return traj;
}

// CASES/<prefix>*.toml, sorted by name.
std::vector<CaseFile> list_cases(const std::filesystem::path& dir, std::string_view prefix) {
    std::error_code ec;
    std::filesystem::directory_iterator it(dir, ec);
    if (ec) throw InputError(fmt::format("{}: cannot read the cases directory: {}", dir.string(), ec.message()));
    std::vector<CaseFile> files;
    for (const std::filesystem::directory_entry& e : it) {
        const std::string file = e.path().filename().string();
        if (file.starts_with(prefix) && e.path().extension() == ".toml")
            files.push_back({e.path().stem().string(), e.path()});
    }
    std::sort(files.begin(), files.end(), [](const CaseFile& a, const CaseFile& b) { return a.name < b.name; });
    return files;
}

}  // namespace

PaperCaseFiles paper_case_files(const std::filesystem::path& cases_dir) {
    PaperCaseFiles files{list_cases(cases_dir, "cor_"), list_cases(cases_dir, "traj_")};
    if (files.curves.empty() && files.trajectories.empty())
        throw InputError(fmt::format("{}: no cor_*.toml or traj_*.toml case files", cases_dir.string()));
    return files;
}

std::optional<TrajectoryStop> trajectory_stop(const PaperTrajectory& traj, const Case& c) {
    if (traj.report.outcome == Outcome::failed) return TrajectoryStop{true, failure_text(traj.report)};
    if (traj.report.outcome == Outcome::unfinished)
        return TrajectoryStop{false, unfinished_text(traj.report, c.reference.max_steps)};
    return std::nullopt;
}

ReproduceResult reproduce(const ReproduceRequest& req, const Work& work) {
    ReproduceResult result;
    result.curves.resize(req.curves.size());
    parallel_for(req.curves.size(), work.jobs,
                 [&](std::size_t i) { result.curves[i] = paper_curve(req.curves[i], req, work); });
    const bool stopped = std::any_of(result.curves.begin(), result.curves.end(), [](const PaperCurve& c) {
        return c.failed_impact || c.search_stopped_by;
    });
    if (stopped) return result;
    for (const PaperCase& pc : req.trajectories) result.trajectories.push_back(paper_trajectory(pc, req, work));
    return result;
}

}  // namespace microimpact::study
