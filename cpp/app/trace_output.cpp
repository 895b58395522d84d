#include "trace_output.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/number_text.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

// Passes on every `every`-th step and step 0 to the sink given by pass_to (the file's
// writer, made once the checks have passed); the last step, known only at the end, is kept
// until finish().
class ThinnedTrace : public TraceSink {
public:
    explicit ThinnedTrace(std::int64_t every) : every_(every) {}
    void pass_to(TraceSink& next) { next_ = &next; }
    void record(const TraceRow& row) override {
        if (row.step % every_ == 0) {
            next_->record(row);
            held_.reset();
        } else {
            held_ = row;
        }
    }
    void finish() {
        if (held_) next_->record(*held_);
        held_.reset();
    }
private:
    TraceSink* next_ = nullptr;
    std::int64_t every_;
    std::optional<TraceRow> held_;
};

void warn_if_large(const LoadedCase& lc, double v0, std::int64_t every) {
    const TraceEstimate e = expected_trace_size(lc, v0, every);
    if (e.bytes <= trace_warning_bytes) return;
    const double enough = std::ceil(e.steps * trace_row_bytes / trace_warning_bytes);
    std::cerr << fmt::format(
        "microimpact: warning: --trace: about {:.1f} GB expected ({:.3g} steps: 2 Hertz contact times / dt, "
        "{:.0f} bytes a row); --trace-every {:.0f} keeps it under 1 GB\n",
        e.bytes / 1e9, e.steps, trace_row_bytes, enough);
}

}  // namespace

std::int64_t parse_trace_every(const std::string& every) {
    return study::integer_argument(integer_text(every), 1, std::numeric_limits<std::int64_t>::max(), "--trace-every");
}

TraceEstimate expected_trace_size(const LoadedCase& lc, double v0, std::int64_t every) {
    const double dt = time_step(lc.mat, v0, lc.c.reference);
    const double steps = std::min(2.0 * hertz_contact_time(lc.mat, v0) / dt,
                                  static_cast<double>(lc.c.reference.max_steps));
    return {steps, (steps / static_cast<double>(every) + 2.0) * trace_row_bytes};
}

study::RunResult run_with_trace(const LoadedCase& lc, study::RunRequest req, const std::string& path,
                                std::int64_t every) {
    study::RunResult result;
    write_file_atomically(path, [&](std::ostream& out) {
        std::optional<CsvTraceWriter> writer;
        ThinnedTrace thinned(every);
        req.trace = &thinned;
        result = run_impact(lc, req, [&] {
            warn_if_large(lc, req.v0, every);
            write_provenance(out, {"run (trace)", lc.path, lc.c}, lc.mat);
            out << "# v0[m/s] = " << format_real(req.v0) << '\n';
            if (every > 1) out << "# trace_every = " << every << " (every " << every << "-th step, step 0 and the last)\n";
            thinned.pass_to(writer.emplace(out));
        });
        thinned.finish();
    });
    return result;
}

}  // namespace microimpact
