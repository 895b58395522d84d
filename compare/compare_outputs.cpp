// microimpact-compare: compares two output tables of the Fortran reference and the C++ port
// (either format, docs/formats.md) column by column and decides whether they agree within the
// tolerance policy below. README.md describes the tiers, the report and the exit codes.

#include "columns.hpp"
#include "physical.hpp"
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

constexpr std::string_view help_text = R"(usage: microimpact-compare [--max-ulp N | --physical [--thresholds T]] [--informational] [--quiet] A B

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
  --physical        for builds whose bits cannot match (FMA, fast-math, x87, another
                    libm): state variables within @RTOL@ relative (quantities that pass
                    through zero, such as a trajectory's h, v, F, against the column's
                    largest value), energies [J] within @RTOL@ of the row's E_in,
                    thresholds within @THRESHOLD_RTOL@ relative; integer, word and null
                    cells identical.
  --thresholds T    with --physical: the thresholds table T of the same case; rows of an
                    impact table whose v0 is within @NEAR@ relative of one of its
                    velocities may differ (one rounding can flip an outcome there):
                    they are reported, not counted.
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
    bool physical = false;
    std::string thresholds;  // --thresholds T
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
        } else if (arg == "--physical") {
            options.physical = true;
        } else if (arg == "--thresholds" || arg.substr(0, 13) == "--thresholds=") {
            if (arg == "--thresholds" && i + 1 >= argc) {
                error = "--thresholds needs a file";
                return false;
            }
            options.thresholds = arg == "--thresholds" ? argv[++i] : std::string(arg.substr(13));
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
    if (options.physical && options.custom_ulp) {
        error = "--physical and --max-ulp are two tiers: give one";
        return false;
    }
    if (!options.thresholds.empty() && !options.physical) {
        error = "--thresholds goes with --physical";
        return false;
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
        if (options.physical) {
            if (c.max_err_row != 0 && (!t.worst || c.max_err / c.cls.rtol > t.worst->max_err / t.worst->cls.rtol))
                t.worst = &c;
        } else if (c.max_ulp_row != 0 && (!t.worst || c.max_ulp > t.worst->max_ulp)) {
            t.worst = &c;
        }
        if (c.exact > 0 && (!t.first_exact || c.first_row < t.first_exact->first_row)) t.first_exact = &c;
        if (options.quiet && !c.failed()) continue;
        std::printf("  %-*s  %-7s  %-4s  %s\n", static_cast<int>(width), c.name.c_str(), kind_name(c.kind),
                    c.failed() ? "FAIL" : "ok", column_summary(c, options.max_ulp, options.physical).c_str());
    }
    return t;
}

// The worst point, the first exact mismatch and the verdict; the exit status.
// The worst real of the physical tier: the largest error against its class's tolerance.
void print_worst_physical(const ColumnReport& w)
{
    std::printf("worst real: row %zu, column %s: A = %.17g, B = %.17g, err %.3g (%s, tolerance %s), %llu ulp\n",
                w.max_err_row, w.name.c_str(), w.max_err_a, w.max_err_b, w.max_err, std::string(w.cls.name).c_str(),
                tolerance(w.cls.rtol).c_str(), static_cast<unsigned long long>(ulp_distance(w.max_err_a, w.max_err_b)));
}

std::string pass_text(const Totals& t, const Options& options, const std::string& tier)
{
    if (options.physical)
        return "PASS (" + tier + ": " + number(t.cells) + " cells, worst err " +
               (t.worst ? format("%.3g", t.worst->max_err) + " <= " + tolerance(t.worst->cls.rtol) + " in " +
                              t.worst->name
                        : std::string("0")) +
               ")";
    return "PASS (" + tier + ": " + number(t.cells) + " cells, max " + number(t.worst ? t.worst->max_ulp : 0) +
           " ulp <= " + number(options.max_ulp) + ")";
}

int print_verdict(const Totals& t, const Options& options, const std::string& tier)
{
    if (t.worst && options.physical)
        print_worst_physical(*t.worst);
    else if (t.worst)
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
        verdict = pass_text(t, options, tier);
    } else {
        verdict = "FAIL (" + tier + ": " + number(t.over + t.exact) + " of " + number(t.cells) +
                  " cells outside tolerance: " + number(t.over) + " real" + (t.over == 1 ? "" : "s") + " > " +
                  (options.physical ? std::string("their class's tolerance") : number(options.max_ulp) + " ulp") +
                  ", " + number(t.exact) + " exact mismatch" + (t.exact == 1 ? "" : "es") + ")";
        if (options.informational) verdict += " [informational: exit 0]";
    }
    std::printf("verdict: %s\n", verdict.c_str());
    return pass || options.informational ? 0 : 1;
}

std::string tier_name(const Options& options)
{
    if (options.physical) return "physical tier";
    if (options.custom_ulp) return "custom tier (--max-ulp " + number(options.max_ulp) + ")";
    return "strict tier";
}

std::string tolerance_text(const Options& options)
{
    if (!options.physical)
        return "reals within " + number(options.max_ulp) + " ulp; integer, word and null cells identical";
    return "state reals within " + tolerance(policy::state_class.rtol) +
           " relative (passing zero: of the column's largest value), energies within " +
           tolerance(policy::energy_class.rtol) + " of E_in, thresholds within " +
           tolerance(policy::threshold_class.rtol) +
           "; integer, word and null cells identical except near a threshold";
}

// Every column of a against its namesake in b, with the physical judge if asked for.
std::vector<ColumnReport> compare_columns(const Table& a, const Table& b, const Options& options,
                                          const PhysicalContext* context)
{
    std::vector<ColumnReport> reports;
    for (std::size_t ia = 0; ia < a.columns.size(); ++ia) {
        const std::size_t ib = *b.column_index(a.columns[ia]);
        if (context) {
            const PhysicalJudge judge = physical_judge(*context, a, ia, b, ib);
            reports.push_back(compare_column(a, ia, b, ib, options.max_ulp, &judge));
        } else {
            reports.push_back(compare_column(a, ia, b, ib, options.max_ulp));
        }
    }
    return reports;
}

int run(const Options& options)
{
    Table a, b;
    std::vector<double> thresholds;
    try {
        a = microimpact::compare::read_table(options.files[0]);
        b = microimpact::compare::read_table(options.files[1]);
        if (!options.thresholds.empty())
            thresholds = threshold_velocities(microimpact::compare::read_table(options.thresholds));
    } catch (const TableError& e) {
        return fail_input(e.what());
    }
    if (const std::string error = shape_error(a, b); !error.empty()) return fail_input(error);

    PhysicalContext context;
    if (options.physical) context = physical_context(a, b, std::move(thresholds));
    const std::vector<ColumnReport> reports = compare_columns(a, b, options, options.physical ? &context : nullptr);
    const std::string tier = tier_name(options);
    if (!options.quiet) {
        std::printf("A: %s (%s, %zu rows, %zu columns)\n", a.path.c_str(), format_name(a.format), a.rows.size(),
                    a.columns.size());
        std::printf("B: %s (%s, %zu rows, %zu columns)\n", b.path.c_str(), format_name(b.format), b.rows.size(),
                    b.columns.size());
        std::printf("tolerance: %s: %s%s\n", tier.c_str(), tolerance_text(options).c_str(),
                    options.informational ? " (informational: exit 0 regardless)" : "");
    }
    const Totals totals = print_columns(reports, options);
    if (options.physical) print_exempt_rows(context, a);
    return print_verdict(totals, options, tier);
}

// The comparison classifies cells with isnan and isinf: a build that assumed them away
// (-ffinite-math-only) cannot compare (compare/CMakeLists.txt forbids it; this is the backstop).
bool ieee_special_values_work()
{
    volatile double v_nan = std::numeric_limits<double>::quiet_NaN();
    volatile double v_inf = std::numeric_limits<double>::infinity();
    const double nan = v_nan, inf = v_inf;
    return std::isnan(nan) && std::isinf(inf) && !(nan == nan);
}

// The help text with the policy's numbers, so that it cannot go stale.
std::string help()
{
    std::string text(help_text);
    const std::pair<std::string, std::string> values[] = {
        {"@MAX_ULP@", std::to_string(policy::strict_max_ulp)},
        {"@RTOL@", tolerance(policy::state_class.rtol)},
        {"@THRESHOLD_RTOL@", tolerance(policy::threshold_class.rtol)},
        {"@NEAR@", tolerance(policy::near_threshold)}};
    for (const auto& [placeholder, value] : values)
        for (auto at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder))
            text.replace(at, placeholder.size(), value);
    return text;
}

}  // namespace

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        if (arg == "--") break;
        if (arg == "--help" || arg == "-h") {
            std::fputs(help().c_str(), stdout);
            return 0;
        }
    }
    if (!ieee_special_values_work())
        return fail_input("built with flags that assume away NaN and infinity (fast-math): it cannot compare");
    Options options;
    std::string error;
    if (!parse_options(argc, argv, options, error)) return fail_usage(error);
    try {
        return run(options);
    } catch (const std::exception& e) {  // e.g. out of memory on an absurd file
        return fail_input(e.what());
    }
}
