// The Fortran reference's input: the namelist deck `&case ... /` of a case file
// (docs/model.md section 1.3), for `microimpact deck` and the build's decks.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace microimpact {

struct CaseValue;

// A value as the deck writes it: a number as written, a string in double quotes, an array as
// its numbers separated by `, ` (a namelist array's values).
std::string deck_value(const CaseValue& v);

// The deck of a case file's text: the same keys and value texts, one per line, nothing
// computed. The same checks as parse_case up to the types (case_settings), so that a file the
// converter refuses the reader refuses with the same message; values are the Fortran's to
// check. With `sets` (KEY=VALUE each, --set), the deck of the case as they modify it
// (case_settings with sets), the sets named in its comment line. Throws InputError, or
// std::logic_error for an internal error.
std::string case_to_deck(std::string_view text, const std::string& source, std::span<const std::string> sets = {});

}  // namespace microimpact
