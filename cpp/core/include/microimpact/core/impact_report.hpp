// One impact and its report (docs/model.md section 4): outcome, COR, history at the stop,
// contact time, steps and the energy budget.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "microimpact/kernels/contact_law.hpp"

namespace microimpact {

enum class Outcome { rebound, stick, unfinished };

struct ImpactReport {
    double v0 = 0.0;
    Outcome outcome = Outcome::unfinished;
    std::optional<double> cor;            // 0 for stick, null when unfinished
    ContactHistory hist;                  // h_U, F_U, F_HA, h_A, yielded at the stop
    std::optional<double> contact_time;   // null if the tail was never reached
    std::int64_t steps = 0;
    std::int64_t force_evaluations = 0;
    double dt = 0.0;                      // reference scheme; 0 for the adaptive mode
    double E_in = 0.0;
    double W_damping = 0.0;
    // Rebound only:
    std::optional<double> E_out, W_contact, W_contact_closed_form, W_plastic, W_adhesion;
};

// Loop area of branches A, B and C for a reached history (docs/model.md section 4.2).
struct ClosedFormWork {
    double W_plastic;    // repulsion hysteresis; 0 if never yielded
    double W_adhesion;   // grown pull-off and tail
};
ClosedFormWork closed_form_work(const Material& mat, const ContactHistory& hist);

// Fill the report's outcome-dependent fields (COR, E_out, W_contact and its closed form)
// from the final velocity; shared by the reference and the adaptive integrators.
void finish_report(const Material& mat, double v_final, ImpactReport& rep);

std::string_view to_string(Outcome outcome);

}  // namespace microimpact
