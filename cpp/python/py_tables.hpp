// A column table of io (columns.hpp) as numpy arrays, the Python module's form of a CSV table:
// one array per column (percentiles: one per level, NAME_pNN), in the table's order. Made with
// the GIL, filled without it, each row by one worker (a sweep's rows come from its threads).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/columns.hpp"

namespace microimpact::python {

namespace py = pybind11;

// A real's element: NaN for null and for a number that is not finite (the tables' empty field).
inline double nan_for_null(const std::optional<double>& x) {
    return x && std::isfinite(*x) ? *x : std::numeric_limits<double>::quiet_NaN();
}

// real: float64; count: int64, -1 for null; flag: bool; label: int8, its code; percentiles:
// float64 per level.
template <typename Row>
class NumpyTable {
public:
    NumpyTable(const Columns<Row>& columns, std::size_t n) : columns_(columns) {
        for (const Column<Row>& c : columns) {
            const std::string name(c.name);
            switch (c.kind) {
                case CellKind::real: add<double>(name, n); break;
                case CellKind::count: add<std::int64_t>(name, n); break;
                case CellKind::flag: add<bool>(name, n); break;
                case CellKind::label: add<std::int8_t>(name, n); break;
                case CellKind::percentiles:
                    for (const double level : percentile_levels) add<double>(name + "_" + percentile_name(level), n);
                    break;
            }
        }
    }

    void set(std::size_t i, const Row& row) const {
        std::size_t a = 0;  // the next array
        for (const Column<Row>& c : columns_) {
            const Cell cell = c.value(row);
            if (const auto* x = std::get_if<std::optional<double>>(&cell))
                element<double>(a, i) = nan_for_null(*x);
            else if (const auto* n = std::get_if<std::optional<std::int64_t>>(&cell))
                element<std::int64_t>(a, i) = n->value_or(-1);
            else if (const auto* b = std::get_if<bool>(&cell))
                element<bool>(a, i) = *b;
            else if (const auto* l = std::get_if<Label>(&cell))
                element<std::int8_t>(a, i) = static_cast<std::int8_t>(l->code);
            else if (const auto* p = std::get_if<std::optional<Percentiles>>(&cell))
                for (std::size_t k = 0; k < percentile_levels.size(); ++k)
                    element<double>(a, i) = *p ? (**p)[k] : std::numeric_limits<double>::quiet_NaN();
        }
    }

    const py::dict& arrays() const { return arrays_; }

private:
    template <typename T>
    void add(const std::string& name, std::size_t n) {
        py::array_t<T> a(static_cast<py::ssize_t>(n));
        arrays_[py::str(name)] = a;
        data_.push_back(a.mutable_data());
    }

    template <typename T>
    T& element(std::size_t& array, std::size_t i) const {
        return static_cast<T*>(data_[array++])[i];
    }

    const Columns<Row>& columns_;
    py::dict arrays_;
    std::vector<void*> data_;  // each array's elements, in the order of arrays_
};

// The table of `rows`, filled with the GIL (a few hundred rows).
template <typename Row>
py::dict numpy_table(const Columns<Row>& columns, const std::vector<Row>& rows) {
    NumpyTable<Row> table(columns, rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) table.set(i, rows[i]);
    return table.arrays();
}

// The trace table of docs/formats.md as arrays (Case.run(trace=True), reproduce's
// trajectories); branch as codes into BRANCHES.
py::dict trace_arrays(const std::vector<TraceRow>& rows);

}  // namespace microimpact::python
