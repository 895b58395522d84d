#include "physical.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace microimpact::compare {

namespace {

bool has(const Table& t, std::string_view column) { return t.column_index(column).has_value(); }

// The value of a real cell, or nothing for a null or a word.
bool real_at(const Table& t, std::size_t row, std::size_t column, double& x)
{
    const Cell& cell = t.rows[row].cells[column];
    return !cell.null && parse_real(t.token(cell), x) && std::isfinite(x);
}

double largest_magnitude(const Table& t, std::size_t column)
{
    double m = 0, x = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (real_at(t, r, column, x)) m = std::max(m, std::fabs(x));
    return m;
}

bool ends_with(std::string_view s, std::string_view tail)
{
    return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// The threshold nearest to v, or 0 when none is within policy::near_threshold.
double near_threshold(double v, const std::vector<double>& thresholds)
{
    for (double t : thresholds)
        if (std::fabs(v - t) <= policy::near_threshold * t) return t;
    return 0;
}

}  // namespace

TableKind table_kind(const Table& t)
{
    if (has(t, "kind")) return TableKind::thresholds;
    if (has(t, "step")) return TableKind::trajectory;
    if (has(t, "outcome")) return TableKind::impact;
    return TableKind::other;
}

std::vector<double> threshold_velocities(const Table& t)
{
    const auto column = t.column_index(policy::threshold_column);
    if (table_kind(t) != TableKind::thresholds || !column)
        throw TableError(t.path + ": --thresholds: not a thresholds table (columns kind, v0[m/s], ...)");
    std::vector<double> v;
    double x = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (real_at(t, r, *column, x) && x > 0) v.push_back(x);
    return v;
}

PhysicalContext physical_context(const Table& a, const Table& b, std::vector<double> thresholds)
{
    PhysicalContext c;
    c.kind = table_kind(a);
    c.thresholds = std::move(thresholds);
    const std::size_t n = a.rows.size();
    c.row_energy.assign(n, 0.0);
    c.exempt.assign(n, false);
    const auto ea = a.column_index(policy::energy_scale_column), eb = b.column_index(policy::energy_scale_column);
    const auto va = a.column_index("v0[m/s]");
    for (std::size_t r = 0; r < n; ++r) {
        double x = 0, y = 0;
        if (ea && eb && real_at(a, r, *ea, x) && real_at(b, r, *eb, y))
            c.row_energy[r] = std::max(std::fabs(x), std::fabs(y));
        if (c.kind == TableKind::impact && va && real_at(a, r, *va, x))
            c.exempt[r] = near_threshold(x, c.thresholds) > 0;
    }
    return c;
}

PhysicalJudge physical_judge(const PhysicalContext& context, const Table& a, std::size_t ia, const Table& b,
                             std::size_t ib)
{
    PhysicalJudge judge;
    const std::string_view name = a.columns[ia];
    judge.exempt = &context.exempt;
    if (context.kind == TableKind::thresholds && name == policy::threshold_column) {
        judge.cls = policy::threshold_class;
    } else if (context.kind == TableKind::trajectory) {
        judge.cls = policy::passes_zero_class;
    } else if (context.kind == TableKind::impact && ends_with(name, policy::energy_unit)) {
        judge.cls = policy::energy_class;
        judge.row_scale = &context.row_energy;
    } else if (context.kind == TableKind::impact &&
               std::find(policy::passes_zero_impact_columns.begin(), policy::passes_zero_impact_columns.end(),
                         name) != policy::passes_zero_impact_columns.end()) {
        judge.cls = policy::passes_zero_class;
    }
    if (judge.cls.scale == policy::Scale::column)
        judge.column_scale = std::max(largest_magnitude(a, ia), largest_magnitude(b, ib));
    return judge;
}

void print_exempt_rows(const PhysicalContext& context, const Table& a)
{
    const auto va = a.column_index("v0[m/s]");
    std::size_t count = 0;
    for (std::size_t r = 0; r < context.exempt.size(); ++r) {
        double v = 0;
        if (!context.exempt[r] || !va || !real_at(a, r, *va, v)) continue;
        ++count;
        std::printf("near a threshold: row %zu, v0 = %.17g, within %s of the threshold %.17g: "
                    "its differences are reported, not counted\n",
                    r + 1, v, tolerance(policy::near_threshold).c_str(), near_threshold(v, context.thresholds));
    }
    if (!context.thresholds.empty())
        std::printf("near a threshold: %zu of %zu rows within %s of one of %zu thresholds\n", count,
                    context.exempt.size(), tolerance(policy::near_threshold).c_str(), context.thresholds.size());
}

}  // namespace microimpact::compare
