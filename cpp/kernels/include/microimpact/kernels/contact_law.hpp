// Tomas's adhesive elastic-plastic contact law with its history (docs/model.md sections 2
// and 3): branches A (virgin loading), B (unloading and elastic reloading), C (detachment
// tail), free flight, plus Tsuji damping D. Pure functions: advance_history moves the
// history for a new overlap (branch A), contact_force evaluates the force from that advanced
// history. Everything a DEM engine needs per contact; the C++ standard library only.
#pragma once

#include <string_view>

#include "microimpact/kernels/material.hpp"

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

// The history after the particle reaches overlap h: a new load if h >= h_U (branch A);
// otherwise the pull-off of the last load, if pending, so that contact_force can use it.
ContactHistory advance_history(const Material& mat, double h, ContactHistory hist);

// The history with F_HA and h_A of its load whatever comes next: for a report or a copy.
ContactHistory settled(const Material& mat, ContactHistory hist);

// Force at overlap h and velocity v_star for a history already advanced to h.
ContactForce contact_force(const Material& mat, double h, double v_star, const ContactHistory& hist);

// True once the gap has passed the tail cut-off: s = h_A - h >= s_c (no force acts).
inline bool is_free(const Material& mat, double h, const ContactHistory& hist) {
    return hist.h_A - h >= mat.s_c;
}

std::string_view to_string(Branch branch);

}  // namespace microimpact
