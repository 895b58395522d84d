#include "microimpact/io/impact_columns.hpp"

namespace microimpact {
namespace {

using R = const ImpactReport&;
using Real = std::optional<double>;
constexpr CellKind real = CellKind::real;

// Made on first use (a static table of std::function would depend on the order of static
// initialisation).
Columns<ImpactReport> make_columns() {
    return {
        {"v0", "m/s", "impact velocity", real, [](R r) -> Cell { return Real(r.v0); }},
        {"cor", "-", "coefficient of restitution |v_out| / v0", real, [](R r) -> Cell { return r.cor; }},
        {"outcome", "", "rebound, stick, unfinished or failed", CellKind::label,
         [](R r) -> Cell { return Label{to_string(r.outcome), static_cast<int>(r.outcome)}; }},
        {"yielded", "", "h_U > h_Y was reached", CellKind::flag, [](R r) -> Cell { return r.hist.yielded; }},
        {"h_U", "m", "largest overlap", real, [](R r) -> Cell { return Real(r.hist.h_U); }},
        {"F_U", "N", "repulsion at h_U", real, [](R r) -> Cell { return Real(r.hist.F_U); }},
        {"F_HA", "N", "pull-off force at the stop", real, [](R r) -> Cell { return Real(r.hist.F_HA); }},
        {"h_A", "m", "overlap where unloading reaches -F_HA", real, [](R r) -> Cell { return Real(r.hist.h_A); }},
        {"contact_time", "s", "time in contact", real, [](R r) -> Cell { return r.contact_time; }},
        {"steps", "", "integration steps", CellKind::count,
         [](R r) -> Cell { return std::optional<std::int64_t>(r.steps); }},
        {"E_in", "J", "m v0^2 / 2", real, [](R r) -> Cell { return Real(r.E_in); }},
        {"E_out", "J", "m v_out^2 / 2", real, [](R r) -> Cell { return r.E_out; }},
        {"W_damping", "J", "removed by the Tsuji damping", real, [](R r) -> Cell { return Real(r.W_damping); }},
        {"W_contact", "J", "E_in - E_out - W_damping", real, [](R r) -> Cell { return r.W_contact; }},
        {"W_contact_closed_form", "J", "W_plastic + W_adhesion", real, [](R r) -> Cell { return r.W_contact_closed_form; }},
        {"W_plastic", "J", "repulsion hysteresis", real, [](R r) -> Cell { return r.W_plastic; }},
        {"W_adhesion", "J", "grown pull-off and tail", real, [](R r) -> Cell { return r.W_adhesion; }},
    };
}

}  // namespace

const Columns<ImpactReport>& impact_columns() {
    static const Columns<ImpactReport> columns = make_columns();
    return columns;
}

}  // namespace microimpact
