// Files of impact velocities, one per line: the numbers of the case-file language, read by its
// lexer, checked by the core's rules of an explicit list.
#include "microimpact/io/velocity_list.hpp"

#include <algorithm>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "case_value_syntax.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

std::size_t skip_blanks(std::string_view s, std::size_t i) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return i;
}

// The number on one line (not blank, not a comment) that starts at line[i].
double line_velocity(std::string_view line, std::size_t i, const case_syntax::Place& at) {
    const auto [value, length] = case_syntax::lex_value(line.substr(i), at);
    if (value.type != ValueType::integer && value.type != ValueType::real)
        case_syntax::refuse(at, 0, "expected a number (one velocity in m/s per line), got a string");
    const std::size_t rest = skip_blanks(line, i + length);
    if (rest < line.size() && line[rest] != '#')
        case_syntax::refuse(at, rest - i, "unexpected text after the value (one velocity per line)");
    return value.real;
}

}  // namespace

VelocityList read_velocity_list(const std::string& path) {
    const std::string text = read_text_file(path, max_velocity_list_bytes, "a list of velocities");
    VelocityList list;
    std::size_t line_no = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        std::string_view line = std::string_view(text).substr(start, end - start);
        start = end + 1;
        ++line_no;
        if (line.ends_with('\r')) line.remove_suffix(1);
        const std::size_t i = skip_blanks(line, 0);
        if (i == line.size() || line[i] == '#') continue;
        list.velocities.push_back(line_velocity(line, i, {path, line_no, i + 1, "v0"}));
        list.lines.push_back(line_no);
    }
    try {
        validate_velocity_count("v0", list.velocities.size());
    } catch (const ParameterError& e) {
        throw InputError(path + ": " + describe(e, {&fortran_es24_16e3, &fortran_es10_3}));
    }
    for (std::size_t k = 0; k < list.velocities.size(); ++k) {
        try {
            validate_list_velocity("v0", list.velocities[k], k ? std::optional(list.velocities[k - 1]) : std::nullopt);
        } catch (const ParameterError& e) {
            throw input_error(e, fmt::format("{}:{}", path, list.lines[k]));
        }
    }
    return list;
}

}  // namespace microimpact
