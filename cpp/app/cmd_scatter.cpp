// microimpact scatter: real keys of a case drawn from distributions, one COR curve and one
// threshold search per sample, the bands over the samples (core scatter.hpp).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "figure_scripts.hpp"
#include "gnuplot.hpp"
#include "scatter_summary.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/scatter_tables.hpp"
#include "microimpact/io/staged_directory.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact/study/scatter.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

struct ScatterFlags {
    CaseArguments input;
    std::vector<std::string> vary;
    std::string samples;
    std::string seed;
    std::string out_dir;
    std::string jobs = "0";  // text: a value beyond 64 bits gets study's message
    std::string integrator = "adaptive";
    bool json = false;
    bool no_figures = false;
};

// The request, checked flag by flag before the case is read; --samples again with its grid.
ScatterRequest parse_request(const ScatterFlags& f) {
    ScatterRequest req;
    req.integrator = parse_integrator(f.integrator).value();  // CLI11 checked the name
    req.vary = study::vary_argument(f.vary, flag_names);
    req.samples = study::samples_argument(integer_text(f.samples), flag_names);
    req.seed = study::seed_argument(integer_text(f.seed), flag_names);
    return req;
}

// Everything --out DIR holds after a scatter: one result (docs/robustness.md).
std::vector<std::string> scatter_set() {
    const std::string fig = scatter_figure_name;
    return {scatter_bands_file, "thresholds.csv", "samples.csv", "scatter.json",
            fig + ".gp",        fig + ".png",     fig + ".svg"};
}

std::string figure_title(const LoadedCase& lc, const ScatterRequest& req) {
    std::string varied;
    for (const Variation& v : req.vary) varied += (varied.empty() ? "" : ", ") + to_string(v);
    return fmt::format("COR scatter of {}: {} samples, {} integrator\nvaried: {}", case_name(lc.path), req.samples,
                       to_string(req.integrator), varied);
}

void write_outputs(const fs::path& dir, const LoadedCase& lc, const ScatterRequest& req, const Draws& draws,
                   const ScatterResult& r, const Provenance& prov) {
    const auto table = [&](const std::string& name, const auto& body) {
        write_file_atomically(dir / name, [&](std::ostream& out) {
            write_provenance(out, prov, lc.mat);
            body(out);
        });
    };
    table(scatter_bands_file, [&](std::ostream& out) { write_bands_csv(out, r); });
    table("thresholds.csv", [&](std::ostream& out) { write_scatter_thresholds_csv(out, r); });
    table("samples.csv", [&](std::ostream& out) { write_samples_csv(out, req, draws, r); });
    write_file_atomically(dir / "scatter.json", [&](std::ostream& out) { out << scatter_json(r, prov) << '\n'; });
    const ScatterFigure fig{figure_title(lc, req), lc.c.grid.v_min, lc.c.grid.v_max, r.nominal.thresholds};
    write_file_atomically(dir / (std::string(scatter_figure_name) + ".gp"),
                          [&](std::ostream& out) { out << scatter_script(fig); });
}

int scatter_command(const ScatterFlags& f) {
    const unsigned jobs = parse_jobs(f.jobs);
    const ScatterRequest req = parse_request(f);
    if (!f.out_dir.empty())
        check_distinct_files(directory_outputs(f.out_dir, scatter_set()),
                             case_file_input(f.input.path));
    const LoadedCase lc = load_case(f.input);
    prepare_sweep(lc);
    const bool figure = !f.out_dir.empty() && !f.no_figures;
    const fs::path gnuplot = figure ? require_gnuplot() : fs::path();
    const Draws draws = study::draw(lc.c, req, flag_names, lc.path);
    std::optional<StagedDirectory> set;  // DIR's new set, complete before it takes DIR's place
    if (!f.out_dir.empty()) set.emplace(f.out_dir, scatter_set());
    ProgressDisplay progress;
    const std::string label = "scatter " + case_name(lc.path);
    const auto bar = [&](std::size_t done, std::size_t total) { progress.bar(label, done, total); };
    const study::ScatterStudy s = study::scatter(lc.c, req, draws, {jobs, bar});
    progress.finish();
    const ScatterResult& r = s.result;
    warn_diagnostics(lc, s.diagnostics);
    const Provenance prov{"scatter", lc.path, lc.c, to_string(req.integrator),
                          case_provenance(lc, scatter_provenance(req, draws))};
    if (set) {
        set->within([&] {
            write_outputs(set->path(), lc, req, draws, r, prov);
            if (figure) draw_figures(gnuplot, set->path(), {scatter_figure_name}, 1, false);
        });
        set->publish();
    }
    write_stdout(f.json ? scatter_json(r, prov) + "\n" : human_summary(lc, req, draws, r));
    fail_on_failure(lc, s.diagnostics);
    return 0;
}

}  // namespace

Command add_scatter_command(CLI::App& parent) {
    auto f = std::make_shared<ScatterFlags>();
    CLI::App* cmd = parent.add_subcommand("scatter", "COR bands over samples of a material's scatter");
    cmd->footer(help_footer(
        "Draws --samples cases from the case file, each --vary KEY=DIST setting one real key (any key of\n"
        "docs/model.md section 1.1 but v_min, v_max, v0; SI units), DIST one of normal:MEAN:SD,\n"
        "lognormal:MEDIAN:SIGMA (SIGMA of ln KEY), uniform:LO:HI, with GSL's gsl_rng_mt19937 seeded by\n"
        "--seed: the same seed gives the same samples and results for any --jobs. A draw outside the\n"
        "key's valid range is drawn again (truncation); more than 1 % of such draws refuse the run.\n"
        "Each sample: a COR curve over the case's grid (v_min, v_max, n_points) and its thresholds.\n"
        "Output on stdout: per grid velocity the COR percentiles 5, 25, 50, 75, 95 (sticks count as\n"
        "COR 0), the probability of sticking with its standard error and the nominal case's COR; the\n"
        "distribution of the rebound onset v_c and of the yield velocity v_Y [m/s] (--json: the same\n"
        "as scatter.json). --out DIR writes bands.csv, thresholds.csv, samples.csv, scatter.json and\n"
        "the figure scatter.png, scatter.svg with its gnuplot script scatter.gp (docs/formats.md),\n"
        "as one set: made beside DIR, then put in its place (the old set or the new, never a mix;\n"
        "other files in DIR are kept).\n"
        "Unfinished and failed impacts are left out of the bands and counted. A progress bar goes to\n"
        "stderr when it is a terminal. docs/model.md section 11 says how everything is computed."));
    add_case_arguments(cmd, f->input);
    // One value per --vary, so that the case file after it is not taken for a second one.
    cmd->add_option("--vary", f->vary, "KEY=DIST, one --vary per varied key")
        ->required()
        ->allow_extra_args(false)
        ->type_name("KEY=DIST");
    cmd->add_option("--samples", f->samples, "samples to draw, 1 to 1000000")->required()->type_name("N");
    cmd->add_option("--seed", f->seed, "seed of the generator, 1 to 4294967295")->required()->type_name("S");
    cmd->add_option("--out", f->out_dir, "write the tables, the JSON and the figure into DIR")->type_name("DIR");
    cmd->add_option("--jobs", f->jobs, "worker threads, 0 = all cores")->type_name("N")->capture_default_str();
    cmd->add_option("--integrator", f->integrator,
                    "adaptive: GSL Runge-Kutta with located branch switches\n"
                    "(docs/model.md section 8); reference: the fixed-step scheme")
        ->check(CLI::IsMember({"reference", "adaptive"}))
        ->type_name("NAME")
        ->capture_default_str();
    cmd->add_flag("--json", f->json, "print the JSON report instead of the readable summary");
    cmd->add_flag("--no-figures", f->no_figures, "with --out: write the numbers only, do not run gnuplot");
    return {cmd, [f] { return scatter_command(*f); }};
}

}  // namespace microimpact
