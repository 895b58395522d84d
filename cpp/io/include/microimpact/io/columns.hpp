// A table's columns (docs/formats.md), in order: name, unit, meaning and how a row gives the
// value. Each table has one such list (impact_columns.hpp, scatter_tables.hpp, fit_tables.hpp)
// from which its CSV header and rows, its JSON objects and the Python module's numpy arrays
// are all made.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "microimpact/core/scatter.hpp"

namespace microimpact {

// A state with a name (an outcome, a threshold class): the name in the CSV and the JSON, the
// code (the enum's value) in the numpy arrays.
struct Label {
    std::string_view name;
    int code;
};

// What a cell holds, in the order of CellKind: a real (empty or null where undefined or not
// finite; NaN in numpy), a count (empty or null where undefined; -1 in numpy), a 0/1 flag
// (true/false in JSON), a label, the percentiles of percentile_levels (one column NAME_pNN per
// level; a JSON object {"p05": ..., ...} or null).
enum class CellKind { real, count, flag, label, percentiles };
using Cell = std::variant<std::optional<double>, std::optional<std::int64_t>, bool, Label, std::optional<Percentiles>>;

template <typename Row>
struct Column {
    std::string_view name;
    std::string_view unit;  // SI; "-" dimensionless; "" for counts, flags and labels
    std::string_view meaning;
    CellKind kind;
    std::function<Cell(const Row&)> value;
    // The member's name in JSON where the formats name the value differently; "": not in JSON.
    std::optional<std::string_view> json_name = std::nullopt;
};
template <typename Row>
using Columns = std::vector<Column<Row>>;

// "NAME[UNIT]" (the unit left out when empty), or one per level for percentiles.
std::string csv_names(std::string_view name, std::string_view unit, CellKind kind);
// A real as a CSV field: empty where undefined or not finite.
std::string csv_real(const std::optional<double>& x);
// The cell as CSV field(s) and as a JSON value.
std::string csv_field(const Cell& cell);
std::string json_value(const Cell& cell);
// "pNN" for a percentile level.
std::string percentile_name(double level);

template <typename Row>
std::string csv_header(const Columns<Row>& columns) {
    std::string line;
    for (const Column<Row>& c : columns) line += (line.empty() ? "" : ",") + csv_names(c.name, c.unit, c.kind);
    return line + '\n';
}

template <typename Row>
std::string csv_row(const Columns<Row>& columns, const Row& row) {
    std::string line;
    for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + csv_field(columns[i].value(row));
    return line + '\n';
}

// (JSON name, JSON value) of each column in JSON, in order.
template <typename Row>
std::vector<std::pair<std::string_view, std::string>> json_members(const Columns<Row>& columns, const Row& row) {
    std::vector<std::pair<std::string_view, std::string>> members;
    for (const Column<Row>& c : columns)
        if (const std::string_view name = c.json_name.value_or(c.name); !name.empty())
            members.emplace_back(name, json_value(c.value(row)));
    return members;
}

// {"NAME": VALUE, ...} on one line.
template <typename Row>
std::string json_object(const Columns<Row>& columns, const Row& row) {
    std::string s;
    for (const auto& [name, value] : json_members(columns, row))
        s += (s.empty() ? "\"" : ", \"") + std::string(name) + "\": " + value;
    return "{" + s + "}";
}

}  // namespace microimpact
