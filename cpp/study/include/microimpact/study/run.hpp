// The use case run: one impact (head-on or oblique), checked, simulated, its trace streamed to
// a sink if wanted, and what it met that is not a result.
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <vector>
#include <string>

#include "microimpact/core/case.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/integrator.hpp"
#include "microimpact/core/oblique.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::study {

// The impact velocity: the one given (--v0, Python's v0), else the case's key v0; without
// either an InputError naming the argument and `source` (the case file; empty: "the case").
double impact_velocity(const Case& c, const std::optional<double>& given, const std::string& source,
                       const ArgumentNames& names);

// A trace is of the reference scheme: asked for with another integrator, an InputError naming
// the argument.
void trace_argument(bool trace, Integrator integrator, const ArgumentNames& names);

// An impact that ended unfinished (a warning: no COR within max_steps) or failed (a failure,
// docs/model.md section 4.3).
Diagnostics impact_diagnostics(const ImpactReport& r, const Case& c);

struct RunRequest {
    double v0 = 0.0;                 // [m/s]; with impact_angle the speed, else the normal speed
    std::string_view v0_key = "v0";  // where v0 came from, as a refusal names it (--v0 or v0)
    Integrator integrator = Integrator::reference;
    TraceSink* trace = nullptr;      // every step (reference scheme, head-on only), if wanted
    ArgumentNames names = {};        // the front end's names of the arguments integrator and trace
};

struct RunResult {
    ImpactReport report;                   // the normal motion (an oblique impact's too)
    std::optional<ObliqueReport> oblique;  // what an oblique case adds (docs/model.md section 13.4)
    Diagnostics diagnostics;               // the checks' warnings, then the impact's (impact_diagnostics)
};

// The checks of the impact (check_impact at the normal speed: ParameterError about the case;
// an oblique case with the adaptive scheme or a trace: InputError naming the argument), then
// `simulating` (may be empty), then the impact. work.stop raised before it starts: Stopped.
RunResult run(const Case& c, const Material& mat, const RunRequest& req, const Work& work = {},
              const std::function<void()>& simulating = {});

// Every step of a trace kept (Python's arrays, reproduce's figures), passed on to `next` too.
class TraceRows : public TraceSink {
public:
    explicit TraceRows(TraceSink* next = nullptr) : next_(next) {}
    void record(const TraceRow& row) override {
        rows.push_back(row);
        if (next_) next_->record(row);
    }
    std::vector<TraceRow> rows;

private:
    TraceSink* next_;
};

}  // namespace microimpact::study
