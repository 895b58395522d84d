// fix wall/microimpact: planar walls with the contact law of pair_style microimpact (docs/lammps.md,
// "Walls"). A wall is the paper's substrate: a plane (no radius2) and a fixed body (no mass2),
// so each atom-wall contact is exactly the one-particle problem of `microimpact run`. The force
// is the kernels' (advance_history, contact_force, is_free); one contact history per atom and
// wall, which travels with the atom between ranks and goes into restart files. With the
// pair_coeff friction keywords, the kernels' tangential, rolling and twisting terms too (the wall
// a body at rest that does not turn).
//
//   fix ID group wall/microimpact xplane|yplane|zplane lo hi [damping_velocity half-step|predictor]
//       [key value ...] [tangential mindlin ...] [rolling sds ...] [twisting marshall]
//       (lo, hi: a position or NULL; the keys and keywords are pair_coeff's)
//
// Written for the LAMMPS 29 Sep 2021 C++ API (Debian 12's lammps 20220106).
#pragma once

#include <vector>

#include "fix.h"

#include "microimpact/kernels/contact_law.hpp"
#include "microimpact/kernels/material.hpp"
#include "pair_microimpact.h"

namespace microimpact::lammps {

class FixWallMicroimpact : public LAMMPS_NS::Fix {
public:
    FixWallMicroimpact(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixWallMicroimpact() override;

    int setmask() override;
    void init() override;
    void setup(int vflag) override;
    void post_force(int vflag) override;
    double compute_vector(int n) override;

    double memory_usage() override;
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int nlocal) override;
    int maxsize_restart() override;

    static LAMMPS_NS::Fix* creator(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

private:
    // The kernels' Material of an atom on the wall, kept per atom type while (R, m) stays.
    struct BodyCache {
        double R = -1.0, m = -1.0;
        Material mat{};
    };

    int axis = 2;                       // 0, 1, 2: xplane, yplane, zplane
    bool has_wall[2] = {false, false};  // lo, hi
    double wall[2] = {0.0, 0.0};
    DampingVelocity damping_velocity = DampingVelocity::half_step;
    MaterialParameters params;
    FrictionLaw friction;               // the friction keywords' constants
    bool with_friction = false;         // any tangential, rolling or twisting term
    // Per atom and wall (lo, then hi): a touch flag, then the slots of the pair style's history
    // (the kernels' ContactHistory, the damping velocity and the force of the last step; with
    // friction, the pair style's friction slots after them).
    int stride = 1 + PairMicroimpact::n_slots;
    int n_values = 2 * stride;
    std::vector<BodyCache> cache;       // per atom type
    double** history = nullptr;         // [atom][n_values]
    // The entries of the pair's global vector: contacts of the last step, works summed [J].
    static constexpr int n_stats = PairMicroimpact::n_extra;
    double stats[n_stats] = {};  // this rank's

    void parse_walls(int narg, char** arg);
    void parse_keys(int narg, char** arg);
    void wall_contact(int i, int side, double* slots);
    void wall_friction(int i, const ContactState& c, bool touched, double* slots);
    const Material& body_material(int i);
    double wall_overlap(int i, int side) const;
};

}  // namespace microimpact::lammps
