// microimpact run: one impact, its report on stdout (readable or JSON), optionally the
// one-row impact table and the trace of every step.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "trace_output.hpp"
#include "microimpact/core/integrator.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/number_text.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/run.hpp"

namespace microimpact {
namespace {

struct RunOptions {
    CaseArguments input;
    std::string v0_text;
    CLI::Option* v0_option = nullptr;  // given or not
    std::string trace_path;
    std::string trace_every = "1";  // --trace-every
    std::string out_path;
    bool json = false;
    std::string integrator = "reference";
};

std::string value_or_na(const std::optional<double>& x, std::string_view unit) {
    return x ? fmt::format("{:.10g} {}", *x, unit) : std::string("n/a");
}

std::string real(double x, std::string_view unit) { return fmt::format("{:.10g} {}", x, unit); }

// One line of the readable report: name, value, note in columns, no trailing blanks.
std::string report_line(std::string_view name, const std::string& value, std::string_view note = {}) {
    // A value as wide as its column (two values of an oblique report) keeps a blank before the note.
    std::string text = fmt::format("  {:<24}{:<28}{}{}", name, value, value.size() >= 28 ? " " : "", note);
    while (text.back() == ' ') text.pop_back();
    return text + '\n';
}

std::string human_report(const ImpactReport& r, const std::string& case_path, std::string_view integrator) {
    std::string s;
    const auto line = [&](std::string_view name, const std::string& value, std::string_view note = {}) {
        s += report_line(name, value, note);
    };
    s += fmt::format("microimpact run: {} at v0 = {} m/s ({} integrator)\n", case_path, r.v0, integrator);
    line("outcome", std::string(to_string(r.outcome)));
    line("COR", r.cor ? fmt::format("{:.10g}", *r.cor) : "n/a", "|v_out| / v0");
    line("yielded", r.hist.yielded ? "yes" : "no", "h_U > h_Y was reached");
    line("h_U", real(r.hist.h_U, "m"), "largest overlap");
    line("F_U", real(r.hist.F_U, "N"), "repulsion at h_U");
    line("F_HA", real(r.hist.F_HA, "N"), "pull-off force at the stop");
    line("h_A", real(r.hist.h_A, "m"), "overlap where unloading reaches -F_HA");
    line("contact time", value_or_na(r.contact_time, "s"));
    line("steps", fmt::format("{}", r.steps));
    line("force evaluations", fmt::format("{}", r.force_evaluations));
    line("dt", r.dt > 0.0 ? real(r.dt, "s") : std::string("n/a"), r.dt > 0.0 ? "" : "adaptive step");
    s += "energy budget:\n";
    line("E_in", real(r.E_in, "J"), "m v0^2 / 2");
    line("E_out", value_or_na(r.E_out, "J"), "m v_out^2 / 2");
    line("W_damping", real(r.W_damping, "J"), "removed by the Tsuji damping");
    line("W_contact", value_or_na(r.W_contact, "J"), "E_in - E_out - W_damping");
    line("W_contact_closed_form", value_or_na(r.W_contact_closed_form, "J"), "W_plastic + W_adhesion");
    line("W_plastic", value_or_na(r.W_plastic, "J"), "repulsion hysteresis");
    line("W_adhesion", value_or_na(r.W_adhesion, "J"), "grown pull-off and tail");
    return s;
}

// What an oblique impact adds (docs/model.md section 13.4): the tangential motion, the
// spins, and the tangential energy budget per mechanism.
std::string oblique_report(const ObliqueReport& r) {
    const auto opt = [](const std::optional<double>& x, std::string_view unit) { return value_or_na(x, unit); };
    std::string s = "oblique impact (t along the incidence, spins about t x n, > 0 rolling forward):\n";
    s += report_line("v_n in", real(r.normal.v0, "m/s"), "normal speed of approach");
    s += report_line("v_t in / out", real(r.v_t_in, "m/s") + " / " + real(r.v_t_out, "m/s"), "centres, tangential");
    s += report_line("tangential COR", r.cor_t ? fmt::format("{:.10g}", *r.cor_t) : "n/a", "v_t_out / v_t_in");
    s += report_line("rebound angle", opt(r.rebound_angle, "deg"), "atan(v_t_out / v_n_out), from the normal");
    s += report_line("spin in / out", real(r.spin_in, "rad/s") + " / " + real(r.spin_out, "rad/s"));
    s += report_line("normal spin in / out", real(r.normal_spin_in, "rad/s") + " / " + real(r.normal_spin_out, "rad/s"));
    if (r.spin2_out) s += report_line("spin of body 2 out", real(*r.spin2_out, "rad/s"));
    s += "tangential energy budget:\n";
    s += report_line("E_in_t", real(r.E_in_t, "J"), "m v_t^2 / 2 + I w^2 / 2");
    s += report_line("E_out_t", real(r.E_out_t, "J"));
    s += report_line("W_t_damping", real(r.W.t_damping, "J"), "tangential dashpot");
    s += report_line("W_sliding", real(r.W.sliding, "J"), "Coulomb slider");
    s += report_line("W_t_spring", real(r.W.t_spring, "J"), "spring energy released by rescaling");
    s += report_line("W_rolling", real(r.W.rolling, "J"), "rolling resistance");
    s += report_line("W_twisting", real(r.W.twisting, "J"), "twisting resistance");
    s += report_line("W_stored", real(r.W_stored, "J"), "left in the springs at the stop");
    s += report_line("W_residual", real(r.W_residual, "J"), "E_in_t - E_out_t - the above: the scheme's error");
    return s;
}

// The impact velocity (--v0, else the case's v0) and the integrator, for study run.
study::RunRequest run_request(const RunOptions& o, const LoadedCase& lc) {
    study::RunRequest req;
    const bool given = o.v0_option->count() > 0;
    req.v0 = study::impact_velocity(lc.c, given ? std::optional(parse_v0(o.v0_text)) : std::nullopt, lc.path,
                                    flag_names);
    req.v0_key = given ? "--v0" : "v0";
    req.integrator = parse_integrator(o.integrator).value();  // CLI11 checked the name
    req.names = flag_names;
    return req;
}

void write_report_table(const RunOptions& o, const LoadedCase& lc, const ImpactReport& rep) {
    try {
        write_file_atomically(o.out_path, [&](std::ostream& out) {
            write_provenance(out, {"run", lc.path, lc.c, o.integrator, case_provenance(lc)}, lc.mat);
            out << "# integrator: " << o.integrator << '\n';
            write_impact_csv(out, {rep});
        });
    } catch (const OutputError&) {
        // As the Fortran does: no trace without its report. Only a plain file that this run
        // wrote is removed, never a device or a link.
        std::error_code ec;
        if (!o.trace_path.empty() &&
            std::filesystem::is_regular_file(std::filesystem::symlink_status(o.trace_path, ec)))
            std::filesystem::remove(o.trace_path, ec);
        throw;
    }
}

// The report on stdout: readable (an oblique impact's with its tangential part) or JSON.
std::string rendered(const RunOptions& o, const LoadedCase& lc, const study::RunResult& result) {
    const Provenance provenance{"run", lc.path, lc.c, o.integrator, case_provenance(lc)};
    if (result.oblique)
        return o.json ? oblique_json(*result.oblique, provenance) + "\n"
                      : human_report(result.report, lc.path, o.integrator) + oblique_report(*result.oblique);
    return o.json ? report_json(result.report, &provenance) + "\n" : human_report(result.report, lc.path, o.integrator);
}

int run_command(const RunOptions& o) {
    // The flags first: a bad flag is reported before any warning about the case.
    const Integrator integrator = parse_integrator(o.integrator).value();  // CLI11 checked the name
    study::trace_argument(!o.trace_path.empty(), integrator, flag_names);
    const std::int64_t trace_every = parse_trace_every(o.trace_every);
    const LoadedCase lc = load_case(o.input);
    std::vector<NamedFile> outputs;
    if (!o.trace_path.empty()) outputs.push_back({"--trace " + o.trace_path, o.trace_path});
    if (!o.out_path.empty()) outputs.push_back({"--out " + o.out_path, o.out_path});
    check_distinct_files(outputs, case_file_input(o.input.path));
    if (is_oblique(lc.c.oblique) && !o.out_path.empty())
        throw InputError("--out: not available for an oblique impact (use --json)");
    const study::RunRequest req = run_request(o, lc);
    const study::RunResult result =
        o.trace_path.empty() ? run_impact(lc, req) : run_with_trace(lc, req, o.trace_path, trace_every);
    // The warnings before the report they qualify; a failure (exit 3) after it, the last line.
    warn_diagnostics(lc, result.diagnostics);
    if (!o.out_path.empty()) write_report_table(o, lc, result.report);
    write_stdout(rendered(o, lc, result));
    fail_on_failure(lc, result.diagnostics);
    return 0;
}

}  // namespace

Command add_run_command(CLI::App& parent) {
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = parent.add_subcommand("run", "one impact: outcome, COR, contact history, energy budget");
    cmd->footer(help_footer(
        "The particle starts at overlap h = 0 moving inward at v0 [m/s] and is followed until it\n"
        "rebounds (free again, moving out), sticks, or runs out of max_steps (unfinished).\n"
        "Output: a readable report on stdout, n/a where a value is undefined; with --json one JSON\n"
        "object with the keys v0, cor, outcome, yielded, h_U, F_U, F_HA, h_A, contact_time, steps,\n"
        "E_in, E_out, W_damping, W_contact, W_contact_closed_form, W_plastic, W_adhesion (SI units,\n"
        "null where undefined). --out writes the same as a one-row impact table (CSV), --trace every\n"
        "step as step,t[s],h[m],v[m/s],F[N],F_d[N],branch (reference integrator only); with\n"
        "--trace-every N only every N-th step, step 0 and the last step. A trace expected above\n"
        "1 GB (2 Hertz contact times / dt steps, 140 bytes a row) is written after a warning.\n"
        "A case with impact_angle, tangential_velocity, spin, normal_spin, friction, rolling_* or\n"
        "twisting_marshall is an oblique impact (docs/model.md section 13): the report adds the\n"
        "tangential COR, the rebound angle, the spins and the tangential energy budget per\n"
        "mechanism (--json: v_t_in ... W_residual); reference integrator only, no --trace, no --out."));
    add_case_arguments(cmd, o->input);
    o->v0_option =
        cmd->add_option("--v0", o->v0_text,
                        "impact velocity [m/s], a number as in a case file (1, 0.5, 2.5e-1), finite and > 0 "
                        "(default: the case's v0)")
            ->type_name("V");
    CLI::Option* trace =
        cmd->add_option("--trace", o->trace_path, "write the trajectory, one CSV row per step")->type_name("FILE");
    cmd->add_option("--trace-every", o->trace_every,
                    "with --trace: write only every N-th step, plus step 0 and the\n"
                    "last step (1: every step)")
        ->type_name("N")
        ->needs(trace)
        ->capture_default_str();
    cmd->add_option("--out", o->out_path, "also write the one-row impact table (CSV)")->type_name("FILE");
    cmd->add_flag("--json", o->json, "print one JSON object instead of the readable report");
    cmd->add_option("--integrator", o->integrator,
                    "reference: fixed-step velocity Verlet, the same as the\n"
                    "Fortran to the bit (docs/model.md section 5); adaptive: GSL\n"
                    "Runge-Kutta with located branch switches (section 8)")
        ->check(CLI::IsMember({"reference", "adaptive"}))
        ->type_name("NAME")
        ->capture_default_str();
    return {cmd, [o] { return run_command(*o); }};
}

}  // namespace microimpact
