// microimpact: the command line of the C++ port (run, sweep, thresholds, reproduce, check,
// deck, scatter, fit), one file per subcommand (cmd_*.cpp). Exit status: 0 success; 2 bad input or
// unwritable output (one line on stderr); 3 a numerical failure (docs/model.md section 4.3);
// 1 any other failure. Never an uncaught exception.
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"

namespace mi = microimpact;

namespace {

// An empty file name would otherwise mean "standard output".
void refuse_empty_file_names(const std::vector<mi::Command>& commands) {
    for (const mi::Command& c : commands)
        for (const CLI::Option* opt : c.app->get_options())
            if (opt->get_type_name() == "FILE" || opt->get_type_name() == "DIR")
                for (const std::string& value : opt->results())
                    if (value.empty()) throw mi::InputError(fmt::format("{}: empty file name", opt->get_name()));
}

int run_cli(int argc, char** argv) {
    CLI::App app{"microimpact " MICROIMPACT_VERSION
                 ": normal impact of an adhesive elastic-plastic micro-sphere on a plane\n"
                 "(Hertz + Tomas adhesion + van der Waals tail + Tsuji damping), with the velocity\n"
                 "Verlet reference scheme of the legacy Fortran program microimpact_f90.",
                 "microimpact"};
    app.set_version_flag("--version", "microimpact " MICROIMPACT_VERSION);
    app.require_subcommand(1);
    app.footer(mi::help_footer("Run `microimpact SUBCOMMAND --help` for its options and outputs."));
    const std::vector<mi::Command> commands = {mi::add_run_command(app),        mi::add_sweep_command(app),
                                               mi::add_thresholds_command(app), mi::add_reproduce_command(app),
                                               mi::add_check_command(app),      mi::add_deck_command(app),
                                               mi::add_scatter_command(app), mi::add_fit_command(app)};

    // CLI11 would call a misspelled subcommand "a subcommand is required"; name it instead.
    const auto known = [&](std::string_view name) {
        for (const mi::Command& c : commands)
            if (c.app->get_name() == name) return true;
        return false;
    };
    if (argc >= 2 && argv[1][0] != '-' && !known(argv[1])) {
        std::string names;
        for (std::size_t i = 0; i < commands.size(); ++i)
            names += (i == 0 ? "" : i + 1 < commands.size() ? ", " : " or ") + commands[i].app->get_name();
        std::cerr << "microimpact: error: unknown subcommand \"" << mi::one_line(argv[1]) << "\" (expected " << names
                  << "; try --help)\n";
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version: to stdout
        std::string where;
        for (const auto* sub : app.get_subcommands()) where = sub->get_name() + ": ";
        std::cerr << "microimpact: error: " << where << mi::one_line(e.what()) << " (try --help)\n";
        return 2;
    }
    refuse_empty_file_names(commands);
    for (const mi::Command& c : commands)
        if (c.app->parsed()) return c.run();
    return 2;  // unreachable: require_subcommand(1)
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run_cli(argc, argv);
    } catch (const mi::InputError& e) {
        std::cerr << "microimpact: error: " << mi::one_line(e.what()) << '\n';
        return 2;
    } catch (const mi::OutputError& e) {
        std::cerr << "microimpact: error: " << mi::one_line(e.what()) << '\n';
        return 2;
    } catch (const mi::NumericalFailure& e) {
        std::cerr << "microimpact: error: " << mi::one_line(e.what()) << '\n';
        return mi::exit_numerical_failure;
    } catch (const std::exception& e) {
        std::cerr << "microimpact: error: " << mi::one_line(e.what()) << '\n';
        return 1;
    } catch (...) {
        std::cerr << "microimpact: error: unknown internal error\n";
        return 1;
    }
}
