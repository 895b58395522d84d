// Tomas's adhesive elastic-plastic contact law with its history (docs/model.md sections 2
// and 3): branches A (virgin loading), B (unloading and elastic reloading), C (detachment
// tail), free flight, plus Tsuji damping D. Pure functions: advance_history moves the
// history for a new overlap (branch A), contact_force evaluates the force from that advanced
// history. Everything a DEM engine needs per contact; the C++ standard library only.
#pragma once

#include <string_view>

#include "microimpact/kernels/detachment_tail.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/kernels/pull_off.hpp"
#include "microimpact/kernels/repulsion.hpp"
#include "microimpact/kernels/tsuji_damping.hpp"

namespace microimpact {

struct ContactHistory {
    double h_U = 0.0;     // largest overlap reached so far
    double F_U = 0.0;     // repulsion at h_U
    double F_HA = 0.0;    // current pull-off force
    double h_A = 0.0;     // overlap where the unloading curve reaches -F_HA
    bool yielded = false; // h_U > h_Y ever
    // F_HA and h_A of a yielded load are computed when unloading starts, not at every loading
    // step (branch A needs neither): true while they are not yet those of h_U.
    bool pull_off_pending = false;
};

enum class Branch { free, A, B, C };

struct ContactForce {
    double F;       // total force F_c + F_d, positive = repulsive
    double F_c;     // displacement-dependent part
    double F_d;     // damping part
    Branch branch;
};

ContactHistory initial_history(const Material& mat);

// The next three are inline: the reference scheme calls them every step, in a sweep for
// several impacts at once (docs/performance.md, "Lanes"); the same operations wherever compiled.

// settled(mat, hist).F_HA without its h_A (a pow): what friction's Coulomb limit needs.
inline double settled_pull_off(const Material& mat, const ContactHistory& hist) {
    return hist.pull_off_pending ? pull_off_force(mat, hist.h_U, hist.F_U) : hist.F_HA;
}

// The history with F_HA and h_A of its load whatever comes next: for a report or a copy.
inline ContactHistory settled(const Material& mat, ContactHistory hist) {
    if (!hist.pull_off_pending) return hist;
    hist.F_HA = settled_pull_off(mat, hist);
    hist.h_A = unloading_end(mat, hist.h_U, hist.F_U, hist.F_HA);
    hist.pull_off_pending = false;
    return hist;
}

// The history after the particle reaches overlap h: a new load if h >= h_U (branch A);
// otherwise the pull-off of the last load, if pending, so that contact_force can use it.
// The pull-off after a new load is computed once, when unloading starts (the same numbers as
// at every step: it depends on h_U and F_U only). Operation order as advance_history in
// legacy_fortran/kernels/contact_law.f90.
inline ContactHistory advance_history(const Material& mat, double h, ContactHistory hist) {
    if (!(h >= hist.h_U)) return settled(mat, hist);
    hist.h_U = h;
    if (mat.elastic || h <= mat.h_Y) {
        hist.F_U = hertz_force(mat.k_H, h);
    } else {
        hist.F_U = plastic_force(mat, h);
        hist.yielded = true;
    }
    if (!hist.yielded) {
        hist.F_HA = mat.F_H0;
        hist.h_A = 0.0;
        return hist;
    }
    hist.pull_off_pending = true;
    return hist;
}

// Force at overlap h and velocity v_star for a history already advanced to h: branches in
// the order A, B, C, free (docs/model.md section 3); damping on A and B only.
inline ContactForce contact_force(const Material& mat, double h, double v_star, const ContactHistory& hist) {
    ContactForce f{0.0, 0.0, 0.0, Branch::free};
    double d = 0.0;
    if (h >= hist.h_U) {
        f.branch = Branch::A;
        f.F_c = hist.F_U - mat.F_H0;
        d = h;
    } else if (h > hist.h_A) {
        f.branch = Branch::B;
        d = h - hist.h_A;
        f.F_c = hertz_force(mat.k_H, d) - hist.F_HA;
    } else {
        const double s = hist.h_A - h;
        if (s < mat.s_c) {
            f.branch = Branch::C;
            f.F_c = tail_force(mat, hist.F_HA, s);
        }
    }
    if (f.branch == Branch::A || f.branch == Branch::B) f.F_d = tsuji_damping(mat, d, v_star);
    f.F = f.F_c + f.F_d;
    return f;
}

// True once the gap has passed the tail cut-off: s = h_A - h >= s_c (no force acts).
inline bool is_free(const Material& mat, double h, const ContactHistory& hist) {
    return hist.h_A - h >= mat.s_c;
}

// Loop area of branches A, B and C for a reached history (docs/model.md section 4.2): what
// a load to h_U and the detachment after it took from the bodies, in two parts.
struct ClosedFormWork {
    double W_plastic;    // repulsion hysteresis; 0 if never yielded
    double W_adhesion;   // grown pull-off and tail
};
ClosedFormWork closed_form_work(const Material& mat, const ContactHistory& hist);

std::string_view to_string(Branch branch);

}  // namespace microimpact
