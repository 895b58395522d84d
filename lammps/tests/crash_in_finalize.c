/* A stand-in for an MPI_Finalize that crashes (LD_PRELOAD, lammps.errors_crash_in_finalize):
 * Open MPI 4.1's does, now and then, in a singleton (open-mpi/ompi#10117), and LAMMPS's
 * error->all calls it before exit(). Dies by SIGSEGV as that one did, without a core file. */
#include <signal.h>
#include <sys/resource.h>

int MPI_Finalize(void)
{
    const struct rlimit no_core = {0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    raise(SIGSEGV);
    return 0;
}
