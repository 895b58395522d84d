// Case file to namelist deck. The value texts are copied as written: every number of the
// language (decimal integers; TOML floats including inf, +inf, -inf, nan, +nan, -nan) is also
// a number of gfortran's list and namelist input, read as the same double as from_chars (the
// validity tests check it through the 17-digit text of refused values, e.g. -4.9e-324). Strings hold
// no quote, backslash or tab, so "text" is the same text to the Fortran, `/`, `&`, `!` and `,`
// included.
#include "microimpact/io/case_deck.hpp"

#include <fmt/format.h>

#include "microimpact/io/case_syntax.hpp"

namespace microimpact {
namespace {

std::string deck_value(const CaseValue& v) { return v.type == ValueType::string ? "\"" + v.text + "\"" : v.text; }

}  // namespace

std::string case_to_deck(std::string_view text, const std::string& source) {
    std::string deck = fmt::format("! generated from {} by microimpact deck; do not edit\n&case\n", printable(source));
    for (const CaseSetting& s : case_settings(text, source))
        deck += fmt::format("  {} = {}\n", s.key->name, deck_value(s.entry.value));
    return deck + "/\n";
}

}  // namespace microimpact
