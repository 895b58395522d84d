#!/usr/bin/env python3
"""fix pour into a box without atoms of the poured type (in.pour): at the end no pair of
spheres overlaps by more than BOUND x (Ri + Rj) (docs/lammps.md, "Validation"). Contacts
with adhesion and yield settle at overlaps of a few nm; a cutoff that ignores the poured
radius lets spheres pass through each other (overlaps of a large part of the radii).

    pour.py LMP_MICROIMPACT in.pour WORKDIR BOUND
"""
import itertools
import math
import os
import re
import subprocess
import sys

from lammps_errors import how_it_ended


def read_dump(path):
    """(radius, x, y, z) of every atom of a write_dump `id type radius x y z`."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS"))) + 1
    return [tuple(float(w) for w in line.split()[2:6]) for line in lines[start:] if line.strip()]


def worst_overlap(atoms, L):
    """The largest overlap / (Ri + Rj) over all pairs, x and y periodic with period L."""
    worst, pair = 0.0, None
    for (a, p), (b, q) in itertools.combinations(enumerate(atoms), 2):
        d = [p[k] - q[k] for k in (1, 2, 3)]
        for k in (0, 1):
            d[k] -= L * round(d[k] / L)
        radsum = p[0] + q[0]
        overlap = (radsum - math.sqrt(sum(c * c for c in d))) / radsum
        if overlap > worst:
            worst, pair = overlap, (a + 1, b + 1)
    return worst, pair


def main():
    lmp, script, work, bound = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3], float(sys.argv[4])
    os.makedirs(work, exist_ok=True)
    r = subprocess.run([lmp, "-in", script, "-log", "none", "-echo", "none", "-nocite"],
                       capture_output=True, text=True, cwd=work)
    m = re.search(r"RESULT atoms=(\d+) L=(\S+)", r.stdout)
    if r.returncode != 0 or not m:
        print(f"FAIL lmp did not finish:\n{how_it_ended(r, 2000)}")
        return 1
    atoms = read_dump(os.path.join(work, "pour.dump"))
    worst, pair = worst_overlap(atoms, float(m.group(2)))
    ok = int(m.group(1)) > 10 and worst <= bound
    print(f"{'ok  ' if ok else 'FAIL'} {m.group(1)} atoms, largest overlap {worst:.3g} x (Ri + Rj) "
          f"(dump lines {pair}), bound {bound}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
