// microimpact fit: free keys of a case fitted to measured COR data (docs/model.md section 12).
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "fit_output.hpp"
#include "gnuplot.hpp"
#include "microimpact/fit/fit.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/cor_data.hpp"
#include "microimpact/io/fit_tables.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/number_text.hpp"
#include "microimpact/io/staged_directory.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/fit.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

struct FitCommandOptions {
    CaseArguments input;
    std::string data_path, out_dir;
    std::vector<std::string> free, bounds;
    std::string integrator = "adaptive";
    bool json = false, no_figures = false;
    std::string starts = "8";
    std::string max_iterations = "100";
    std::string seed = "1";
    std::string sigma;  // empty: the data's column, else pooled; "binned"
    std::string jobs = "0";  // text: a value beyond 64 bits gets study's message
};

// Everything --out DIR holds after a fit: one result (docs/robustness.md).
const std::vector<std::string> fit_set = {"fit.json", "fit.csv", "fit_points.csv", "fit_curve.csv",
                                          "fit.gp",   "fit.png", "fit.svg",        "fitted.toml"};

double bound_number(std::string_view text, const std::string& entry) {
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        throw InputError(fmt::format("--bounds: \"{}\": LO and HI must be numbers (KEY=LO:HI)", entry));
    return x;
}

study::KeyBounds parse_bound(const std::string& entry) {
    const std::size_t eq = entry.find('='), colon = entry.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || eq == 0 || colon == std::string::npos)
        throw InputError(fmt::format("--bounds: \"{}\": expected KEY=LO:HI", one_line(entry)));
    return {entry.substr(0, eq), bound_number(std::string_view(entry).substr(eq + 1, colon - eq - 1), entry),
            bound_number(std::string_view(entry).substr(colon + 1), entry)};
}

// The free keys with their bounds: from --bounds, else the defaults (study free_keys_argument).
std::vector<FreeKey> free_keys(const FitCommandOptions& o, const Case& c) {
    std::vector<study::KeyBounds> bounds;
    for (const std::string& entry : o.bounds) bounds.push_back(parse_bound(entry));
    return study::free_keys_argument(c, o.free, bounds, flag_names);
}

FitOptions fit_options(const FitCommandOptions& o, ProgressDisplay& progress, const std::string& label) {
    FitOptions f;
    const Integrator integrator = study::integrator_argument(o.integrator, flag_names);
    f.starts = study::starts_argument(integer_text(o.starts), flag_names);
    f.integrator = integrator;
    f.max_iterations = study::max_iterations_argument(integer_text(o.max_iterations), flag_names);
    f.seed = study::fit_seed_argument(integer_text(o.seed), flag_names);
    f.binned_sigma = study::binned_sigma_argument(o.sigma, flag_names);
    f.jobs = parse_jobs(o.jobs);
    f.progress = [&progress, label](const FitProgress& p) {
        static constexpr const char* stage[] = {"screening", "probe", "start"};
        progress.status(fmt::format("{}: {} {}/{}, iteration {}, chi2 = {:.6g}", label,
                                    stage[static_cast<int>(p.stage)], p.index, p.count, p.iteration, p.chi2));
    };
    return f;
}

struct FitRun {
    const FitCommandOptions& o;
    const LoadedCase& lc;
    const CorData& data;
    const FitOptions& f;
    const FitResult& fit;
    const FittedThresholds& th;
};

// The set is written into the staging directory and takes DIR's place when complete.
void write_outputs(const FitRun& run, const StagedDirectory& set) {
    const fs::path dir = set.path();
    const Provenance provenance{"fit", run.lc.path, run.lc.c, to_string(run.f.integrator), case_provenance(run.lc)};
    const FitRequest request{run.o.data_path, run.f};
    write_file_atomically(dir / "fit.json", [&](std::ostream& out) {
        out << fit_json(run.fit, run.th, request, provenance) << '\n';
    });
    write_file_atomically(dir / "fit.csv", [&](std::ostream& out) {
        write_provenance(out, provenance, run.lc.mat);
        write_fit_comments(out, run.fit, request);
        write_fit_csv(out, run.fit);
    });
    std::string source = run.lc.path;
    for (const CaseSetting& set : run.lc.sets) source += " " + set.origin;
    write_file_atomically(dir / "fitted.toml", [&](std::ostream& out) {
        out << fitted_case_text(run.lc.settings, run.fit, source + " to " + run.o.data_path);
    });
    const FitBand band = study::fit_curve(run.fit, run.data, run.f);
    for (const FigureFile& file : fit_figure_files(run.fit, band, run.th, run.lc.path, run.o.data_path))
        write_file_atomically(dir / file.name, [&](std::ostream& out) { out << file.text; });
    if (!run.o.no_figures)
        for (const std::string& w : run_gnuplot(require_gnuplot(), {dir, "fit"}))
            std::cerr << fmt::format("microimpact: fit: gnuplot {}\n", w);
}

int fit_command(const FitCommandOptions& o) {
    if (!o.out_dir.empty()) {
        std::vector<NamedFile> inputs = case_file_input(o.input.path);
        inputs.push_back({"the --data file " + o.data_path, o.data_path});
        check_distinct_files(directory_outputs(o.out_dir, fit_set), inputs);
    }
    const LoadedCase lc = load_case(o.input);
    refuse_oblique_case(lc);
    const CorDataFile file = read_cor_data(o.data_path);
    const CorData& data = file.data;
    for (const std::string& text : file.notes) warn(o.data_path, text);
    std::optional<StagedDirectory> set;
    if (!o.out_dir.empty()) set.emplace(o.out_dir, fit_set);
    ProgressDisplay progress;
    const FitOptions f = fit_options(o, progress, "fit " + case_name(lc.path));
    const std::vector<FreeKey> keys = free_keys(o, lc.c);
    study::check_fit_data(lc.mat, data, keys.size(), o.data_path);
    if (!o.out_dir.empty() && !o.no_figures) require_gnuplot();  // before the work, not after it
    const FitResult fit = study::fit_search(lc.c, data, keys, f, o.data_path);
    progress.status("fit " + case_name(lc.path) + ": the thresholds of the fitted curve ...");
    const FittedThresholds th = fitted_thresholds(fit, f.integrator, f.jobs);
    if (!o.out_dir.empty()) {
        progress.status("fit " + case_name(lc.path) + ": the band of the fitted curve and the figure ...");
        set->within([&] { write_outputs({o, lc, data, f, fit, th}, *set); });
        set->publish();
    }
    progress.finish();
    const Provenance provenance{"fit", lc.path, lc.c, to_string(f.integrator), case_provenance(lc)};
    write_stdout(o.json ? fit_json(fit, th, {o.data_path, f}, provenance) + "\n"
                        : study::fit_text_report(fit, th, lc.path, o.data_path, f.integrator));
    for (const std::string& w : fit_warnings(fit)) warn(o.data_path, w);
    return fit.converged ? 0 : exit_not_converged;
}

// What `fit --help` says beyond the options.
constexpr std::string_view fit_details =
    "Fits the free keys of CASE (the others keep their values) to the data by weighted least\n"
    "squares: GSL's trust-region solver (Levenberg-Marquardt) from several starts, the keys\n"
    "bounded (log scale for keys that span decades), a stick (COR 0) met by the model counted\n"
    "as a constraint met (docs/model.md section 12).\n"
    "Data (--data): a table with the columns v0 (or v_0, v, v_i, v_in, velocity) and cor (or e,\n"
    "e_n, restitution), optionally sigma (or err, error, sd: one standard deviation of the COR per\n"
    "point), names in any case, each with an optional unit, `v0 [m/s]`, `V0 (m/s)`, `cor [-]` (a\n"
    "unit that is not the column's is refused); comma-, tab- or blank-separated as the header is;\n"
    "other columns are ignored, `#` lines are comments; v0 >= 1e-100 [m/s] as a case's v0, cor in\n"
    "[0, 2] (0 = stuck; above 1 is measurement scatter, a residual like any other, said in one\n"
    "warning), sigma >= 1e-100; repeated v0 are repeated measurements (docs/formats.md).\n"
    "Without sigma the points weigh alike and the scatter is estimated from the\n"
    "residuals (chi2_reduced = residual variance; Student's t intervals): one pooled value.\n"
    "--sigma binned instead estimates it per velocity bin before the fit, for data whose scatter\n"
    "changes with velocity (several times larger around the threshold than on the plateau):\n"
    "bins of equal ln v0 width with at least 8 residuals of the rebounds about the line through\n"
    "their two neighbours, thin bins joined to a neighbour, no bin below 0.1 x the estimate over\n"
    "all points; too few rebounds for 2 bins is refused. The points are then weighed as by a\n"
    "given sigma (normal quantile); the report lists the bins.\n"
    "Free keys (--free): real material keys, e.g. yield_strength [Pa], damping [-],\n"
    "adhesion_force [N], radius [m], hamaker [J], and the literature's effective_modulus [Pa],\n"
    "surface_energy [J/m^2], work_of_adhesion [J/m^2], restitution [-] (docs/model.md section\n"
    "1.5). Default bounds: a factor 10 either side of the case's value (log-scaled keys),\n"
    "damping 0 to 2, restitution 0 to 1, poisson ratios 0 to 0.49, narrowed to\n"
    "where the case stays valid; --bounds KEY=LO:HI in the key's unit replaces them.\n"
    "Output: a readable report on stdout (values, standard errors, 95 % intervals, correlations,\n"
    "chi-square, degeneracy, thresholds of the fitted curve with their 95 % intervals by the\n"
    "delta method, marked EXTRAPOLATED outside the data's velocities); a key is not determined (no\n"
    "standard error, no interval, and the report says why) when it is at a bound, its interval\n"
    "reaches a bound or covers most of the bounds, its standard error exceeds its value (a\n"
    "factor 10 for log-scaled keys), or its correlation with another key is beyond 1 - 1e-4\n"
    "(then the combination the data determine is named). --json: the JSON object of\n"
    "docs/formats.md instead. --out DIR also writes DIR/fit.json, DIR/fit.csv (data, model,\n"
    "residuals), DIR/fitted.toml (the case with the fitted values of the free keys, their\n"
    "intervals in comments: a case for sweep, thresholds and scatter), and the figure: fit.png,\n"
    "fit.svg, fit_points.csv, fit_curve.csv (curve and 95 % band on a fine grid) and fit.gp, as\n"
    "one set: made beside DIR, then put in its place (the old set or the new, never a mix; other\n"
    "files in DIR are kept). The result does not depend on --jobs.\n"
    "Exit status 4: the solver did not converge (--max-iterations reached, or no progress\n"
    "short of an optimum): the report gives the best point found and why it stopped, and a\n"
    "warning says so on stderr.";

}  // namespace

Command add_fit_command(CLI::App& parent) {
    auto o = std::make_shared<FitCommandOptions>();
    CLI::App* cmd = parent.add_subcommand("fit", "fit free keys of a case to measured COR data");
    cmd->footer(help_footer(fit_details));
    add_case_arguments(cmd, o->input, "case file: the fixed keys and the starting values");
    cmd->add_option("--data", o->data_path, "measured COR data (CSV, TSV or blank-separated)")->required()->type_name("FILE");
    cmd->add_option("--free", o->free, "the keys to fit, comma-separated")
        ->required()
        ->delimiter(',')
        ->transform([](std::string name) { return std::string(trim_blanks(name)); })  // "KEY, KEY" as "KEY,KEY"
        ->type_name("KEY");
    cmd->add_option("--max-iterations", o->max_iterations, "solver iterations per start")
        ->type_name("N")
        ->capture_default_str();
    cmd->add_option("--bounds", o->bounds, "bounds of a free key in its unit (repeat per key)")
        ->type_name("KEY=LO:HI");
    cmd->add_flag("--json", o->json, "JSON on stdout instead of the report");
    cmd->add_option("--out", o->out_dir, "write fit.json, fit.csv and the figure into DIR")->type_name("DIR");
    cmd->add_flag("--no-figures", o->no_figures, "with --out: the figure's tables and script, not gnuplot's drawing");
    cmd->add_option("--integrator", o->integrator, "adaptive (smooth, fast) or reference (the fixed-step scheme)")
        ->type_name("NAME")
        ->capture_default_str();
    cmd->add_option("--starts", o->starts, "solver runs to convergence from the best probes")
        ->type_name("N")
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "seed of the start design and of the band's draws")
        ->type_name("S")
        ->capture_default_str();
    cmd->add_option("--sigma", o->sigma, "binned: data without sigma weighed per velocity bin (docs/model.md 12.1)")
        ->type_name("MODE");
    cmd->add_option("--jobs", o->jobs, "worker threads for the impacts, 0 = all cores")
        ->type_name("N")
        ->capture_default_str();
    return {cmd, [o] { return fit_command(*o); }};
}

}  // namespace microimpact
