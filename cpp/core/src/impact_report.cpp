#include "microimpact/core/impact_report.hpp"

#include <cmath>

#include "finite.hpp"
#include "microimpact/kernels/detachment_tail.hpp"

namespace microimpact {

// Operation order as escape_deficit in legacy_fortran/core/thresholds.f90.
double escape_deficit(const Material& mat, const ImpactReport& stick) {
    const ContactHistory& hist = stick.hist;
    if (stick.h_stop <= hist.h_A) {  // in the tail: what is left of it
        const double s = hist.h_A - stick.h_stop;
        return s >= mat.s_c ? 0.0 : hist.F_HA * (mat.a0 * mat.a0) * (1.0 / (mat.a0 + s) - 1.0 / (mat.a0 + mat.s_c));
    }
    const double d = stick.h_stop - hist.h_A;  // on the unloading curve: its energy to h_A, then the whole tail
    return tail_work(mat, hist.F_HA) - (0.4 * mat.k_H * (d * d * std::sqrt(d)) - hist.F_HA * d);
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
        case Outcome::unfinished:
        case Outcome::failed: break;
    }
    check_validity(rep);
}

namespace {

bool all_finite(const ImpactReport& r) {
    return finite(r.E_in) && finite(r.W_damping) && finite(r.cor) && finite(r.hist.h_U) && finite(r.hist.F_U) &&
           finite(r.hist.F_HA) && finite(r.hist.h_A) && finite(r.contact_time) && finite(r.E_out) &&
           finite(r.W_contact) && finite(r.W_contact_closed_form) && finite(r.W_plastic) && finite(r.W_adhesion);
}

void fail(ImpactReport& rep, Failure why, double value) {
    rep.outcome = Outcome::failed;
    rep.failure = why;
    rep.failure_value = value;
    rep.cor.reset();
    rep.E_out.reset();
    rep.W_contact.reset();
    rep.W_contact_closed_form.reset();
    rep.W_plastic.reset();
    rep.W_adhesion.reset();
}

}  // namespace

// Same checks, same order as check_validity in legacy_fortran/core/impact.f90.
void check_validity(ImpactReport& rep) {
    if (rep.outcome == Outcome::failed) {
        fail(rep, rep.failure, rep.failure_value);  // the integrator stopped on a non-finite state
    } else if (!all_finite(rep)) {
        fail(rep, Failure::non_finite, 0.0);
        rep.failure_step = rep.steps;
    } else if (rep.E_out && *rep.E_out - rep.E_in > energy_gain_tolerance * rep.E_in) {
        fail(rep, Failure::energy_gain, *rep.E_out);
    } else if (rep.W_damping < -(damping_work_tolerance * rep.E_in)) {
        fail(rep, Failure::negative_damping_work, rep.W_damping);
    }
}

std::string_view to_string(Outcome outcome) {
    switch (outcome) {
        case Outcome::rebound: return "rebound";
        case Outcome::stick: return "stick";
        case Outcome::failed: return "failed";
        case Outcome::unfinished: break;
    }
    return "unfinished";
}

std::string_view to_string(Failure failure) {
    switch (failure) {
        case Failure::non_finite: return "non_finite";
        case Failure::energy_gain: return "energy_gain";
        case Failure::negative_damping_work: return "negative_damping_work";
        case Failure::none: break;
    }
    return "none";
}

}  // namespace microimpact
