// microimpact check: is a case file valid? Read, validate, derive the constants and apply the
// overlap guard, without simulating: what microimpact_f90 check does with the case's deck.
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"

namespace microimpact {
namespace {

int check_command(const std::string& case_path) {
    const LoadedCase lc = load_case_for_sweep(case_path);  // v_max's overlap guard
    if (lc.c.v0) check_velocity_of(lc, *lc.c.v0, "v0");
    write_stdout("valid\n");
    return 0;
}

}  // namespace

Command add_check_command(CLI::App& parent) {
    auto case_path = std::make_shared<std::string>();
    CLI::App* cmd = parent.add_subcommand("check", "check a case file without simulating");
    cmd->footer(help_footer(
        "Reads CASE, checks its syntax (docs/model.md section 1.3), keys, types and values (section\n"
        "1.4), derives the constants and applies the overlap guard to v_max and, if the case has\n"
        "one, to v0: everything sweep, thresholds and run would refuse before simulating. Prints\n"
        "\"valid\"; otherwise the one-line message of those commands. `microimpact_f90 check DECK`\n"
        "does the same with the case's deck (`microimpact deck`)."));
    cmd->add_option("CASE", *case_path, "case file")->required()->type_name("FILE");
    return {cmd, [case_path] { return check_command(*case_path); }};
}

}  // namespace microimpact
