#!/usr/bin/python3
"""Runs a LAMMPS input script with pair_style microimpact through Debian's python3-lammps
module (LAMMPS without the PLUGIN package):

    mpirun -np N /usr/bin/python3 load_with_python_module.py LOADER.so PLUGIN.so in.script [lmp options]

LOADER.so is build/lammps/liblmp_plugin_loader.so, PLUGIN.so build/lammps/microimpactplugin.so.
/usr/bin/python3: the module is in Debian's dist-packages, which another python3 on PATH
(pyenv, venv) may not see.

The LAMMPS instance is finalized (lammps.finalize: lammps_close, then MPI_Finalize) on every
exit, an error included: without mpi4py nothing else calls MPI_Finalize, and mpirun reports
the rank's exit as improper.
"""
import ctypes
import sys

from lammps import lammps


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    loader, plugin, script = sys.argv[1:4]
    lmp = lammps(cmdargs=["-log", "none"] + sys.argv[4:])
    try:
        lib = ctypes.CDLL(loader, mode=ctypes.RTLD_GLOBAL)
        lib.lmp_plugin_load.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
        if lib.lmp_plugin_load(lmp.lmp, plugin.encode()) < 1:
            sys.exit(f"could not load {plugin}")
        lmp.file(script)
    finally:
        lmp.finalize()


if __name__ == "__main__":
    main()
