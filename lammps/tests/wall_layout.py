#!/usr/bin/env python3
"""Restart files of fix wall/microimpact across its history layouts (docs/lammps.md, "Walls"):
the paper's sphere (yield_strength 500e6, damping 0.35) hits the zplane wall at 1 m/s (in.wall),
a restart file is written at step 1500, in contact (compressed, yielded), and read by
in.wall_restart. Layout 1 (files without the fix's layout number, written before 2026-12-22)
kept the friction history at the pair style's slot numbers: without friction its histories are
this build's, and its run goes on to the bit of this build's file; with friction it is refused
with one ERROR naming the layout.

    wall_layout.py LMP_MICROIMPACT LAMMPS_TESTS_DIR WORKDIR
    wall_layout.py write LMP_MICROIMPACT LAMMPS_TESTS_DIR OUTDIR   the layout-1 files of
        cases/ (wall_layout1.restart, wall_layout1_friction.restart), run with the
        lmp_microimpact of commit d5cd60c, the last of layout 1
"""
import os
import re
import subprocess
import sys

COEFFS = "yield_strength 500e6 damping 0.35"
# wall_friction.py's friction, spins and a tangential velocity: illustrative values, from no paper.
FRICTION = ["-var", "fstyle", "tangential mindlin 0.3 0.3 rolling sds 1 1e-9 0.05 twisting marshall",
            "-var", "drift", "0.5", "-var", "omega", "0 2e5 -1e5"]
WRITE_AT = "1500"
OLD = {False: "wall_layout1.restart", True: "wall_layout1_friction.restart"}
NOW = {False: "now.restart", True: "now_friction.restart"}
REFUSED = ("ERROR on proc 0: fix wall wall/microimpact: the restart file's wall histories are of layout 1, "
           "written by a build before layout 2: their friction slots are elsewhere; continue it with the build "
           "that wrote it")


def lammps(lmp, tests, work, script, friction, restart_file, write=False):
    options = ["-log", "none", "-echo", "none", "-nocite", "-var", "coeffs", COEFFS,
               "-var", "restart_file", restart_file] + (FRICTION if friction else [])
    if write:
        options += ["-var", "write_at", WRITE_AT]
    return subprocess.run([lmp, "-in", os.path.join(os.path.abspath(tests), script)] + options, capture_output=True, text=True,
                          cwd=work)


def result(run):
    """The continued run's RESULT line (COR, contacts, velocity to 17 digits), or None."""
    found = re.search(r"^RESULT .*$", run.stdout, re.M)
    return found.group(0) if run.returncode == 0 and found else None


def write(lmp, tests, out, names=OLD):
    for friction, name in names.items():
        run = lammps(lmp, tests, out, "in.wall", friction, name, write=True)
        if run.returncode != 0:
            print(f"FAIL writing {name}:\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
            return 1
    return 0


def check(lmp, tests, work):
    cases = os.path.join(os.path.abspath(tests), "cases")
    failures = 0
    if write(lmp, tests, work, NOW):
        return 1
    ours = result(lammps(lmp, tests, work, "in.wall_restart", False, NOW[False]))
    old = result(lammps(lmp, tests, work, "in.wall_restart", False, os.path.join(cases, OLD[False])))
    same = ours is not None and old == ours
    failures += not same
    print(f"layout 1 without friction, continued: {old}\nthis build's file, continued:        {ours}\n"
          f"{'identical' if same else 'FAIL: not the same run'}")
    refused = lammps(lmp, tests, work, "in.wall_restart", True, os.path.join(cases, OLD[True]))
    text = refused.stdout + refused.stderr
    ok = refused.returncode != 0 and REFUSED in text
    failures += not ok
    print(f"layout 1 with friction: {'refused' if ok else 'FAIL: ' + text[-2000:]}")
    ours = result(lammps(lmp, tests, work, "in.wall_restart", True, NOW[True]))
    failures += ours is None
    print(f"this build's file with friction, continued: {ours or 'FAIL'}")
    return failures


def main():
    if sys.argv[1] == "write":
        return write(*sys.argv[2:5])
    os.makedirs(sys.argv[3], exist_ok=True)
    return 1 if check(*sys.argv[1:4]) else 0


if __name__ == "__main__":
    sys.exit(main())
