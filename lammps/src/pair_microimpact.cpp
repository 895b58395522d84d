// pair_style microimpact: settings, coefficients and initialisation. The force loop is in
// pair_microimpact_compute.cpp, restart files in pair_microimpact_restart.cpp.
#include "pair_microimpact.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"  // not in liblammps-dev: from the source package (scripts/get-lammps-headers.sh)
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_request.h"      // ditto
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "contact_coeffs.hpp"
#include "friction_coeffs.hpp"
#include "microimpact/kernels/parameter_error.hpp"

using namespace LAMMPS_NS;

namespace microimpact::lammps {

PairMicroimpact::PairMicroimpact(LAMMPS* lmp) : Pair(lmp) {
    single_enable = 1;                // single(): compute pair/local, from the last step's forces
    single_extra = 12;                // pair granular's p1..p12 (docs/lammps.md)
    svector = new double[single_extra]();
    no_virial_fdotr_compute = 1;      // the virial is tallied pair by pair
    finitecutflag = 1;                // the cutoff depends on the atoms' radii
    restartinfo = 1;                  // settings and coefficients go into restart files
    beyond_contact = 1;               // adhesion and the tail act beyond r = Ri + Rj
    nondefault_history_transfer = 1;  // transfer_history copies
    nextra = n_extra;
    pvector = new double[nextra]();

    // The history fix ID: the lowest free index, not instance_me (a process-wide counter of
    // pair styles), so that after `clear` a restart file's history finds its fix again.
    while (modify->find_fix(fix_id()) >= 0 || modify->find_fix(dummy_id()) >= 0) hist_index++;
    // A placeholder now, so that the history fix created in init_style sits at this place
    // in the fix list (before the integrator), as for LAMMPS's granular styles.
    modify->add_fix(dummy_id() + " all DUMMY");
}

PairMicroimpact::~PairMicroimpact() {
    delete[] pvector;
    delete[] svector;
    if (copymode) return;
    if (modify->find_fix(fix_id()) >= 0) modify->delete_fix(fix_id());
    if (modify->find_fix(dummy_id()) >= 0) modify->delete_fix(dummy_id());
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
}

Pair* PairMicroimpact::creator(LAMMPS* lmp) { return new PairMicroimpact(lmp); }

int PairMicroimpact::atom_ntypes() const { return atom->ntypes; }
std::string PairMicroimpact::fix_id() const { return "MICROIMPACT_HISTORY" + std::to_string(hist_index); }
std::string PairMicroimpact::dummy_id() const { return "MICROIMPACT_HISTORY_DUMMY" + std::to_string(hist_index); }

void PairMicroimpact::allocate() {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= n; j++) setflag[i][j] = 0;
    params.assign((n + 1) * (n + 1), MaterialParameters{});
    s_c.assign((n + 1) * (n + 1), 0.0);
    constants.assign((n + 1) * (n + 1), PairConstants{});
    pair_material.assign((n + 1) * (n + 1), Material{});
    friction_keys.assign((n + 1) * (n + 1), FrictionKeys{});
    friction.assign((n + 1) * (n + 1), FrictionLaw{});
    with_friction.assign((n + 1) * (n + 1), 0);
    maxrad.assign(n + 1, 0.0);
    given_keys.assign((n + 1) * (n + 1), {});
}

void PairMicroimpact::require_si_units() const {
    if (std::strcmp(update->unit_style, "si") != 0)
        error->all(FLERR, "pair microimpact: units {}: the contact law is written in SI units; use `units si`",
                   update->unit_style);
}

void PairMicroimpact::settings(int narg, char** arg) {
    require_si_units();
    damping_velocity = DampingVelocity::half_step;
    for (int iarg = 0; iarg < narg; iarg += 2) {
        if (std::strcmp(arg[iarg], "damping_velocity") != 0 || iarg + 1 >= narg)
            error->all(FLERR, "pair_style microimpact: expected `damping_velocity half-step|predictor`, got `{}`",
                       arg[iarg]);
        if (std::strcmp(arg[iarg + 1], "half-step") == 0) damping_velocity = DampingVelocity::half_step;
        else if (std::strcmp(arg[iarg + 1], "predictor") == 0) damping_velocity = DampingVelocity::predictor;
        else error->all(FLERR, "pair_style microimpact: damping_velocity {}: expected half-step or predictor",
                        arg[iarg + 1]);
    }
}

void PairMicroimpact::store_coeffs(int i, int j, const MaterialParameters& p, const FrictionKeys& k) {
    for (const auto& [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
        params[pair_index(a, b)] = p;
        friction_keys[pair_index(a, b)] = k;
        friction[pair_index(a, b)] = friction_law(k, p);
        with_friction[pair_index(a, b)] = has_friction(k);
        s_c[pair_index(a, b)] = tail_range(p);
    }
}

void PairMicroimpact::set_coeffs(int i, int j, const MaterialParameters& p, const FrictionKeys& k) {
    store_coeffs(i, j, p, k);
    setflag[std::min(i, j)][std::max(i, j)] = 1;
}

// An unlike pair of types without a pair_coeff of its own takes the mixed material of its
// two types (mix_materials), again at every run's start: a later pair_coeff I I changes it.
void PairMicroimpact::mix_unlike_types() {
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i + 1; j <= atom->ntypes; j++) {
            if (setflag[i][j]) continue;
            try {
                const MaterialParameters p = mix_materials(params[pair_index(i, i)], params[pair_index(j, j)]);
                check_contact_keys(p);
                store_coeffs(i, j, p, mix_friction_keys(friction_keys[pair_index(i, i)], friction_keys[pair_index(j, j)]));
            } catch (const std::invalid_argument& e) {  // CoeffError, ParameterError: "KEY: why"
                error->all(FLERR, "pair microimpact: no pair_coeff {} {}, and types {} and {} do not mix: {}", i, j,
                           i, j, e.what());
            }
        }
}

// pair_coeff I J key value ...: every pair of types in the ranges gets all the keys given,
// the others at their case-file defaults (also where an earlier pair_coeff set them: warned).
void PairMicroimpact::coeff(int narg, char** arg) {
    if (narg < 2) error->all(FLERR, "Incorrect args for pair coefficients");
    if (!allocated) allocate();
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
    MaterialParameters p;
    PairCoeffWords words;
    try {
        words = split_friction_words(std::vector<std::string_view>(arg + 2, arg + narg));
        p = parse_contact_keys(words.material);
        check_contact_keys(p);
    } catch (const std::invalid_argument& e) {  // CoeffError, ParameterError: "KEY: why"
        error->all(FLERR, "pair_coeff {} {}: {}", arg[0], arg[1], e.what());
    }
    std::vector<std::string> given;
    for (std::size_t k = 0; k < words.material.size(); k += 2) given.emplace_back(words.material[k]);
    for (const char* keyword : {"tangential", "rolling", "twisting"})
        for (int k = 2; k < narg; k++)
            if (std::strcmp(arg[k], keyword) == 0) given.emplace_back(keyword);
    warn_reset_keys(arg, ilo, ihi, jlo, jhi, given);
    if (fix_history && history_size < n_friction_slots && has_friction(words.friction))
        error->all(FLERR, "pair_coeff {} {}: friction keywords after the first run without them: the contact "
                   "histories were created without their slots; give them before the first run", arg[0], arg[1]);
    for (int i = ilo; i <= ihi; i++)
        for (int j = jlo; j <= jhi; j++) {
            set_coeffs(i, j, p, words.friction);
            given_keys[pair_index(i, j)] = given_keys[pair_index(j, i)] = given;
        }
}

// A pair_coeff line replaces all keys of the pairs it names: the keys an earlier line gave
// and this one omits go back to their defaults, which a user adding one key does not expect.
void PairMicroimpact::warn_reset_keys(char** arg, int ilo, int ihi, int jlo, int jhi,
                                      const std::vector<std::string>& given) const {
    std::string pairs, reset;
    for (int i = ilo; i <= ihi; i++)
        for (int j = jlo; j <= jhi; j++) {
            if (j < i && j >= ilo && i <= jhi) continue;  // the pair j i is named too
            bool any = false;
            for (const std::string& key : given_keys[pair_index(i, j)]) {
                if (std::find(given.begin(), given.end(), key) != given.end()) continue;
                any = true;
                if (reset.find(" " + key + ",") == std::string::npos) reset += " " + key + ",";
            }
            if (any) pairs += fmt::format("{}{} {}", pairs.empty() ? "" : ", ", i, j);
        }
    if (reset.empty() || comm->me != 0) return;
    reset.pop_back();
    error->warning(FLERR, "pair_coeff {} {}: replaces the earlier pair_coeff of types {}; the keys it omits are "
                   "reset to their defaults:{}", arg[0], arg[1], pairs, reset);
}

void PairMicroimpact::request_history() {
    const int irq = neighbor->request(this, instance_me);
    neighbor->requests[irq]->size = 1;
    neighbor->requests[irq]->history = 1;
    if (modify->find_fix(fix_id()) < 0) {
        // The friction slots only where a pair_coeff has friction: head-on runs keep their memory.
        history_size = std::any_of(with_friction.begin(), with_friction.end(), [](char c) { return c != 0; })
                           ? int(n_friction_slots) : int(n_body_slots);
        const bool probed = restart_layout < restart_layout_now && refuse_old_histories();
        modify->replace_fix(probed ? fix_id() : dummy_id(),
                            fmt::format("{} all NEIGH_HISTORY {}", fix_id(), history_size), 1);
    }
    const int ifix = modify->find_fix(fix_id());
    fix_history = ifix < 0 ? nullptr : dynamic_cast<FixNeighHistory*>(modify->fix[ifix]);
    if (!fix_history) error->all(FLERR, "pair microimpact: history fix {} missing", fix_id());
    fix_history->pair = this;
    // FixNeighHistory picks its communication from newton_pair when it is created.
    if (newton_at_fix < 0) newton_at_fix = force->newton_pair;
    else if (newton_at_fix != force->newton_pair)
        error->all(FLERR, "pair microimpact: newton pair changed after the contact histories were created");
}

void PairMicroimpact::init_style() {
    require_si_units();
    if (!atom->radius_flag || !atom->rmass_flag)
        error->all(FLERR, "pair microimpact requires atom attributes radius and rmass (atom_style sphere)");
    if (!atom->tag_enable) error->all(FLERR, "pair microimpact requires atom IDs");
    if (comm->ghost_velocity == 0)
        error->all(FLERR, "pair microimpact requires ghost atoms to store velocities: use `comm_modify vel yes`");
    request_history();
    if (history_size == n_friction_slots && (!atom->omega_flag || !atom->torque_flag))
        error->all(FLERR, "pair microimpact: the friction keywords need atom attributes omega and torque "
                   "(atom_style sphere)");
    // fix wall/gran runs with any pair style and computes LAMMPS's own law at the wall.
    if (comm->me == 0 && modify->find_fix_by_style("^wall/gran") >= 0)
        error->warning(FLERR, "pair microimpact: fix wall/gran computes LAMMPS's own granular physics at the "
                              "wall, not this contact law: use fix wall/microimpact (docs/lammps.md, Walls)");
    const int ifreeze = modify->find_fix_by_style("^freeze");
    freeze_group_bit = ifreeze < 0 ? 0 : modify->fix[ifreeze]->groupbit;
    check_atoms();
    mix_unlike_types();
    maxrad = type_radii(true);
    add_inserted_radii(maxrad);
    check_adhesion_overlap(type_radii(false));
    check_skin();
    // The BodySlots of every contact anew at the setup of the run (pair_coeff, fix freeze or
    // radii may have changed since the last), and at every step while fix adapt may change radii.
    adapting = modify->find_fix_by_style("^adapt") >= 0;
    rederive = true;
}

// The largest (or smallest) radius of each type over all ranks; 0 for a type without atoms.
std::vector<double> PairMicroimpact::type_radii(bool largest) const {
    const int n = atom->ntypes;
    const double none = largest ? 0.0 : std::numeric_limits<double>::infinity();
    std::vector<double> local(n + 1, none), all(n + 1, none);
    for (int i = 0; i < atom->nlocal; i++) {
        double& r = local[atom->type[i]];
        r = largest ? std::max(r, atom->radius[i]) : std::min(r, atom->radius[i]);
    }
    MPI_Allreduce(local.data(), all.data(), n + 1, MPI_DOUBLE, largest ? MPI_MAX : MPI_MIN, world);
    for (double& r : all)
        if (r == none) r = 0.0;
    return all;
}

// The largest radius fix pour and fix deposit will insert of each type, asked as LAMMPS's
// granular styles ask them: the cutoff must also cover atoms that do not exist yet.
void PairMicroimpact::add_inserted_radii(std::vector<double>& rad) const {
    for (int k = 0; k < modify->nfix; k++) {
        Fix* fix = modify->fix[k];
        if (!utils::strmatch(fix->style, "^pour") && !utils::strmatch(fix->style, "^deposit")) continue;
        for (int type = 1; type <= atom->ntypes; type++) {
            int itype = type;  // extract() may change it
            const auto* inserted = static_cast<const double*>(fix->extract("radius", itype));
            if (inserted) rad[type] = std::max(rad[type], *inserted);
        }
    }
}

// Every atom's radius and mass by the kernels' rules for a body (docs/model.md section 1.4).
void PairMicroimpact::check_atoms() {
    for (int i = 0; i < atom->nlocal; i++) {
        MaterialParameters body;
        body.radius = atom->radius[i];
        body.mass = atom->rmass[i];
        try {
            validate_material(body);
        } catch (const ParameterError& e) {
            error->one(FLERR, "pair microimpact: atom {}: {}", atom->tag[i], e.what());
        }
    }
}

// Adhesion alone must not press a contact in beyond R/2 (derive_material's rule), checked
// for the smallest effective radius of each pair of types present.
void PairMicroimpact::check_adhesion_overlap(const std::vector<double>& minrad) {
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++) {
            if (minrad[i] == 0.0 || minrad[j] == 0.0) continue;
            MaterialParameters p = params[pair_index(i, j)];
            p.radius = minrad[i];
            p.radius2 = minrad[j];
            try {
                derive_material(p);
            } catch (const ParameterError& e) {
                error->all(FLERR, "pair_coeff {} {}: {} (radii {} and {} m)", i, j, e.what(), minrad[i], minrad[j]);
            }
        }
}

// The size neighbour lists keep a pair only while r <= Ri + Rj + skin at a rebuild: a
// contact in its detachment tail beyond the skin would lose its force and history.
void PairMicroimpact::check_skin() {
    double worst = 0.0;
    int wi = 0, wj = 0;
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++)
            if (s_c[pair_index(i, j)] > worst) {
                worst = s_c[pair_index(i, j)];
                wi = i;
                wj = j;
            }
    s_c_max = worst;
    if (neighbor->skin < worst)
        error->all(FLERR, "pair microimpact: neighbor skin {} m < detachment-tail range s_c = {} m of pair_coeff {} {}: "
                   "contacts in the tail would be dropped at neighbour list rebuilds; use e.g. `neighbor {} bin`",
                   neighbor->skin, worst, wi, wj, 2.0 * worst);
}

// The pair's constants, once per run (init_style has mixed the unlike pairs and checked the
// keys: derive_pair_constants does not throw here), and the pair's Material of them (its
// BodySlots fields are each contact's, set per contact).
double PairMicroimpact::init_one(int i, int j) {
    constants[pair_index(i, j)] = constants[pair_index(j, i)] = derive_pair_constants(params[pair_index(i, j)]);
    pair_material[pair_index(i, j)] = pair_material[pair_index(j, i)] =
        contact_law_material(constants[pair_index(i, j)], 1.0, 1.0);
    return maxrad[i] + maxrad[j] + s_c[pair_index(i, j)];
}

double PairMicroimpact::atom2cut(int i) { return 2.0 * atom->radius[i] + s_c_max; }
double PairMicroimpact::radii2cut(double r1, double r2) { return r1 + r2 + s_c_max; }

// Seen from the other atom: the normal history, rolling and twisting (w1 - w2 and n both turn)
// are the same; the tangential displacement and force are the other body's, negated.
void PairMicroimpact::transfer_history(double* source, double* target) {
    std::copy(source, source + history_size, target);
    if (history_size < n_friction_slots) return;
    for (int k = 0; k < 3; k++) {
        target[xi_t + k] = -source[xi_t + k];
        target[F_t + k] = -source[F_t + k];
    }
}

}  // namespace microimpact::lammps
