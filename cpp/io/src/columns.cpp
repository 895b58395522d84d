// The cells of the column tables as CSV and JSON text (columns.hpp).
#include "microimpact/io/columns.hpp"

#include <cmath>

#include <fmt/format.h>

#include "microimpact/io/number_text.hpp"
#include "microimpact/io/tables.hpp"

namespace microimpact {
namespace {

template <class... F>
struct Overload : F... {
    using F::operator()...;
};

}  // namespace

// A number that is not finite is never written (docs/model.md section 4.3): empty, as null.
std::string csv_real(const std::optional<double>& x) {
    return x && std::isfinite(*x) ? format_real(*x) : std::string();
}

std::string percentile_name(double level) { return fmt::format("p{:02}", static_cast<int>(std::lround(100 * level))); }

std::string csv_names(std::string_view name, std::string_view unit, CellKind kind) {
    const std::string u = unit.empty() ? "" : "[" + std::string(unit) + "]";
    if (kind != CellKind::percentiles) return std::string(name) + u;
    std::string s;
    for (const double level : percentile_levels)
        s += fmt::format("{}{}{}{}{}", s.empty() ? "" : ",", name, name.empty() ? "" : "_", percentile_name(level), u);
    return s;
}

std::string csv_field(const Cell& cell) {
    return std::visit(
        Overload{[](const std::optional<double>& x) { return csv_real(x); },
                 [](const std::optional<std::int64_t>& n) { return n ? std::to_string(*n) : std::string(); },
                 [](bool b) { return std::string(b ? "1" : "0"); },
                 [](const Label& l) { return std::string(l.name); },
                 [](const std::optional<Percentiles>& p) {
                     std::string s;
                     for (std::size_t i = 0; i < percentile_levels.size(); ++i)
                         s += (i ? "," : "") + (p ? csv_real((*p)[i]) : std::string());
                     return s;
                 }},
        cell);
}

std::string json_value(const Cell& cell) {
    return std::visit(
        Overload{[](const std::optional<double>& x) { return json_number(x); },
                 [](const std::optional<std::int64_t>& n) { return n ? std::to_string(*n) : std::string("null"); },
                 [](bool b) { return std::string(json_bool(b)); },
                 [](const Label& l) { return json_string(l.name); },
                 [](const std::optional<Percentiles>& p) {
                     if (!p) return std::string("null");
                     std::string s;
                     for (std::size_t i = 0; i < percentile_levels.size(); ++i)
                         s += fmt::format("{}\"{}\": {}", i ? ", " : "", percentile_name(percentile_levels[i]),
                                          json_number((*p)[i]));
                     return "{" + s + "}";
                 }},
        cell);
}

}  // namespace microimpact
