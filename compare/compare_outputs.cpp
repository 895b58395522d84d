// microimpact-compare: compares two output tables of the Fortran reference and the C++ port
// (either format, docs/formats.md) column by column and decides whether they agree within the
// tolerance policy below. README.md describes the tiers, the report and the exit codes.

#include "table.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace policy {
// ---- Tolerance policy: the one place that says what "agree" means (README.md, "Tiers"). ----
// Strict tier, the default and what the cross-validation enforces:
//   - every real within strict_max_ulp units in the last place. The ULP distance is the
//     difference of the two doubles' positions in the monotone integer ordering of doubles,
//     so it is exact across binades; +0 and -0 coincide; NaN never matches (not even NaN);
//     an infinity matches only the same infinity;
//   - integer columns, word columns and nulls identical.
// Why 2 and not 0: both programs execute the same IEEE operations in the same order (-O2
// -ffp-contract=off, no fast-math), so what may remain is the last-bit rounding of library
// functions (pow, cbrt, exp) that the two runtimes may implement differently, carried through
// a few operations. A real divergence of the algorithm shows up far above 2 ULP.
// --max-ulp N replaces strict_max_ulp (experiments); --informational reports but never fails.
constexpr std::uint64_t strict_max_ulp = 2;

// Integer-valued columns (docs/formats.md), matched by full name and compared exactly.
constexpr std::array<std::string_view, 4> integer_columns{"steps", "step", "yielded",
                                                          "coincides_with_yield"};
}  // namespace policy

namespace {

using microimpact::compare::Cell;
using microimpact::compare::format_name;
using microimpact::compare::parse_integer;
using microimpact::compare::parse_real;
using microimpact::compare::Table;
using microimpact::compare::TableError;

constexpr std::string_view program = "microimpact-compare";

constexpr std::string_view help_text = R"(usage: microimpact-compare [--max-ulp N] [--informational] [--quiet] A B

Compares two microimpact output tables (impact table, trajectory, thresholds), each in
either the Fortran text format or the C++ CSV format of docs/formats.md (detected by
content). Columns are matched by full name (e.g. v0[m/s]); both files must have the same
column names (in any order) and the same number of data rows. Comments are ignored.

Column kinds:
  integer  steps, step, yielded, coincides_with_yield: compared exactly as integers.
  real     a column whose non-null values (in both files) all parse as numbers.
  word     any other column (outcome, branch, kind, from, to): compared exactly.
  A null (Fortran `null`, CSV empty field) must be null on both sides.

Tiers:
  strict (default)  every real within @MAX_ULP@ ULP (units in the last place; +0 equals -0;
                    NaN never matches); integer, word and null cells identical.
  --max-ulp N       reals within N ULP instead of @MAX_ULP@ (experiments).
  --informational   print the same report, but exit 0 even when outside tolerance.

Other options:
  --quiet           print only failing columns, the worst point and the verdict.
  -h, --help        print this text and exit 0.

Report: one line per column (kind, largest ULP distance, its row and relative error,
mismatch counts with the first offending row and values), then the worst real point
(row, column, both values as %.17g, ULP distance, relative error), the first exact
mismatch if any, and a final verdict line. Rows are 1-based data rows: comment and
header lines are not counted.

Exit status:
  0  within tolerance (or --informational)
  1  outside tolerance: any real beyond the ULP limit, or any integer, word, null or
     NaN mismatch
  2  bad usage, unreadable or non-table file, different columns or row counts
)";

struct Options {
    std::uint64_t max_ulp = policy::strict_max_ulp;
    bool custom_ulp = false;
    bool informational = false;
    bool quiet = false;
    std::vector<std::string> files;
};

enum class Kind { real, integer, word };

const char* kind_name(Kind kind)
{
    switch (kind) {
    case Kind::real: return "real";
    case Kind::integer: return "integer";
    case Kind::word: return "word";
    }
    return "?";
}

// Position of a double in a monotone integer ordering: -denorm_min -> -1, -0 and +0 -> 0,
// +denorm_min -> 1, and so on up to the infinities.
std::int64_t ordered(double x)
{
    auto bits = std::bit_cast<std::int64_t>(x);
    return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
}

std::uint64_t ulp_distance(double a, double b)
{
    // Unsigned difference: the span from -max to +max does not fit in int64.
    auto ua = static_cast<std::uint64_t>(ordered(a));
    auto ub = static_cast<std::uint64_t>(ordered(b));
    return ordered(a) >= ordered(b) ? ua - ub : ub - ua;
}

double relative_error(double a, double b)
{
    double scale = std::max(std::fabs(a), std::fabs(b));
    return scale == 0 ? 0.0 : std::fabs(a - b) / scale;
}

struct ColumnReport {
    std::string name;
    Kind kind = Kind::word;
    std::size_t cells = 0;  // rows compared
    std::size_t reals = 0;  // cells with a finite number on both sides
    // Largest ULP distance and where (row 0: no real compared).
    std::uint64_t max_ulp = 0;
    std::size_t max_ulp_row = 0;
    double max_ulp_a = 0, max_ulp_b = 0, max_ulp_rel = 0;
    double max_rel = 0;
    std::size_t max_rel_row = 0;
    std::size_t over_tolerance = 0;  // reals beyond the ULP limit
    // Exact mismatches: word, integer, null against value, NaN, infinity; the first one.
    std::size_t exact = 0;
    std::size_t first_row = 0;
    std::string first_a, first_b;

    bool failed() const { return over_tolerance > 0 || exact > 0; }
};

bool is_integer_column(std::string_view name)
{
    return std::find(policy::integer_columns.begin(), policy::integer_columns.end(), name) !=
           policy::integer_columns.end();
}

bool all_real(const Table& table, std::size_t column)
{
    double ignored;
    for (const auto& row : table.rows) {
        const Cell& cell = row.cells[column];
        if (!cell.null && !parse_real(table.token(cell), ignored)) return false;
    }
    return true;
}

std::string shown(const Table& table, const Cell& cell)
{
    return cell.null ? std::string("null") : std::string(table.token(cell));
}

ColumnReport compare_column(const Table& a, std::size_t ia, const Table& b, std::size_t ib,
                            std::uint64_t max_ulp)
{
    ColumnReport report;
    report.name = a.columns[ia];
    if (is_integer_column(report.name))
        report.kind = Kind::integer;
    else if (all_real(a, ia) && all_real(b, ib))
        report.kind = Kind::real;
    else
        report.kind = Kind::word;

    for (std::size_t r = 0; r < a.rows.size(); ++r) {
        const Cell& ca = a.rows[r].cells[ia];
        const Cell& cb = b.rows[r].cells[ib];
        const std::size_t row = r + 1;
        ++report.cells;
        auto mismatch = [&] {
            if (report.exact++ == 0) {
                report.first_row = row;
                report.first_a = shown(a, ca);
                report.first_b = shown(b, cb);
            }
        };

        if (ca.null || cb.null) {
            if (ca.null != cb.null) mismatch();
            continue;
        }
        std::string_view ta = a.token(ca), tb = b.token(cb);
        double x = 0, y = 0;

        if (report.kind == Kind::integer) {
            long long i = 0, j = 0;
            bool numbers = parse_integer(ta, i) && parse_integer(tb, j);
            if (numbers ? i != j : ta != tb) mismatch();
        } else if (report.kind == Kind::word) {
            // Identical text, or the identical number: a stray word elsewhere in a numeric
            // column should not turn every differently spelled number into a mismatch.
            if (ta != tb && !(parse_real(ta, x) && parse_real(tb, y) && x == y)) mismatch();
        } else {
            parse_real(ta, x);  // all_real guaranteed both parse
            parse_real(tb, y);
            if (std::isnan(x) || std::isnan(y)) {
                mismatch();
                continue;
            }
            if (std::isinf(x) || std::isinf(y)) {
                if (x != y) mismatch();
                continue;
            }
            ++report.reals;
            std::uint64_t d = ulp_distance(x, y);
            double rel = relative_error(x, y);
            if (report.max_ulp_row == 0 || d > report.max_ulp) {
                report.max_ulp = d;
                report.max_ulp_row = row;
                report.max_ulp_a = x;
                report.max_ulp_b = y;
                report.max_ulp_rel = rel;
            }
            if (report.max_rel_row == 0 || rel > report.max_rel) {
                report.max_rel = rel;
                report.max_rel_row = row;
            }
            if (d > max_ulp) ++report.over_tolerance;
        }
    }
    return report;
}

std::string format(const char* fmt, double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, fmt, value);
    return buffer;
}

std::string number(std::uint64_t n) { return std::to_string(n); }

std::string column_summary(const ColumnReport& c, std::uint64_t max_ulp)
{
    std::string s;
    if (c.kind == Kind::real) {
        if (c.max_ulp_row == 0) {
            s = "no numeric cells on both sides";
        } else if (c.max_ulp == 0 && c.max_rel == 0) {
            s = "max 0 ulp (" + number(c.reals) + " reals, all equal)";
        } else {
            s = "max " + number(c.max_ulp) + " ulp at row " + number(c.max_ulp_row) + " (rel " +
                format("%.3g", c.max_ulp_rel) + ")";
            if (c.max_rel_row != c.max_ulp_row)
                s += ", max rel " + format("%.3g", c.max_rel) + " at row " + number(c.max_rel_row);
        }
        if (c.over_tolerance > 0)
            s += "; " + number(c.over_tolerance) + " of " + number(c.reals) + " > " +
                 number(max_ulp) + " ulp";
        if (c.exact > 0)
            s += "; " + number(c.exact) + " null/NaN/inf mismatch" + (c.exact > 1 ? "es" : "") +
                 ", first at row " + number(c.first_row) + ": " + c.first_a + " vs " + c.first_b;
    } else if (c.exact == 0) {
        s = "identical";
    } else {
        s = number(c.exact) + " of " + number(c.cells) + " differ, first at row " +
            number(c.first_row) + ": " + c.first_a + " vs " + c.first_b;
    }
    return s;
}

bool parse_options(int argc, char** argv, Options& options, std::string& error)
{
    bool only_files = false;
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (only_files || arg.empty() || arg.front() != '-' || arg == "-") {
            options.files.emplace_back(arg);
        } else if (arg == "--") {
            only_files = true;
        } else if (arg == "--informational") {
            options.informational = true;
        } else if (arg == "--quiet") {
            options.quiet = true;
        } else if (arg == "--max-ulp" || arg.substr(0, 10) == "--max-ulp=") {
            std::string_view value;
            if (arg == "--max-ulp") {
                if (i + 1 >= argc) {
                    error = "--max-ulp needs a value";
                    return false;
                }
                value = argv[++i];
            } else {
                value = arg.substr(10);
            }
            std::uint64_t n = 0;
            auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
            if (value.empty() || ec != std::errc() || ptr != value.data() + value.size()) {
                error = "--max-ulp needs a non-negative integer, not '" + std::string(value) + "'";
                return false;
            }
            options.max_ulp = n;
            options.custom_ulp = true;
        } else {
            error = "unknown option '" + std::string(arg) + "'";
            return false;
        }
    }
    if (options.files.size() != 2) {
        error = "expected two files, got " + std::to_string(options.files.size());
        return false;
    }
    return true;
}

// Names of `of`'s columns that `in` lacks, comma-separated.
std::string missing_columns(const Table& of, const Table& in)
{
    std::string list;
    for (const auto& name : of.columns)
        if (!in.column_index(name)) list += (list.empty() ? "" : ", ") + name;
    return list;
}

std::string row_extent(const Table& t)
{
    if (t.rows.empty())
        return t.path + " has 0 data rows (header at line " + number(t.header_line) + ")";
    return t.path + " has " + number(t.rows.size()) + " data rows (last at line " +
           number(t.rows.back().line) + ")";
}

int fail_usage(const std::string& message)
{
    std::fprintf(stderr, "%s: error: %s (try --help)\n", program.data(), message.c_str());
    return 2;
}

int fail_input(const std::string& message)
{
    std::fprintf(stderr, "%s: error: %s\n", program.data(), message.c_str());
    return 2;
}

int run(const Options& options)
{
    Table a, b;
    try {
        a = microimpact::compare::read_table(options.files[0]);
        b = microimpact::compare::read_table(options.files[1]);
    } catch (const TableError& e) {
        return fail_input(e.what());
    }

    // Shape: same column names, same row count; otherwise there is nothing to compare.
    std::string lacks_b = missing_columns(a, b), lacks_a = missing_columns(b, a);
    if (!lacks_b.empty() || !lacks_a.empty()) {
        std::string message = "columns differ:";
        if (!lacks_b.empty())
            message += " " + b.path + ":" + number(b.header_line) + " lacks " + lacks_b + ";";
        if (!lacks_a.empty())
            message += " " + a.path + ":" + number(a.header_line) + " lacks " + lacks_a + ";";
        message.pop_back();
        return fail_input(message);
    }
    if (a.rows.size() != b.rows.size())
        return fail_input("row counts differ: " + row_extent(a) + ", " + row_extent(b));

    std::vector<ColumnReport> reports;
    for (std::size_t ia = 0; ia < a.columns.size(); ++ia)
        reports.push_back(compare_column(a, ia, b, *b.column_index(a.columns[ia]), options.max_ulp));

    const std::string tier = options.custom_ulp
                                 ? "custom tier (--max-ulp " + number(options.max_ulp) + ")"
                                 : std::string("strict tier");
    if (!options.quiet) {
        std::printf("A: %s (%s, %zu rows, %zu columns)\n", a.path.c_str(), format_name(a.format),
                    a.rows.size(), a.columns.size());
        std::printf("B: %s (%s, %zu rows, %zu columns)\n", b.path.c_str(), format_name(b.format),
                    b.rows.size(), b.columns.size());
        std::printf("tolerance: %s: reals within %llu ulp; integer, word and null cells identical%s\n",
                    tier.c_str(), static_cast<unsigned long long>(options.max_ulp),
                    options.informational ? " (informational: exit 0 regardless)" : "");
    }

    std::size_t width = 0;
    for (const auto& c : reports) width = std::max(width, c.name.size());
    const ColumnReport* worst = nullptr;      // largest ULP distance
    const ColumnReport* first_exact = nullptr;  // earliest row with an exact mismatch
    std::size_t cells = 0, over = 0, exact = 0;
    for (const auto& c : reports) {
        cells += c.cells;
        over += c.over_tolerance;
        exact += c.exact;
        if (c.max_ulp_row != 0 && (!worst || c.max_ulp > worst->max_ulp)) worst = &c;
        if (c.exact > 0 && (!first_exact || c.first_row < first_exact->first_row)) first_exact = &c;
        if (options.quiet && !c.failed()) continue;
        std::printf("  %-*s  %-7s  %-4s  %s\n", static_cast<int>(width), c.name.c_str(),
                    kind_name(c.kind), c.failed() ? "FAIL" : "ok",
                    column_summary(c, options.max_ulp).c_str());
    }

    if (worst)
        std::printf("worst real: row %zu, column %s: A = %.17g, B = %.17g, %llu ulp, rel err %.3g\n",
                    worst->max_ulp_row, worst->name.c_str(), worst->max_ulp_a, worst->max_ulp_b,
                    static_cast<unsigned long long>(worst->max_ulp), worst->max_ulp_rel);
    else
        std::printf("worst real: none (no numeric cells on both sides)\n");
    if (first_exact)
        std::printf("first exact mismatch: row %zu, column %s: A = %s, B = %s (%zu exact mismatch%s in all)\n",
                    first_exact->first_row, first_exact->name.c_str(), first_exact->first_a.c_str(),
                    first_exact->first_b.c_str(), exact, exact == 1 ? "" : "es");

    const bool pass = over == 0 && exact == 0;
    std::string verdict;
    if (pass) {
        verdict = "PASS (" + tier + ": " + number(cells) + " cells, max " +
                  number(worst ? worst->max_ulp : 0) + " ulp <= " + number(options.max_ulp) + ")";
    } else {
        verdict = "FAIL (" + tier + ": " + number(over + exact) + " of " + number(cells) +
                  " cells outside tolerance: " + number(over) + " real" + (over == 1 ? "" : "s") +
                  " > " + number(options.max_ulp) + " ulp, " + number(exact) + " exact mismatch" +
                  (exact == 1 ? "" : "es") + ")";
        if (options.informational) verdict += " [informational: exit 0]";
    }
    std::printf("verdict: %s\n", verdict.c_str());
    return pass || options.informational ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "--") break;
        if (arg == "--help" || arg == "-h") {
            // The limit comes from the policy, so the text cannot go stale.
            std::string text(help_text);
            const std::string placeholder = "@MAX_ULP@";
            for (auto at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder))
                text.replace(at, placeholder.size(), std::to_string(policy::strict_max_ulp));
            std::fputs(text.c_str(), stdout);
            return 0;
        }
    }
    Options options;
    std::string error;
    if (!parse_options(argc, argv, options, error)) return fail_usage(error);
    try {
        return run(options);
    } catch (const std::exception& e) {  // e.g. out of memory on an absurd file
        return fail_input(e.what());
    }
}
