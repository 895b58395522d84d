// The use case reproduce: every COR curve of the paper with its thresholds and the single
// impacts of the thresholds table, and every trajectory with its steps. Writing them (tables,
// figures, the fidelity report) is the front end's.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::study {

// The thresholds table gives the COR of single impacts at exactly these velocities [m/s].
inline constexpr std::array<double, 3> table_velocities = {1.0, 10.0, 50.0};

// A case file of a cases directory: its name (the file's, without .toml) and its path.
struct CaseFile {
    std::string name;
    std::filesystem::path path;
};

// CASES/cor_*.toml (the curves) and CASES/traj_*.toml (the trajectories), each sorted by name:
// the one list of both front ends. An InputError naming CASES when it cannot be read or has
// neither.
struct PaperCaseFiles {
    std::vector<CaseFile> curves, trajectories;
};
PaperCaseFiles paper_case_files(const std::filesystem::path& cases_dir);

// A case of cases/: its name (the file's, without .toml), its file as messages name it.
struct PaperCase {
    std::string name;
    std::string source;
    Case c;
    Material mat;
};

struct PaperCurve {
    std::vector<ImpactReport> grid;   // one reference impact per velocity of the case's grid
    Thresholds thresholds;            // none found after a failed impact (see failed_impact)
    // Null where the velocity is outside the physical range of the case (check_velocity).
    std::array<std::optional<ImpactReport>, table_velocities.size()> at_table_velocities;
    std::vector<ImpactWarning> warnings = {};   // the sweep's checks, said once for all curves
    Diagnostics diagnostics = {};               // the sweep's (study tally_diagnostics)
    std::optional<ImpactReport> failed_impact;  // the first failed of the grid: no thresholds then
    std::optional<ImpactReport> search_stopped_by;  // the impact that ended the threshold search
    double seconds = 0.0;                       // its wall-clock time
};

struct PaperTrajectory {
    ImpactReport report;              // the reference impact at the case's v0
    std::vector<TraceRow> rows;       // every step of it
    Diagnostics diagnostics;          // its checks' warnings and the impact's (study run)
    double seconds = 0.0;
};

// What reproduce is doing, case by case (from worker threads): a case started, `done` of
// `total` impacts of its sweep, its threshold search, a case done (`seconds` set, and a
// trajectory's `impact`).
struct CaseProgress {
    enum class Stage { started, impacts, searching, done };
    const std::string& name;
    Stage stage;
    std::size_t done = 0, total = 0;
    double seconds = 0.0;
    const ImpactReport* impact = nullptr;
};

struct ReproduceRequest {
    std::vector<PaperCase> curves;        // cases/cor_*.toml
    std::vector<PaperCase> trajectories;  // cases/traj_*.toml
    std::function<void(const CaseProgress&)> progress = {};  // may be empty
};

struct ReproduceResult {
    std::vector<PaperCurve> curves;              // in the order of the request
    std::vector<PaperTrajectory> trajectories;   // none when a curve failed or its search stopped
};

// A trajectory that failed or ended unfinished is one impact and no result: both front ends
// stop on it (the command line with exit 3 or 1, Python with NumericalFailure or RuntimeError).
struct TrajectoryStop {
    bool failed;       // else unfinished
    std::string text;  // failure_text, or unfinished_text naming max_steps
};
std::optional<TrajectoryStop> trajectory_stop(const PaperTrajectory& traj, const Case& c);

// The curves side by side (work.jobs of them at once, each sweep and search serial inside,
// identical to a serial run), then the trajectories. A refusal of a case is an InputError
// naming its source.
ReproduceResult reproduce(const ReproduceRequest& req, const Work& work);

}  // namespace microimpact::study
