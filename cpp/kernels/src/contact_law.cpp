#include "microimpact/kernels/contact_law.hpp"

#include "microimpact/kernels/detachment_tail.hpp"
#include "microimpact/kernels/pull_off.hpp"
#include "microimpact/kernels/repulsion.hpp"
#include "microimpact/kernels/tsuji_damping.hpp"

namespace microimpact {

ContactHistory initial_history(const Material& mat) {
    ContactHistory hist;
    hist.F_HA = mat.F_H0;
    return hist;
}

// Branch A: a new largest overlap and its repulsion; the load-dependent pull-off after it is
// computed once, when unloading starts (the same numbers as at every step: it depends on
// h_U and F_U only). Operation order as advance_history in legacy_fortran/kernels/contact_law.f90.
ContactHistory advance_history(const Material& mat, double h, ContactHistory hist) {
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

ContactHistory settled(const Material& mat, ContactHistory hist) {
    if (!hist.pull_off_pending) return hist;
    hist.F_HA = pull_off_force(mat, hist.h_U, hist.F_U);
    hist.h_A = unloading_end(mat, hist.h_U, hist.F_U, hist.F_HA);
    hist.pull_off_pending = false;
    return hist;
}

// Branches in the order A, B, C, free (docs/model.md section 3); damping on A and B only.
ContactForce contact_force(const Material& mat, double h, double v_star, const ContactHistory& hist) {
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

std::string_view to_string(Branch branch) {
    switch (branch) {
        case Branch::A: return "A";
        case Branch::B: return "B";
        case Branch::C: return "C";
        case Branch::free: break;
    }
    return "free";
}

}  // namespace microimpact
