// pair_style microimpact: the force loop. For every pair of atoms that touches or is still
// attached, the kernels' contact law on the overlap h = Ri + Rj - r (docs/model.md sections
// 2 and 3, the same call order as the reference integrator: advance the history with the
// new h, then evaluate the force).
#include <algorithm>
#include <cmath>

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"  // not in liblammps-dev: from the source package
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "microimpact/kernels/parameter_error.hpp"
#include "pair_microimpact.h"

using namespace LAMMPS_NS;

namespace microimpact::lammps {

void PairMicroimpact::compute(int eflag, int vflag) {
    ev_init(eflag, vflag);
    double stats[n_extra] = {};
    for (int ii = 0; ii < list->inum; ii++) {
        const int i = list->ilist[ii];
        const int* jlist = list->firstneigh[i];
        int* touch = fix_history->firstflag[i];
        double* slots = fix_history->firstvalue[i];  // history_size doubles per neighbour (16, 31 with friction)
        for (int jj = 0; jj < list->numneigh[i]; jj++)
            contact(i, jlist[jj] & NEIGHMASK, touch[jj], &slots[history_size * jj], stats);
    }
    rederive = adapting;
    W_damping += stats[damping_work];
    std::copy(stats, stats + n_extra, pvector);
    pvector[damping_work] = W_damping;
    for (int k = t_damping_work; k < n_extra; k++) pvector[k] = W_sums[k] += stats[k];
}

namespace {

// The change of a contact's plastic work (closed_form_work's W_plastic, docs/model.md section
// 4.2) over a step: a load's is known once its unloading starts (the kernels then settle its
// h_A); a new load beyond h_U takes back the value of the load it extends.
double plastic_work_change(const Material& mat, const ContactHistory& before, const ContactHistory& after) {
    if (!before.pull_off_pending && after.pull_off_pending) return -closed_form_work(mat, before).W_plastic;
    if (before.pull_off_pending && !after.pull_off_pending) return closed_form_work(mat, after).W_plastic;
    return 0.0;
}

}  // namespace

// One pair (i, j) of the neighbour list with its touch flag and history slots. A pair that
// never touched is skipped until r <= Ri + Rj; from then on it keeps its history, and the
// force acts, until it is free (h_A - h >= s_c). Its history is reset once it is free and
// r > Ri + Rj: a flattened pair (h_A > 0) is free while its undeformed spheres still
// overlap, and must not jump in again there as a new contact.
void PairMicroimpact::contact(int i, int j, int& touch, double* slots, double* stats) {
    double** x = atom->x;
    const double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    const double radsum = atom->radius[i] + atom->radius[j];
    if (!touch && rsq > radsum * radsum) return;
    if ((atom->mask[i] & atom->mask[j] & freeze_group_bit) != 0) return;  // two frozen bodies: nothing moves

    const Material& mat = contact_material(i, j, touch, slots);
    const double r = std::sqrt(rsq);
    const double h = radsum - r;  // overlap, > 0 compresses
    const ContactHistory before = touch ? load_history(slots) : initial_history(mat);
    ContactHistory hist = advance_history(mat, h, before);
    // Each contact counted once over all ranks (with newton off a pair across ranks is in
    // both ranks' lists).
    const double once = (force->newton_pair || j < atom->nlocal) ? 1.0 : 0.5;
    stats[plastic_work] += once * plastic_work_change(mat, before, hist);
    if (is_free(mat, h, hist)) {  // no force acts
        if (h < 0.0) {  // the contact ends: its adhesive work is that of its last history
            if (touch) stats[adhesive_work] += once * closed_form_work(mat, hist).W_adhesion;
            touch = 0;
            std::fill(slots, slots + history_size, 0.0);
        } else {
            store_history(hist, slots);
            slots[F_last] = 0.0;
            std::fill(slots + xi_t, slots + history_size, 0.0);  // no area: the friction history is released
        }
        return;
    }
    check_reach(i, j, mat, hist);
    const double v_star = velocity_for_damping(damping_velocity, touch != 0, update->setupflag != 0, slots,
                                               approach_velocity(i, j, dx, r), mat.m, update->dt);
    const ContactForce f = contact_force(mat, h, v_star, hist);
    store_history(hist, slots);
    slots[Slot::v_star] = v_star;
    slots[F_last] = f.F;
    const int touched = touch;
    touch = 1;
    const double fpair = f.F / r;
    Vec3 f_i{dx[0] * fpair, dx[1] * fpair, dx[2] * fpair};
    if (with_friction[pair_index(atom->type[i], atom->type[j])]) {
        const Vec3 n{-dx[0] / r, -dx[1] / r, -dx[2] / r};  // from i (body 1) to j
        tangential(i, j, mat, contact_state(mat, h, f, hist, n), touched, slots, f_i, stats);
    }
    apply_force(i, j, dx, f_i);

    stats[attached] += once;
    if (h > 0.0) stats[compressed] += once;
    if (hist.yielded) stats[yielded_contacts] += once;
    if (!update->setupflag) stats[damping_work] += once * f.F_d * v_star * update->dt;
}

// The kernels' Material of the contact: the type pair's constants with the contact's
// BodySlots, derived when it is created and at the setup of each run (init_style): within a
// run a contact's bodies keep their radii and masses, but with fix adapt.
const Material& PairMicroimpact::contact_material(int i, int j, int touch, double* slots) {
    const int ij = pair_index(atom->type[i], atom->type[j]);
    if (!touch || rederive) derive_body_slots(i, j, ij, slots);
    Material& mat = pair_material[ij];
    mat.R = slots[mat_R];
    mat.m = slots[mat_m];
    mat.F_H0 = slots[mat_F_H0];
    mat.k_H = slots[mat_k_H];
    mat.damp_coef = slots[mat_damp_coef];
    mat.h_Y = slots[mat_h_Y];
    mat.F_Y = slots[mat_F_Y];
    mat.k_P = slots[mat_k_P];
    return mat;
}

// Effective radius and mass of docs/model.md section 7; a frozen atom (fix freeze, as for
// LAMMPS's granular styles) is a fixed body, so the mass is the other atom's. The law's
// fields of the type pair's constants (contact_law_material: no h_eq, v_adh).
void PairMicroimpact::derive_body_slots(int i, int j, int ij, double* slots) {
    const bool i_fixed = (atom->mask[i] & freeze_group_bit) != 0;
    const bool j_fixed = (atom->mask[j] & freeze_group_bit) != 0;
    if (i_fixed) std::swap(i, j);  // body 1 moves
    const double R = effective_radius(atom->radius[i], atom->radius[j]);
    const double m = (i_fixed || j_fixed) ? atom->rmass[i] : effective_mass(atom->rmass[i], atom->rmass[j]);
    const Material mat = contact_law_material(constants[ij], R, m);
    // Adhesion pressing in beyond R/2 (h_eq = (F_H0/k_H)^(2/3) > R/2), without the pow unless
    // it fails: init_style checked the atoms present, this also covers atoms inserted since.
    if (!(mat.F_H0 / mat.k_H <= 0.5 * R * std::sqrt(0.5 * R))) {
        try {
            material_of_contact(constants[ij], R, m);  // the kernels' rule and message
        } catch (const ParameterError& e) {
            error->one(FLERR, "pair microimpact: atoms {} and {}: {}", atom->tag[i], atom->tag[j], e.what());
        }
    }
    const double body[] = {mat.R, mat.m, mat.F_H0, mat.k_H, mat.damp_coef, mat.h_Y, mat.F_Y, mat.k_P};
    std::copy(std::begin(body), std::end(body), slots + mat_R);
}

// dh/dt of the pair from the velocities LAMMPS holds now: > 0 approaching.
double PairMicroimpact::approach_velocity(int i, int j, const double* dx, double r) const {
    double** v = atom->v;
    const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
    return -(dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2]) / r;
}

// An unloading curve that reaches -F_HA in the gap (h_A < 0) extends the tail beyond s_c;
// the neighbour skin must still cover it.
void PairMicroimpact::check_reach(int i, int j, const Material& mat, const ContactHistory& hist) const {
    if (hist.h_A >= 0.0 || mat.s_c - hist.h_A <= neighbor->skin) return;
    error->one(FLERR, "pair microimpact: atoms {} and {}: the detachment tail reaches {} m beyond touching, "
               "more than the neighbor skin {} m", atom->tag[i], atom->tag[j], mat.s_c - hist.h_A, neighbor->skin);
}

// The force f_i on atom i (-f_i on j): F (> 0 repulsive) along the line of centres, dx F / r,
// and the tangential force.
void PairMicroimpact::apply_force(int i, int j, const double* dx, const Vec3& f_i) {
    double** f = atom->f;
    const double fx = f_i[0], fy = f_i[1], fz = f_i[2];
    f[i][0] += fx;
    f[i][1] += fy;
    f[i][2] += fz;
    const int nlocal = atom->nlocal;
    if (force->newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
    }
    if (evflag) ev_tally_xyz(i, j, nlocal, force->newton_pair, 0.0, 0.0, fx, fy, fz, dx[0], dx[1], dx[2]);
}

}  // namespace microimpact::lammps
