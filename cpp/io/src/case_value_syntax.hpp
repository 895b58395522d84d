// The values of the case-file language (docs/model.md section 1.3): decimal integers, TOML
// floats and basic strings without escapes. Internal to the lexer (case_syntax.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "microimpact/io/case_syntax.hpp"

namespace microimpact::case_syntax {

// Where a piece of text is, for messages "SOURCE:LINE:COLUMN: KEY: what".
struct Place {
    const std::string& source;
    std::size_t line;     // 0: text given outside a file (--set), named without a position
    std::size_t column;   // of the text's first byte
    std::string_view key; // empty before the key is known
};

// Throws InputError naming the place `offset` bytes after `at` (only the source for line 0).
[[noreturn]] void refuse(const Place& at, std::size_t offset, std::string_view what);

// The value at the start of `rest` (the rest of the line from the value's first byte) and the
// number of bytes it takes. Throws InputError for anything that is not a value of the language.
// Not an array: the lexer of lines (case_syntax.cpp) reads those, which may span lines.
std::pair<CaseValue, std::size_t> lex_value(std::string_view rest, const Place& at);

// The same for an element of an array, which must be a number (integer or real).
std::pair<CaseValue, std::size_t> lex_array_number(std::string_view rest, const Place& at);

}  // namespace microimpact::case_syntax
