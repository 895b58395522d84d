#include "microimpact/kernels/friction.hpp"

#include <algorithm>

namespace microimpact {
namespace {

// Stored energy 1/2 k |xi|^2 of a spring.
double spring_energy(double k, const Vec3& xi) { return 0.5 * k * dot(xi, xi); }

// A spring whose stiffness changes from k_old to k with the contact (and whose displacement
// is scaled by `scale`): the energy it releases.
double rescale(double k_old, double k, double scale, Vec3& xi) {
    const double before = spring_energy(k_old, xi);
    xi = scale * xi;
    return before - spring_energy(k, xi);
}

}  // namespace

double effective_shear_modulus(double E1, double nu1, double E2, double nu2) {
    const double G1 = E1 / (2.0 * (1.0 + nu1));
    const double G2 = E2 / (2.0 * (1.0 + nu2));
    return 1.0 / ((2.0 - nu1) / G1 + (2.0 - nu2) / G2);
}

ContactState contact_state(const Material& mat, double h, const ContactForce& f, const ContactHistory& hist,
                           const Vec3& n) {
    const bool touching = (f.branch == Branch::A || f.branch == Branch::B) && h > 0.0;
    const double a = touching ? std::sqrt(mat.R * h) : 0.0;
    return {n, a, mat.m, mat.R, f.F_c, f.F_d, settled_pull_off(mat, hist)};
}

Vec3 rotate_into_plane(const Vec3& xi, const Vec3& n) {
    const Vec3 in_plane = xi - dot(xi, n) * n;
    const double length = norm(in_plane);
    if (!(length > 0.0)) return Vec3{};
    return (norm(xi) / length) * in_plane;
}

Vec3 spring_dashpot_slider(double k, double eta, double F_max, const Vec3& v, double dt, Vec3& xi,
                           double& W_damping, double& W_sliding, bool& sliding) {
    const Vec3 xi_before = xi;
    xi = xi + dt * v;
    const Vec3 F = (-k) * xi - eta * v;
    const double F_norm = norm(F);
    sliding = F_norm > F_max;
    if (!sliding) {
        // The dashpot's work -F_d . v dt; a spring that sticks returns its (trapezoidal) work.
        W_damping += eta * dot(v, v) * dt;
        return F;
    }
    // Sliding: the slider alone carries the limit, the dashpot rests (Tsuji et al. 1992), and
    // the spring holds the limit's displacement.
    const Vec3 F_slip = (F_max / F_norm) * F;
    xi = (-1.0 / k) * F_slip;
    // The slider takes the spring's trapezoidal work minus what the spring keeps.
    W_sliding += 0.5 * k * dot(xi_before + xi, v) * dt - (spring_energy(k, xi) - spring_energy(k, xi_before));
    return F_slip;
}

double coulomb_normal_force(const FrictionLaw& law, const ContactState& c) {
    const double F_n0 = law.adhesive_limit ? c.F_c + 2.0 * c.F_HA : c.F_c + c.F_d;
    return std::max(F_n0, 0.0);
}

FrictionForce friction_step(const FrictionLaw& law, const ContactState& c, const RelativeMotion& motion, double dt,
                            FrictionHistory& hist) {
    FrictionForce f;
    const double k_old = mindlin_stiffness(law.G_star, hist.a);
    const double k_t = mindlin_stiffness(law.G_star, c.a);
    // Marshall's twisting spring 0.5 k_t a^2 (and dashpot 0.5 eta_t a^2) follows the contact too.
    const double kw_old = 0.5 * k_old * hist.a * hist.a;
    const double kw = 0.5 * k_t * c.a * c.a;
    // The springs lie in the current tangent plane; a shrinking contact carries less load
    // (LAMMPS mindlin_rescale); no contact area releases everything. A term that is off keeps
    // its spring at zero, which turning and rescaling leave at zero: skipped.
    hist.xi_t = rotate_into_plane(hist.xi_t, c.n);
    if (law.rolling) hist.xi_roll = rotate_into_plane(hist.xi_roll, c.n);
    const double shrink = c.a < hist.a ? c.a / hist.a : 1.0;
    f.work.t_spring = rescale(k_old, k_t, shrink, hist.xi_t);
    Vec3 twist{hist.xi_twist, 0.0, 0.0};
    if (law.twisting) f.work.twisting = rescale(kw_old, kw, shrink, twist);
    hist.a = c.a;
    if (!(c.a > 0.0)) {
        if (law.rolling) f.work.rolling = rescale(law.k_roll, law.k_roll, 0.0, hist.xi_roll);
        hist.xi_twist = 0.0;
        return f;
    }
    const double F_n0 = coulomb_normal_force(law, c);
    const Vec3 v_t = motion.v_slip - dot(motion.v_slip, c.n) * c.n;
    const double eta_t = law.alpha_t * std::sqrt(c.m * k_t);
    f.F_t = spring_dashpot_slider(k_t, eta_t, law.mu * F_n0, v_t, dt, hist.xi_t, f.work.t_damping, f.work.sliding,
                                  f.sliding);
    if (law.rolling) {
        // v_roll = R (w1 - w2) x n: the rolling pseudo-force's power is that of its torques.
        const Vec3 w_t = motion.w_rel - dot(motion.w_rel, c.n) * c.n;
        const Vec3 v_roll = c.R * cross(w_t, c.n);
        bool rolling_slip = false;
        f.F_roll = spring_dashpot_slider(law.k_roll, law.gamma_roll, law.mu_roll * F_n0, v_roll, dt, hist.xi_roll,
                                         f.work.rolling, f.work.rolling, rolling_slip);
    }
    if (law.twisting) {
        const Vec3 w_twist{dot(motion.w_rel, c.n), 0.0, 0.0};
        bool twist_slip = false;
        const Vec3 M = spring_dashpot_slider(kw, 0.5 * eta_t * c.a * c.a, (2.0 / 3.0) * c.a * law.mu * F_n0, w_twist,
                                             dt, twist, f.work.twisting, f.work.twisting, twist_slip);
        f.M_twist = M[0];
    }
    hist.xi_twist = twist[0];
    return f;
}

}  // namespace microimpact
