// Output: the CSV tables of docs/formats.md, the JSON reports, and files that appear whole
// or not at all (written to a temporary file beside the target, then renamed).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "microimpact/impact.hpp"
#include "microimpact/material.hpp"
#include "microimpact/reference_integrator.hpp"
#include "microimpact/thresholds.hpp"

namespace microimpact {

// A failure to write an output (unwritable directory, disk full, path is a directory, ...).
// The command line maps it to exit status 2.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Real in the tables' form: 18 significant digits ({:.17e}), empty for null.
std::string format_real(double x);

// `# name = value` comment lines with the derived constants (docs/formats.md).
void write_material_comments(std::ostream& out, const Material& mat);

// Impact table (sweep and run), header line with units, one row per report.
void write_impact_csv(std::ostream& out, const std::vector<ImpactReport>& reports);
void write_thresholds_csv(std::ostream& out, const Thresholds& th);

// A trace sink writing rows of the trajectory table (header written on construction).
class CsvTraceWriter : public TraceSink {
public:
    explicit CsvTraceWriter(std::ostream& out);
    void record(const TraceRow& row) override;
private:
    std::ostream& out_;
};

// JSON objects with the keys of MODEL.md section 4 / issue 3 (null where undefined).
std::string report_json(const ImpactReport& rep);
std::string thresholds_json(const Thresholds& th);

// Write `path` atomically: `fill` writes into a temporary file in the same directory,
// which is flushed, checked and renamed over `path`; on any failure the temporary file is
// removed and OutputError thrown, so no partial output is ever left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

}  // namespace microimpact
