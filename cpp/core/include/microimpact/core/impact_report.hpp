// One impact and its report (docs/model.md section 4): outcome, COR, history at the stop,
// contact time, steps and the energy budget.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "microimpact/kernels/contact_law.hpp"

namespace microimpact {

enum class Outcome { rebound, stick, unfinished, failed };

// Why a finished impact is not a result (docs/model.md section 4.3): no mechanism of the model
// creates energy, and every reported number is finite.
enum class Failure {
    none,
    non_finite,             // h or v became NaN or infinite (at step failure_step)
    energy_gain,            // E_out > E_in (1 + 1e-4): the scheme created energy
    negative_damping_work,  // W_damping < -1e-10 E_in: the damping added energy
};

struct ImpactReport {
    double v0 = 0.0;
    Outcome outcome = Outcome::unfinished;
    std::optional<double> cor;            // 0 for stick, null when unfinished or failed
    ContactHistory hist;                  // h_U, F_U, F_HA, h_A, yielded at the stop
    std::optional<double> contact_time;   // null if the tail was never reached
    std::int64_t steps = 0;
    std::int64_t force_evaluations = 0;
    double h_stop = 0.0;                  // the overlap at the stop (a stick: where it turned back)
    double dt = 0.0;                      // reference scheme; 0 for the adaptive mode
    double E_in = 0.0;
    double W_damping = 0.0;
    // Rebound only:
    std::optional<double> E_out, W_contact, W_contact_closed_form, W_plastic, W_adhesion;
    // Failed only: which check, at which step (non_finite), and the offending value (E_out or
    // W_damping; the report's own fields are cleared).
    Failure failure = Failure::none;
    std::int64_t failure_step = 0;
    double failure_value = 0.0;
};

// closed_form_work (the loop area of branches A, B and C): in the kernels' contact_law.hpp,
// which pair_style microimpact's compute uses too.

// The energy a stuck particle lacked to escape from where it turned back (h_stop), damping
// left out: the rest of the tail if it turned in the tail, else the unloading curve to h_A
// plus the whole tail (docs/model.md section 12.4). It goes to 0 at a critical sticking
// velocity as E_out does on the other side.
double escape_deficit(const Material& mat, const ImpactReport& stick);

// Fill the report's outcome-dependent fields (COR, E_out, W_contact and its closed form)
// from the final velocity, then apply the validity checks; shared by the reference and the
// adaptive integrators.
void finish_report(const Material& mat, double v_final, ImpactReport& rep);

// The validity checks of docs/model.md section 4.3, in their order: every reported number
// finite, E_out <= E_in (1 + energy_gain_tolerance), W_damping >= -damping_work_tolerance E_in.
// A report that fails one becomes outcome `failed` with no COR and no rebound fields.
inline constexpr double energy_gain_tolerance = 1e-4;
inline constexpr double damping_work_tolerance = 1e-10;
void check_validity(ImpactReport& rep);

std::string_view to_string(Outcome outcome);
std::string_view to_string(Failure failure);

}  // namespace microimpact
