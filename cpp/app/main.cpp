// microimpact: the command line of the C++ port (run, sweep, thresholds, reproduce).
// Exit status: 0 success; 2 bad input or unwritable output (one line on stderr); 1 any
// other failure. Never an uncaught exception.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include "microimpact/adaptive_integrator.hpp"
#include "microimpact/case.hpp"
#include "microimpact/material.hpp"
#include "microimpact/output.hpp"
#include "microimpact/reference_integrator.hpp"
#include "microimpact/reproduce.hpp"
#include "microimpact/sweep.hpp"
#include "microimpact/thresholds.hpp"

#ifndef MICROIMPACT_VERSION
#define MICROIMPACT_VERSION "unknown"
#endif
#ifndef MICROIMPACT_DEFAULT_CASES_DIR
#define MICROIMPACT_DEFAULT_CASES_DIR "cases"
#endif

namespace mi = microimpact;

namespace {

// The jobs flag: 0 = all cores; a bound keeps a typo from starting a million threads.
constexpr long long max_jobs = 1024;

struct RunOptions {
    std::string case_path;
    std::optional<std::string> v0_text;  // absent: the case's v0
    std::string trace_path;
    std::string out_path;
    bool json = false;
    std::string integrator = "reference";
};

struct SweepOptions {
    std::string case_path;
    std::string out_path;
    long long jobs = 0;
};

struct ThresholdsOptions {
    std::string case_path;
    std::string out_path;
    bool json = false;
    long long jobs = 0;
};

struct ReproduceFlags {
    std::string out_dir = "microimpact-output";
    std::string cases_dir = MICROIMPACT_DEFAULT_CASES_DIR;
    long long jobs = 0;
    bool no_figures = false;
};

std::string one_line(std::string text) {
    for (char& ch : text)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

// --v0 as the Fortran reads V0: a finite number > 0, reported with the text as given.
double parse_v0(const std::string& text) {
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || end != s.data() + s.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range))
        throw mi::InputError(fmt::format("--v0: not a number: \"{}\"", text));
    if (ec == std::errc::result_out_of_range || !(v > 0.0 && std::isfinite(v)))
        throw mi::InputError(fmt::format("--v0: must be a finite number > 0 (got \"{}\")", text));
    return v;
}

unsigned parse_jobs(long long jobs) {
    if (jobs < 0 || jobs > max_jobs)
        throw mi::InputError(
            fmt::format("--jobs: must be an integer from 0 (all cores) to {} (got {})", max_jobs, jobs));
    return static_cast<unsigned>(jobs);
}

// Standard output is an output like any other: a failed write is an error, not silence.
void write_stdout(const std::string& text) {
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout)
        throw mi::OutputError(fmt::format("standard output: cannot write: {}",
                                          errno != 0 ? std::strerror(errno) : "write failed"));
}

// `# microimpact <subcommand>`, `# case: <path>` and the derived constants.
void write_provenance(std::ostream& out, std::string_view subcommand, const std::string& case_path,
                      const mi::Material& mat) {
    out << "# microimpact " << subcommand << '\n' << "# case: " << case_path << '\n';
    mi::write_material_comments(out, mat);
}

// A progress bar on stderr, only when stderr is a terminal: `sweep cor_x: [#####.....] 60/120`.
class ProgressBar {
public:
    explicit ProgressBar(std::string label)
        : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;
    ~ProgressBar() { finish(); }

    void operator()(std::size_t done, std::size_t total) {
        if (!enabled_ || total == 0) return;
        // Redraw once per percent, not once per impact.
        const std::size_t percent = done * 100 / total;
        if (drawn_ && percent == last_percent_ && done != total) return;
        last_percent_ = percent;
        constexpr std::size_t width = 40;
        const std::size_t filled = done * width / total;
        std::cerr << '\r' << label_ << ": [" << std::string(filled, '#') << std::string(width - filled, '.')
                  << "] " << done << '/' << total << std::flush;
        drawn_ = true;
    }
    void message(std::string_view text) {
        if (!enabled_) return;
        finish();
        std::cerr << label_ << ": " << text << std::flush;
        drawn_ = true;
    }
    void finish() {
        if (drawn_) std::cerr << '\n' << std::flush;
        drawn_ = false;
    }

private:
    std::string label_;
    bool enabled_;
    bool drawn_ = false;
    std::size_t last_percent_ = 0;
};

std::string case_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

struct LoadedCase {
    mi::Case c;
    mi::Material mat;
};

LoadedCase load(const std::string& path) {
    mi::Case c = mi::read_case_file(path);
    mi::Material mat = mi::derive_material(c, path);
    return {c, mat};
}

// A sweep or a threshold search: the case, checked up to its fastest impact.
LoadedCase load_for_sweep(const std::string& path) {
    LoadedCase lc = load(path);
    mi::check_velocity(lc.mat, lc.c.v_max, path, "v_max");
    return lc;
}

std::vector<mi::ImpactReport> sweep_reports(const LoadedCase& lc, unsigned jobs, ProgressBar& bar) {
    const std::vector<double> v0s = mi::velocity_grid(lc.c.v_min, lc.c.v_max, lc.c.n_points);
    auto reports =
        mi::run_sweep(lc.mat, v0s, jobs, [&](std::size_t done, std::size_t total) { bar(done, total); });
    bar.finish();
    // Unfinished impacts have no COR and are skipped by the threshold search: say so.
    const auto unfinished = std::count_if(reports.begin(), reports.end(), [](const mi::ImpactReport& r) {
        return r.outcome == mi::Outcome::unfinished;
    });
    if (unfinished > 0)
        std::cerr << fmt::format("microimpact: warning: {} of {} impacts unfinished within max_steps = {}\n",
                                 unfinished, reports.size(), lc.c.max_steps);
    return reports;
}

// ---- run ------------------------------------------------------------------------------

std::string value_or_na(const std::optional<double>& x, std::string_view unit) {
    return x ? fmt::format("{:.10g} {}", *x, unit) : std::string("n/a");
}

std::string human_report(const mi::ImpactReport& r, const std::string& case_path,
                         std::string_view integrator) {
    std::string s;
    const auto line = [&](std::string_view name, const std::string& value, std::string_view note = {}) {
        std::string text = fmt::format("  {:<24}{:<28}{}", name, value, note);
        while (text.back() == ' ') text.pop_back();
        s += text + '\n';
    };
    const auto real = [](double x, std::string_view unit) { return fmt::format("{:.10g} {}", x, unit); };
    s += fmt::format("microimpact run: {} at v0 = {} m/s ({} integrator)\n", case_path, r.v0, integrator);
    line("outcome", std::string(mi::to_string(r.outcome)));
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

int run_command(const RunOptions& o) {
    const LoadedCase lc = load(o.case_path);
    double v0 = 0.0;
    if (o.v0_text)
        v0 = parse_v0(*o.v0_text);
    else if (lc.c.v0)
        v0 = *lc.c.v0;
    else
        throw mi::InputError(fmt::format("--v0: not given, and {} has no v0 key", o.case_path));
    mi::check_velocity(lc.mat, v0, o.case_path, o.v0_text ? "--v0" : "v0");
    const bool adaptive = o.integrator == "adaptive";
    if (adaptive && !o.trace_path.empty())
        throw mi::InputError("--trace: only available with --integrator reference");

    mi::ImpactReport rep;
    if (adaptive) {
        rep = mi::simulate_impact_adaptive(lc.mat, v0);
    } else if (!o.trace_path.empty()) {
        mi::write_file_atomically(o.trace_path, [&](std::ostream& out) {
            write_provenance(out, "run (trace)", o.case_path, lc.mat);
            out << "# v0[m/s] = " << mi::format_real(v0) << '\n';
            mi::CsvTraceWriter writer(out);
            rep = mi::simulate_impact(lc.mat, v0, &writer);
        });
    } else {
        rep = mi::simulate_impact(lc.mat, v0);
    }

    if (!o.out_path.empty()) {
        try {
            mi::write_file_atomically(o.out_path, [&](std::ostream& out) {
                write_provenance(out, "run", o.case_path, lc.mat);
                out << "# integrator: " << o.integrator << '\n';
                mi::write_impact_csv(out, {rep});
            });
        } catch (const mi::OutputError&) {
            // As the Fortran does: no trace without its report. Only a plain file that this
            // run wrote is removed, never a device or a link.
            std::error_code ec;
            if (!o.trace_path.empty() &&
                std::filesystem::is_regular_file(std::filesystem::symlink_status(o.trace_path, ec)))
                std::filesystem::remove(o.trace_path, ec);
            throw;
        }
    }
    write_stdout(o.json ? mi::report_json(rep) + "\n" : human_report(rep, o.case_path, o.integrator));
    return 0;
}

// ---- sweep ----------------------------------------------------------------------------

int sweep_command(const SweepOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    const LoadedCase lc = load_for_sweep(o.case_path);
    ProgressBar bar("sweep " + case_name(o.case_path));
    const std::vector<mi::ImpactReport> reports = sweep_reports(lc, jobs, bar);
    const auto fill = [&](std::ostream& out) {
        write_provenance(out, "sweep", o.case_path, lc.mat);
        mi::write_impact_csv(out, reports);
    };
    if (!o.out_path.empty()) {
        mi::write_file_atomically(o.out_path, fill);
    } else {
        std::ostringstream text;
        fill(text);
        write_stdout(text.str());
    }
    return 0;
}

// ---- thresholds -----------------------------------------------------------------------

std::string human_thresholds(const mi::Thresholds& th, const LoadedCase& lc, const std::string& case_path) {
    std::string s =
        fmt::format("thresholds of {}: {} velocities from {} to {} m/s, located to {:g} relative\n",
                    case_path, lc.c.n_points, lc.c.v_min, lc.c.v_max, mi::threshold_epsrel);
    std::string yield;
    if (lc.mat.elastic)
        yield = "n/a (purely elastic: no yield_strength)";
    else if (!th.yield_velocity)
        yield = "none (never yields on the grid)";
    else if (*th.yield_velocity == 0.0)
        yield = "0 m/s (yields at any velocity)";
    else
        yield = fmt::format("{:.10g} m/s", *th.yield_velocity);
    s += fmt::format("yield velocity v_Y: {}\n", yield);
    if (th.sticking.empty()) return s + "critical sticking velocities: none on the grid\n";
    s += "critical sticking velocities:\n";
    s += fmt::format("  {:<20}{:<10}{:<10}{}\n", "v0 [m/s]", "below", "above", "note");
    for (const mi::StickingVelocity& sv : th.sticking) {
        std::string row =
            fmt::format("  {:<20.10g}{:<10}{:<10}{}", sv.v0, mi::to_string(sv.below), mi::to_string(sv.above),
                        sv.coincides_with_yield ? "coincides with the yield (reported at v_Y)" : "");
        while (row.back() == ' ') row.pop_back();
        s += row + '\n';
    }
    return s;
}

int thresholds_command(const ThresholdsOptions& o) {
    const unsigned jobs = parse_jobs(o.jobs);
    const LoadedCase lc = load_for_sweep(o.case_path);
    ProgressBar bar("thresholds " + case_name(o.case_path));
    const std::vector<mi::ImpactReport> reports = sweep_reports(lc, jobs, bar);
    bar.message("locating the thresholds by bisection ...");
    const mi::Thresholds th = mi::find_thresholds(lc.mat, reports);
    bar.finish();

    if (!o.out_path.empty()) {
        mi::write_file_atomically(o.out_path, [&](std::ostream& out) {
            if (o.json) {
                out << mi::thresholds_json(th) << '\n';
                return;
            }
            write_provenance(out, "thresholds", o.case_path, lc.mat);
            mi::write_thresholds_csv(out, th);
        });
    } else {
        write_stdout(o.json ? mi::thresholds_json(th) + "\n" : human_thresholds(th, lc, o.case_path));
    }
    return 0;
}

// ---- reproduce ------------------------------------------------------------------------

int reproduce_command(const ReproduceFlags& f) {
    mi::ReproduceOptions options;
    options.jobs = parse_jobs(f.jobs);
    options.cases_dir = f.cases_dir;
    options.out_dir = f.out_dir;
    options.figures = !f.no_figures;
    options.progress = true;
    mi::reproduce(options);
    return 0;
}

// ---- command line ---------------------------------------------------------------------

// Exit status and documentation, at the end of every help text.
std::string help_footer(std::string_view details) {
    std::string s(details);
    if (!s.empty()) s += "\n\n";
    return s +
           "Units: SI throughout (m, kg, s, N, Pa, J; velocities in m/s).\n"
           "Exit status: 0 success; 2 bad input or unwritable output (one line on stderr);\n"
           "1 any other failure.\n"
           "Documentation: docs/ in the source tree; docs/formats.md describes the output tables.\n"
           "Case files are flat TOML with the names and defaults of MODEL.md section 1.";
}

int run_cli(int argc, char** argv) {
    CLI::App app{"microimpact " MICROIMPACT_VERSION
                 ": normal impact of an adhesive elastic-plastic micro-sphere on a plane\n"
                 "(Hertz + Tomas adhesion + van der Waals tail + Tsuji damping), with the velocity\n"
                 "Verlet reference scheme of the legacy Fortran program microimpact_f90.",
                 "microimpact"};
    app.set_version_flag("--version", "microimpact " MICROIMPACT_VERSION);
    app.require_subcommand(1);
    app.footer(help_footer("Run `microimpact SUBCOMMAND --help` for its options and outputs."));

    RunOptions run;
    auto* run_cmd = app.add_subcommand("run", "one impact: outcome, COR, contact history, energy budget");
    run_cmd->footer(help_footer(
        "The particle starts at overlap h = 0 moving inward at v0 [m/s] and is followed until it\n"
        "rebounds (free again, moving out), sticks, or runs out of max_steps (unfinished).\n"
        "Output: a readable report on stdout, n/a where a value is undefined; with --json one JSON\n"
        "object with the keys v0, cor, outcome, yielded, h_U, F_U, F_HA, h_A, contact_time, steps,\n"
        "E_in, E_out, W_damping, W_contact, W_contact_closed_form, W_plastic, W_adhesion (SI units,\n"
        "null where undefined). --out writes the same as a one-row impact table (CSV), --trace every\n"
        "step as step,t[s],h[m],v[m/s],F[N],F_d[N],branch (reference integrator only)."));
    run_cmd->add_option("CASE", run.case_path, "case file")->required()->type_name("FILE");
    std::string v0_text;
    auto* v0_option =
        run_cmd->add_option("--v0", v0_text, "impact velocity [m/s], finite and > 0 (default: the case's v0)")
            ->type_name("V");
    run_cmd->add_option("--trace", run.trace_path, "write the trajectory, one CSV row per step")
        ->type_name("FILE");
    run_cmd->add_option("--out", run.out_path, "also write the one-row impact table (CSV)")
        ->type_name("FILE");
    run_cmd->add_flag("--json", run.json, "print one JSON object instead of the readable report");
    run_cmd
        ->add_option("--integrator", run.integrator,
                     "reference: fixed-step velocity Verlet, the same as the\n"
                     "Fortran to the bit (MODEL.md section 5); adaptive: GSL\n"
                     "Runge-Kutta with located branch switches")
        ->check(CLI::IsMember({"reference", "adaptive"}))
        ->type_name("NAME")
        ->capture_default_str();

    SweepOptions sweep;
    auto* sweep_cmd = app.add_subcommand("sweep", "the COR curve over the case's velocity grid (CSV)");
    sweep_cmd->footer(help_footer(
        "One reference impact per velocity of the grid: n_points velocities log-spaced from v_min\n"
        "to v_max [m/s], both ends included (case keys). Output: CSV (docs/formats.md), comment\n"
        "lines with the case and its derived constants (E_star[Pa], k_H[N/m^1.5], ...), then the\n"
        "header v0[m/s],cor[-],outcome,yielded,h_U[m],...,W_adhesion[J] and one row per velocity;\n"
        "an empty field is null. The rows do not depend on --jobs. A progress bar goes to stderr\n"
        "when it is a terminal."));
    sweep_cmd->add_option("CASE", sweep.case_path, "case file")->required()->type_name("FILE");
    sweep_cmd
        ->add_option("--out", sweep.out_path, "write the CSV to FILE, whole or not at all (default: stdout)")
        ->type_name("FILE");
    sweep_cmd->add_option("--jobs", sweep.jobs, "worker threads, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();

    ThresholdsOptions thresholds;
    auto* thresholds_cmd =
        app.add_subcommand("thresholds", "critical sticking velocities and the yield velocity");
    thresholds_cmd->footer(help_footer(
        "Runs the sweep, then locates every change between stick and rebound and the yield velocity\n"
        "v_Y [m/s] by GSL bisection to 1e-6 relative (MODEL.md section 6). v_Y = 0: it yields at any\n"
        "velocity; no v_Y: it never yields on the grid. A sticking velocity that coincides with the\n"
        "yield (the pull-off jump of the \"tomas\" law) is reported at v_Y and flagged.\n"
        "Output: a readable table on stdout; --json: one JSON object {sticking_velocities, yield_velocity,\n"
        "sticking}; --out FILE: the CSV table kind,v0[m/s],coincides_with_yield,from,to (or the JSON,\n"
        "with --json) written to FILE instead."));
    thresholds_cmd->add_option("CASE", thresholds.case_path, "case file")->required()->type_name("FILE");
    thresholds_cmd->add_flag("--json", thresholds.json, "JSON instead of the table");
    thresholds_cmd->add_option("--out", thresholds.out_path, "write to FILE (CSV, or JSON with --json)")
        ->type_name("FILE");
    thresholds_cmd->add_option("--jobs", thresholds.jobs, "worker threads of the sweep, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();

    ReproduceFlags reproduce;
    auto* reproduce_cmd =
        app.add_subcommand("reproduce", "every curve, trajectory, threshold table and figure of the study");
    reproduce_cmd->footer(help_footer(
        "Reads the case files CASES/*.toml and writes below DIR the COR curves, trajectories and\n"
        "threshold tables as CSV, then the figures (PNG and SVG, with gnuplot) unless --no-figures.\n"
        "A progress bar goes to stderr when it is a terminal."));
    reproduce_cmd->add_option("--out", reproduce.out_dir, "output directory, created if needed")
        ->type_name("DIR")
        ->capture_default_str();
    reproduce_cmd->add_option("--cases", reproduce.cases_dir, "directory of the case files")
        ->type_name("DIR")
        ->capture_default_str();
    reproduce_cmd->add_option("--jobs", reproduce.jobs, "worker threads, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();
    reproduce_cmd->add_flag("--no-figures", reproduce.no_figures,
                            "write the numbers only, do not run gnuplot");

    // CLI11 would call a misspelled subcommand "a subcommand is required"; name it instead.
    const auto is_subcommand = [&](std::string_view name) {
        for (const auto* sub : {run_cmd, sweep_cmd, thresholds_cmd, reproduce_cmd})
            if (sub->get_name() == name) return true;
        return false;
    };
    if (argc >= 2 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
        std::cerr << "microimpact: error: unknown subcommand \"" << one_line(argv[1])
                  << "\" (expected run, sweep, thresholds or reproduce; try --help)\n";
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version: to stdout
        std::string where;
        for (const auto* sub : app.get_subcommands()) where = sub->get_name() + ": ";
        std::cerr << "microimpact: error: " << where << one_line(e.what()) << " (try --help)\n";
        return 2;
    }

    if (v0_option->count() > 0) run.v0_text = v0_text;
    // An empty file name would otherwise mean "standard output".
    for (const auto* sub : {run_cmd, sweep_cmd, thresholds_cmd, reproduce_cmd})
        for (const auto* opt : sub->get_options())
            if (opt->get_type_name() == "FILE" || opt->get_type_name() == "DIR")
                for (const std::string& value : opt->results())
                    if (value.empty())
                        throw mi::InputError(fmt::format("{}: empty file name", opt->get_name()));
    if (run_cmd->parsed()) return run_command(run);
    if (sweep_cmd->parsed()) return sweep_command(sweep);
    if (thresholds_cmd->parsed()) return thresholds_command(thresholds);
    return reproduce_command(reproduce);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run_cli(argc, argv);
    } catch (const mi::InputError& e) {
        std::cerr << "microimpact: error: " << one_line(e.what()) << '\n';
        return 2;
    } catch (const mi::OutputError& e) {
        std::cerr << "microimpact: error: " << one_line(e.what()) << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "microimpact: error: " << one_line(e.what()) << '\n';
        return 1;
    } catch (...) {
        std::cerr << "microimpact: error: unknown internal error\n";
        return 1;
    }
}
