#!/usr/bin/env python3
"""The deposition example (lammps/examples/deposit) at its test size: a powder of two materials
falls onto a fix wall/microimpact floor and settles, then an agglomerate hits it. Checks
(docs/lammps.md, "Example: deposition and an agglomerate"):

- the energy budget: the kinetic energy left plus every work that compute pair microimpact and
  the walls count (Tsuji damping, tangential dashpot, slider, spring rescaling, rolling,
  twisting) is at most the input (initial kinetic energy, the agglomerate's launch, the work of
  gravity) plus what adhesion can release into the contacts attached at the end, N x F_max x
  (s_c + 1 nm) (F_max the largest DMT pull-off, 2 pi R w of the two largest type-2 spheres);
  what is left over is the normal law's plastic and adhesive hysteresis and stored energy
  (compute pair microimpact's c_ID[10], c_ID[11] count the first two, in the RESULT line; not
  added here: the adhesive bound was derived for the sum without them), and must be >= 0
  within that adhesive bound;
- no pair overlaps by more than OVERLAP x (Ri + Rj) at the end (pour.worst_overlap);
- at least LINKED of the agglomerate's spheres end connected to the powder through contacts
  (centre distance below Ri + Rj + s_c); the impact knocks a few off (at 0.5 m/s 2 of 20, at
  2 m/s 6), as the agglomerate example's fragments.

    deposit.py LMP_MICROIMPACT EXAMPLE_DIR WORKDIR [--np N] [--overlap B] [--linked F] [--var NAME VALUE ...]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

import pour

S_C = 3.024e-9                                  # the tail range of the default a0, tail_eps
F_MAX = 2.0 * math.pi * 0.6e-6 * 2.0 * 0.009    # DMT 2 pi R w, R = 1.2 um x 1.2 um / 2.4 um


def run(args):
    os.makedirs(args.work, exist_ok=True)
    data = os.path.join(args.work, "deposit.data")
    subprocess.run([sys.executable, os.path.join(args.example, "make_deposit.py"), str(args.n), str(args.m), data],
                   check=True)
    cmd = [args.lmp, "-in", os.path.join(args.example, "in.deposit"), "-log", "log.lammps", "-echo", "none",
           "-nocite", "-var", "data", data, "-var", "n_deposit", str(args.n)]
    for name, value in args.var:
        cmd += ["-var", name, value]
    if args.np > 1 and shutil.which("mpirun"):
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=args.work)
    m = re.search(r"RESULT (.*)", r.stdout)
    if r.returncode != 0 or not m:
        print(f"FAIL lmp did not finish:\n{r.stdout[-2000:]}{r.stderr[-1000:]}")
        return None
    return {k: float(v) for k, v in (w.split("=") for w in m.group(1).split())}


def budget(res):
    """(input, accounted, adhesive bound) of the RESULT line."""
    E_in = res["E_start"] + res["E_launch"] - res["E_settled"] + res["W_gravity"]
    works = ("W_damping", "W_t_damping", "W_sliding", "W_t_spring", "W_rolling", "W_twisting", "W_wall")
    accounted = res["E_end"] + sum(res[w] for w in works)
    adhesive = (res["contacts"] + res["wall_contacts"]) * F_MAX * (S_C + 1e-9)
    return E_in, accounted, adhesive


def connected_agglomerate(atoms, n, L):
    """The agglomerate spheres (index >= n) not linked to a powder sphere by a chain of contacts."""
    linked, todo = set(range(n)), list(range(n))
    while todo:
        i = todo.pop()
        for j in range(len(atoms)):
            if j in linked:
                continue
            d = [atoms[i][k] - atoms[j][k] for k in (1, 2, 3)]
            for k in (0, 1):
                d[k] -= L * round(d[k] / L)
            if math.sqrt(sum(c * c for c in d)) < atoms[i][0] + atoms[j][0] + S_C:
                linked.add(j)
                todo.append(j)
    return [j + 1 for j in range(n, len(atoms)) if j not in linked]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("lmp")
    p.add_argument("example")
    p.add_argument("work")
    p.add_argument("--n", type=int, default=200)
    p.add_argument("--m", type=int, default=20)
    p.add_argument("--np", type=int, default=1)  # 220 atoms: one rank is faster
    p.add_argument("--overlap", type=float, default=0.01)
    p.add_argument("--linked", type=float, default=0.8)
    p.add_argument("--var", nargs=2, action="append", default=[])
    args = p.parse_args()
    args.lmp, args.example = os.path.abspath(args.lmp), os.path.abspath(args.example)
    res = run(args)
    if res is None:
        return 1
    E_in, accounted, adhesive = budget(res)
    ok_budget = 0.0 < accounted <= E_in + adhesive and math.isfinite(accounted)
    print(f"{'ok  ' if ok_budget else 'FAIL'} budget: input {E_in:.4e} J, kinetic + counted works {accounted:.4e} J "
          f"(bound: input + {adhesive:.3e} J of adhesion), left to the contacts {(E_in - accounted) / E_in:.3f} of it")
    atoms = pour.read_dump(os.path.join(args.work, "deposit.dump"))
    with open(os.path.join(args.work, "deposit.dump")) as fh:
        box = fh.read().split("ITEM: BOX BOUNDS")[1].split("\n")[1].split()
    worst, pair = pour.worst_overlap(atoms, float(box[1]) - float(box[0]))
    ok_overlap = worst <= args.overlap
    print(f"{'ok  ' if ok_overlap else 'FAIL'} largest overlap {worst:.3g} x (Ri + Rj) (atoms {pair}), bound {args.overlap}")
    loose = connected_agglomerate(atoms, args.n, float(box[1]) - float(box[0]))
    ok_linked = len(loose) <= (1.0 - args.linked) * args.m
    print(f"{'ok  ' if ok_linked else 'FAIL'} agglomerate spheres not in contact with the deposit: {loose} "
          f"(at most {1.0 - args.linked:.0%} of {args.m})")
    return 0 if ok_budget and ok_overlap and ok_linked else 1


if __name__ == "__main__":
    sys.exit(main())
