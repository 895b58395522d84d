// Files of impact velocities: one per line, the numbers of the case-file language, read by its
// lexer; or the v0 column of a data file (io/cor_data.hpp), sorted, repeats dropped. Checked by
// the core's rules of an explicit list.
#include "microimpact/io/velocity_list.hpp"

#include <algorithm>
#include <numeric>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "case_value_syntax.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/cor_data.hpp"
#include "microimpact/io/messages.hpp"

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

VelocityList plain_list(const std::string& text, const std::string& path) {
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
    return list;
}

// A data file's v0 column: measured in any order, with repeated measurements at one velocity;
// a sweep computes each velocity once, in ascending order.
VelocityList data_list(const std::string& text, const std::string& path) {
    const DataVelocities data = parse_data_velocities(text, path);
    for (std::size_t k = 0; k < data.v0.size(); ++k) try {  // finite and > 0 before sorting
            validate_list_velocity("v0", data.v0[k], std::nullopt);
        } catch (const ParameterError& e) {
            throw input_error(e, fmt::format("{}:{}", path, data.lines[k]));
        }
    std::vector<std::size_t> order(data.v0.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return data.v0[a] < data.v0[b]; });
    VelocityList list;
    for (const std::size_t k : order) {
        if (!list.velocities.empty() && list.velocities.back() == data.v0[k]) {
            ++list.duplicates;
            continue;
        }
        list.velocities.push_back(data.v0[k]);
        list.lines.push_back(data.lines[k]);
    }
    return list;
}

}  // namespace

VelocityList read_velocity_list(const std::string& path) {
    const std::string text = read_text_file(path, max_velocity_list_bytes, "a list of velocities");
    VelocityList list = starts_with_header(text) ? data_list(text, path) : plain_list(text, path);
    try {
        validate_velocity_count("v0", list.velocities.size());
    } catch (const ParameterError& e) {
        throw InputError(path + ": " + e.reason());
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
