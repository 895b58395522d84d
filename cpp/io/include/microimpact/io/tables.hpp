// The CSV tables of docs/formats.md and the JSON reports.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/kernels/material.hpp"

namespace microimpact {

// `# name = value` comment lines with the derived constants (docs/formats.md).
void write_material_comments(std::ostream& out, const Material& mat);

// The head of every table: `# microimpact HEADING`, `# case: PATH` and the derived constants.
void write_provenance(std::ostream& out, std::string_view heading, const std::string& case_path,
                      const Material& mat);

// Impact table (sweep and run), header line with units, one row per report; the header and
// the rows also one by one, for a sweep that streams its rows.
void write_impact_csv(std::ostream& out, const std::vector<ImpactReport>& reports);
void write_impact_header(std::ostream& out);
void write_impact_row(std::ostream& out, const ImpactReport& r);
void write_thresholds_csv(std::ostream& out, const Thresholds& th);

// A trace sink writing rows of the trajectory table (header written on construction).
class CsvTraceWriter : public TraceSink {
public:
    explicit CsvTraceWriter(std::ostream& out);
    void record(const TraceRow& row) override;
private:
    std::ostream& out_;
};

// JSON objects with the keys of docs/model.md section 4.2 (null where undefined).
std::string report_json(const ImpactReport& rep);
std::string thresholds_json(const Thresholds& th);

}  // namespace microimpact
