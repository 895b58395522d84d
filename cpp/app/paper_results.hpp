// What `reproduce` computes for each case of cases/: a COR curve with its thresholds and
// single impacts, or a trajectory with every step; and the summary tables over all curves.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "microimpact/study/reproduce.hpp"

namespace microimpact {

using study::table_velocities;

using study::CaseFile;

// What study computed for a case (study reproduce), with its file and the loaded case.
struct Curve : study::PaperCurve {
    CaseFile file;
    LoadedCase lc;
};

struct Trajectory : study::PaperTrajectory {
    CaseFile file;
    LoadedCase lc;
};

// OUT/thresholds.csv and OUT/thresholds.md: per curve v_c, v_Y and the COR at table_velocities.
void write_thresholds_summary_csv(std::ostream& out, const std::vector<Curve>& curves);
void write_thresholds_summary_md(std::ostream& out, const std::vector<Curve>& curves);

}  // namespace microimpact
