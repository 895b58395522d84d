#include "microimpact/kernels/contact_law.hpp"

#include <cmath>

namespace microimpact {

ContactHistory initial_history(const Material& mat) {
    ContactHistory hist;
    hist.F_HA = mat.F_H0;
    return hist;
}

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
