#include "columns.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

namespace microimpact::compare {

const char* kind_name(Kind kind)
{
    switch (kind) {
    case Kind::real: return "real";
    case Kind::integer: return "integer";
    case Kind::word: return "word";
    }
    return "?";
}

namespace {

// Position of a double in a monotone integer ordering: -denorm_min -> -1, -0 and +0 -> 0,
// +denorm_min -> 1, and so on up to the infinities.
std::int64_t ordered(double x)
{
    auto bits = std::bit_cast<std::int64_t>(x);
    return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
}

}  // namespace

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



namespace {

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

// One pair of finite reals into the column's report.
void add_real(ColumnReport& report, std::size_t row, double x, double y, std::uint64_t max_ulp)
{
    ++report.reals;
    const std::uint64_t d = ulp_distance(x, y);
    const double rel = relative_error(x, y);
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

// The physical tier's verdict on one pair of finite reals; true when within tolerance.
bool judge_real(ColumnReport& report, std::size_t row, double x, double y, const PhysicalJudge& judge)
{
    double scale = std::max(std::fabs(x), std::fabs(y));
    if (judge.cls.scale == policy::Scale::column) scale = judge.column_scale;
    if (judge.cls.scale == policy::Scale::row_energy && judge.row_scale) scale = (*judge.row_scale)[row - 1];
    const double diff = std::fabs(x - y);
    const double err = diff == 0 ? 0.0 : scale > 0 ? diff / scale : std::numeric_limits<double>::infinity();
    if (report.max_err_row == 0 || err > report.max_err) {
        report.max_err = err;
        report.max_err_row = row;
        report.max_err_a = x;
        report.max_err_b = y;
    }
    return err <= judge.cls.rtol;
}

}  // namespace

ColumnReport compare_column(const Table& a, std::size_t ia, const Table& b, std::size_t ib,
                            std::uint64_t max_ulp, const PhysicalJudge* physical)
{
    ColumnReport report;
    report.name = a.columns[ia];
    if (physical) {
        report.cls = physical->cls;
        max_ulp = std::numeric_limits<std::uint64_t>::max();  // reported, the judge decides
    }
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
        const bool exempt = physical && physical->exempt && (*physical->exempt)[r];
        ++report.cells;
        auto mismatch = [&] {
            if (exempt) {
                ++report.exempt;
                return;
            }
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
            // NaN never matches; an infinity only the same infinity.
            if (std::isnan(x) || std::isnan(y) || ((std::isinf(x) || std::isinf(y)) && x != y))
                mismatch();
            else if (!std::isinf(x)) {
                add_real(report, row, x, y, max_ulp);
                if (physical && !judge_real(report, row, x, y, *physical)) {
                    if (exempt)
                        ++report.exempt;
                    else
                        ++report.over_tolerance;
                }
            }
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

std::string tolerance(double value)
{
    std::string s = format("%g", value);
    const auto e = s.find("e-0");
    if (e != std::string::npos) s.erase(e + 2, 1);
    return s;
}

namespace {

const char* scale_name(policy::Scale scale)
{
    switch (scale) {
    case policy::Scale::own: return "own value";
    case policy::Scale::column: return "column's largest value";
    case policy::Scale::row_energy: return "E_in";
    }
    return "?";
}

// The physical tier's words for a real column: its error against the class's scale.
std::string physical_error_summary(const ColumnReport& c)
{
    const std::string within = "tolerance " + tolerance(c.cls.rtol) + " of " + scale_name(c.cls.scale);
    if (c.max_err == 0) return "; " + std::string(c.cls.name) + " (" + within + ")";
    std::string s = "; " + std::string(c.cls.name) + ": err " + format("%.3g", c.max_err) + " at row " +
                    number(c.max_err_row) + " (" + within + ")";
    if (c.over_tolerance > 0)
        s += "; " + number(c.over_tolerance) + " of " + number(c.reals) + " > " + tolerance(c.cls.rtol);
    return s;
}

}  // namespace

std::string column_summary(const ColumnReport& c, std::uint64_t max_ulp, bool physical)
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
        if (physical)
            s += physical_error_summary(c);
        else if (c.over_tolerance > 0)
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
    if (c.exempt > 0)
        s += "; " + number(c.exempt) + " difference" + (c.exempt > 1 ? "s" : "") +
             " in rows near a threshold (reported, not counted)";
    return s;
}

}  // namespace microimpact::compare
