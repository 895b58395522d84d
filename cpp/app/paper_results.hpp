// What `reproduce` computes for each case of cases/: a COR curve with its thresholds and
// single impacts, or a trajectory with every step; and the summary tables over all curves.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/thresholds.hpp"

namespace microimpact {

// The thresholds table gives the COR of single impacts at exactly these velocities [m/s].
inline constexpr std::array<double, 3> table_velocities = {1.0, 10.0, 50.0};

struct CaseFile {
    std::string name;   // file name without .toml
    std::filesystem::path path;
};

struct Curve {
    CaseFile file;
    LoadedCase lc;
    std::vector<ImpactReport> grid;
    Thresholds thresholds;
    // Null where the velocity is outside the physical range of the case (check_velocity).
    std::array<std::optional<ImpactReport>, table_velocities.size()> at_table_velocities;
    std::vector<ImpactWarning> warnings = {};   // the summary of the sweep's, said once for all curves
};

struct Trajectory {
    CaseFile file;
    LoadedCase lc;
    ImpactReport report;
    std::vector<TraceRow> rows;
};

// OUT/thresholds.csv and OUT/thresholds.md: per curve v_c, v_Y and the COR at table_velocities.
void write_thresholds_summary_csv(std::ostream& out, const std::vector<Curve>& curves);
void write_thresholds_summary_md(std::ostream& out, const std::vector<Curve>& curves);

}  // namespace microimpact
