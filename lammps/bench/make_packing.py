#!/usr/bin/env python3
"""A polydisperse packing of N spheres of two materials for bench.sh, as a LAMMPS data file
(atom_style sphere): radii uniform in [0.4, 1.2] um, types 1 and 2 at random, density 2000
kg/m^3. Random sequential attachment inside a sphere of the given solid fraction: each new
sphere touches a random earlier one at the overlap h0 and overlaps no other, so every contact
has its own pair of radii (a tree of N - 1 contacts, coordination number about 2). The spheres
spin at random (each component of omega uniform in [-W, W]; at W = 1e6 rad/s the surfaces slip
at about 1 m/s), at rest otherwise: in.poly holds them in place, the spins load the friction.

    make_packing.py N OUT.data [--h0 H] [--fraction F] [--seed S] [--spin W]
"""
import argparse
import math
import random

R_MIN, R_MAX = 0.4e-6, 1.2e-6


def random_direction(rng):
    z = rng.uniform(-1.0, 1.0)
    phi = rng.uniform(0.0, 2.0 * math.pi)
    s = math.sqrt(1.0 - z * z)
    return [s * math.cos(phi), s * math.sin(phi), z]


def cell(p):
    return tuple(int(math.floor(x / (2.0 * R_MAX))) for x in p)


def free(p, r, spheres, grid, parent):
    """No sphere but the parent within r + R_j of p (the grid's cells are 2 R_MAX wide)."""
    cx, cy, cz = cell(p)
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                for k in grid.get((cx + dx, cy + dy, cz + dz), ()):
                    if k != parent and math.dist(p, spheres[k][0]) < r + spheres[k][1]:
                        return False
    return True


def attach(n, h0, fraction, rng):
    mean_volume = (R_MAX ** 4 - R_MIN ** 4) / (4.0 * (R_MAX - R_MIN))  # <R^3> of a uniform R
    R_out = (n * mean_volume / fraction) ** (1.0 / 3.0)
    spheres = [([0.0, 0.0, 0.0], rng.uniform(R_MIN, R_MAX))]
    grid = {cell(spheres[0][0]): [0]}
    while len(spheres) < n:
        r = rng.uniform(R_MIN, R_MAX)
        parent = rng.randrange(len(spheres))
        (c, R), u = spheres[parent], random_direction(rng)
        p = [c[k] + (R + r - h0) * u[k] for k in range(3)]
        if math.dist(p, [0.0, 0.0, 0.0]) + r > R_out or not free(p, r, spheres, grid, parent):
            continue
        grid.setdefault(cell(p), []).append(len(spheres))
        spheres.append((p, r))
    return spheres, R_out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("n", type=int)
    p.add_argument("out")
    p.add_argument("--h0", type=float, default=1e-9, help="the overlap of each new contact [m]")
    p.add_argument("--fraction", type=float, default=0.3)
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--spin", type=float, default=1e6, help="the largest spin component [rad/s]")
    args = p.parse_args()
    rng = random.Random(args.seed)
    spheres, R_out = attach(args.n, args.h0, args.fraction, rng)
    L = R_out + 2.0 * R_MAX
    with open(args.out, "w") as fh:
        fh.write(f"# {len(spheres)} spheres, radii {R_MIN}-{R_MAX} m, two types (seed {args.seed})\n\n"
                 f"{len(spheres)} atoms\n2 atom types\n\n")
        for axis in "xyz":
            fh.write(f"{-L!r} {L!r} {axis}lo {axis}hi\n")
        fh.write("\nAtoms\n\n")
        for i, (c, r) in enumerate(spheres):
            fh.write(f"{i + 1} {rng.randint(1, 2)} {2.0 * r!r} 2000.0 {c[0]!r} {c[1]!r} {c[2]!r}\n")
        fh.write("\nVelocities\n\n")
        for i in range(len(spheres)):
            w = [rng.uniform(-args.spin, args.spin) for _ in range(3)]
            fh.write(f"{i + 1} 0.0 0.0 0.0 {w[0]!r} {w[1]!r} {w[2]!r}\n")
    print(f"{len(spheres)} spheres in a sphere of radius {R_out:.3e} m")


if __name__ == "__main__":
    main()
