// pair_style microimpact: restart files (the settings word and the pair_coeffs; the contact
// histories are LAMMPS's history fix's) and the refusal of histories of an older layout.
#include <cstdio>

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "utils.h"

#include "contact_coeffs.hpp"
#include "friction_coeffs.hpp"
#include "pair_microimpact.h"

using namespace LAMMPS_NS;

namespace microimpact::lammps {

// LAMMPS's history fix reads the contacts of a restart file with the slot count it is created
// with; a file before layout 2 has no BodySlots (8 or 23 slots per contact) and would be read
// misaligned. Probed with the n_slots every layout has (so read in bounds): a file with the
// histories (written after a run) is refused, one without is read. Returns true (the probe
// replaced the dummy fix).
bool PairMicroimpact::refuse_old_histories() {
    const Fix* probe = modify->replace_fix(dummy_id(), fmt::format("{} all NEIGH_HISTORY {}", fix_id(), n_slots), 1);
    if (probe->restart_reset)
        error->all(FLERR, "pair microimpact: the restart file is of layout {}, written by a build before layout {}: "
                   "its contact histories lack the slots this build keeps per contact; continue it with the build "
                   "that wrote it", restart_layout, restart_layout_now);
    return true;
}

// ---- restart files: proc 0 writes and reads, everyone receives -----------------------

// The settings word: bit 0 the damping velocity, the rest the layout (2: the history with
// the BodySlots; 1: packed_size doubles per pair_coeff; 0: the 12 of files written before
// the surface-energy keys).
void PairMicroimpact::write_restart_settings(FILE* fp) {
    const int mode = (damping_velocity == DampingVelocity::predictor ? 1 : 0) + 2 * restart_layout_now;
    fwrite(&mode, sizeof(int), 1, fp);
}

void PairMicroimpact::read_restart_settings(FILE* fp) {
    int mode = 0;
    if (comm->me == 0) utils::sfread(FLERR, &mode, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&mode, 1, MPI_INT, 0, world);
    damping_velocity = mode % 2 == 1 ? DampingVelocity::predictor : DampingVelocity::half_step;
    restart_layout = mode / 2;
}

void PairMicroimpact::write_restart(FILE* fp) {
    write_restart_settings(fp);
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++) {
            fwrite(&setflag[i][j], sizeof(int), 1, fp);
            if (!setflag[i][j]) continue;
            double packed[packed_size + friction_packed_size];
            pack(params[pair_index(i, j)], packed);
            pack_friction(friction_keys[pair_index(i, j)], packed + packed_size);
            fwrite(packed, sizeof(double), packed_size + friction_packed_size, fp);
        }
}

void PairMicroimpact::read_restart(FILE* fp) {
    read_restart_settings(fp);
    allocate();
    for (int i = 1; i <= atom->ntypes; i++)
        for (int j = i; j <= atom->ntypes; j++) {
            int set = 0;
            if (comm->me == 0) utils::sfread(FLERR, &set, sizeof(int), 1, fp, nullptr, error);
            MPI_Bcast(&set, 1, MPI_INT, 0, world);
            if (!set) continue;
            // Layout 0 (files written before the surface-energy keys): the 12 material doubles, no
            // friction keywords; layouts 1 and 2: packed_size material doubles, then the friction keywords.
            double packed[packed_size + friction_packed_size];
            const int n = restart_layout == 0 ? packed_size_v0 : packed_size + friction_packed_size;
            if (restart_layout == 0) pack(MaterialParameters{}, packed);  // the keys the old layout lacks
            if (restart_layout == 0) pack_friction(FrictionKeys{}, packed + packed_size);
            if (comm->me == 0) utils::sfread(FLERR, packed, sizeof(double), n, fp, nullptr, error);
            MPI_Bcast(packed, n, MPI_DOUBLE, 0, world);
            set_coeffs(i, j, unpack(packed), unpack_friction(packed + packed_size));
        }
}

}  // namespace microimpact::lammps
