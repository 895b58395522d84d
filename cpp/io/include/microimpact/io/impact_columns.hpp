// The impact table's columns (docs/formats.md), in order: name, unit, meaning and how a report
// gives the value. The one list from which the CSV header and rows, the members of the JSON
// reports (run --json, sweep --json) and the Python module's numpy arrays are all made.
#pragma once

#include "microimpact/core/impact_report.hpp"
#include "microimpact/io/columns.hpp"

namespace microimpact {

const Columns<ImpactReport>& impact_columns();

}  // namespace microimpact
