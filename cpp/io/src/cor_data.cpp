// The COR data reader (docs/formats.md, "COR data"): a small CSV dialect, comma-separated,
// no quoting (the fields are numbers), `#` comments as in the tables this program writes,
// so that a sweep table or a fit.csv reads back as data.
#include "microimpact/io/cor_data.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "microimpact/io/case_file.hpp"

namespace microimpact {
namespace {

// One physical line with its number (1-based), without its end (\n or \r\n).
struct Line {
    std::size_t number;
    std::string_view text;
};

std::vector<Line> content_lines(std::string_view text) {
    std::vector<Line> lines;
    std::size_t number = 0;
    while (!text.empty()) {
        ++number;
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos || line[first] == '#') continue;
        lines.push_back({number, line});
    }
    return lines;
}

std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    for (;;) {
        const std::size_t comma = line.find(',');
        out.push_back(trim_blanks(line.substr(0, comma)));
        if (comma == std::string_view::npos) return out;
        line.remove_prefix(comma + 1);
    }
}

// The columns the fit reads: the plain name or the name with its unit, as the tables write it.
struct Column {
    std::string_view name, with_unit;
    std::optional<std::size_t> index;
};

std::array<Column, 3> header_columns(const Line& header, const std::string& source) {
    std::array<Column, 3> cols{{{"v0", "v0[m/s]", {}}, {"cor", "cor[-]", {}}, {"sigma", "sigma[-]", {}}}};
    const std::vector<std::string_view> names = fields(header.text);
    for (std::size_t k = 0; k < names.size(); ++k)
        for (Column& c : cols)
            if (names[k] == c.name || names[k] == c.with_unit) {
                if (c.index)
                    throw InputError(fmt::format("{}:{}: {}: column given twice", source, header.number, c.name));
                c.index = k;
            }
    for (std::size_t k = 0; k < 2; ++k)
        if (!cols[k].index)
            throw InputError(fmt::format("{}:{}: {}: missing column (the header needs {} or {}; found \"{}\")",
                                         source, header.number, cols[k].name, cols[k].name, cols[k].with_unit,
                                         header.text));
    return cols;
}

double number_field(const std::vector<std::string_view>& row, const Column& c, const Line& line,
                    const std::string& source) {
    if (*c.index >= row.size())
        throw InputError(fmt::format("{}:{}: {}: missing field (the row has {} fields)", source, line.number, c.name,
                                     row.size()));
    const std::string_view f = row[*c.index];
    // from_chars takes no leading '+'; a spreadsheet may write one.
    const std::string_view digits = f.size() > 1 && f[0] == '+' && f[1] != '-' ? f.substr(1) : f;
    double x = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
    // from_chars reads "inf" and "nan": validate_cor_data refuses them with the value.
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        throw InputError(fmt::format("{}:{}: {}: not a number: \"{}\"", source, line.number, c.name, f));
    return x;
}

}  // namespace

std::string_view trim_blanks(std::string_view s) {
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

CorData parse_cor_data(std::string_view text, const std::string& source) {
    const std::vector<Line> lines = content_lines(text);
    if (lines.empty()) throw InputError(fmt::format("{}: no header and no data (empty, or comments only)", source));
    const std::array<Column, 3> cols = header_columns(lines.front(), source);
    if (lines.size() == 1) throw InputError(fmt::format("{}: no data rows after the header", source));
    CorData d;
    for (std::size_t k = 1; k < lines.size(); ++k) {
        const std::vector<std::string_view> row = fields(lines[k].text);
        d.v0.push_back(number_field(row, cols[0], lines[k], source));
        d.cor.push_back(number_field(row, cols[1], lines[k], source));
        if (cols[2].index) d.sigma.push_back(number_field(row, cols[2], lines[k], source));
    }
    try {
        validate_cor_data(d);
    } catch (const FitInputError& e) {
        throw InputError(fmt::format("{}:{}: {}: {}", source, lines[e.point + 1].number, e.key, e.what()));
    }
    return d;
}

CorData read_cor_data(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(fmt::format("{}: cannot open: is a directory", path));
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw InputError(fmt::format("{}: cannot open: {}", path, err != 0 ? std::strerror(err) : "cannot open the file"));
    }
    std::string text;
    std::array<char, 65536> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_cor_data_bytes)
            throw InputError(fmt::format("{}: cannot read: larger than {} bytes", path, max_cor_data_bytes));
    }
    if (in.bad()) throw InputError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
    return parse_cor_data(text, path);
}

}  // namespace microimpact
