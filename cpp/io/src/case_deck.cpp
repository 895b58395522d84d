// Case file to namelist deck. The value texts are copied as written: every number of the
// language (decimal integers; TOML floats including inf, +inf, -inf, nan, +nan, -nan) is also
// a number of gfortran's list and namelist input, read as the same double as from_chars (the
// validity tests check it through the 17-digit text of refused values, e.g. -4.9e-324). Strings hold
// no quote, backslash or tab, so "text" is the same text to the Fortran, `/`, `&`, `!` and `,`
// included. An array (of numbers) becomes the namelist's list of values, `a, b, c`, on one line
// (gfortran reads lines of any length).
#include "microimpact/io/case_deck.hpp"

#include <fmt/format.h>

#include "microimpact/io/case_syntax.hpp"

namespace microimpact {

std::string deck_value(const CaseValue& v) {
    if (v.type == ValueType::string) return "\"" + v.text + "\"";
    if (v.type != ValueType::array) return v.text;
    std::string list;
    for (const CaseValue& item : v.items) list += (list.empty() ? "" : ", ") + item.text;
    return list;
}

std::string case_to_deck(std::string_view text, const std::string& source, std::span<const std::string> sets) {
    std::string from = printable(source);
    for (const std::string& set : sets) from += " --set " + printable(set);
    std::string deck = fmt::format("! generated from {} by microimpact deck; do not edit\n&case\n", from);
    for (const CaseSetting& s : case_settings(text, source, sets))
        deck += fmt::format("  {} = {}\n", s.key->name, deck_value(s.entry.value));
    return deck + "/\n";
}

}  // namespace microimpact
