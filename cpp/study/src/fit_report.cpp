#include "microimpact/study/fit_report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace microimpact::study {
namespace {

std::string g(const std::optional<double>& x, int digits = 6) {
    return x ? fmt::format("{:.{}g}", *x, digits) : std::string("-");
}

std::string keys_table(const FitResult& fit) {
    std::string s = fmt::format("  {:<18}{:<15}{:<13}{:<29}{}\n", "key", "value", "stderr", "95 % interval", "bounds");
    for (const FittedKey& k : fit.keys) {
        const std::string ci = k.ci95 ? fmt::format("[{}, {}]", g((*k.ci95)[0]), g((*k.ci95)[1]))
                                      : std::string(k.determined ? "-" : "- (not determined)");
        std::string row = fmt::format("  {:<18}{:<15}{:<13}{:<29}[{}, {}] {}{}", k.free.key, g(k.value, 8),
                                      g(k.stderr_value, 4), ci, g(k.free.lo, 4), g(k.free.hi, 4),
                                      to_string(k.free.scale), k.at_bound ? ", AT A BOUND" : "");
        s += row + '\n';
    }
    return s;
}

// The bins of --sigma binned, each with its velocities, points and sigma.
std::string binned_text(const FitResult& fit) {
    std::string s = fmt::format("  sigma binned: estimated per velocity bin from the rebounds' scatter about a local "
                                "trend (docs/model.md section 12.1), then used as given, normal quantile {}:\n",
                                g(fit.quantile, 4));
    for (const SigmaBin& b : fit.sigma_bins)
        s += fmt::format("    {} to {} m/s: {} points, sigma = {}{}\n", g(b.v_lo, 4), g(b.v_hi, 4), b.points,
                         g(b.sigma, 4), b.floored ? " (the floor, 0.1 x the estimate over all points)" : "");
    return s;
}

std::string chi2_text(const FitResult& fit) {
    std::string s = fmt::format("chi-square: {} over {} points ({} sticks met, no residual), {} free key{}, {} "
                                "degrees of freedom; reduced: {}\n",
                                g(fit.chi2), fit.n, fit.n_stuck_both, fit.p, fit.p == 1 ? "" : "s", fit.dof,
                                g(fit.chi2_reduced));
    if (fit.sigma_source == SigmaSource::binned) return s + binned_text(fit);
    if (fit.sigma_given)
        return s + fmt::format("  sigma given per point: intervals from the covariance as it is, normal quantile {}\n",
                               g(fit.quantile, 4));
    if (!fit.chi2_reduced) return s + "  no sigma and no degree of freedom: no scatter estimate, no intervals\n";
    return s + fmt::format("  no sigma given: the scatter of the data estimated as sqrt(chi2_reduced) = {}; "
                           "intervals with Student's t quantile {}\n",
                           g(std::sqrt(*fit.chi2_reduced), 4), g(fit.quantile, 4));
}

std::string correlation_text(const FitResult& fit) {
    if (fit.p < 2 || fit.correlation.empty()) return "";
    std::string s = fmt::format("correlation:\n  {:<18}", "");
    for (const FittedKey& k : fit.keys) s += fmt::format("{:<18}", k.free.key);
    while (s.back() == ' ') s.pop_back();
    s += '\n';
    for (std::size_t j = 0; j < fit.p; ++j) {
        std::string row = fmt::format("  {:<18}", fit.keys[j].free.key);
        for (std::size_t l = 0; l < fit.p; ++l)
            row += fmt::format("{:<18}", fit.correlation[j][l] ? fmt::format("{:.4f}", *fit.correlation[j][l]) : "-");
        while (row.back() == ' ') row.pop_back();
        s += row + '\n';
    }
    return s;
}

// A combination as the data determine it: a product of powers for log-scaled keys (its
// relative standard error), else a sum (its standard error).
std::string combination_text(const DeterminedCombination& c) {
    bool all_log = true;
    for (const KeyScale sc : c.scales) all_log = all_log && sc == KeyScale::log;
    std::string terms;
    for (std::size_t a = 0; a < c.keys.size(); ++a) {
        if (all_log) terms += fmt::format("{}{}^{:.4g}", a ? " * " : "", c.keys[a], c.exponents[a]);
        else
            terms += fmt::format("{}{:.4g} {}", a ? " + " : "", c.exponents[a],
                                 c.scales[a] == KeyScale::log ? "ln(" + c.keys[a] + ")" : c.keys[a]);
    }
    return all_log ? fmt::format("{} is determined to {:.3g} %", terms, 100.0 * c.stderr_s)
                   : fmt::format("{} is determined to +- {:.3g}", terms, c.stderr_s);
}

std::string degenerate_text(const FitResult& fit) {
    if (!fit.degenerate) return "degenerate: no (every free key is determined by the data)\n";
    std::string keys, why;
    for (const FittedKey& k : fit.keys) {
        if (k.determined) continue;
        keys += (keys.empty() ? "" : ", ") + k.free.key;
        why += fmt::format("  {}: {}\n", k.free.key, k.undetermined_reason);
    }
    std::string s = fmt::format("degenerate: YES: the data do not determine {} (no standard error, no interval; the "
                                "value is where the solver stopped, not a measurement):\n",
                                keys) +
                    why;
    for (const DeterminedCombination& c : fit.combinations) s += "  what the data determine: " + combination_text(c) + '\n';
    return s;
}

// One threshold's 95 % interval (delta method), and whether the data reach it.
std::string interval_text(const FitResult& fit, const ThresholdInterval& t) {
    const auto [lo, hi] = std::minmax_element(fit.points.begin(), fit.points.end(),
                                              [](const PointFit& a, const PointFit& b) { return a.v0 < b.v0; });
    const std::string name = t.kind == ThresholdInterval::Kind::sticking ? "v_c" : "v_Y";
    std::string s = t.ci95 ? fmt::format("  {} = {} m/s, 95 % interval [{}, {}] m/s (delta method)", name, g(t.value, 8),
                                         g((*t.ci95)[0]), g((*t.ci95)[1]))
                           : fmt::format("  {} = {} m/s, no interval ({})", name, g(t.value, 8), t.reason);
    if (t.extrapolated)
        s += fmt::format("; EXTRAPOLATED: outside the data's velocities ({} to {} m/s)", g(lo->v0, 4), g(hi->v0, 4));
    return s + '\n';
}

std::string thresholds_text(const FitResult& fit, const FittedThresholds& th) {
    if (!th.thresholds) return "thresholds of the fitted curve: not available (" + th.reason + ")\n";
    const Thresholds& t = *th.thresholds;
    std::string vc;
    for (const StickingVelocity& s : t.sticking) vc += (vc.empty() ? "" : ", ") + g(s.v0, 8);
    const std::string vy = t.yield_velocity ? g(t.yield_velocity, 8) + " m/s" : std::string("none on the grid");
    std::string s = fmt::format("thresholds of the fitted curve: v_Y = {}; v_c = {}\n", vy,
                                vc.empty() ? std::string("none on the grid") : vc + " m/s");
    for (const ThresholdInterval& i : th.intervals) s += interval_text(fit, i);
    return s;
}

std::string flagged_points(const FitResult& fit) {
    std::string jump, threshold;
    for (const PointFit& p : fit.points) {
        if (p.near_yield_jump) jump += (jump.empty() ? "" : ", ") + g(p.v0, 5);
        if (p.at_sticking_threshold) threshold += (threshold.empty() ? "" : ", ") + g(p.v0, 5);
    }
    std::string s;
    if (!jump.empty()) s += "points within the 95 % region of the yield jump (v0 [m/s]): " + jump + '\n';
    if (!threshold.empty()) s += "points at a sticking threshold of the model (v0 [m/s], not in the covariance): " + threshold + '\n';
    return s;
}

}  // namespace

std::string fit_text_report(const FitResult& fit, const FittedThresholds& th, const std::string& case_path,
                            const std::string& data_path, Integrator integrator) {
    std::string s = fmt::format("fit of {} to {}: {} points, {} free key{}, {} integrator\n", case_path, data_path,
                                fit.n, fit.p, fit.p == 1 ? "" : "s", to_string(integrator));
    s += keys_table(fit);
    s += chi2_text(fit);
    s += correlation_text(fit);
    s += degenerate_text(fit);
    s += thresholds_text(fit, th);
    s += flagged_points(fit);
    s += fmt::format("solver: {} ({}) after {} iterations of the best start; {} starts to convergence from {} probes "
                     "of {} screened points ({} invalid), {} iterations and {} impacts in all\n",
                     fit.converged ? "converged" : "NOT CONVERGED", fit.stop_reason, fit.iterations, fit.starts,
                     fit.probes, fit.screened, fit.invalid_points, fit.total_iterations, fit.impacts);
    return s;
}

}  // namespace microimpact::study
