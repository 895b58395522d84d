// microimpact reproduce: every curve, trajectory, threshold table and figure of the paper.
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
    long long jobs = 0;
    bool no_figures = false;
};

int reproduce_command(const ReproduceFlags& f) {
    ReproduceOptions options;
    options.jobs = parse_jobs(f.jobs);
    options.cases_dir = f.cases_dir;
    options.out_dir = f.out_dir;
    options.figures = !f.no_figures;
    options.progress = true;
    reproduce(options);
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
        "A progress bar goes to stderr when it is a terminal."));
    cmd->add_option("--out", f->out_dir, "output directory, created if needed")->type_name("DIR")->capture_default_str();
    cmd->add_option("--cases", f->cases_dir, "directory of the case files")->type_name("DIR")->capture_default_str();
    cmd->add_option("--jobs", f->jobs, "worker threads, 0 = all cores")->type_name("N")->capture_default_str();
    cmd->add_flag("--no-figures", f->no_figures, "write the numbers only, do not run gnuplot");
    return {cmd, [f] { return reproduce_command(*f); }};
}

}  // namespace microimpact
