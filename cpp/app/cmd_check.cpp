// microimpact check: is a case file valid? Read, validate, derive the constants and make the
// pre-run checks of a sweep over its grid and of an impact at its v0, without simulating:
// what microimpact_f90 check does with the case's deck. With --keys: the key table.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/number_text.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

struct CheckOptions {
    CaseArguments input;
    bool keys = false;
};

// The key table (core case_keys, as Python's help(Case)): a header, then a key a line, its
// fields tab-separated; the default is the empty case's value.
std::string key_table() {
    std::string text = "# key\tunit\tdefault\tvalid\tmeaning\n";
    for (const CaseKey& key : case_keys())
        text += fmt::format("{}\t{}\t{}\t{}\t{}\n", key.name, key.unit, key_value(Case{}, key, true).value_or("absent"),
                            key.range, key.meaning);
    return text;
}

int check_command(const CheckOptions& o) {
    if (o.keys) {
        write_stdout(key_table());
        return 0;
    }
    if (o.input.path.empty()) throw InputError("check: CASE is required (or --keys)");
    const LoadedCase lc = load_case(o.input);
    check_case(lc);
    std::string text = "valid\n";
    for (const DerivedInput& d : derived_inputs(lc.c.material, lc.mat))
        text += "  " + std::string(d.name) + " = " + format_real(d.value) + " " + std::string(d.unit) + " (" +
                std::string(d.how) + ")\n";
    write_stdout(text);
    return 0;
}

}  // namespace

Command add_check_command(CLI::App& parent) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* cmd = parent.add_subcommand("check", "check a case file without simulating");
    cmd->footer(help_footer(
        "Reads CASE, checks its syntax (docs/model.md section 1.3), keys, types and values (section\n"
        "1.4), derives the constants and makes the pre-run checks (section 5.2) of a sweep over its\n"
        "grid and, if the case has one, of an impact at its v0: everything sweep, thresholds and run\n"
        "would refuse before simulating, with the same warnings. Prints \"valid\" (and, for a case\n"
        "with effective_modulus, restitution, surface_energy or work_of_adhesion, what they set:\n"
        "E_star, damping, adhesion_force, hamaker, gamma, kappa_p; docs/model.md section 1.5);\n"
        "otherwise the one-line message of those commands. `microimpact_f90 check DECK` does the\n"
        "same with the case's deck (`microimpact deck`).\n"
        "--keys instead prints every key a case may hold, a line each, tab-separated: its name, unit\n"
        "(- for a number without one), default (absent: the key is not set unless given), valid range\n"
        "and meaning (docs/model.md section 1.1; help(microimpact.Case) in Python, from the same table)."));
    add_case_arguments(cmd, o->input);
    CLI::Option* case_file = cmd->get_option("CASE");
    case_file->required(false);
    cmd->add_flag("--keys", o->keys, "list every case key (unit, default, valid range, meaning), no CASE")
        ->excludes(case_file)
        ->excludes(cmd->get_option("--set"));
    return {cmd, [o] { return check_command(*o); }};
}

}  // namespace microimpact
