// The physical tier of microimpact-compare (--physical; the policy is in columns.hpp): the
// class of each column, the scales of its judge, and the rows near a threshold it exempts.
#pragma once

#include <cstddef>
#include <vector>

#include "columns.hpp"
#include "table.hpp"

namespace microimpact::compare {

// The tables of docs/formats.md, told apart by their columns.
enum class TableKind { impact, trajectory, thresholds, other };

TableKind table_kind(const Table& t);

struct PhysicalContext {
    TableKind kind = TableKind::other;
    std::vector<double> row_energy;       // per row: the larger E_in of the two (impact tables)
    std::vector<bool> exempt;             // per row: a grid point near a threshold
    std::vector<double> thresholds;       // the velocities of --thresholds
};

// The located velocities of a thresholds table (its non-null, non-zero v0 cells); TableError
// if the table is not one.
std::vector<double> threshold_velocities(const Table& t);

PhysicalContext physical_context(const Table& a, const Table& b, std::vector<double> thresholds);

// The judge of column ia of a against column ib of b.
PhysicalJudge physical_judge(const PhysicalContext& context, const Table& a, std::size_t ia, const Table& b,
                             std::size_t ib);

// One report line per exempt row: its v0 and the threshold it is near.
void print_exempt_rows(const PhysicalContext& context, const Table& a);

}  // namespace microimpact::compare
