// microimpact-compare: compares two output tables of the Fortran reference and the C++ port
// (either format, docs/formats.md) column by column and decides whether they agree within the
// tolerance policy below. README.md describes the tiers, the report and the exit codes.

#include "columns.hpp"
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

namespace {

using namespace microimpact::compare;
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

// Same column names and row count, or what differs: otherwise there is nothing to compare.
std::string shape_error(const Table& a, const Table& b)
{
    const std::string lacks_b = missing_columns(a, b), lacks_a = missing_columns(b, a);
    if (!lacks_b.empty() || !lacks_a.empty()) {
        std::string message = "columns differ:";
        if (!lacks_b.empty()) message += " " + b.path + ":" + number(b.header_line) + " lacks " + lacks_b + ";";
        if (!lacks_a.empty()) message += " " + a.path + ":" + number(a.header_line) + " lacks " + lacks_a + ";";
        message.pop_back();
        return message;
    }
    if (a.rows.size() != b.rows.size()) return "row counts differ: " + row_extent(a) + ", " + row_extent(b);
    return {};
}

// What the columns add up to, for the last lines of the report.
struct Totals {
    std::size_t cells = 0, over = 0, exact = 0;
    const ColumnReport* worst = nullptr;        // largest ULP distance
    const ColumnReport* first_exact = nullptr;  // earliest row with an exact mismatch
};

// One line per column (only the failing ones with --quiet), and their totals.
Totals print_columns(const std::vector<ColumnReport>& reports, const Options& options)
{
    std::size_t width = 0;
    for (const auto& c : reports) width = std::max(width, c.name.size());
    Totals t;
    for (const auto& c : reports) {
        t.cells += c.cells;
        t.over += c.over_tolerance;
        t.exact += c.exact;
        if (c.max_ulp_row != 0 && (!t.worst || c.max_ulp > t.worst->max_ulp)) t.worst = &c;
        if (c.exact > 0 && (!t.first_exact || c.first_row < t.first_exact->first_row)) t.first_exact = &c;
        if (options.quiet && !c.failed()) continue;
        std::printf("  %-*s  %-7s  %-4s  %s\n", static_cast<int>(width), c.name.c_str(), kind_name(c.kind),
                    c.failed() ? "FAIL" : "ok", column_summary(c, options.max_ulp).c_str());
    }
    return t;
}

// The worst point, the first exact mismatch and the verdict; the exit status.
int print_verdict(const Totals& t, const Options& options, const std::string& tier)
{
    if (t.worst)
        std::printf("worst real: row %zu, column %s: A = %.17g, B = %.17g, %llu ulp, rel err %.3g\n",
                    t.worst->max_ulp_row, t.worst->name.c_str(), t.worst->max_ulp_a, t.worst->max_ulp_b,
                    static_cast<unsigned long long>(t.worst->max_ulp), t.worst->max_ulp_rel);
    else
        std::printf("worst real: none (no numeric cells on both sides)\n");
    if (t.first_exact)
        std::printf("first exact mismatch: row %zu, column %s: A = %s, B = %s (%zu exact mismatch%s in all)\n",
                    t.first_exact->first_row, t.first_exact->name.c_str(), t.first_exact->first_a.c_str(),
                    t.first_exact->first_b.c_str(), t.exact, t.exact == 1 ? "" : "es");
    const bool pass = t.over == 0 && t.exact == 0;
    std::string verdict;
    if (pass) {
        verdict = "PASS (" + tier + ": " + number(t.cells) + " cells, max " + number(t.worst ? t.worst->max_ulp : 0) +
                  " ulp <= " + number(options.max_ulp) + ")";
    } else {
        verdict = "FAIL (" + tier + ": " + number(t.over + t.exact) + " of " + number(t.cells) +
                  " cells outside tolerance: " + number(t.over) + " real" + (t.over == 1 ? "" : "s") + " > " +
                  number(options.max_ulp) + " ulp, " + number(t.exact) + " exact mismatch" +
                  (t.exact == 1 ? "" : "es") + ")";
        if (options.informational) verdict += " [informational: exit 0]";
    }
    std::printf("verdict: %s\n", verdict.c_str());
    return pass || options.informational ? 0 : 1;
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
    if (const std::string error = shape_error(a, b); !error.empty()) return fail_input(error);

    std::vector<ColumnReport> reports;
    for (std::size_t ia = 0; ia < a.columns.size(); ++ia)
        reports.push_back(compare_column(a, ia, b, *b.column_index(a.columns[ia]), options.max_ulp));

    const std::string tier = options.custom_ulp ? "custom tier (--max-ulp " + number(options.max_ulp) + ")"
                                                : std::string("strict tier");
    if (!options.quiet) {
        std::printf("A: %s (%s, %zu rows, %zu columns)\n", a.path.c_str(), format_name(a.format), a.rows.size(),
                    a.columns.size());
        std::printf("B: %s (%s, %zu rows, %zu columns)\n", b.path.c_str(), format_name(b.format), b.rows.size(),
                    b.columns.size());
        std::printf("tolerance: %s: reals within %llu ulp; integer, word and null cells identical%s\n",
                    tier.c_str(), static_cast<unsigned long long>(options.max_ulp),
                    options.informational ? " (informational: exit 0 regardless)" : "");
    }
    return print_verdict(print_columns(reports, options), options, tier);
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
