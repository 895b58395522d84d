#include "microimpact/study/run.hpp"

#include <fmt/format.h>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/study/check.hpp"

namespace microimpact::study {

double impact_velocity(const Case& c, const std::optional<double>& given, const std::string& source,
                       const ArgumentNames& names) {
    if (given) return *given;
    if (!c.v0)
        throw InputError(fmt::format("{}: not given, and {} has no v0 key", names.name("v0"),
                                     source.empty() ? "the case" : source));
    return *c.v0;
}

void trace_argument(bool trace, Integrator integrator, const ArgumentNames& names) {
    if (trace && integrator != Integrator::reference)
        throw InputError(fmt::format("{}: only available with {} reference (the trace is of the fixed-step scheme)",
                                     names.name("trace"), names.name("integrator")));
}

Diagnostics impact_diagnostics(const ImpactReport& r, const Case& c) {
    if (r.outcome == Outcome::unfinished) return {{Diagnostic::Kind::warning, unfinished_text(r, c.reference.max_steps)}};
    if (r.outcome == Outcome::failed) return {{Diagnostic::Kind::failure, failure_text(r)}};
    return {};
}

namespace {

// What an oblique impact does not take (docs/model.md section 13.4).
void refuse_oblique_arguments(const RunRequest& req) {
    if (req.integrator != Integrator::reference)
        throw InputError(req.names.name("integrator") + ": an oblique impact has the reference scheme only");
    if (req.trace) throw InputError(req.names.name("trace") + ": not available for an oblique impact");
}

}  // namespace

RunResult run(const Case& c, const Material& mat, const RunRequest& req, const Work& work,
              const std::function<void()>& simulating) {
    const bool oblique = is_oblique(c.oblique);
    if (oblique) refuse_oblique_arguments(req);
    RunResult result;
    // The normal speed is what the contact sees (v0 itself for a head-on impact).
    add_warnings(result.diagnostics, check_impact(c, mat, incident_velocity(c.oblique, req.v0).v_n, req.v0_key));
    if (simulating) simulating();
    if (work.stop && work.stop->load()) throw Stopped();
    if (oblique) {
        result.oblique = simulate_oblique_impact(c, mat, req.v0);
        result.report = result.oblique->normal;
    } else if (req.trace) {
        result.report = simulate_impact(mat, req.v0, c.reference, req.trace);
    } else {
        result.report = simulate_with(req.integrator, mat, req.v0, c.reference);
    }
    const Diagnostics met = impact_diagnostics(result.report, c);
    result.diagnostics.insert(result.diagnostics.end(), met.begin(), met.end());
    return result;
}

}  // namespace microimpact::study
