#include "microimpact/core/impact_report.hpp"

#include <cmath>

#include "microimpact/kernels/detachment_tail.hpp"

namespace microimpact {

// Operation order as closed_form_work in legacy_fortran/core/impact.f90.
ClosedFormWork closed_form_work(const Material& mat, const ContactHistory& hist) {
    const double W_tail = tail_work(mat, hist.F_HA);
    double W_plastic = 0.0;
    if (hist.yielded) {
        // Integral of F_rep from 0 to h_U: Hertz up to h_Y, then the linear plastic branch.
        const double W_rep =
            0.4 * mat.k_H * (mat.h_Y * mat.h_Y * std::sqrt(mat.h_Y)) +
            mat.k_P * ((hist.h_U - mat.h_Y) * (0.5 * (hist.h_U + mat.h_Y) - mat.h_Y / 3.0));
        const double dh = hist.h_U - hist.h_A;
        W_plastic = W_rep - 0.4 * mat.k_H * (dh * dh * std::sqrt(dh));
    }
    const double W_adhesion = hist.F_HA * (hist.h_U - hist.h_A) - mat.F_H0 * hist.h_U + W_tail;
    return {W_plastic, W_adhesion};
}

void finish_report(const Material& mat, double v_final, ImpactReport& rep) {
    rep.E_in = 0.5 * mat.m * rep.v0 * rep.v0;
    switch (rep.outcome) {
        case Outcome::rebound: {
            rep.cor = -v_final / rep.v0;
            const double E_out = 0.5 * mat.m * v_final * v_final;
            rep.E_out = E_out;
            rep.W_contact = (rep.E_in - E_out) - rep.W_damping;
            const ClosedFormWork w = closed_form_work(mat, rep.hist);
            rep.W_plastic = w.W_plastic;
            rep.W_adhesion = w.W_adhesion;
            rep.W_contact_closed_form = w.W_plastic + w.W_adhesion;
            break;
        }
        case Outcome::stick: rep.cor = 0.0; break;
        case Outcome::unfinished: break;
    }
}

std::string_view to_string(Outcome outcome) {
    switch (outcome) {
        case Outcome::rebound: return "rebound";
        case Outcome::stick: return "stick";
        case Outcome::unfinished: break;
    }
    return "unfinished";
}

}  // namespace microimpact
