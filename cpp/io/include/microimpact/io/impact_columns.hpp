// The impact table's columns (docs/formats.md), in order: name, unit, meaning and how a report
// gives the value. The one list from which the CSV header and rows, the members of the JSON
// reports (run --json, sweep --json) and the Python module's numpy arrays are all made; the
// same for the trajectory table of one impact, a row a step, and for what an oblique impact adds.
#pragma once

#include "microimpact/core/impact_report.hpp"
#include "microimpact/core/oblique.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/columns.hpp"

namespace microimpact {

const Columns<ImpactReport>& impact_columns();

// The trajectory table (run --trace, reproduce's traces, Python's report.trace).
const Columns<TraceRow>& trace_columns();

// An oblique impact's members after the impact's (run --json, Python's ObliqueReport;
// docs/model.md section 13.4): the tangential motion, the spins, the tangential energy budget.
const Columns<ObliqueReport>& oblique_columns();

}  // namespace microimpact
