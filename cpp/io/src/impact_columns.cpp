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

using T = const TraceRow&;

Columns<TraceRow> make_trace_columns() {
    return {
        {"step", "", "n", CellKind::count, [](T r) -> Cell { return std::optional<std::int64_t>(r.step); }},
        {"t", "s", "n dt", real, [](T r) -> Cell { return Real(r.t); }},
        {"h", "m", "overlap h_n", real, [](T r) -> Cell { return Real(r.h); }},
        {"v", "m/s", "velocity v_n", real, [](T r) -> Cell { return Real(r.v); }},
        {"F", "N", "total force F_c + F_d of the evaluation that produced a_n", real, [](T r) -> Cell { return Real(r.F); }},
        {"F_d", "N", "its damping part", real, [](T r) -> Cell { return Real(r.F_d); }},
        {"branch", "", "A, B, C or free (the branch of that evaluation)", CellKind::label,
         [](T r) -> Cell { return Label{to_string(r.branch), static_cast<int>(r.branch)}; }},
    };
}

using O = const ObliqueReport&;

Columns<ObliqueReport> make_oblique_columns() {
    return {
        {"v_t_in", "m/s", "tangential velocity of the centres in", real, [](O r) -> Cell { return Real(r.v_t_in); }},
        {"v_t_out", "m/s", "tangential velocity of the centres out", real, [](O r) -> Cell { return Real(r.v_t_out); }},
        {"cor_t", "-", "tangential COR v_t_out / v_t_in", real, [](O r) -> Cell { return r.cor_t; }},
        {"rebound_angle", "deg", "atan(v_t_out / v_n_out), from the normal", real, [](O r) -> Cell { return r.rebound_angle; }},
        {"spin_in", "rad/s", "spin about t x n in, > 0 rolling forward", real, [](O r) -> Cell { return Real(r.spin_in); }},
        {"spin_out", "rad/s", "spin about t x n out", real, [](O r) -> Cell { return Real(r.spin_out); }},
        {"normal_spin_in", "rad/s", "spin about n in", real, [](O r) -> Cell { return Real(r.normal_spin_in); }},
        {"normal_spin_out", "rad/s", "spin about n out", real, [](O r) -> Cell { return Real(r.normal_spin_out); }},
        {"spin2_out", "rad/s", "body 2's spin about t x n out (a free sphere)", real, [](O r) -> Cell { return r.spin2_out; }},
        {"E_in_t", "J", "m v_t^2 / 2 + I w^2 / 2 in", real, [](O r) -> Cell { return Real(r.E_in_t); }},
        {"E_out_t", "J", "the same out", real, [](O r) -> Cell { return Real(r.E_out_t); }},
        {"W_t_damping", "J", "tangential dashpot", real, [](O r) -> Cell { return Real(r.W.t_damping); }},
        {"W_sliding", "J", "Coulomb slider", real, [](O r) -> Cell { return Real(r.W.sliding); }},
        {"W_t_spring", "J", "spring energy released by rescaling", real, [](O r) -> Cell { return Real(r.W.t_spring); }},
        {"W_rolling", "J", "rolling resistance", real, [](O r) -> Cell { return Real(r.W.rolling); }},
        {"W_twisting", "J", "twisting resistance", real, [](O r) -> Cell { return Real(r.W.twisting); }},
        {"W_stored", "J", "left in the springs at the stop", real, [](O r) -> Cell { return Real(r.W_stored); }},
        {"W_residual", "J", "E_in_t - E_out_t - the above: the scheme's error", real, [](O r) -> Cell { return Real(r.W_residual); }},
    };
}

}  // namespace

const Columns<ImpactReport>& impact_columns() {
    static const Columns<ImpactReport> columns = make_columns();
    return columns;
}

const Columns<TraceRow>& trace_columns() {
    static const Columns<TraceRow> columns = make_trace_columns();
    return columns;
}

const Columns<ObliqueReport>& oblique_columns() {
    static const Columns<ObliqueReport> columns = make_oblique_columns();
    return columns;
}

}  // namespace microimpact
