// The trajectory of `microimpact run --trace FILE [--trace-every N]` (docs/formats.md): every
// N-th step, plus step 0 and the last step, written whole or not at all; a warning on stderr
// first when the trace is expected to exceed trace_warning_bytes.
#pragma once

#include <cstdint>
#include <string>

#include "cli_support.hpp"
#include "microimpact/study/run.hpp"

namespace microimpact {

inline constexpr double trace_warning_bytes = 1e9;
// The length of a trace row, step,t,h,v,F,F_d,branch: 5 reals of 24 characters, the step, the
// separators and the branch.
inline constexpr double trace_row_bytes = 140.0;

// The expected size of the trace: 2 t_H / dt steps (t_H the Hertz contact time; the impacts
// of the paper's cases take 1.4 to 8 t_H / dt steps: loading, adhesive unloading and the
// tail), at most max_steps, every `every`-th of them and two more, trace_row_bytes each.
struct TraceEstimate {
    double steps;
    double bytes;
};
TraceEstimate expected_trace_size(const LoadedCase& lc, double v0, std::int64_t every);

// --trace-every: an integer >= 1, or an InputError.
std::int64_t parse_trace_every(const std::string& every);

// The impact of `req` (study run_impact), its trace written to `path`: the header and the size
// warning once the checks have passed, then the rows.
study::RunResult run_with_trace(const LoadedCase& lc, study::RunRequest req, const std::string& path,
                                std::int64_t every);

}  // namespace microimpact
