// The main job: every curve, trajectory, threshold table and figure of the paper.
//   OUT/curves/<case>.csv, <case>.thresholds.csv     every cases/cor_*.toml
//   OUT/trajectories/<case>.trace.csv, <case>.csv    every cases/traj_*.toml (at its v0)
//   OUT/thresholds.csv, OUT/thresholds.md            per curve: v_c, v_Y, COR at 1/10/50 m/s
//   OUT/figures/<fig>.csv (+ .marks.csv), <fig>.gp   the numbers of each figure and its script
//   OUT/figures/<fig>.png, <fig>.svg                 drawn by gnuplot unless figures = false
//   OUT/report/index.html                            the fidelity report when report = true
//                                                    (fidelity_report.hpp)
#pragma once

#include <filesystem>

namespace microimpact {

struct ReproduceOptions {
    std::filesystem::path cases_dir;    // cases/*.toml; empty = the repository's cases/
    std::filesystem::path out_dir;      // everything is written below it
    unsigned jobs = 0;                  // 0 = all cores
    bool figures = true;                // run gnuplot (PNG and SVG); the figures' CSVs and
                                        // scripts are written either way
    bool report = false;                // OUT/report: the Fortran run on the same decks, compared
    std::filesystem::path fortran;      // the Fortran program of the report; empty = beside this one
    bool progress = true;               // progress on stderr: a live line on a terminal,
                                        // one line per curve otherwise
};

// Throws InputError / OutputError / std::runtime_error with a one-line message.
void reproduce(const ReproduceOptions& options);

}  // namespace microimpact
