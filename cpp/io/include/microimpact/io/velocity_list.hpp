// A file of impact velocities (`sweep` and `thresholds --v0-list FILE`, docs/formats.md): the
// grid of a sweep given as a file instead of the case's velocities key.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace microimpact {

// A list file is at most this large (a million lines of long numbers with comments).
inline constexpr std::size_t max_velocity_list_bytes = std::size_t{64} << 20;

struct VelocityList {
    std::vector<double> velocities;   // [m/s], ascending
    std::vector<std::size_t> lines;   // the line of each, from 1
    std::size_t duplicates = 0;       // repeats of a data file's velocities, dropped
};

// One velocity per line, a number of the case-file language (120, 0.6e-6, ...) in m/s; blank
// lines and `#` comments are skipped. Or a data file (its first line not a comment starts with
// a letter: a header, io/cor_data.hpp): the column naming v0 (v0 [m/s], V, v_i, ...), in any
// order, sorted, each velocity once (`duplicates` counts the others). Checked by the rules of the case key velocities
// (docs/model.md section 1.4): "PATH: must hold at least 2 velocities (got N)", or
// "PATH:LINE: v0: must be greater than the velocity before it (got X <= Y)" and the like.
// Throws InputError.
VelocityList read_velocity_list(const std::string& path);

}  // namespace microimpact
