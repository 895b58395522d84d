// microimpact-perturb: test helper for microimpact-compare. Writes a copy of a table (either
// format) in which one cell is changed and every other byte is kept:
//   microimpact-perturb IN ROW COLUMN ULPS OUT     move a real by ULPS units in the last place
//   microimpact-perturb --set TEXT IN ROW COLUMN OUT   replace the cell's text verbatim
// ROW is the 1-based data row, COLUMN the full column name. The moved value is written in the
// style of the original token (exponent letter, exponent digits, precision) and is checked to
// read back as exactly the intended double. Exit 0 on success, 2 on any error.

#include "table.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace {

using microimpact::compare::Format;
using microimpact::compare::parse_real;
using microimpact::compare::Table;

constexpr const char* usage =
    "usage: microimpact-perturb IN ROW COLUMN ULPS OUT\n"
    "       microimpact-perturb --set TEXT IN ROW COLUMN OUT\n"
    "Writes OUT, a copy of the table IN (Fortran text or CSV) with one cell changed: the real\n"
    "in data row ROW (1-based) of column COLUMN (full name, e.g. 'cor[-]') moved by ULPS\n"
    "units in the last place (signed; std::nextafter), or with --set its text replaced by\n"
    "TEXT verbatim (e.g. a word, 'null', or a number). Exit 0 on success, 2 on error.\n";

struct Failure {
    std::string message;
};

long long to_integer(std::string_view text, const char* what)
{
    long long value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
        throw Failure{std::string(what) + " must be an integer, not '" + std::string(text) + "'"};
    return value;
}

double move_by_ulps(double x, long long ulps)
{
    const double direction = ulps > 0 ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity();
    for (long long i = 0; i < (ulps > 0 ? ulps : -ulps); ++i) x = std::nextafter(x, direction);
    return x;
}

// Writes x in the style of `original`: same exponent letter and case, at least as many
// exponent digits, same mantissa precision (but never fewer than the 17 significant digits
// that make any double round-trip).
std::string format_like(double x, std::string_view original)
{
    char buffer[64];
    std::size_t e = original.find_first_of("eEdD");
    if (e == std::string_view::npos) {
        std::snprintf(buffer, sizeof buffer, "%.17g", x);
        return buffer;
    }
    std::size_t dot = original.find('.');
    int precision = dot != std::string_view::npos && dot < e ? static_cast<int>(e - dot - 1) : 17;
    if (precision < 16) precision = 16;
    std::size_t exponent_digits = original.size() - e - 1;
    if (exponent_digits > 0 && (original[e + 1] == '+' || original[e + 1] == '-')) --exponent_digits;

    std::snprintf(buffer, sizeof buffer, "%.*e", precision, x);  // d.ddde[+-]XX
    std::string text = buffer;
    std::size_t pe = text.find('e');
    std::string mantissa = text.substr(0, pe);
    char sign = text[pe + 1];
    std::string digits = text.substr(pe + 2);
    if (digits.size() < exponent_digits) digits.insert(0, exponent_digits - digits.size(), '0');
    if (original.front() == '+' && mantissa.front() != '-') mantissa.insert(0, 1, '+');
    return mantissa + original[e] + sign + digits;
}

// Replaces the token at [pos, pos + len) by `replacement`. In the Fortran format, keeps the
// columns aligned: pads a shorter token on the left, and lets a longer one take blanks from
// its left (always leaving one blank after the previous field).
void splice(Table& table, std::size_t pos, std::size_t len, std::string replacement)
{
    if (table.format == Format::fortran) {
        if (replacement.size() < len) {
            replacement.insert(0, len - replacement.size(), ' ');
        } else {
            std::size_t extra = replacement.size() - len;
            std::size_t blanks = 0;
            while (blanks < pos && table.text[pos - blanks - 1] == ' ') ++blanks;
            bool at_line_start = blanks == pos || table.text[pos - blanks - 1] == '\n';
            std::size_t available = at_line_start ? blanks : (blanks > 0 ? blanks - 1 : 0);
            std::size_t take = extra < available ? extra : available;
            pos -= take;
            len += take;
        }
    }
    table.text.replace(pos, len, replacement);
}

int run(int argc, char** argv)
{
    std::string_view set_text;
    bool set = false;
    int first = 1;
    if (argc > 1 && std::string_view(argv[1]) == "--set") {
        if (argc != 7) throw Failure{"--set needs TEXT IN ROW COLUMN OUT"};
        set = true;
        set_text = argv[2];
        first = 3;
    } else if (argc != 6) {
        throw Failure{"expected IN ROW COLUMN ULPS OUT"};
    }
    const std::string in = argv[first];
    const long long row = to_integer(argv[first + 1], "ROW");
    const std::string_view column = argv[first + 2];
    const std::string out = set ? argv[first + 3] : argv[first + 4];

    Table table = microimpact::compare::read_table(in);
    if (row < 1 || static_cast<unsigned long long>(row) > table.rows.size())
        throw Failure{in + ": no data row " + std::to_string(row) + " (the table has " +
                      std::to_string(table.rows.size()) + ")"};
    auto index = table.column_index(column);
    if (!index) throw Failure{in + ": no column '" + std::string(column) + "'"};
    const std::size_t line = table.rows[static_cast<std::size_t>(row - 1)].line;
    const auto cell = table.rows[static_cast<std::size_t>(row - 1)].cells[*index];
    const std::string original(table.token(cell));
    const std::string at = in + ":" + std::to_string(line) + ": ";

    std::string replacement;
    if (set) {
        replacement = set_text;
    } else {
        const long long ulps = to_integer(argv[first + 3], "ULPS");
        if (ulps > 100000000 || ulps < -100000000) throw Failure{"|ULPS| is limited to 1e8"};
        double x = 0;
        if (cell.null || !parse_real(original, x) || !std::isfinite(x))
            throw Failure{at + "cell '" + std::string(column) + "' is not a finite real: '" +
                          original + "'"};
        const double moved = move_by_ulps(x, ulps);
        if (!std::isfinite(moved)) throw Failure{at + "moving by that many ULPs overflows"};
        replacement = format_like(moved, original);
        double back = 0;
        if (!parse_real(replacement, back) ||
            std::bit_cast<unsigned long long>(back) != std::bit_cast<unsigned long long>(moved))
            throw Failure{"internal error: '" + replacement + "' does not read back exactly"};
    }
    splice(table, cell.pos, cell.len, replacement);

    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    file << table.text;
    file.close();
    if (!file) throw Failure{out + ": cannot write"};
    std::printf("%s: row %lld (line %zu), %s: %s -> %s\n", out.c_str(), row, line,
                std::string(column).c_str(), original.empty() ? "(empty)" : original.c_str(),
                replacement.empty() ? "(empty)" : replacement.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 2 && (std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "-h")) {
        std::fputs(usage, stdout);
        return 0;
    }
    try {
        return run(argc, argv);
    } catch (const Failure& f) {
        std::fprintf(stderr, "microimpact-perturb: error: %s\n%s", f.message.c_str(), usage);
    } catch (const std::exception& e) {  // TableError and anything unexpected
        std::fprintf(stderr, "microimpact-perturb: error: %s\n", e.what());
    }
    return 2;
}
