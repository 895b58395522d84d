#!/usr/bin/env python3
"""Friction on adhesive contacts at rest (in.at_rest): three silica spheres in an equilateral
triangle, each pair at an overlap h0 near its equilibrium. By symmetry no contact slips, so the
friction keywords must change nothing: the friction works stay at rounding (<= 1e-12 of the
normal Tsuji damping work), the kinetic energy and the damping work are those of the run without
friction keywords (1e-6 relative), the kinetic energy does not grow over the last tenth of the
run, all three contacts stay attached. Each friction line on 1 rank, the last also on 2 ranks
with newton off (the pair seen from both ranks).

    at_rest.py LMP_MICROIMPACT WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

from lammps_errors import how_it_ended

HERE = os.path.dirname(os.path.abspath(__file__))
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader"]
FRICTION = ["tangential mindlin 0.35 0.3", "tangential mindlin 0.35 0.3 adhesion off",
            "tangential mindlin 0.35 0.3 rolling sds 1e-3 0 0.05 twisting marshall"]
WORKS = ("W_t_damping", "W_sliding", "W_t_spring", "W_rolling", "W_twisting")


def run(lmp, work, fric, np=1):
    cmd = [lmp, "-in", os.path.join(HERE, "in.at_rest"), "-log", "none", "-echo", "none", "-nocite",
           "-var", "fric", fric]
    if np > 1:
        cmd = MPIRUN + ["-np", str(np)] + cmd + ["-var", "newton", "off", "-var", "procs", f"{np} 1 1"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=work)
    m = re.search(r"^RESULT (.*)$", r.stdout, re.M)
    if r.returncode != 0 or not m:
        print(f"FAIL '{fric}' on {np} rank(s): lmp did not finish\n{how_it_ended(r)}")
        return None
    return {k: float(v) for k, v in (w.split("=") for w in m.group(1).split())}


def check(res, ref, label):
    failures = []
    friction = sum(abs(res[w]) for w in WORKS)
    if not friction <= 1e-12 * ref["W_damping"]:
        failures.append(f"friction works {friction:.3e} J > 1e-12 x the damping work {ref['W_damping']:.3e} J")
    for key in ("E_end", "W_damping"):
        if not abs(res[key] - ref[key]) <= 1e-6 * ref[key]:
            failures.append(f"{key} {res[key]:.6e} J, without friction {ref[key]:.6e} J")
    if not res["E_end"] <= res["E_late"]:
        failures.append(f"kinetic energy grew over the last tenth: {res['E_late']:.3e} -> {res['E_end']:.3e} J")
    if res["contacts"] != 3:
        failures.append(f"{res['contacts']:.0f} contacts attached, not 3")
    for f in failures:
        print(f"FAIL {label}: {f}")
    if not failures:
        print(f"ok   {label}: friction works {friction:.3e} J, E_end {res['E_end']:.6e} J")
    return len(failures)


def main():
    lmp, work = os.path.abspath(sys.argv[1]), sys.argv[2]
    os.makedirs(work, exist_ok=True)
    ref = run(lmp, work, "")
    if ref is None:
        return 1
    cases = [(fric, 1) for fric in FRICTION] + ([(FRICTION[-1], 2)] if shutil.which("mpirun") else [])
    failures = 0
    for fric, np in cases:
        res = run(lmp, work, fric, np)
        failures += 1 if res is None else check(res, ref, f"'{fric}' on {np} rank(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
