// pair_style microimpact: the normal contact of adhesive elastic-plastic micro-spheres of
// microimpact (Hertz, Tomas's elastic-plastic contact with load-dependent pull-off, van der
// Waals detachment tail, Tsuji damping: docs/model.md sections 2 and 3) for LAMMPS, with
// one contact history per pair of touching atoms. The force is the kernels' own
// (microimpact::kernels: advance_history, contact_force, is_free); nothing of the law is
// written here. With pair_coeff keywords, the tangential, rolling and twisting terms of the
// friction kernels (friction.hpp: forces and torques on both atoms, their history per
// contact beside the normal one). docs/lammps.md.
//
//   pair_style microimpact [damping_velocity half-step|predictor]
//   pair_coeff I J [key value] ... [tangential mindlin ...] [rolling sds ...] [twisting marshall]
//              (the case-file keys of contact_coeffs.hpp, the keywords of friction_coeffs.hpp;
//               an unlike pair without one mixes I I and J J)
//
// Written for the LAMMPS 29 Sep 2021 C++ API (Debian 12's lammps 20220106).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "pair.h"

#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/kernels/friction_keys.hpp"
#include "microimpact/kernels/material.hpp"

namespace LAMMPS_NS {
class FixNeighHistory;
}

namespace microimpact::lammps {

// The velocity the Tsuji damping sees (docs/lammps.md, "The damping velocity"):
//   half_step  the relative normal velocity LAMMPS's velocity Verlet holds when forces are
//              computed, v + a dt/2 (default; what every LAMMPS granular style uses);
//   predictor  microimpact's v* = v + a dt, with a the relative acceleration this
//              contact's own force of the previous step gives: exactly the reference
//              scheme for two bodies, an approximation where an atom has several contacts.
enum class DampingVelocity { half_step, predictor };

class PairMicroimpact : public LAMMPS_NS::Pair {
public:
    explicit PairMicroimpact(LAMMPS_NS::LAMMPS* lmp);
    ~PairMicroimpact() override;

    void compute(int eflag, int vflag) override;
    double single(int i, int j, int itype, int jtype, double rsq, double factor_coul, double factor_lj,
                  double& fforce) override;
    void settings(int narg, char** arg) override;
    void coeff(int narg, char** arg) override;
    void init_style() override;
    double init_one(int i, int j) override;

    void write_restart(FILE* fp) override;
    void read_restart(FILE* fp) override;
    void write_restart_settings(FILE* fp) override;
    void read_restart_settings(FILE* fp) override;

    // The history is symmetric in the two atoms: copied, never negated.
    void transfer_history(double* source, double* target) override;
    double atom2cut(int i) override;
    double radii2cut(double r1, double r2) override;

    static LAMMPS_NS::Pair* creator(LAMMPS_NS::LAMMPS* lmp);

    // One contact's slots in the neighbour history: the kernels' ContactHistory, then the
    // damping velocity and the total force of the last step (for the setup force
    // computation of a run and for the predictor).
    // (fix wall/microimpact keeps these n_slots per atom and wall.)
    enum Slot { h_U, F_U, F_HA, h_A, yielded, pull_off_pending, v_star, F_last, n_slots };
    // Then the fields of the contact's Material that depend on the two bodies' radii and
    // masses (contact_law_material), derived when the contact is created and at the setup of
    // each run (contact_material), so that a step costs only the law.
    enum BodySlot { mat_R = n_slots, mat_m, mat_F_H0, mat_k_H, mat_damp_coef, mat_h_Y, mat_F_Y, mat_k_P, n_body_slots };
    // Then, where a pair_coeff has friction keywords: the kernels' FrictionHistory, and the
    // tangential force, rolling pseudo-force and twisting torque of the last step (the setup
    // force of a run reuses them: the history is not advanced there, as in pair granular).
    enum FrictionSlot { xi_t = n_body_slots, xi_roll = xi_t + 3, xi_twist = xi_roll + 3, a_last, F_t,
                        F_roll = F_t + 3, M_twist = F_roll + 3, n_friction_slots };
    // The settings word of restart files (write_restart_settings): since layout 2 the history
    // has the BodySlots; LAMMPS's history fix cannot read the contacts of older files.
    static constexpr int restart_layout_now = 2;
    // The global vector of `compute pair microimpact`; the works are sums since the pair style
    // was defined [J]; new elements go at the end (inputs use c_ID[5] etc.).
    enum Extra { attached, compressed, yielded_contacts, damping_work, t_damping_work, sliding_work, t_spring_work,
                 rolling_work, twisting_work, plastic_work, adhesive_work, n_extra };

private:
    DampingVelocity damping_velocity = DampingVelocity::half_step;
    std::vector<MaterialParameters> params;  // per type pair, symmetric, (ntypes+1)^2: given or mixed
    std::vector<PairConstants> constants;    // per type pair, derived in init_one
    std::vector<double> s_c;                 // the tail range of each type pair [m]
    std::vector<Material> pair_material;     // per type pair: its constants; the BodySlots of the contact at hand
    std::vector<FrictionKeys> friction_keys; // per type pair, as given
    std::vector<FrictionLaw> friction;       // per type pair, its constants
    std::vector<char> with_friction;         // per type pair: any tangential, rolling or twisting term
    int history_size = n_body_slots;         // slots per contact: n_body_slots, or n_friction_slots with friction
    std::vector<std::vector<std::string>> given_keys;  // per type pair, the keys its pair_coeff gave
    std::vector<double> maxrad;              // largest radius of each type, all ranks and insertions
    double s_c_max = 0.0;
    int restart_layout = restart_layout_now; // of the restart file read (read_restart_settings)
    bool adapting = false;                   // fix adapt may change radii: BodySlots derived at every step
    bool rederive = true;                    // derive every contact's BodySlots at the next compute
    double W_damping = 0.0;                  // this rank's Tsuji damping work [J]
    double W_sums[n_extra] = {};             // this rank's friction, plastic and adhesive works [J], by Extra
    int freeze_group_bit = 0;
    LAMMPS_NS::FixNeighHistory* fix_history = nullptr;
    int newton_at_fix = -1;
    int hist_index = 0;

    int pair_index(int i, int j) const { return i * (atom_ntypes() + 1) + j; }
    int atom_ntypes() const;
    std::string fix_id() const;
    std::string dummy_id() const;
    void allocate();
    void set_coeffs(int i, int j, const MaterialParameters& p, const FrictionKeys& k);
    void store_coeffs(int i, int j, const MaterialParameters& p, const FrictionKeys& k);
    void mix_unlike_types();
    void warn_reset_keys(char** arg, int ilo, int ihi, int jlo, int jhi, const std::vector<std::string>& given) const;
    void require_si_units() const;
    void request_history();
    bool refuse_old_histories();
    void check_atoms();
    void check_adhesion_overlap(const std::vector<double>& minrad);
    void check_skin();
    std::vector<double> type_radii(bool largest) const;
    void add_inserted_radii(std::vector<double>& rad) const;

    // compute(): pair_microimpact_compute.cpp
    void contact(int i, int j, int& touch, double* slots, double* stats);
    const Material& contact_material(int i, int j, int touch, double* slots);
    void derive_body_slots(int i, int j, int ij, double* slots);
    double approach_velocity(int i, int j, const double* dx, double r) const;
    void check_reach(int i, int j, const Material& mat, const ContactHistory& hist) const;
    void apply_force(int i, int j, const double* dx, const Vec3& f_i);
    // pair_microimpact_friction.cpp
    void tangential(int i, int j, const Material& mat, const ContactState& c, int touched, double* slots,
                    Vec3& f_i, double* stats);
    void apply_torques(int i, int j, const Material& mat, const Vec3& n, const double* slots);
    const double* find_slots(int i, int j) const;
};

// The ContactHistory in a contact's slots and back.
inline ContactHistory load_history(const double* slots) {
    using P = PairMicroimpact;
    return ContactHistory{slots[P::h_U],           slots[P::F_U],
                          slots[P::F_HA],          slots[P::h_A],
                          slots[P::yielded] != 0.0, slots[P::pull_off_pending] != 0.0};
}

inline void store_history(const ContactHistory& hist, double* slots) {
    using P = PairMicroimpact;
    slots[P::h_U] = hist.h_U;
    slots[P::F_U] = hist.F_U;
    slots[P::F_HA] = hist.F_HA;
    slots[P::h_A] = hist.h_A;
    slots[P::yielded] = hist.yielded ? 1.0 : 0.0;
    slots[P::pull_off_pending] = hist.pull_off_pending ? 1.0 : 0.0;
}

// The velocity the Tsuji damping sees (DampingVelocity), for the pair style and the wall fix:
// v = dh/dt from the velocities LAMMPS holds now, slots a contact's (touched: it has a history).
// The setup force computation of a run repeats the force of the step it starts from, which was
// computed with the stored velocity; the velocities LAMMPS holds then are a half step later.
// Using the stored one keeps a run continued (or read from a restart file) the same as one run.
inline double velocity_for_damping(DampingVelocity mode, bool touched, bool setup, const double* slots, double v,
                                   double m, double dt) {
    if (touched && setup) return slots[PairMicroimpact::v_star];
    if (mode == DampingVelocity::half_step) return v;
    // v* = v_n + a_n dt with LAMMPS's v = v_n + a_n dt/2 and a_n = -F_n/m (this contact).
    return v - 0.5 * dt * slots[PairMicroimpact::F_last] / m;
}

inline Vec3 load_vec(const double* s) { return {s[0], s[1], s[2]}; }
inline void store_vec(const Vec3& v, double* s) { std::copy(v.begin(), v.end(), s); }

inline FrictionHistory load_friction(const double* slots) {
    using P = PairMicroimpact;
    return FrictionHistory{load_vec(slots + P::xi_t), load_vec(slots + P::xi_roll), slots[P::xi_twist], slots[P::a_last]};
}

inline void store_friction(const FrictionHistory& h, double* slots) {
    using P = PairMicroimpact;
    store_vec(h.xi_t, slots + P::xi_t);
    store_vec(h.xi_roll, slots + P::xi_roll);
    slots[P::xi_twist] = h.xi_twist;
    slots[P::a_last] = h.a;
}

// One step of a contact's friction in its slots (the pair style's and the wall fix's): the
// kernels' friction_step on the stored history, its forces stored (the setup force of a run
// repeats them); outside setup the history advanced and the works added to stats by Extra, times
// `weight` (a pair seen by two ranks counts half on each). pair_microimpact_friction.cpp.
void step_friction(const FrictionLaw& law, const ContactState& c, const RelativeMotion& motion, double dt, bool setup,
                   double weight, double* slots, double* stats);

}  // namespace microimpact::lammps
