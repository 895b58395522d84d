// Measured COR data for `microimpact fit` (docs/formats.md, "COR data"): a CSV file with the
// columns v0 and cor (and optionally sigma), in any order, other columns ignored.
#pragma once

#include <string>
#include <string_view>

#include "microimpact/core/fit.hpp"

namespace microimpact {

// The largest data file read [bytes].
inline constexpr std::size_t max_cor_data_bytes = 16u << 20;

// Parse the data's text; `source` names the file in messages. Lines starting with `#` and
// blank lines are skipped; the first other line is the header. Throws InputError
// "SOURCE:LINE: COLUMN: what" for a missing or repeated column, a field that is not a
// number, a row with too few fields, no rows, or a value the fit refuses
// (validate_cor_data: v0 as the case's v0, cor in [0, 2], sigma >= 1e-100).
CorData parse_cor_data(std::string_view text, const std::string& source);

// s without its leading and trailing blanks (spaces, tabs), as the reader's fields; the
// command line's lists (--free KEY, KEY) too.
std::string_view trim_blanks(std::string_view s);

// Read and parse a data file (InputError naming it when it cannot be read).
CorData read_cor_data(const std::string& path);

}  // namespace microimpact
