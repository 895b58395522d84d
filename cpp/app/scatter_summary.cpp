// The readable summary of `microimpact scatter` on stdout: the bands, one row per grid
// velocity, and the thresholds' distributions.
#include <fmt/format.h>

#include "scatter_summary.hpp"

namespace microimpact {
namespace {

std::string g(const std::optional<double>& x) { return x ? fmt::format("{:.4g}", *x) : std::string("n/a"); }

std::string band_row(const CorBand& b) {
    std::string row = fmt::format("  {:<12.6g}{:<8}", b.v0, b.used);
    for (std::size_t i = 0; i < percentile_levels.size(); ++i)
        row += fmt::format("{:<9}", b.cor ? g((*b.cor)[i]) : std::string("n/a"));
    row += fmt::format("{:<20}{:<9}", b.p_stick ? g(b.p_stick) + " +- " + g(b.p_stick_se) : std::string("n/a"),
                       g(b.nominal_cor));
    if (b.unfinished + b.failed > 0) row += fmt::format("{} unfinished, {} failed", b.unfinished, b.failed);
    while (!row.empty() && row.back() == ' ') row.pop_back();
    return row + '\n';
}

std::string threshold_block(std::string_view title, const ThresholdDistribution& d, std::size_t samples,
                            std::string_view below, std::string_view none, const std::optional<double>& nominal,
                            ThresholdClass nominal_class) {
    std::string s = fmt::format("  {}: located in {} of {} samples ({} {}, {} {}, {} undetermined", title, d.located,
                                samples, d.below_grid, below, d.none_on_grid, none, d.undetermined);
    if (title.starts_with("v_c")) s += fmt::format("; {} with further transitions", d.further_transitions);
    s += ")\n    ";
    for (std::size_t i = 0; i < percentile_levels.size(); ++i)
        s += fmt::format("p{:02.0f} {}  ", 100 * percentile_levels[i], d.percentiles ? g((*d.percentiles)[i]) : "n/a");
    const bool has_value = nominal_class == ThresholdClass::located || nominal_class == ThresholdClass::below_grid;
    return s + fmt::format("nominal {} ({})\n", has_value ? g(nominal) : "n/a", to_string(nominal_class));
}

}  // namespace

std::string human_summary(const LoadedCase& lc, const ScatterRequest& req, const Draws& draws, const ScatterResult& r) {
    std::string s = fmt::format("scatter of {}: {} samples, {} integrator; {} velocities from {} to {} m/s\n", lc.path,
                                r.samples.size(), to_string(req.integrator), r.velocities.size(), lc.c.grid.v_min,
                                lc.c.grid.v_max);
    s += fmt::format("drawn with gsl_rng_{}, seed {}: {} draws, {} outside the valid range (drawn again)\n",
                     scatter_generator, req.seed, draws.draws, draws.rejected);
    s += "varied:";
    for (const Variation& v : req.vary) s += " " + to_string(v);
    s += "\nCOR over the samples (percentiles, sticks count as 0) and the probability of sticking:\n";
    s += fmt::format("  {:<12}{:<8}{:<9}{:<9}{:<9}{:<9}{:<9}{:<20}{}\n", "v0 [m/s]", "used", "p05", "p25", "p50",
                     "p75", "p95", "P(stick)", "nominal");
    for (const CorBand& b : r.bands) s += band_row(b);
    s += "thresholds over the samples [m/s] (percentiles of the located ones):\n";
    const SampleThresholds& nom = r.nominal.thresholds;
    s += threshold_block("v_c, rebound onset", r.rebound_onset, r.samples.size(), "rebound on the whole grid",
                         "without a stick -> rebound transition", nom.rebound_onset, classify_rebound_onset(nom));
    s += threshold_block("v_Y, yield velocity", r.yield_velocity, r.samples.size(), "yield at any velocity",
                         "never yield on the grid", nom.yield_velocity, classify_yield_velocity(nom));
    return s;
}

}  // namespace microimpact
