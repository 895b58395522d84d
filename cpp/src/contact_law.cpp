#include "microimpact/contact_law.hpp"

#include <cmath>

#include "microimpact/detachment_tail.hpp"
#include "microimpact/tsuji_damping.hpp"

namespace microimpact {

ContactHistory initial_history(const Material& mat) {
    ContactHistory hist;
    hist.F_HA = mat.F_H0;
    return hist;
}

// Branch A: a new largest overlap, its repulsion and the load-dependent pull-off after it.
// Operation order as in legacy_fortran/src/contact_law.f90, advance_history.
ContactHistory advance_history(const Material& mat, double h, ContactHistory hist) {
    if (!(h >= hist.h_U)) return hist;
    hist.h_U = h;
    double F_rep;
    if (h <= mat.h_Y) {
        F_rep = mat.k_H * (h * std::sqrt(h));
    } else {
        F_rep = mat.k_P * (h - mat.h_Y / 3.0);  // continuous at Y
        hist.yielded = true;
    }
    hist.F_U = F_rep;
    if (!hist.yielded) {
        hist.F_HA = mat.F_H0;
        hist.h_A = 0.0;
        return hist;
    }
    if (mat.adhesion_law == AdhesionLaw::tomas) {
        const double kappa_A = 1.0 - mat.h_Y / (3.0 * hist.h_U);
        const double kappa = mat.kappa_p / (kappa_A - mat.kappa_p);
        hist.F_HA = mat.F_H0 + kappa * hist.F_U;
    } else {
        hist.F_HA = mat.F_H0 + (mat.kappa_p / (1.0 - mat.kappa_p)) * (hist.F_U - mat.F_Y);
    }
    // May be negative just above yield: the unloading curve reaches -F_HA in the gap.
    hist.h_A = hist.h_U - std::pow(((hist.F_U - mat.F_H0) + hist.F_HA) / mat.k_H, 2.0 / 3.0);
    return hist;
}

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
        f.F_c = mat.k_H * (d * std::sqrt(d)) - hist.F_HA;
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
