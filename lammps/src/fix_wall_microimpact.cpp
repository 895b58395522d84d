// fix wall/microimpact: arguments, the force on every atom of the group from each wall, and the
// per-atom history's ways through LAMMPS (sorting, exchange between ranks, restart files).
#include "fix_wall_microimpact.h"

#include <algorithm>
#include <cstring>
#include <string_view>

#include <mpi.h>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include "contact_coeffs.hpp"
#include "friction_coeffs.hpp"
#include "microimpact/kernels/parameter_error.hpp"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace microimpact::lammps {
namespace {

constexpr const char* usage = "expected `fix ID group wall/microimpact xplane|yplane|zplane lo hi "
                              "[damping_velocity half-step|predictor] [key value ...] [tangential mindlin ...] "
                              "[rolling sds ...] [twisting marshall]` (lo, hi: a position or NULL)";
constexpr char axis_name[3] = {'x', 'y', 'z'};

}  // namespace

FixWallMicroimpact::FixWallMicroimpact(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    restart_peratom = 1;   // the histories go into restart files
    create_attribute = 1;  // a new atom starts without contacts (set_arrays)
    vector_flag = 1;
    size_vector = n_stats;
    global_freq = 1;
    extvector = 1;
    parse_walls(narg, arg);
    parse_keys(narg, arg);
    stride = 1 + (with_friction ? int(PairMicroimpact::n_friction_slots) : int(PairMicroimpact::n_slots));
    n_values = 2 * stride;
    maxexchange = n_values;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixWallMicroimpact::~FixWallMicroimpact() {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(history);
}

Fix* FixWallMicroimpact::creator(LAMMPS* lmp, int narg, char** arg) { return new FixWallMicroimpact(lmp, narg, arg); }

// xplane|yplane|zplane lo hi: each a position in box units or NULL (no wall there).
void FixWallMicroimpact::parse_walls(int narg, char** arg) {
    if (narg < 6) error->all(FLERR, "fix {} wall/microimpact: {}", id, usage);
    const std::string_view style = arg[3];
    if (style == "xplane") axis = 0;
    else if (style == "yplane") axis = 1;
    else if (style == "zplane") axis = 2;
    else error->all(FLERR, "fix {} wall/microimpact: wall style {}: {}", id, arg[3], usage);
    for (int side = 0; side < 2; side++) {
        const char* word = arg[4 + side];
        if (std::strcmp(word, "NULL") == 0) continue;
        if (!utils::is_double(word))
            error->all(FLERR, "fix {} wall/microimpact: {}: expected a position or NULL, got '{}'", id,
                       side == 0 ? "lo" : "hi", word);
        has_wall[side] = true;
        wall[side] = utils::numeric(FLERR, word, false, lmp);
    }
    if (!has_wall[0] && !has_wall[1]) error->all(FLERR, "fix {} wall/microimpact: lo and hi are both NULL: no wall", id);
    if (has_wall[0] && has_wall[1] && !(wall[0] < wall[1]))
        error->all(FLERR, "fix {} wall/microimpact: lo {} must be below hi {}", id, arg[4], arg[5]);
    if (domain->periodicity[axis])
        error->all(FLERR, "fix {} wall/microimpact: the box is periodic in {}: a wall there needs `boundary` f or m",
                   id, axis_name[axis]);
}

// damping_velocity, the pair_coeff keys and friction keywords, checked by the same rules
// (contact_coeffs.hpp, friction_coeffs.hpp): young, poisson are the atoms', substrate_young,
// substrate_poisson the wall's (G* of the tangential spring too).
void FixWallMicroimpact::parse_keys(int narg, char** arg) {
    std::vector<std::string_view> words;
    bool mode_given = false;
    for (int k = 6; k < narg; k++) {
        if (std::strcmp(arg[k], "damping_velocity") != 0) {
            words.push_back(arg[k]);
            continue;
        }
        if (mode_given) error->all(FLERR, "fix {} wall/microimpact: damping_velocity: given twice", id);
        mode_given = true;
        const std::string_view mode = k + 1 < narg ? arg[++k] : "";
        if (mode == "half-step") damping_velocity = DampingVelocity::half_step;
        else if (mode == "predictor") damping_velocity = DampingVelocity::predictor;
        else error->all(FLERR, "fix {} wall/microimpact: damping_velocity {}: expected half-step or predictor", id, mode);
    }
    try {
        const PairCoeffWords w = split_friction_words(words);
        params = parse_contact_keys(w.material);
        check_contact_keys(params);
        friction = friction_law(w.friction, params);
        with_friction = has_friction(w.friction);
    } catch (const std::invalid_argument& e) {  // CoeffError, ParameterError: "KEY: why"
        error->all(FLERR, "fix {} wall/microimpact: {}", id, e.what());
    }
}

int FixWallMicroimpact::setmask() { return POST_FORCE; }

void FixWallMicroimpact::init() {
    if (std::strcmp(update->unit_style, "si") != 0)
        error->all(FLERR, "fix {} wall/microimpact: units {}: the contact law is written in SI units; use `units si`",
                   id, update->unit_style);
    if (!atom->radius_flag || !atom->rmass_flag)
        error->all(FLERR, "fix {} wall/microimpact requires atom attributes radius and rmass (atom_style sphere)", id);
    if (with_friction && (!atom->omega_flag || !atom->torque_flag))
        error->all(FLERR, "fix {} wall/microimpact: the friction keywords need atom attributes omega and torque "
                   "(atom_style sphere)", id);
    if (!utils::strmatch(update->integrate_style, "^verlet"))
        error->all(FLERR, "fix {} wall/microimpact: run_style {}: only verlet is supported", id, update->integrate_style);
    cache.assign(atom->ntypes + 1, BodyCache{});
}

// The setup force of a run is that of the step it starts from (the damping velocity stored with
// each contact's history, as the pair style does), so a continued run is the uninterrupted one.
void FixWallMicroimpact::setup(int vflag) { post_force(vflag); }

void FixWallMicroimpact::post_force(int) {
    std::fill(stats, stats + PairMicroimpact::damping_work, 0.0);
    for (int i = 0; i < atom->nlocal; i++) {
        if (!(atom->mask[i] & groupbit)) continue;
        for (int side = 0; side < 2; side++)
            if (has_wall[side]) wall_contact(i, side, &history[i][side * stride]);
    }
}

// How far atom i's sphere reaches through wall `side` (0 lo, 1 hi): h > 0 compresses.
double FixWallMicroimpact::wall_overlap(int i, int side) const {
    const double x = atom->x[i][axis];
    return atom->radius[i] - (side == 0 ? x - wall[0] : wall[1] - x);
}

// One atom on one wall, as the pair style treats a pair (pair_microimpact_compute.cpp): no force
// until it touches (h >= 0), then its history and force until it is free (h_A - h >= s_c); the
// history is reset once it is free and no longer touching.
void FixWallMicroimpact::wall_contact(int i, int side, double* slots) {
    const double h = wall_overlap(i, side);
    double& touch = slots[0];
    double* hist_slots = slots + 1;
    if (touch == 0.0 && h < 0.0) return;
    if (h > atom->radius[i])
        error->one(FLERR, "fix {} wall/microimpact: atom {}: its centre is beyond the wall at {} = {}", id,
                   atom->tag[i], axis_name[axis], wall[side]);
    const Material& mat = body_material(i);
    ContactHistory hist = advance_history(mat, h, touch != 0.0 ? load_history(hist_slots) : initial_history(mat));
    if (is_free(mat, h, hist)) {
        if (h < 0.0) std::fill(slots, slots + stride, 0.0);
        else {
            store_history(hist, hist_slots);
            std::fill(hist_slots + PairMicroimpact::F_last, slots + stride, 0.0);  // no area: no friction history
        }
        return;
    }
    const double v = side == 0 ? -atom->v[i][axis] : atom->v[i][axis];  // dh/dt
    const double v_star = velocity_for_damping(damping_velocity, touch != 0.0, update->setupflag != 0, hist_slots, v,
                                               mat.m, update->dt);
    const ContactForce f = contact_force(mat, h, v_star, hist);
    store_history(hist, hist_slots);
    hist_slots[PairMicroimpact::v_star] = v_star;
    hist_slots[PairMicroimpact::F_last] = f.F;
    const bool touched = touch != 0.0;
    touch = 1.0;
    atom->f[i][axis] += side == 0 ? f.F : -f.F;
    if (with_friction) {
        Vec3 n{};  // from the atom (body 1) to the wall (body 2)
        n[axis] = side == 0 ? -1.0 : 1.0;
        wall_friction(i, contact_state(mat, h, f, hist, n), touched, hist_slots);
    }
    stats[PairMicroimpact::attached] += 1.0;
    if (h > 0.0) stats[PairMicroimpact::compressed] += 1.0;
    if (hist.yielded) stats[PairMicroimpact::yielded_contacts] += 1.0;
    if (!update->setupflag) stats[PairMicroimpact::damping_work] += f.F_d * v_star * update->dt;
}

// The friction of atom i on a wall, a body at rest that does not turn: the slip velocity is
// v_i + R_i w_i x n, the relative spin w_i. Force F_t and torques R_i n x F_t + R_i n x F_roll +
// M n on the atom, as on body 1 of a pair (the effective radius is R_i).
void FixWallMicroimpact::wall_friction(int i, const ContactState& c, bool touched, double* slots) {
    using P = PairMicroimpact;
    const Vec3 w = load_vec(atom->omega[i]);
    if (!(touched && update->setupflag)) {
        const Vec3 v_slip = load_vec(atom->v[i]) + cross(atom->radius[i] * w, c.n);
        step_friction(friction, c, {v_slip, w}, update->dt, update->setupflag != 0, 1.0, slots, stats);
    }
    const Vec3 F = load_vec(slots + P::F_t);
    const Vec3 T = atom->radius[i] * cross(c.n, F) + c.R * cross(c.n, load_vec(slots + P::F_roll)) +
                   slots[P::M_twist] * c.n;
    for (int k = 0; k < 3; k++) {
        atom->f[i][k] += F[k];
        atom->torque[i][k] += T[k];
    }
}

// The particle of the paper's problem: radius and mass the atom's, the wall a plane (no radius2)
// and a fixed body (no mass2), so R and m are the atom's, bit for bit.
const Material& FixWallMicroimpact::body_material(int i) {
    BodyCache& c = cache[atom->type[i]];
    if (c.R == atom->radius[i] && c.m == atom->rmass[i]) return c.mat;
    MaterialParameters p = params;
    p.radius = atom->radius[i];
    p.mass = atom->rmass[i];
    try {
        validate_material(p);
        c.mat = derive_material(p);
    } catch (const ParameterError& e) {
        error->one(FLERR, "fix {} wall/microimpact: atom {}: {}", id, atom->tag[i], e.what());
    }
    c.R = atom->radius[i];
    c.m = atom->rmass[i];
    return c.mat;
}

// The global vector, as `compute pair microimpact`'s: attached, compressed, yielded contacts of
// the last step, then the works since the fix was defined [J]: Tsuji damping, tangential
// dashpot, slider, tangential spring rescaling, rolling, twisting; summed over ranks.
double FixWallMicroimpact::compute_vector(int n) {
    double all = 0.0;
    MPI_Allreduce(&stats[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
}

// ---- the per-atom history: LAMMPS moves it with its atom --------------------------------

double FixWallMicroimpact::memory_usage() { return double(atom->nmax) * n_values * sizeof(double); }

void FixWallMicroimpact::grow_arrays(int nmax) { memory->grow(history, nmax, n_values, "wall/microimpact:history"); }

void FixWallMicroimpact::copy_arrays(int i, int j, int) { std::copy(history[i], history[i] + n_values, history[j]); }

void FixWallMicroimpact::set_arrays(int i) { std::fill(history[i], history[i] + n_values, 0.0); }

int FixWallMicroimpact::pack_exchange(int i, double* buf) {
    std::copy(history[i], history[i] + n_values, buf);
    return n_values;
}

int FixWallMicroimpact::unpack_exchange(int nlocal, double* buf) {
    std::copy(buf, buf + n_values, history[nlocal]);
    return n_values;
}

// Restart files: per atom, the count of values (this one included), then the values.
int FixWallMicroimpact::pack_restart(int i, double* buf) {
    buf[0] = n_values + 1;
    std::copy(history[i], history[i] + n_values, buf + 1);
    return n_values + 1;
}

void FixWallMicroimpact::unpack_restart(int nlocal, int nth) {
    const double* extra = atom->extra[nlocal];
    int m = 0;
    for (int k = 0; k < nth; k++) m += static_cast<int>(extra[m]);  // skip the fixes stored before
    if (static_cast<int>(extra[m]) != n_values + 1)  // written with friction keywords and read without, or back
        error->one(FLERR, "fix {} wall/microimpact: the restart file has {} wall history values per atom, this fix "
                   "{}: give the fix the friction keywords it had when the file was written", id,
                   static_cast<int>(extra[m]) - 1, n_values);
    std::copy(extra + m + 1, extra + m + 1 + n_values, history[nlocal]);
}

int FixWallMicroimpact::size_restart(int) { return n_values + 1; }
int FixWallMicroimpact::maxsize_restart() { return n_values + 1; }

}  // namespace microimpact::lammps
