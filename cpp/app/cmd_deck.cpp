// microimpact deck: the Fortran reference's namelist deck of a case file.
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_deck.hpp"
#include "microimpact/io/case_file.hpp"

namespace microimpact {
namespace {

struct DeckOptions {
    CaseArguments input;
    std::string out_path;
};

int deck_command(const DeckOptions& o) {
    if (!o.out_path.empty())
        check_distinct_files({{"--out " + o.out_path, o.out_path}}, case_file_input(o.input.path));
    const std::string deck = case_to_deck(read_case_text(o.input.path), case_source(o.input.path), o.input.sets);
    if (o.out_path.empty())
        write_stdout(deck);
    else
        write_file_atomically(o.out_path, [&](std::ostream& out) { out << deck; });
    return 0;
}

}  // namespace

Command add_deck_command(CLI::App& parent) {
    auto o = std::make_shared<DeckOptions>();
    CLI::App* cmd = parent.add_subcommand("deck", "the Fortran reference's namelist deck of a case file");
    cmd->footer(help_footer(
        "Turns CASE into the namelist deck `&case ... /` that microimpact_f90 reads: the same keys\n"
        "and value texts, one per line, nothing computed (docs/model.md section 1.3). The file is\n"
        "read by the same lexer and key table as every other subcommand, and refused with the same\n"
        "message; values are not checked here (microimpact_f90 checks them, as `check` does).\n"
        "Example: microimpact deck cases/cor_pf500_d035.toml --out cor_pf500_d035.nml"));
    add_case_arguments(cmd, o->input);
    cmd->add_option("--out", o->out_path, "write the deck to FILE, whole or not at all (default: stdout)")
        ->type_name("FILE");
    return {cmd, [o] { return deck_command(*o); }};
}

}  // namespace microimpact
