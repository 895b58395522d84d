// The scatter's tables and JSON report (docs/formats.md, "Scatter").
#include "microimpact/io/scatter_tables.hpp"

#include <cmath>

#include <fmt/format.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

std::string field(const std::optional<double>& x) {
    return x && std::isfinite(*x) ? format_real(*x) : std::string();
}

std::string percentile_fields(const std::optional<Percentiles>& p) {
    std::string s;
    for (std::size_t i = 0; i < percentile_levels.size(); ++i)
        s += (i ? "," : "") + (p ? format_real((*p)[i]) : std::string());
    return s;
}

std::string percentile_names(std::string_view prefix, std::string_view unit) {
    std::string s;
    for (const double level : percentile_levels)
        s += fmt::format("{}{}p{:02}{}", s.empty() ? "" : ",", prefix, static_cast<int>(std::lround(100 * level)), unit);
    return s;
}

std::string percentiles_json(const std::optional<Percentiles>& p) {
    if (!p) return "null";
    std::string s;
    for (std::size_t i = 0; i < percentile_levels.size(); ++i)
        s += fmt::format("{}\"p{:02}\": {}", i ? ", " : "", static_cast<int>(std::lround(100 * percentile_levels[i])),
                         json_number((*p)[i]));
    return "{" + s + "}";
}

const char* const percentile_comment =
    "# Percentiles over the samples: gsl_stats_quantile_from_sorted_data (linear between order statistics:\n"
    "# x_i + d (x_{i+1} - x_i), i + d = f (n - 1), for n sorted values and level f).\n";

// The nominal value of a threshold: the velocity when located, 0 for v_Y at any velocity.
std::optional<double> nominal_value(ThresholdClass c, const std::optional<double>& v) {
    return c == ThresholdClass::located || c == ThresholdClass::below_grid ? v : std::nullopt;
}

std::string threshold_row(std::string_view name, const ThresholdDistribution& d, std::size_t samples, bool further,
                          ThresholdClass nominal_class, const std::optional<double>& nominal) {
    return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", name, samples, d.located, d.below_grid, d.none_on_grid,
                       d.undetermined, further ? std::to_string(d.further_transitions) : std::string(),
                       percentile_fields(d.percentiles), field(nominal_value(nominal_class, nominal)),
                       to_string(nominal_class));
}

std::string threshold_json(const ThresholdDistribution& d, bool further, ThresholdClass nominal_class,
                           const std::optional<double>& nominal) {
    return fmt::format(
        "{{\"located\": {}, \"below_grid\": {}, \"none_on_grid\": {}, \"undetermined\": {},{} \"percentiles\": {}, "
        "\"nominal\": {}, \"nominal_status\": {}}}",
        d.located, d.below_grid, d.none_on_grid, d.undetermined,
        further ? fmt::format(" \"further_transitions\": {},", d.further_transitions) : std::string(),
        percentiles_json(d.percentiles), json_number(nominal_value(nominal_class, nominal)),
        json_string(to_string(nominal_class)));
}

std::string band_json(const CorBand& b) {
    return fmt::format(
        "{{\"v0\": {}, \"samples_used\": {}, \"unfinished\": {}, \"failed\": {}, \"cor\": {}, \"p_stick\": {}, "
        "\"p_stick_se\": {}, \"nominal_cor\": {}}}",
        json_number(b.v0), b.used, b.unfinished, b.failed, percentiles_json(b.cor), json_number(b.p_stick),
        json_number(b.p_stick_se), json_number(b.nominal_cor));
}

}  // namespace

std::vector<ProvenanceItem> scatter_provenance(const ScatterRequest& request, const Draws& draws) {
    std::string text, json;
    for (const Variation& v : request.vary) {
        text += (text.empty() ? "" : " ") + to_string(v);
        json += (json.empty() ? "" : ", ") + json_string(to_string(v));
    }
    const std::string generator = "gsl_rng_" + std::string(scatter_generator);
    const std::string seed = std::to_string(request.seed), samples = std::to_string(request.samples);
    return {{"vary", text, "[" + json + "]"},
            {"seed", seed, seed},
            {"generator", generator, json_string(generator)},
            {"samples", samples, samples},
            {"draws", fmt::format("{} ({} outside the valid range, drawn again)", draws.draws, draws.rejected),
             fmt::format("{{\"made\": {}, \"rejected\": {}}}", draws.draws, draws.rejected)}};
}

void write_bands_csv(std::ostream& out, const ScatterResult& r) {
    out << "# COR over the samples at each grid velocity: sticks count as COR 0; unfinished and failed impacts\n"
           "# are left out (counted); p_stick = sticks / samples_used, p_stick_se = sqrt(p (1 - p) / samples_used).\n"
        << percentile_comment;
    out << "v0[m/s],samples_used,unfinished,failed," << percentile_names("cor_", "[-]")
        << ",p_stick[-],p_stick_se[-],nominal_cor[-]\n";
    for (const CorBand& b : r.bands)
        out << fmt::format("{},{},{},{},{},{},{},{}\n", format_real(b.v0), b.used, b.unfinished, b.failed,
                           percentile_fields(b.cor), field(b.p_stick), field(b.p_stick_se), field(b.nominal_cor));
}

void write_scatter_thresholds_csv(std::ostream& out, const ScatterResult& r) {
    out << "# v_c: the rebound onset, the lowest stick -> rebound transition of a sample (below_grid: rebounds at\n"
           "# every grid velocity; none_on_grid: no such transition; further_transitions: samples with more than\n"
           "# one transition). v_Y: the yield velocity (below_grid: yields at any velocity, v_Y = 0; none_on_grid:\n"
           "# never yields on the grid, or elastic). undetermined: an impact of the curve or of the search\n"
           "# unfinished or failed. The percentiles are over the located samples.\n"
        << percentile_comment;
    out << "threshold,samples,located,below_grid,none_on_grid,undetermined,further_transitions,"
        << percentile_names("", "[m/s]") << ",nominal[m/s],nominal_status\n";
    const SampleThresholds& nom = r.nominal.thresholds;
    out << threshold_row("v_c", r.rebound_onset, r.samples.size(), true, classify_rebound_onset(nom), nom.rebound_onset);
    out << threshold_row("v_Y", r.yield_velocity, r.samples.size(), false, classify_yield_velocity(nom),
                         nom.yield_velocity);
}

void write_samples_csv(std::ostream& out, const ScatterRequest& request, const Draws& draws, const ScatterResult& r) {
    out << "# One row per sample, in draw order: the drawn values, the rebound onset v_c and the yield velocity v_Y\n"
           "# with their status (thresholds.csv), the stick/rebound transitions, unfinished and failed impacts.\n";
    out << "sample";
    for (const Variation& v : request.vary) {
        const std::string_view unit = find_case_key(v.key)->unit;
        out << ',' << v.key << (unit.empty() ? "" : "[" + std::string(unit) + "]");
    }
    out << ",v_c[m/s],v_c_status,transitions,v_Y[m/s],v_Y_status,unfinished,failed\n";
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
        const SampleResult& s = r.samples[k];
        out << k;
        for (const double x : draws.values[k]) out << ',' << format_real(x);
        std::size_t unfinished = 0, failed = 0;
        for (const SampleImpact& imp : s.impacts) {
            unfinished += imp.outcome == Outcome::unfinished;
            failed += imp.outcome == Outcome::failed;
        }
        const SampleThresholds& t = s.thresholds;
        const ThresholdClass c = classify_rebound_onset(t), y = classify_yield_velocity(t);
        out << fmt::format(",{},{},{},{},{},{},{}\n", field(nominal_value(c, t.rebound_onset)), to_string(c),
                           t.determined ? std::to_string(t.transitions) : std::string(),
                           field(nominal_value(y, t.yield_velocity)), to_string(y), unfinished, failed);
    }
}

std::string scatter_json(const ScatterResult& r, const Provenance& p) {
    std::string bands;
    for (const CorBand& b : r.bands) bands += (bands.empty() ? "\n    " : ",\n    ") + band_json(b);
    const SampleThresholds& nom = r.nominal.thresholds;
    return fmt::format(
        "{{\n  \"bands\": [{}\n  ],\n  \"thresholds\": {{\n    \"v_c\": {},\n    \"v_Y\": {}\n  }},\n"
        "  \"provenance\": {}\n}}",
        bands,
        threshold_json(r.rebound_onset, true, classify_rebound_onset(nom), nom.rebound_onset),
        threshold_json(r.yield_velocity, false, classify_yield_velocity(nom), nom.yield_velocity), provenance_json(p));
}

}  // namespace microimpact
