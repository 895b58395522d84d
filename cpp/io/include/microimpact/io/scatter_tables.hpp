// The outputs of a scatter (docs/formats.md, "Scatter"): the COR bands per grid velocity, the
// distributions of the thresholds, one row per sample, and the JSON report.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "microimpact/core/scatter.hpp"
#include "microimpact/io/columns.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {

// What a scatter was asked for, for the provenance and the tables.
struct ScatterRequest {
    std::vector<Variation> vary;
    std::int64_t samples = 0;
    std::uint64_t seed = 0;
    Integrator integrator = Integrator::adaptive;
};

// The provenance items of a scatter: vary, seed, generator, samples, draws.
std::vector<ProvenanceItem> scatter_provenance(const ScatterRequest& request, const Draws& draws);

// The columns of bands.csv (one row per grid velocity), the objects of scatter.json's "bands"
// and Case.scatter's band_table: v0[m/s],samples_used,unfinished,failed,cor_p05[-],...,
// cor_p95[-],p_stick[-],p_stick_se[-],nominal_cor[-].
const Columns<CorBand>& band_columns();

// One row of samples.csv: the sample's index in draw order, its drawn values (one per varied
// key) and its result.
struct SampleRow {
    std::size_t index;
    const std::vector<double>& drawn;
    const SampleResult& result;
};

// The columns of samples.csv and Case.scatter's sample_table: sample, the drawn value of each
// varied key (named and in the unit of the key), v_c[m/s], v_c_status, transitions, v_Y[m/s],
// v_Y_status, unfinished, failed. The names refer to `vary`, which must outlive them.
Columns<SampleRow> sample_columns(const std::vector<Variation>& vary);

// One row of thresholds.csv: v_c or v_Y over the samples, and the nominal case's.
struct ThresholdRow {
    std::string_view name;  // v_c or v_Y
    std::size_t samples;
    const ThresholdDistribution& d;
    ThresholdClass nominal_class;
    std::optional<double> nominal;
};

// The columns of thresholds.csv: threshold,samples,located,below_grid,none_on_grid,
// undetermined,further_transitions,p05[m/s],...,p95[m/s],nominal[m/s],nominal_status; and of
// scatter.json's "v_c" or "v_Y" objects, without threshold and samples, the percentiles as
// "percentiles", further_transitions for v_c only (rebound_onset: the columns of v_c).
const Columns<ThresholdRow>& threshold_columns(bool rebound_onset);

// bands.csv: the comment lines, then the table of band_columns.
void write_bands_csv(std::ostream& out, const ScatterResult& r);

// thresholds.csv: one row for v_c (the rebound onset) and one for v_Y.
void write_scatter_thresholds_csv(std::ostream& out, const ScatterResult& r);

// samples.csv: sample, the drawn value of each varied key, the sample's thresholds and the
// count of its unfinished and failed impacts.
void write_samples_csv(std::ostream& out, const ScatterRequest& request, const Draws& draws, const ScatterResult& r);

// scatter.json: {"bands": [...], "thresholds": {"v_c": ..., "v_Y": ...}, "provenance": ...}
// (the provenance with the items of scatter_provenance).
std::string scatter_json(const ScatterResult& r, const Provenance& p);

}  // namespace microimpact
