// The CSV tables of docs/formats.md and the JSON reports.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/case_keys.hpp"
#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/core/thresholds.hpp"
#include "microimpact/kernels/material.hpp"

namespace microimpact {

// `# name = value` comment lines with the derived constants (docs/formats.md).
void write_material_comments(std::ostream& out, const Material& mat);

// A value that the literature's keys of a case set (docs/model.md section 1.5) and how.
struct DerivedInput {
    std::string_view name, unit;
    double value;
    std::string_view how;
};

// A key's value as the tables write it (reals in full precision), or nothing when absent;
// json: as a JSON value (numbers shortest, strings quoted).
std::optional<std::string> key_value(const Case& c, const CaseKey& key, bool json);

// What effective_modulus, restitution, surface_energy or work_of_adhesion set in `mat`; empty
// without them.
std::vector<DerivedInput> derived_inputs(const MaterialParameters& p, const Material& mat);

// What a command adds to the provenance (scatter: the sampling): `# NAME: TEXT` in a table's
// head, "NAME": JSON in the provenance object.
struct ProvenanceItem {
    std::string name, text, json;
};

// Where a table or a report comes from: the program and its version, the command, the case
// file and every input value of it (absent keys as null), the integrator, and the file of
// velocities that replaced the case's grid (--v0-list), if any.
struct Provenance {
    std::string_view command;       // "sweep", "run", "run (trace)", "reproduce", ...
    std::string case_path;
    const Case& c;
    std::string_view integrator = "reference";
    std::vector<ProvenanceItem> extra = {};
};

// The head of every table: `# microimpact COMMAND`, `# program: ...`, `# case: PATH`, the
// extra items, `# input: KEY[UNIT] = VALUE` for every key (null: absent, or set by a literature
// key), `# derived: KEY[UNIT] = VALUE (HOW)` for what those set, then the derived constants.
void write_provenance(std::ostream& out, const Provenance& p, const Material& mat);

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

// JSON objects with the keys of docs/model.md section 4.2 (null where undefined), and with a
// provenance object {program, version, implementation, command, case, integrator, inputs}
// when one is given.
std::string report_json(const ImpactReport& rep, const Provenance* p = nullptr);
// The members of that object (name, JSON value), in the order of docs/model.md section 4.2.
std::vector<std::pair<std::string_view, std::string>> report_members(const ImpactReport& rep);
// thresholds_json has "warnings" too: every impact's of the sweep (as sweep --json's).
std::string thresholds_json(const Thresholds& th, const std::vector<ImpactWarning>& warnings,
                            const Provenance* p = nullptr);

// `sweep --json`, one document written as the sweep goes (docs/formats.md):
// {"provenance": {...}, "warnings": [{...}, ...], "reports": [{...}, ...]}, the warnings of
// every impact (core each_impact_warnings: kind, v0, value, limit), each report on one line
// with the members of report_json. The head, report i (i = 0, 1, ...), then the tail with
// their number.
void write_sweep_json_head(std::ostream& out, const Provenance& p, const std::vector<ImpactWarning>& warnings);
void write_sweep_json_report(std::ostream& out, const ImpactReport& rep, std::size_t i);
void write_sweep_json_tail(std::ostream& out, std::size_t reports);
// The provenance object alone, indented as a member of a top-level object.
std::string provenance_json(const Provenance& p);

// JSON numbers: the shortest text that reads back as the same double; null for nothing, NaN
// or infinity. JSON strings (the text is taken as it is: no quotes or control characters).
std::string json_number(const std::optional<double>& x);
std::string json_string(std::string_view s);
// A flag as JSON: true or false.
std::string_view json_bool(bool b);

}  // namespace microimpact
