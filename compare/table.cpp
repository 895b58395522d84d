#include "table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>

namespace microimpact::compare {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// [begin, end) of s without leading and trailing blanks.
std::pair<std::size_t, std::size_t> trim(std::string_view s, std::size_t begin, std::size_t end)
{
    while (begin < end && is_blank(s[begin])) ++begin;
    while (end > begin && is_blank(s[end - 1])) --end;
    return {begin, end};
}

std::string where(const std::string& path, std::size_t line)
{
    return path + ":" + std::to_string(line) + ": ";
}

// Splits [begin, end) of text into fields: on blanks for Fortran, on commas for CSV.
std::vector<Cell> split_fields(std::string_view text, std::size_t begin, std::size_t end,
                               Format format)
{
    std::vector<Cell> cells;
    if (format == Format::fortran) {
        std::size_t i = begin;
        while (true) {
            while (i < end && is_blank(text[i])) ++i;
            if (i == end) break;
            std::size_t j = i;
            while (j < end && !is_blank(text[j])) ++j;
            Cell cell{i, j - i, false};
            cell.null = text.substr(i, j - i) == "null";
            cells.push_back(cell);
            i = j;
        }
    } else {
        std::size_t field_begin = begin;
        while (true) {
            std::size_t comma = text.find(',', field_begin);
            std::size_t field_end = (comma == std::string_view::npos || comma > end) ? end : comma;
            auto [b, e] = trim(text, field_begin, field_end);
            cells.push_back(Cell{b, e - b, b == e});
            if (field_end == end) break;
            field_begin = field_end + 1;
        }
    }
    return cells;
}

// The names after `columns:` if the comment line is a Fortran column line.
std::optional<std::string_view> fortran_column_list(std::string_view comment)
{
    comment.remove_prefix(1);  // '#'
    while (!comment.empty() && is_blank(comment.front())) comment.remove_prefix(1);
    constexpr std::string_view key = "columns:";
    if (comment.substr(0, key.size()) != key) return std::nullopt;
    return comment.substr(key.size());
}

}  // namespace

const char* format_name(Format format) { return format == Format::fortran ? "fortran" : "csv"; }

std::optional<std::size_t> Table::column_index(std::string_view name) const
{
    auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) return std::nullopt;
    return static_cast<std::size_t>(it - columns.begin());
}

bool parse_real(std::string_view token, double& value)
{
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);  // from_chars rejects a leading '+'; Fortran may write one
        if (!token.empty() && (token.front() == '+' || token.front() == '-')) return false;
    }
    if (token.empty()) return false;
    std::string buffer(token);
    // Fortran double-precision exponent letter; only in numeric tokens (not "infinity" etc.).
    if (std::isdigit(static_cast<unsigned char>(buffer.front())) || buffer.front() == '.' ||
        buffer.front() == '-') {
        std::replace(buffer.begin(), buffer.end(), 'D', 'E');
        std::replace(buffer.begin(), buffer.end(), 'd', 'e');
    }
    const char* first = buffer.data();
    const char* last = first + buffer.size();
    auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last;
}

bool parse_integer(std::string_view token, long long& value)
{
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty() || token.front() == '+') return false;
    const char* last = token.data() + token.size();
    auto [ptr, ec] = std::from_chars(token.data(), last, value);
    return ec == std::errc() && ptr == last;
}

namespace {

// The whole file, refused if it is not a text table (control bytes other than tab/CR/LF:
// binary, wrong file).
std::string read_text(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw TableError(path + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw TableError(path + ": cannot open file");
    std::string text(std::istreambuf_iterator<char>(in), {});
    if (in.bad()) throw TableError(path + ": read error");
    std::size_t line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') ++line;
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", c);
            throw TableError(where(path, line) + "not a text table (control byte " + hex +
                             " at offset " + std::to_string(i) + ")");
        }
    }
    return text;
}

// Splits the lines of a table's text into its header and rows, one line at a time.
class TableParser {
public:
    explicit TableParser(Table& table) : table_(table), text_(table.text) {}

    void line(std::size_t number, std::size_t b, std::size_t e)
    {
        const std::string_view content = text_.substr(b, e - b);
        if (content.front() == '#') {
            if (!have_header_)
                if (auto list = fortran_column_list(content)) {
                    column_list_ = list;
                    column_line_ = number;
                }
            return;
        }
        if (!have_header_) {
            have_header_ = true;
            if (column_list_) {
                set_fortran_columns();
            } else {
                set_csv_columns(number, b, e);
                return;  // the header is not a data row
            }
        }
        add_row(number, b, e);
    }

    void finish()
    {
        if (!have_header_) {
            if (!column_list_)
                throw TableError(table_.path + ": no table: the file is empty or has only comments");
            set_fortran_columns();  // a column line and no rows: a valid, empty table
        }
        if (table_.columns.empty()) throw TableError(where(table_.path, table_.header_line) + "no column names");
        std::set<std::string_view> seen;
        for (const std::string& name : table_.columns)
            if (!seen.insert(name).second)
                throw TableError(where(table_.path, table_.header_line) + "duplicate column '" + name + "'");
    }

private:
    void set_fortran_columns()
    {
        table_.format = Format::fortran;
        table_.header_line = column_line_;
        // column_list_ is a view into the text, so the row splitter can split it in place.
        const auto list_begin = static_cast<std::size_t>(column_list_->data() - text_.data());
        for (const Cell& cell : split_fields(text_, list_begin, list_begin + column_list_->size(), Format::fortran))
            table_.columns.emplace_back(table_.token(cell));
    }

    void set_csv_columns(std::size_t number, std::size_t b, std::size_t e)
    {
        table_.format = Format::csv;
        table_.header_line = number;
        for (const Cell& cell : split_fields(text_, b, e, Format::csv)) {
            if (cell.null) throw TableError(where(table_.path, number) + "empty column name in the CSV header");
            table_.columns.emplace_back(table_.token(cell));
        }
    }

    void add_row(std::size_t number, std::size_t b, std::size_t e)
    {
        Row row{number, split_fields(text_, b, e, table_.format)};
        if (row.cells.size() != table_.columns.size())
            throw TableError(where(table_.path, number) + "ragged row: " + std::to_string(row.cells.size()) +
                             " fields, but " + std::to_string(table_.columns.size()) + " columns (line " +
                             std::to_string(table_.header_line) + ")" +
                             (table_.format == Format::fortran && row.cells.size() < table_.columns.size()
                                  ? "; fields run together? they need a blank between them"
                                  : ""));
        table_.rows.push_back(std::move(row));
    }

    Table& table_;
    std::string_view text_;
    bool have_header_ = false;
    std::optional<std::string_view> column_list_;  // from the last `# columns:` comment
    std::size_t column_line_ = 0;
};

}  // namespace

Table read_table(const std::string& path)
{
    Table table;
    table.path = path;
    table.text = read_text(path);
    const std::string_view text = table.text;
    TableParser parser(table);
    std::size_t line = 0;
    for (std::size_t begin = 0; begin < text.size();) {
        const std::size_t newline = text.find('\n', begin);
        std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        const std::size_t next = newline == std::string_view::npos ? text.size() : newline + 1;
        ++line;
        if (end > begin && text[end - 1] == '\r') --end;  // CRLF files
        const auto [b, e] = trim(text, begin, end);
        begin = next;
        if (b != e) parser.line(line, b, e);  // blank lines are skipped
    }
    parser.finish();
    return table;
}

}  // namespace microimpact::compare
