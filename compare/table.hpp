// Reader for the two table formats of docs/formats.md, shared by microimpact-compare and
// its test helper microimpact-perturb.
//   Fortran: whitespace-separated; `#` comments; the column names are on the comment line
//            `# columns: name name ...` before the data; a missing value is the token `null`.
//   C++:     CSV; `#` comment lines, then one header line, then the rows; a missing value is
//            an empty field. No quoting (the tables never need it).
// The format is detected by content: a `# columns:` comment before the first non-comment
// line means Fortran, anything else is read as CSV.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace microimpact::compare {

enum class Format { fortran, csv };

const char* format_name(Format format);

// One field of a data row, located in Table::text by byte offset so that a helper can
// rewrite a single value and leave every other byte of the file untouched.
struct Cell {
    std::size_t pos = 0;  // first byte of the (trimmed) token
    std::size_t len = 0;  // 0 for a CSV null
    bool null = false;
};

struct Row {
    std::size_t line = 0;  // 1-based line number in the file
    std::vector<Cell> cells;
};

struct Table {
    std::string path;
    std::string text;  // the whole file
    Format format = Format::csv;
    std::vector<std::string> columns;
    std::size_t header_line = 0;  // line of `# columns:` or of the CSV header
    std::vector<Row> rows;

    std::string_view token(const Cell& cell) const
    {
        return std::string_view(text).substr(cell.pos, cell.len);
    }
    std::optional<std::size_t> column_index(std::string_view name) const;
};

// Anything that makes a file unusable as a table. what() is one line, "path:line: problem"
// (or "path: problem" when no line applies).
struct TableError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Reads and splits a table; throws TableError for unreadable files, binary content, a missing
// header, duplicate or empty column names and ragged rows.
Table read_table(const std::string& path);

// True if the whole token is a double: decimal or exponent form, optional leading '+',
// Fortran 'D' exponent, inf/infinity/nan in any case. The empty token is not a number.
bool parse_real(std::string_view token, double& value);

// True if the whole token is a decimal integer (optional sign) that fits in 64 bits.
bool parse_integer(std::string_view token, long long& value);

}  // namespace microimpact::compare
