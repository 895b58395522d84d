// The comparison of one column of two tables (microimpact-compare): the tolerance policy, the
// ULP distance and the per-column report.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "table.hpp"

namespace microimpact::compare {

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


enum class Kind { real, integer, word };

const char* kind_name(Kind kind);

// Distance of two doubles in units in the last place: the difference of their positions in
// the monotone integer ordering of doubles (+0 and -0 coincide).
std::uint64_t ulp_distance(double a, double b);

// |a - b| / max(|a|, |b|), 0 when both are 0.
double relative_error(double a, double b);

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

// Column `ia` of `a` against column `ib` of `b` (same row count), reals within max_ulp.
ColumnReport compare_column(const Table& a, std::size_t ia, const Table& b, std::size_t ib, std::uint64_t max_ulp);

// The report's one-line summary.
std::string column_summary(const ColumnReport& c, std::uint64_t max_ulp);

std::string number(std::uint64_t n);
std::string format(const char* fmt, double value);

}  // namespace microimpact::compare
