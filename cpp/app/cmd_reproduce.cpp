// microimpact reproduce: every curve, trajectory, threshold table and figure of the paper.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "reproduce.hpp"

namespace microimpact {
namespace {

struct ReproduceFlags {
    std::string out_dir = default_output_dir;
    std::string cases_dir = MICROIMPACT_DEFAULT_CASES_DIR;
    std::string jobs = "0";  // text: a value beyond 64 bits gets study's message
    bool no_figures = false;
    bool report = false;
    std::string fortran;
};

int reproduce_command(const ReproduceFlags& f) {
    ReproduceOptions options;
    options.jobs = parse_jobs(f.jobs);
    options.cases_dir = f.cases_dir;
    options.out_dir = f.out_dir;
    options.figures = !f.no_figures;
    options.report = f.report;
    options.fortran = f.fortran;
    options.progress = true;
    reproduce(options);
    if (f.report) std::cout << (std::filesystem::path(f.out_dir) / "report" / "index.html").string() << "\n";
    return 0;
}

}  // namespace

Command add_reproduce_command(CLI::App& parent) {
    auto f = std::make_shared<ReproduceFlags>();
    CLI::App* cmd =
        parent.add_subcommand("reproduce", "every curve, trajectory, threshold table and figure of the study");
    cmd->footer(help_footer(
        "Reads the case files CASES/*.toml and writes below DIR the COR curves, trajectories and\n"
        "threshold tables as CSV, then the figures (PNG and SVG, with gnuplot) unless --no-figures,\n"
        "as one set: made beside DIR, then put in its place (the old set or the new, never a mix;\n"
        "other files in DIR are kept, another directory in it is refused).\n"
        "With --report also DIR/report/index.html, a page of its own (no network): the figures,\n"
        "the Fortran reference run on the decks of the same case files and every table compared\n"
        "with the C++'s (microimpact-compare --max-ulp 0: green only when every cell is identical),\n"
        "the thresholds, the trajectories and the provenance; its path is printed on stdout. The\n"
        "Fortran program is microimpact_f90 beside this program unless --fortran names one; when\n"
        "it is missing the page says so, red.\n"
        "A failed impact (exit 3) or a trajectory or threshold search unfinished within max_steps\n"
        "(exit 1) ends the command before any output, naming its case file.\n"
        "A progress bar goes to stderr when it is a terminal."));
    cmd->add_option("--out", f->out_dir, "output directory, created if needed")->type_name("DIR")->capture_default_str();
    cmd->add_option("--cases", f->cases_dir, "directory of the case files")->type_name("DIR")->capture_default_str();
    cmd->add_option("--jobs", f->jobs, "worker threads, 0 = all cores")->type_name("N")->capture_default_str();
    CLI::Option* no_figures = cmd->add_flag("--no-figures", f->no_figures, "write the numbers only, do not run gnuplot");
    cmd->add_flag("--report", f->report, "also write DIR/report/index.html, the fidelity report")->excludes(no_figures);
    cmd->add_option("--fortran", f->fortran, "the Fortran reference of the report (default: microimpact_f90 beside this program)")
        ->type_name("PATH");
    return {cmd, [f] { return reproduce_command(*f); }};
}

}  // namespace microimpact
