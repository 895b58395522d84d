// The subcommands of `microimpact`, one file each: each registers its options on the parent
// CLI11 app and returns what to run once the command line has been parsed.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace microimpact {

struct Command {
    CLI::App* app;              // the subcommand, for parsed()
    std::function<int()> run;   // exit status 0, or throws
};

Command add_run_command(CLI::App& parent);
Command add_sweep_command(CLI::App& parent);
Command add_thresholds_command(CLI::App& parent);
Command add_scatter_command(CLI::App& parent);
Command add_reproduce_command(CLI::App& parent);
Command add_check_command(CLI::App& parent);
Command add_deck_command(CLI::App& parent);
Command add_fit_command(CLI::App& parent);

}  // namespace microimpact
