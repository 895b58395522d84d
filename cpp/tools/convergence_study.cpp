// microimpact-convergence: how the reference scheme converges, measured against the adaptive
// mode, and what the adaptive mode costs for a COR within 1e-6. Prints two Markdown tables
// on stdout (docs-ready):
//   1. for a few paper cases and v0 in {0.05, 1, 50} m/s: the reference COR at dt, dt/2,
//      dt/4, dt/8 (n_hertz and n_gap scaled), the converged COR (adaptive, rel_tol 1e-13),
//      the errors, the observed order per halving, and the force evaluations of each;
//   2. the adaptive mode at the loosest tolerance whose COR, and that of every tighter one
//      down to 1e-12, is within 1e-6 of the converged value, and at the fixed rel_tol 1e-6:
//      force evaluations and their ratio to the reference at its default dt.
// Usage: microimpact-convergence [CASES_DIR]   (default: the source tree's cases/)
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "microimpact/core/adaptive_integrator.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/material.hpp"

namespace mi = microimpact;

namespace {

constexpr double target = 1e-6;           // COR accuracy asked of the adaptive mode
constexpr double converged_tol = 1e-13;   // rel_tol of the converged value
constexpr double fixed_tol = 1e-6;        // the one tolerance for every case of table 2
// A selection of the curves of cases/ (elastic and plastic, undamped and damped, both laws).
const std::vector<std::string> case_names = {
    "cor_elastic_d000", "cor_elastic_d035", "cor_pf150_d000",
    "cor_pf500_d000",   "cor_pf500_d035",   "cor_pf300_d000_plastic_core"};
const std::vector<double> velocities = {0.05, 1.0, 50.0};
const std::vector<int> refinements = {1, 2, 4, 8};

double cor_of(const mi::ImpactReport& r) { return r.cor.value_or(std::nan("")); }

std::string sci(double x) { return std::isfinite(x) ? fmt::format("{:.1e}", x) : "n/a"; }

mi::ImpactReport adaptive(const mi::Material& mat, double v0, double rel_tol) {
    mi::AdaptiveOptions o;
    o.rel_tol = rel_tol;
    return mi::simulate_impact_adaptive(mat, v0, o);
}

struct Row {
    std::string name;
    double v0;
    mi::Outcome outcome;
    std::vector<mi::ImpactReport> ref;  // per refinement
    mi::ImpactReport conv;
};

void reference_table(const std::vector<Row>& rows) {
    fmt::print("## Reference scheme against the converged COR\n\n");
    fmt::print("Converged COR: adaptive mode at rel_tol {:.0e}. Reference: velocity Verlet with "
               "n_hertz, n_gap scaled by k (dt/k). Order per halving: log2(|err(dt/k)| / "
               "|err(dt/2k)|). Evaluations: force-law calls.\n\n",
               converged_tol);
    fmt::print("| case | v0 [m/s] | outcome | COR dt | COR dt/2 | COR dt/4 | COR dt/8 | COR converged "
               "| err dt | err dt/2 | err dt/4 | err dt/8 | order | evals dt | evals dt/2 | evals dt/4 "
               "| evals dt/8 | evals converged |\n");
    fmt::print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows) {
        fmt::print("| {} | {} | {} |", r.name, r.v0, mi::to_string(r.outcome));
        for (const auto& ref : r.ref) fmt::print(" {:.10f} |", cor_of(ref));
        fmt::print(" {:.10f} |", cor_of(r.conv));
        std::vector<double> err;
        for (const auto& ref : r.ref) err.push_back(cor_of(ref) - cor_of(r.conv));
        for (const double e : err) fmt::print(" {} |", sci(e));
        std::string order;
        if (r.outcome == mi::Outcome::rebound) {
            for (std::size_t i = 0; i + 1 < err.size(); ++i)
                order += fmt::format("{}{:.2f}", i ? " / " : "", std::log2(std::fabs(err[i] / err[i + 1])));
        } else {
            order = "n/a";
        }
        fmt::print(" {} |", order);
        for (const auto& ref : r.ref) fmt::print(" {} |", ref.force_evaluations);
        fmt::print(" {} |\n", r.conv.force_evaluations);
    }
    fmt::print("\n");
}

// The loosest rel_tol of the grid 1e-3, 10^-3.5, ..., 1e-12 from which every tighter one
// gives a COR within `target` of the converged value (and the same outcome).
std::optional<std::pair<double, mi::ImpactReport>> loosest_tolerance(const mi::Material& mat, const Row& r) {
    std::optional<std::pair<double, mi::ImpactReport>> best;
    for (int i = 24; i >= 6; --i) {  // rel_tol = 10^(-i/2), tightest first
        const double tol = std::pow(10.0, -0.5 * i);
        const mi::ImpactReport a = adaptive(mat, r.v0, tol);
        const bool ok = a.outcome == r.outcome &&
                        (r.outcome != mi::Outcome::rebound || std::fabs(*a.cor - *r.conv.cor) <= target);
        if (!ok) break;
        best = std::make_pair(tol, a);
    }
    return best;
}

void efficiency_table(const std::vector<Row>& rows, const std::vector<mi::Material>& mats) {
    fmt::print("## Adaptive mode: force evaluations for a COR within {:.0e}\n\n", target);
    fmt::print("Ratio: force evaluations of the reference at its default dt over those of the "
               "adaptive mode. Loosest tolerance: of rel_tol = 1e-3, 10^-3.5, ..., the largest "
               "from which every tighter one meets the target. A stick meets it with the right "
               "outcome (COR 0).\n\n");
    fmt::print("| case | v0 [m/s] | outcome | evals reference dt | loosest rel_tol | its COR error | "
               "its evals | ratio | 10x | COR error at rel_tol {:.0e} | evals | ratio | 10x |\n", fixed_tol);
    fmt::print("|---|---:|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---|\n");
    int met_loose = 0, met_fixed = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& r = rows[k];
        const double ref_evals = static_cast<double>(r.ref.front().force_evaluations);
        const auto loose = loosest_tolerance(mats[k], r);
        const mi::ImpactReport fixed = adaptive(mats[k], r.v0, fixed_tol);
        const bool fixed_ok = fixed.outcome == r.outcome &&
                              (r.outcome != mi::Outcome::rebound || std::fabs(*fixed.cor - *r.conv.cor) <= target);
        const double fixed_ratio = ref_evals / static_cast<double>(fixed.force_evaluations);
        const double fixed_err = r.outcome == mi::Outcome::rebound ? std::fabs(cor_of(fixed) - cor_of(r.conv)) : 0.0;
        fmt::print("| {} | {} | {} | {} |", r.name, r.v0, mi::to_string(r.outcome), r.ref.front().force_evaluations);
        if (loose) {
            const double err = r.outcome == mi::Outcome::rebound ? std::fabs(*loose->second.cor - *r.conv.cor) : 0.0;
            const double ratio = ref_evals / static_cast<double>(loose->second.force_evaluations);
            fmt::print(" {:.1e} | {} | {} | {:.1f} | {} |", loose->first, sci(err),
                       loose->second.force_evaluations, ratio, ratio >= 10.0 ? "yes" : "no");
            if (ratio >= 10.0) ++met_loose;
        } else {
            fmt::print(" none | | | | no |");
        }
        const bool ok = fixed_ok && fixed_ratio >= 10.0;
        fmt::print(" {} | {} | {:.1f} | {} |\n", sci(fixed_err), fixed.force_evaluations, fixed_ratio,
                   ok ? "yes" : "no");
        if (ok) ++met_fixed;
    }
    fmt::print("\nCOR within {:.0e} of the converged value with at least 10x fewer force evaluations "
               "than the reference at its default dt: {} of {} rows at the loosest tolerance, {} of {} "
               "at the fixed rel_tol {:.0e}.\n",
               target, met_loose, rows.size(), met_fixed, rows.size(), fixed_tol);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc > 2) {
            std::fprintf(stderr, "usage: microimpact-convergence [CASES_DIR]\n");
            return 2;
        }
        const std::string dir = argc == 2 ? argv[1] : MICROIMPACT_DEFAULT_CASES_DIR;
        std::vector<Row> rows;
        std::vector<mi::Material> mats;
        for (const std::string& name : case_names) {
            const std::string path = dir + "/" + name + ".toml";
            const mi::Case c = mi::read_case_file(path);
            const mi::Material mat = mi::derive_material(c.material);
            for (const double v0 : velocities) {
                Row row{name, v0, mi::Outcome::unfinished, {}, adaptive(mat, v0, converged_tol)};
                row.outcome = row.conv.outcome;
                for (const int k : refinements) {
                    mi::ReferenceOptions refined = c.reference;
                    refined.n_hertz *= k;
                    refined.n_gap *= k;
                    row.ref.push_back(mi::simulate_impact(mat, v0, refined));
                }
                rows.push_back(std::move(row));
                mats.push_back(mat);
            }
        }
        reference_table(rows);
        efficiency_table(rows, mats);
    } catch (const mi::InputError& e) {
        std::fprintf(stderr, "microimpact-convergence: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "microimpact-convergence: %s\n", e.what());
        return 1;
    }
    return 0;
}
