// The comparison of one column of two tables (microimpact-compare): the tolerance policy, the
// ULP distance and the per-column report.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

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

// Physical tier (--physical): for builds whose bits cannot match (FMA contraction, fast-math
// reassociation, x87 excess precision, another platform's libm), where rounding differences
// of 1e-16 grow through thousands of steps to about 1e-12 (docs/toolchains.md). A real agrees
// when |a - b| <= rtol * scale, the scale depending on the column's class:
//   own         max(|a|, |b|): a plain relative error;
//   column      the largest |value| of the column in either table: for quantities that pass
//               through zero (a trajectory's h, v, F, F_d; h_A, negative just above yield),
//               whose error is only meaningful against the size of the motion;
//   row_energy  the row's E_in (the larger of the two): an energy is judged against the
//               energy that came in, so W_contact = E_in - E_out - W_damping, a small
//               difference of large terms, is not judged against itself.
// 1e-9 is 1000 times the largest difference of any IEEE build measured and 100 times below
// the reference scheme's own discretisation error (COR within 1e-8..5e-7 of the converged
// value, docs/validation.md): passing it means the physics is the same. Thresholds come
// from bisections that stop at a bracket of 1e-6 relative width: two searches of the same
// outcome change end within one bracket of each other whichever midpoint decision rounding
// flipped. Integer, word and null cells stay identical, except in the rows of grid points
// within near_threshold of a threshold (--thresholds), where one rounding can flip the
// outcome: those rows are reported, not counted.
enum class Scale { own, column, row_energy };

struct ColumnClass {
    std::string_view name;
    Scale scale;
    double rtol;
};

constexpr ColumnClass state_class{"state", Scale::own, 1e-9};
constexpr ColumnClass passes_zero_class{"passes zero", Scale::column, 1e-9};
constexpr ColumnClass energy_class{"energy", Scale::row_energy, 1e-9};
constexpr ColumnClass threshold_class{"threshold", Scale::own, 1e-6};

// Columns outside the state class, by table (docs/formats.md); every [J] column of an impact
// table is an energy, every real column of a trajectory passes zero.
constexpr std::array<std::string_view, 1> passes_zero_impact_columns{"h_A[m]"};
constexpr std::string_view energy_unit = "[J]";
constexpr std::string_view energy_scale_column = "E_in[J]";
constexpr std::string_view threshold_column = "v0[m/s]";  // of a thresholds table

constexpr double near_threshold = 1e-6;  // relative distance of an exempt grid point
}  // namespace policy

// What the physical tier judges a real column with (physical.hpp builds it).
struct PhysicalJudge {
    policy::ColumnClass cls = policy::state_class;
    double column_scale = 0;                        // Scale::column
    const std::vector<double>* row_scale = nullptr;  // Scale::row_energy, per row
    const std::vector<bool>* exempt = nullptr;       // rows near a threshold
};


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

    // Physical tier: the largest |a - b| / scale and where; the class's rtol; cells of rows
    // near a threshold that differ (reported, not counted).
    double max_err = 0;
    std::size_t max_err_row = 0;
    double max_err_a = 0, max_err_b = 0;
    policy::ColumnClass cls = policy::state_class;
    std::size_t exempt = 0;

    bool failed() const { return over_tolerance > 0 || exact > 0; }
};

// Column `ia` of `a` against column `ib` of `b` (same row count): reals within max_ulp, or,
// given a judge, within the physical tier's tolerance (and their ULP distance reported).
ColumnReport compare_column(const Table& a, std::size_t ia, const Table& b, std::size_t ib, std::uint64_t max_ulp,
                            const PhysicalJudge* physical = nullptr);

// The report's one-line summary (physical: with the error against the class's scale).
std::string column_summary(const ColumnReport& c, std::uint64_t max_ulp, bool physical = false);

std::string number(std::uint64_t n);
std::string format(const char* fmt, double value);
// A tolerance as written in the policy: 1e-9, not 1e-09.
std::string tolerance(double value);

}  // namespace microimpact::compare
