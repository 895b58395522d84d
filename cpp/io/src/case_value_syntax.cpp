// The values of the case-file language (docs/model.md section 1.3). Each form of TOML, and of
// Fortran namelists, that the language leaves out is refused with a message of its own.
#include "case_value_syntax.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace microimpact::case_syntax {

void refuse(const Place& at, std::size_t offset, std::string_view what) {
    const std::string key = at.key.empty() ? std::string() : std::string(at.key) + ": ";
    if (at.line == 0) throw InputError(fmt::format("{}: {}{}", at.source, key, what));
    throw InputError(fmt::format("{}:{}:{}: {}{}", at.source, at.line, at.column + offset, key, what));
}

namespace {

bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

bool is_letter(char ch) { return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z'); }

// What a number, a bare word or a date is made of; a value of that kind ends at anything else.
bool is_word_char(char ch) {
    return is_digit(ch) || is_letter(ch) || ch == '+' || ch == '-' || ch == '.' || ch == '_' || ch == ':';
}

std::size_t digits_at(std::string_view s, std::size_t i) {
    std::size_t n = 0;
    while (i + n < s.size() && is_digit(s[i + n])) ++n;
    return n;
}

// A basic string "...": on one line, no escapes, no tabs, at most max_value_length characters,
// no blank at either end (the Fortran cannot see trailing blanks in its character variable).
std::pair<CaseValue, std::size_t> lex_string(std::string_view rest, const Place& at) {
    if (rest.starts_with(R"(""")")) refuse(at, 0, "multi-line strings are not allowed in a case file");
    std::size_t end = 1;
    for (; end < rest.size() && rest[end] != '"'; ++end) {
        if (rest[end] == '\\') refuse(at, end, "escape sequences (\\) are not allowed in a string");
        if (rest[end] == '\t') refuse(at, end, "tabs are not allowed in a string");
    }
    if (end == rest.size()) refuse(at, 0, "unterminated string (the closing \" must be on the same line)");
    const std::string_view text = rest.substr(1, end - 1);
    if (text.size() > max_value_length)
        refuse(at, 0, fmt::format("a string of more than {} characters", max_value_length));
    if (!text.empty() && (text.front() == ' ' || text.back() == ' '))
        refuse(at, 0, "a string may not begin or end with a blank");
    return {CaseValue{ValueType::string, std::string(text)}, end + 1};
}

bool is_date_or_time(std::string_view word) {
    return (digits_at(word, 0) == 4 && word.size() > 4 && word[4] == '-') ||
           (digits_at(word, 0) == 2 && word.size() > 2 && word[2] == ':');
}

bool is_capitalised_special(std::string_view body) {
    std::string lower(body);
    for (char& ch : lower) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    return lower != body && (lower == "inf" || lower == "nan" || lower == "infinity");
}

// Words that are not numbers of the language but would be TOML or Fortran values.
void refuse_other_words(std::string_view word, std::string_view body, const Place& at) {
    if (word == "true" || word == "false") refuse(at, 0, "booleans are not allowed");
    if (is_date_or_time(word)) refuse(at, 0, "dates and times are not allowed");
    if (body.starts_with("0x")) refuse(at, 0, "hexadecimal integers (0x) are not allowed: write the number in decimal");
    if (body.starts_with("0o")) refuse(at, 0, "octal integers (0o) are not allowed: write the number in decimal");
    if (body.starts_with("0b")) refuse(at, 0, "binary integers (0b) are not allowed: write the number in decimal");
    if (const std::size_t at_ = word.find('_'); at_ != std::string_view::npos)
        refuse(at, at_, "digit separators (_) are not allowed in a number");
    if (is_capitalised_special(body)) refuse(at, 0, "infinity and NaN are written inf and nan, in lower case");
    if (word.size() > max_value_length)
        refuse(at, 0, fmt::format("a number of more than {} characters", max_value_length));
}

[[noreturn]] void refuse_not_a_value(std::string_view word, const Place& at) {
    refuse(at, 0,
           fmt::format("`{}` is not a value (numbers are written as 120, 0.6e-6, -1.5E+3, inf or nan; strings in "
                       "double quotes)",
                       word));
}

// Checks `body` (a number without its sign, which takes `sign` bytes) against the grammar
// 0|[1-9][0-9]* then optionally .[0-9]+ then optionally [eE][+-]?[0-9]+; true if it is an integer.
bool check_number_form(std::string_view word, std::string_view body, std::size_t sign, const Place& at) {
    const std::size_t int_digits = digits_at(body, 0);
    if (int_digits == 0 && body.starts_with('.'))
        refuse(at, 0, "a number needs a digit before the decimal point (0.5, not .5)");
    if (int_digits == 0) refuse_not_a_value(word, at);
    if (int_digits > 1 && body[0] == '0') refuse(at, sign, "leading zeros are not allowed in a number");
    std::size_t i = int_digits;
    const bool integer = i == body.size();
    if (i < body.size() && body[i] == '.') {
        const std::size_t n = digits_at(body, i + 1);
        if (n == 0) refuse(at, sign + i, "a number needs a digit after the decimal point (5.0, not 5.)");
        i += 1 + n;
    }
    if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < body.size() && (body[j] == '+' || body[j] == '-')) ++j;
        const std::size_t n = digits_at(body, j);
        if (n == 0) refuse(at, sign + i, "an exponent needs digits (1e-6, not 1e)");
        i = j + n;
    }
    if (i != body.size()) refuse_not_a_value(word, at);
    return integer;
}

// The double nearest to the text (strtod's, gfortran's and toml++'s reading), or InputError
// when it is beyond the range of a double or so small that it would round to zero.
double read_double(std::string_view digits, const Place& at) {
    double x = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
    if (ec == std::errc::result_out_of_range) {
        if (std::isinf(std::strtod(std::string(digits).c_str(), nullptr)))
            refuse(at, 0, "beyond the range of a double (the largest is 1.7976931348623157e308)");
        refuse(at, 0, "too small for a double: it would round to 0 (the smallest is 4.9e-324)");
    }
    if (ec != std::errc() || end != digits.data() + digits.size())
        refuse(at, 0, "not a number");  // unreachable: the grammar was checked
    return x;
}

CaseValue read_number(std::string_view word, const Place& at) {
    const std::size_t sign = word.front() == '+' || word.front() == '-' ? 1 : 0;
    const std::string_view body = word.substr(sign);
    // from_chars takes no '+'; a '-' it reads itself.
    const std::string_view digits = word.front() == '+' ? word.substr(1) : word;
    CaseValue v{ValueType::real, std::string(word)};
    const bool special = body == "inf" || body == "nan";
    if (!special && check_number_form(word, body, sign, at)) {
        v.type = ValueType::integer;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v.integer);
        if (ec != std::errc() || end != digits.data() + digits.size())
            refuse(at, 0, "integer out of the 64-bit range (-9223372036854775808 to 9223372036854775807)");
    }
    v.real = read_double(digits, at);
    return v;
}

std::pair<CaseValue, std::size_t> lex_word(std::string_view rest, const Place& at) {
    std::size_t n = 0;
    while (n < rest.size() && is_word_char(rest[n])) ++n;
    if (n == 0) refuse(at, 0, "expected a value: a number, or a string in double quotes");
    const std::string_view word = rest.substr(0, n);
    const std::size_t sign = word.front() == '+' || word.front() == '-' ? 1 : 0;
    refuse_other_words(word, word.substr(sign), at);
    return {read_number(word, at), n};
}

}  // namespace

std::pair<CaseValue, std::size_t> lex_value(std::string_view rest, const Place& at) {
    switch (rest.front()) {
        case '"': return lex_string(rest, at);
        case '\'':
            refuse(at, 0, rest.starts_with("'''") ? "multi-line strings are not allowed in a case file"
                                                  : "literal strings ('...') are not allowed: write the string in "
                                                    "double quotes");
        case '{': refuse(at, 0, "inline tables are not allowed (a case file is flat)");
        default: return lex_word(rest, at);
    }
}

std::pair<CaseValue, std::size_t> lex_array_number(std::string_view rest, const Place& at) {
    switch (rest.front()) {
        case '"':
        case '\'': refuse(at, 0, "an array holds numbers only (velocities = [0.1, 0.5, 2])");
        case '[': refuse(at, 0, "nested arrays are not allowed");
        case '{': refuse(at, 0, "inline tables are not allowed (a case file is flat)");
        case ',': refuse(at, 0, "expected a number before `,`");
        default:
            if (!is_word_char(rest.front())) refuse(at, 0, "expected a number, `,` or `]` in an array");
            return lex_word(rest, at);
    }
}

}  // namespace microimpact::case_syntax

namespace microimpact {

std::optional<double> number_value(std::string_view text) {
    const std::string source;
    try {
        const auto [value, length] = case_syntax::lex_word(text, case_syntax::Place{source, 1, 1, {}});
        if (length == text.size()) return value.real;
    } catch (const InputError&) {
        // not a number of the language: the caller names the argument
    }
    return std::nullopt;
}

}  // namespace microimpact
