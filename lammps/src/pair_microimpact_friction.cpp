// pair_style microimpact: the tangential, rolling and twisting terms of a contact (the
// kernels' friction_step, docs/model.md section 13.1) with their torques on both atoms, and
// single() for compute pair/local. Body 1 is atom i, n points from i to j.
#include <algorithm>
#include <cmath>

#include "atom.h"
#include "error.h"
#include "fix_neigh_history.h"  // not in liblammps-dev: from the source package
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include "pair_microimpact.h"

using namespace LAMMPS_NS;

namespace microimpact::lammps {

void step_friction(const FrictionLaw& law, const ContactState& c, const RelativeMotion& motion, double dt, bool setup,
                   double weight, double* fs, double* stats) {
    using P = PairMicroimpact;
    FrictionHistory hist = load_friction(fs);
    const FrictionForce ff = friction_step(law, c, motion, dt, hist);
    store_vec(ff.F_t, fs + FrictionSlots::F_t);
    store_vec(ff.F_roll, fs + FrictionSlots::F_roll);
    fs[FrictionSlots::M_twist] = ff.M_twist;
    if (setup) return;
    store_friction(hist, fs);
    const FrictionWork& w = ff.work;
    stats[P::t_damping_work] += weight * w.t_damping;
    stats[P::sliding_work] += weight * w.sliding;
    stats[P::t_spring_work] += weight * w.t_spring;
    stats[P::rolling_work] += weight * w.rolling;
    stats[P::twisting_work] += weight * w.twisting;
}

// The friction of one attached pair at this step; adds the tangential force to f_i. The setup
// force of a run repeats the last step's forces without advancing the history (as pair
// granular does), so that a continued or restarted run is the uninterrupted one.
void PairMicroimpact::tangential(int i, int j, const Material& mat, const ContactState& c, int touched, double* slots,
                                 Vec3& f_i, double* stats) {
    if (!(touched && update->setupflag)) {
        const double Ri = atom->radius[i], Rj = atom->radius[j];
        const Vec3 wi = load_vec(atom->omega[i]), wj = load_vec(atom->omega[j]);
        const Vec3 v_slip = load_vec(atom->v[i]) - load_vec(atom->v[j]) + cross(Ri * wi + Rj * wj, c.n);
        const double once = (force->newton_pair || j < atom->nlocal) ? 1.0 : 0.5;
        step_friction(friction[pair_index(atom->type[i], atom->type[j])], c, {v_slip, wi - wj}, update->dt,
                      update->setupflag != 0, once, slots + xi_t, stats);
    }
    f_i = f_i + load_vec(slots + F_t);
    apply_torques(i, j, mat, c.n, slots);
}

// Torques of the stored forces: F_t at the contact point (R_i n x F_t on i, R_j n x F_t on j),
// the rolling pseudo-force's R n x F_roll and the twisting M n, opposite on j.
void PairMicroimpact::apply_torques(int i, int j, const Material& mat, const Vec3& n, const double* slots) {
    const Vec3 n_x_F = cross(n, load_vec(slots + F_t));
    const Vec3 T_pair = mat.R * cross(n, load_vec(slots + F_roll)) + slots[M_twist] * n;
    const Vec3 t_i = atom->radius[i] * n_x_F + T_pair;
    double** torque = atom->torque;
    for (int k = 0; k < 3; k++) torque[i][k] += t_i[k];
    if (!force->newton_pair && j >= atom->nlocal) return;
    const Vec3 t_j = atom->radius[j] * n_x_F - T_pair;
    for (int k = 0; k < 3; k++) torque[j][k] += t_j[k];
}

// The slots of pair (i, j) in the pair's neighbour list, from i's side; nullptr if none.
const double* PairMicroimpact::find_slots(int i, int j) const {
    if (!list || !fix_history || i >= atom->nlocal) return nullptr;
    const int* jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++)
        if ((jlist[jj] & NEIGHMASK) == j) return &fix_history->firstvalue[i][history_size * jj];
    return nullptr;
}

// compute pair/local: the last step's forces of the pair (the history law cannot evaluate a
// force without advancing the history). fforce = F / r with F > 0 repulsive; svector as pair
// granular's: F_t on i (1-3) and its magnitude (4), F_roll (5-7) and its magnitude (8), the
// twisting torque M (9), x_i - x_j (10-12).
double PairMicroimpact::single(int i, int j, int, int, double rsq, double, double, double& fforce) {
    std::fill(svector, svector + single_extra, 0.0);
    fforce = 0.0;
    double sign = 1.0;
    const double* slots = find_slots(i, j);
    if (!slots && (slots = find_slots(j, i))) sign = -1.0;  // the pair is j's: its body 1 is j
    if (!slots) return 0.0;
    fforce = slots[F_last] / std::sqrt(rsq);
    if (history_size == n_friction_slots) {
        const Vec3 F = sign * load_vec(slots + F_t), R = load_vec(slots + F_roll);
        std::copy(F.begin(), F.end(), svector);
        svector[3] = norm(F);
        std::copy(R.begin(), R.end(), svector + 4);
        svector[7] = norm(R);
        svector[8] = slots[M_twist];
    }
    for (int k = 0; k < 3; k++) svector[9 + k] = atom->x[i][k] - atom->x[j][k];
    return 0.0;
}

}  // namespace microimpact::lammps
