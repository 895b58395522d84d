#!/usr/bin/env python3
"""A process that dies in MPI_Finalize keeps what it wrote: LAMMPS's error->all calls
MPI_Finalize before exit(), and stdout in a pipe waits in a buffer until exit() flushes it, so
a crash there (Open MPI 4.1 crashes in MPI_Finalize now and then, open-mpi/ompi#10117) left
stdout empty, not even the banner. lmp_microimpact writes stdout line by line; here
MPI_Finalize is replaced by one that dies by SIGSEGV (crash_in_finalize.c, LD_PRELOAD), and
the banner and the ERROR line of a bad input, and the RESULT line of the good one, must be
on stdout all the same.

    crash_in_finalize.py LMP_MICROIMPACT CRASH_IN_FINALIZE_SO in.errors WORKDIR
"""
import os
import signal
import sys

from lammps_errors import how_it_ended, run

INPUTS = [
    # name, -var overrides of in.errors, the lines stdout must hold
    ("key without value", {"coeffs": "pair_coeff * * damping"},
     ["LAMMPS (", "ERROR: pair_coeff * *: damping: no value"]),
    ("the good input", {}, ["LAMMPS (", "RESULT ran"]),
]


def main():
    lmp, crash, script, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4]
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ, LD_PRELOAD=crash)
    failures = 0
    for name, overrides, lines in INPUTS:
        r = run(lmp, script, work, overrides, env)
        # Another ending than the stand-in's SIGSEGV: it was not called, nothing was tested.
        crashed = r.returncode == -signal.SIGSEGV
        missing = [line for line in lines if line not in r.stdout]
        ok = crashed and not missing
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: " + ("crashed in MPI_Finalize" if crashed else "did not crash")
              + (f", stdout lacks {missing}" if missing else ", stdout complete"))
        if not ok:
            print(how_it_ended(r))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
