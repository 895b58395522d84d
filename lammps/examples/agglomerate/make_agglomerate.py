#!/usr/bin/env python3
"""A loose agglomerate of N equal spheres above a square bed of frozen spheres, as a LAMMPS
data file (atom_style sphere; type 1 agglomerate, type 2 bed). The agglomerate grows by
random sequential attachment inside a sphere of the given solid fraction; each new sphere
touches one earlier sphere at the centre distance 2R - h0 (h0: the overlap where adhesion
and Hertz balance, so the contact starts without force): a tree of contacts, coordination
number about 2.

    make_agglomerate.py N OUT.data [--radius R] [--h0 H] [--fraction F] [--gap G] [--seed S]
"""
import argparse
import math
import random


def random_direction(rng):
    z = rng.uniform(-1.0, 1.0)
    phi = rng.uniform(0.0, 2.0 * math.pi)
    s = math.sqrt(1.0 - z * z)
    return [s * math.cos(phi), s * math.sin(phi), z]


def aggregate(n, R, h0, fraction, rng):
    """Random sequential attachment inside a sphere holding the solid fraction `fraction`: each
    new sphere touches a random earlier one (centre distance 2R - h0) from a random direction,
    overlaps no other and stays inside."""
    d = 2.0 * R - h0
    R_agg = R * (n / fraction) ** (1.0 / 3.0)
    centres = [[0.0, 0.0, 0.0]]
    while len(centres) < n:
        parent = rng.choice(centres)
        u = random_direction(rng)
        p = [parent[k] + d * u[k] for k in range(3)]
        if math.dist(p, [0.0, 0.0, 0.0]) + R > R_agg:
            continue
        if all(math.dist(p, c) >= d * (1.0 - 1e-12) for c in centres if c is not parent):
            centres.append(p)
    return centres


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("n", type=int)
    p.add_argument("out")
    p.add_argument("--radius", type=float, default=0.6e-6)
    p.add_argument("--h0", type=float, default=3.2e-11)
    p.add_argument("--gap", type=float, default=5e-9, help="from the agglomerate's lowest sphere to the bed")
    p.add_argument("--seed", type=int, default=13)
    p.add_argument("--fraction", type=float, default=0.25, help="solid fraction of the agglomerate's sphere")
    args = p.parse_args()
    R = args.radius
    agg = aggregate(args.n, R, args.h0, args.fraction, random.Random(args.seed))
    com = [sum(c[k] for c in agg) / len(agg) for k in range(3)]
    zmin = min(c[2] for c in agg)
    agg = [[c[0] - com[0], c[1] - com[1], c[2] - zmin + 2.0 * R + args.gap] for c in agg]  # bed centres at z = 0
    # A square lattice of touching bed spheres, periodic in x and y, wider than the agglomerate.
    half = max(max(abs(c[0]), abs(c[1])) for c in agg) + 6.0 * R
    nbed = int(math.ceil(half / (2.0 * R)))
    bed = [[2.0 * R * i, 2.0 * R * j, 0.0] for i in range(-nbed, nbed) for j in range(-nbed, nbed)]
    top = max(c[2] for c in agg) + 2.0 * R
    lo, hi = -nbed * 2.0 * R - R, nbed * 2.0 * R - R
    with open(args.out, "w") as fh:
        fh.write(f"# agglomerate of {len(agg)} spheres (solid fraction {args.fraction}, seed {args.seed}) on a bed of "
                 f"{len(bed)}\n\n{len(agg) + len(bed)} atoms\n2 atom types\n\n")
        fh.write(f"{lo!r} {hi!r} xlo xhi\n{lo!r} {hi!r} ylo yhi\n{-2.0 * R!r} {top!r} zlo zhi\n\nAtoms\n\n")
        for i, c in enumerate(agg + bed):
            fh.write(f"{i + 1} {1 if i < len(agg) else 2} {2.0 * R!r} 2000.0 {c[0]!r} {c[1]!r} {c[2]!r}\n")
    vol = len(agg) * (4.0 / 3.0) * math.pi * R ** 3
    rg = math.sqrt(sum(math.dist(c, [0.0, 0.0, sum(a[2] for a in agg) / len(agg)]) ** 2 for c in agg) / len(agg))
    print(f"{len(agg)} spheres, height {max(c[2] for c in agg) - min(c[2] for c in agg) + 2 * R:.3e} m, radius of gyration {rg:.3e} m, "
          f"solid fraction within sqrt(5/3) r_g {vol / ((4.0 / 3.0) * math.pi * (math.sqrt(5.0 / 3.0) * rg) ** 3):.3f}; "
          f"bed {len(bed)}")


if __name__ == "__main__":
    main()
