// The scatter's tables and JSON report (docs/formats.md, "Scatter").
#include "microimpact/io/scatter_tables.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/columns.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

const char* const percentile_comment =
    "# Percentiles over the samples: gsl_stats_quantile_from_sorted_data (linear between order statistics:\n"
    "# x_i + d (x_{i+1} - x_i), i + d = f (n - 1), for n sorted values and level f).\n";

// The nominal value of a threshold: the velocity when located, 0 for v_Y at any velocity.
std::optional<double> nominal_value(ThresholdClass c, const std::optional<double>& v) {
    return c == ThresholdClass::located || c == ThresholdClass::below_grid ? v : std::nullopt;
}

using Real = std::optional<double>;
using Count = std::optional<std::int64_t>;

Columns<CorBand> make_band_columns() {
    using B = const CorBand&;
    return {
        {"v0", "m/s", "grid velocity", CellKind::real, [](B b) -> Cell { return Real(b.v0); }},
        {"samples_used", "", "samples whose impact rebounded or stuck", CellKind::count,
         [](B b) -> Cell { return Count(b.used); }},
        {"unfinished", "", "samples whose impact did not finish (left out)", CellKind::count,
         [](B b) -> Cell { return Count(b.unfinished); }},
        {"failed", "", "samples whose impact failed a check (left out)", CellKind::count,
         [](B b) -> Cell { return Count(b.failed); }},
        {"cor", "-", "COR percentiles over the samples used, sticks as 0", CellKind::percentiles,
         [](B b) -> Cell { return b.cor; }},
        {"p_stick", "-", "sticks / samples_used", CellKind::real, [](B b) -> Cell { return b.p_stick; }},
        {"p_stick_se", "-", "sqrt(p_stick (1 - p_stick) / samples_used)", CellKind::real,
         [](B b) -> Cell { return b.p_stick_se; }},
        {"nominal_cor", "-", "the nominal case's COR", CellKind::real, [](B b) -> Cell { return b.nominal_cor; }},
    };
}

// v_c or v_Y of a sample (value, class) as samples.csv has them.
void add_threshold_columns(Columns<SampleRow>& columns, bool rebound_onset) {
    const auto get = [rebound_onset](const SampleRow& r) {
        const SampleThresholds& t = r.result.thresholds;
        return rebound_onset ? std::pair(classify_rebound_onset(t), t.rebound_onset)
                             : std::pair(classify_yield_velocity(t), t.yield_velocity);
    };
    const std::string_view meaning =
        rebound_onset ? "rebound onset (located or below the grid)" : "yield velocity (located, or 0 below the grid)";
    columns.push_back({rebound_onset ? "v_c" : "v_Y", "m/s", meaning, CellKind::real, [get](const SampleRow& r) -> Cell {
                           const auto [c, v] = get(r);
                           return nominal_value(c, v);
                       }});
    columns.push_back({rebound_onset ? "v_c_status" : "v_Y_status", "", "located, below_grid, none_on_grid or "
                       "undetermined", CellKind::label, [get](const SampleRow& r) -> Cell {
                           const ThresholdClass c = get(r).first;
                           return Label{to_string(c), static_cast<int>(c)};
                       }});
}

// thresholds.csv's columns, and those of scatter.json's "v_c" or "v_Y" (named by the member,
// without the sample count; further_transitions of v_c only).
Columns<ThresholdRow> make_threshold_columns(bool rebound_onset) {
    using T = const ThresholdRow&;
    const auto count = [](std::int64_t ThresholdDistribution::*n) {
        return [n](T t) -> Cell { return Count(t.d.*n); };
    };
    return {
        {"threshold", "", "v_c or v_Y", CellKind::label,
         [](T t) -> Cell { return Label{t.name, t.name == "v_Y"}; }, ""},
        {"samples", "", "samples drawn", CellKind::count, [](T t) -> Cell { return Count(t.samples); }, ""},
        {"located", "", "samples with the threshold on the grid", CellKind::count,
         count(&ThresholdDistribution::located)},
        {"below_grid", "", "samples with it below the grid", CellKind::count,
         count(&ThresholdDistribution::below_grid)},
        {"none_on_grid", "", "samples without it on the grid", CellKind::count,
         count(&ThresholdDistribution::none_on_grid)},
        {"undetermined", "", "samples with an impact unfinished or failed", CellKind::count,
         count(&ThresholdDistribution::undetermined)},
        {"further_transitions", "", "samples with more than one transition (v_c only)", CellKind::count,
         [rebound_onset](T t) -> Cell { return rebound_onset ? Count(t.d.further_transitions) : std::nullopt; },
         rebound_onset ? std::nullopt : std::optional<std::string_view>("")},
        {"", "m/s", "percentiles over the located samples", CellKind::percentiles,
         [](T t) -> Cell { return t.d.percentiles; }, "percentiles"},
        {"nominal", "m/s", "the nominal case's threshold", CellKind::real,
         [](T t) -> Cell { return nominal_value(t.nominal_class, t.nominal); }},
        {"nominal_status", "", "the nominal case's status", CellKind::label,
         [](T t) -> Cell { return Label{to_string(t.nominal_class), static_cast<int>(t.nominal_class)}; }},
    };
}

// The rows of v_c and v_Y.
std::array<ThresholdRow, 2> threshold_rows(const ScatterResult& r) {
    const SampleThresholds& nom = r.nominal.thresholds;
    return {ThresholdRow{"v_c", r.samples.size(), r.rebound_onset, classify_rebound_onset(nom), nom.rebound_onset},
            ThresholdRow{"v_Y", r.samples.size(), r.yield_velocity, classify_yield_velocity(nom), nom.yield_velocity}};
}

}  // namespace

const Columns<CorBand>& band_columns() {
    static const Columns<CorBand> columns = make_band_columns();
    return columns;
}

const Columns<ThresholdRow>& threshold_columns(bool rebound_onset) {
    static const Columns<ThresholdRow> v_c = make_threshold_columns(true), v_Y = make_threshold_columns(false);
    return rebound_onset ? v_c : v_Y;
}

Columns<SampleRow> sample_columns(const std::vector<Variation>& vary) {
    Columns<SampleRow> columns = {{"sample", "", "the sample's index, in draw order", CellKind::count,
                                   [](const SampleRow& r) -> Cell { return Count(static_cast<std::int64_t>(r.index)); }}};
    for (std::size_t i = 0; i < vary.size(); ++i)
        columns.push_back({vary[i].key, find_case_key(vary[i].key)->unit, "the drawn value", CellKind::real,
                           [i](const SampleRow& r) -> Cell { return Real(r.drawn[i]); }});
    add_threshold_columns(columns, true);
    columns.push_back({"transitions", "", "stick/rebound transitions of the curve (empty where undetermined)",
                       CellKind::count, [](const SampleRow& r) -> Cell {
                           const SampleThresholds& t = r.result.thresholds;
                           return t.determined ? Count(static_cast<std::int64_t>(t.transitions)) : std::nullopt;
                       }});
    add_threshold_columns(columns, false);
    for (const Outcome o : {Outcome::unfinished, Outcome::failed})
        columns.push_back({to_string(o), "", "the sample's impacts with this outcome", CellKind::count,
                           [o](const SampleRow& r) -> Cell { return Count(outcome_count(o, r.result)); }});
    return columns;
}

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
    out << csv_header(band_columns());
    for (const CorBand& b : r.bands) out << csv_row(band_columns(), b);
}

void write_scatter_thresholds_csv(std::ostream& out, const ScatterResult& r) {
    out << "# v_c: the rebound onset, the lowest stick -> rebound transition of a sample (below_grid: rebounds at\n"
           "# every grid velocity; none_on_grid: no such transition; further_transitions: samples with more than\n"
           "# one transition). v_Y: the yield velocity (below_grid: yields at any velocity, v_Y = 0; none_on_grid:\n"
           "# never yields on the grid, or elastic). undetermined: an impact of the curve or of the search\n"
           "# unfinished or failed. The percentiles are over the located samples.\n"
        << percentile_comment;
    const auto [v_c, v_Y] = threshold_rows(r);
    out << csv_header(threshold_columns(true)) << csv_row(threshold_columns(true), v_c)
        << csv_row(threshold_columns(false), v_Y);
}

void write_samples_csv(std::ostream& out, const ScatterRequest& request, const Draws& draws, const ScatterResult& r) {
    out << "# One row per sample, in draw order: the drawn values, the rebound onset v_c and the yield velocity v_Y\n"
           "# with their status (thresholds.csv), the stick/rebound transitions, unfinished and failed impacts.\n";
    const Columns<SampleRow> columns = sample_columns(request.vary);
    out << csv_header(columns);
    for (std::size_t k = 0; k < r.samples.size(); ++k) out << csv_row(columns, SampleRow{k, draws.values[k], r.samples[k]});
}

std::string scatter_json(const ScatterResult& r, const Provenance& p) {
    std::string bands;
    for (const CorBand& b : r.bands) bands += (bands.empty() ? "\n    " : ",\n    ") + json_object(band_columns(), b);
    const auto [v_c, v_Y] = threshold_rows(r);
    return fmt::format(
        "{{\n  \"bands\": [{}\n  ],\n  \"thresholds\": {{\n    \"v_c\": {},\n    \"v_Y\": {}\n  }},\n"
        "  \"provenance\": {}\n}}",
        bands, json_object(threshold_columns(true), v_c), json_object(threshold_columns(false), v_Y),
        provenance_json(p));
}

}  // namespace microimpact
