// The main job: every curve, trajectory, threshold table and figure of CURVES.md.
#pragma once

#include <filesystem>

namespace microimpact {

struct ReproduceOptions {
    std::filesystem::path cases_dir;    // cases/*.toml
    std::filesystem::path out_dir;      // everything is written below it
    unsigned jobs = 0;                  // 0 = all cores
    bool figures = true;                // run gnuplot (PNG and SVG) after the numbers
    bool progress = true;               // progress on stderr when it is a terminal
};

// Throws InputError / OutputError / std::runtime_error with a one-line message.
void reproduce(const ReproduceOptions& options);

}  // namespace microimpact
