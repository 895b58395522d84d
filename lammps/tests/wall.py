#!/usr/bin/env python3
"""Head-on impacts of one sphere on a planar wall in LAMMPS (fix wall/microimpact) against
`microimpact run` on the same case file, a sphere on the plane (docs/lammps.md, "Walls").

    wall.py agree   CASE --v0 V,V,... --bound B --work-bound W [--fstyle "damping_velocity predictor"]
    wall.py ranks   CASE --v0 V --at F   the atom drifts across the boundary of 2 ranks at F x steps
    wall.py restart CASE --v0 V --at F,F restart files written at F x (the reference's steps), read back
    wall.py mirror  CASE --v0 V          the wall hi instead of lo, xplane and yplane: the same COR
    wall.py row     CASE --v0 V,V,V,V    four atoms at once, sorted every step, passing each other
    wall.py budget  CASE --v0 V,... --bound B --closure C  the plastic and adhesive work, the budget
    wall.py cylinder CASE --v0 V         inside a zcylinder: the xplane wall's COR

Common options: --microimpact BIN --lmp BIN (lmp_microimpact) --work DIR. The case's radius and
mass (or density) become the atom's, its other keys the fix's (and pair_coeff's); the wall is
the case's substrate. Exit status 1 when a check fails.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tomllib

import headon


def body(case):
    """The atom's radius and mass: the case's (or its density's), else the paper's sphere."""
    R = float(case.get("radius", 0.6e-6))
    return R, float(case["mass"]) if "mass" in case else (
        headon.sphere_mass(float(case["density"]), R) if "density" in case else 1.8e-15)


def wall_variables(args, case, v0, dt, nsteps, np=1, extra=(), plane="z", sign=1, shift=0.0, cylinder=None):
    """The -var options of in.wall for this case: the atom touches the wall (lo for sign 1, hi
    for -1) of the given plane at `shift` at step 0, moving onto it at v0 (and in x at the drift);
    with a cylinder radius, that zcylinder wall in place of the plane."""
    R, m = body(case)
    s_c = float(case.get("a0", 0.336e-9)) * (1.0 / math.sqrt(float(case.get("tail_eps", 0.01))) - 1.0)
    variables = {"R": repr(R), "m": repr(m), "v0": repr(v0), "dt": repr(dt), "nsteps": str(nsteps),
                 "coeffs": headon.coeff_words(case), "fstyle": args.fstyle, "skin": repr(2.0 * s_c),
                 "procs": f"{np} 1 1"}
    variables.update(dict(extra))
    axis = "xyz".index(plane)
    position, velocity = ["0", "0", "0"], [variables.get("drift", "0"), "0", "0"]
    position[axis], velocity[axis] = repr(shift + sign * R), repr(-sign * v0)
    at = repr(shift) if shift else "0"
    walls = f"zcylinder {cylinder!r}" if cylinder else f"{plane}plane " + (f"{at} NULL" if sign > 0 else f"NULL {at}")
    variables.update({"plane": plane, "sign": str(sign), "position": " ".join(position),
                      "velocity": " ".join(velocity), "walls": walls})
    options = ["-log", "none", "-echo", "none", "-nocite"]
    for k, v in variables.items():
        options += ["-var", k, v]
    return options


def lammps(args, case, v0, dt, nsteps, np=1, extra=(), script="in.wall", plane="z", sign=1, **walls):
    """COR, attached wall contacts at the end and the atom's end rank (start rank in
    headon.run_lammps.start_ranks); None for a run that writes a restart file. The COR is
    sign v/v0 of the atom's end velocity v along the axis (lammps.v_end), printed to 17 digits:
    LAMMPS's `$(v_cor)` of an equal-style variable passes through 15 digits ("%.15g")."""
    options = wall_variables(args, case, v0, dt, nsteps, np, extra, plane, sign, **walls)
    result = headon.run_lammps(args, [args.lmp, "-in", os.path.join(args.input, script)] + options, np)
    if result is None:
        return None
    velocity = re.search(r"RESULT .* v=(\S+),(\S+),(\S+)", headon.run_lammps.stdout)
    lammps.v_end = float(velocity.group(1 + "xyz".index(plane)))
    return sign * lammps.v_end / v0, result[1], result[2]


def damping_work(args, case_path, v0):
    """W_damping and E_in of `microimpact run`, and the fix's f_ID[4] of the last LAMMPS run."""
    out = json.loads(subprocess.run([args.microimpact, "run", case_path, "--v0", repr(v0), "--json"],
                                    check=True, capture_output=True, text=True).stdout)
    fix = float(re.search(r"RESULT .* damping=(\S+) ", headon.run_lammps.stdout).group(1))
    return out["W_damping"], out["E_in"], fix


def agree(args, case_path, case):
    """The COR within --bound, and after a rebound the Tsuji damping work at the wall (f_ID[4],
    a sum of F_d v* dt) within --work-bound x E_in of the reference's (a trapezoidal sum)."""
    failures = 0
    print(f"{'v0 [m/s]':>10} {'microimpact COR':>22} {'LAMMPS COR':>22} {'|difference|':>12} outcome "
          f"{'|dW_damping|/E_in':>17}")
    for v0 in args.v0:
        cor, outcome, dt, steps = headon.reference(args, case_path, v0)
        cor_l, attached, _ = lammps(args, case, v0, dt, headon.lammps_steps(steps))
        outcome_l = "stick" if attached else "rebound"
        diff = abs(cor_l - cor) if outcome_l == "rebound" else 0.0
        W, E_in, W_l = damping_work(args, case_path, v0)
        dW = abs(W_l - W) / E_in if outcome_l == "rebound" else 0.0
        ok = outcome_l == outcome and diff <= args.bound and dW <= args.work_bound
        failures += not ok
        print(f"{v0:>10g} {cor:>22.17g} {cor_l if attached == 0 else 0.0:>22.17g} {diff:>12.3e} "
              f"{outcome}/{outcome_l} {dW:>17.3e} {'ok' if ok else 'FAIL'}")
    print(f"bounds |COR_LAMMPS - COR_microimpact| <= {args.bound:g}, |dW_damping| <= {args.work_bound:g} E_in: "
          f"{'PASS' if not failures else 'FAIL'}")
    return failures


def budget(args, case_path, case):
    """Rebounds with yield and adhesion: the fix's plastic and adhesive work (f_ID[10], f_ID[11])
    against W_plastic and W_adhesion of `microimpact run` (within --bound E_in), and the kinetic
    energy lost less the damping, plastic and adhesive works (within --closure E_in): nothing else
    takes energy in a head-on impact on the wall."""
    m = body(case)[1]
    failures = 0
    for v0 in args.v0:
        _, outcome, dt, steps = headon.reference(args, case_path, v0)
        run = json.loads(subprocess.run([args.microimpact, "run", case_path, "--v0", repr(v0), "--json"],
                                        check=True, capture_output=True, text=True).stdout)
        _, attached, _ = lammps(args, case, v0, dt, 2 * headon.lammps_steps(steps))
        w = headon.works_line(headon.run_lammps.stdout)
        W_damping = float(re.search(r"RESULT .* damping=(\S+) ", headon.run_lammps.stdout).group(1))
        E_in = run["E_in"]
        closure = (0.5 * m * (v0 * v0 - lammps.v_end ** 2) - W_damping - w["plastic"] - w["adhesive"]) / E_in
        rebound = outcome == "rebound" and not attached and w["adhesive"] > 0.0
        failures += not headon.works_agree(args, v0, run, w, closure, "wall", rebound)
    print(f"bounds {args.bound:g} E_in (works), {args.closure:g} E_in (closure): {'PASS' if not failures else 'FAIL'}")
    return failures


def ranks(args, case_path, case):
    """The atom drifts in x at 256 m/s on 2 ranks whose boundary it crosses in mid-contact: its
    wall history moves with it, and the COR is the resting atom's on 1 rank to the bit (motion
    in x does not enter the wall force)."""
    v0, u = args.v0[0], 256.0
    cor, outcome, dt, steps = headon.reference(args, case_path, v0)
    total = headon.lammps_steps(steps)
    R = float(case.get("radius", 0.6e-6))
    half_box = 8.0 * R + 2.0 * u * total * dt
    cross = int(args.at[0] * steps)
    extra = {"drift": repr(u), "half_box": repr(half_box),
             "xsplit": repr((u * cross * dt + half_box) / (2.0 * half_box))}
    rest = lammps(args, case, v0, dt, total)
    print(f"at rest, 1 rank: COR={rest[0]:.17g} attached={rest[1]} (microimpact {cor:.17g} {outcome}); the "
          f"atom crosses the ranks' boundary at step {cross} (branch {headon.reference.branches[cross]})")
    moved = lammps(args, case, v0, dt, total, 2, extra.items())
    migrated = headon.run_lammps.start_ranks == (0, 0) and moved[2][0] == 1
    ok = moved[:2] == rest[:2] and migrated
    print(f"drifting, 2 ranks: COR={moved[0]:.17g} attached={moved[1]} atom on rank "
          f"{headon.run_lammps.start_ranks[0]} -> {moved[2][0]}: {'identical' if ok else 'FAIL'}")
    return 0 if ok else 1


def restart(args, case_path, case):
    """Restart files written at fractions of the reference's steps (mid-contact) on 1 or 2 ranks,
    read on 1 or 2 ranks: the COR of the continued run is the uninterrupted run's, to the bit."""
    v0 = args.v0[0]
    cor, outcome, dt, steps = headon.reference(args, case_path, v0)
    total = headon.lammps_steps(steps)
    whole = lammps(args, case, v0, dt, total)[:2]
    print(f"uninterrupted: COR={whole[0]:.17g} attached={whole[1]} (microimpact {cor:.17g} {outcome})")
    failures = 0
    for at in (max(1, int(f * steps)) for f in args.at):
        for np_write, np_read in ((1, 1), (2, 2), (1, 2), (2, 1)):
            rfile = f"wall.{np_write}.restart"
            lammps(args, case, v0, dt, total, np_write, {"write_at": str(at), "restart_file": rfile}.items())
            again = lammps(args, case, v0, dt, total, np_read, {"restart_file": rfile}.items(),
                           script="in.wall_restart")[:2]
            ok = again == whole
            failures += not ok
            print(f"step {at} (branch {headon.reference.branches[at]}): written on {np_write} rank(s), read on "
                  f"{np_read}: COR={again[0]:.17g} attached={again[1]} {'identical' if ok else 'DIFFERENT'}")
    return failures


def mirror(args, case_path, case):
    """The impact on the hi wall instead of the lo one, and on xplane and yplane walls: the
    mirrored and turned arithmetic is the same, so the COR is the same to the bit."""
    v0 = args.v0[0]
    cor, outcome, dt, steps = headon.reference(args, case_path, v0)
    total = headon.lammps_steps(steps)
    first = lammps(args, case, v0, dt, total)[:2]
    print(f"zplane, lo wall: COR={first[0]:.17g} attached={first[1]} (microimpact {cor:.17g} {outcome})")
    failures = 0
    for plane, sign in (("z", -1), ("x", 1), ("x", -1), ("y", 1), ("y", -1)):
        again = lammps(args, case, v0, dt, total, plane=plane, sign=sign)[:2]
        failures += again != first
        print(f"{plane}plane, {'lo' if sign > 0 else 'hi'} wall: COR={again[0]:.17g} attached={again[1]} "
              f"{'identical' if again == first else 'DIFFERENT'}")
    return failures


def cylinder(args, case_path, case):
    """The atom inside a zcylinder of radius 2 R, at R from the axis, moving out along x onto the
    wall: the contact of the xplane wall at 2 R (the cylinder's curvature is not counted), so the
    same COR to the bit (rho = sqrt(x^2) = x exactly, the normal (1, 0, 0))."""
    v0 = args.v0[0]
    cor, outcome, dt, steps = headon.reference(args, case_path, v0)
    total, R = headon.lammps_steps(steps), body(case)[0]
    plane = lammps(args, case, v0, dt, total, plane="x", sign=-1, shift=2 * R)[:2]
    cyl = lammps(args, case, v0, dt, total, plane="x", sign=-1, shift=2 * R, cylinder=2 * R)[:2]
    ok = cyl == plane and plane[1] == 0
    print(f"xplane NULL 2R: COR={plane[0]:.17g} attached={plane[1]} (microimpact {cor:.17g} {outcome}); "
          f"zcylinder 2R: COR={cyl[0]:.17g} attached={cyl[1]}: {'identical' if ok else 'FAIL'}")
    return 0 if ok else 1


def row(args, case_path, case):
    """Four atoms hit the wall at once at their own speeds (in.wall_row), drifting in x past each
    other and past x = 0 in mid-contact, sorted at every step, on 1 and 2 ranks: each atom's end
    velocity is the one of the same atom alone (in.wall, the same time step), to the bit."""
    drifts = (256.0, -256.0, 128.0, -128.0)
    refs = [headon.reference(args, case_path, v0) for v0 in args.v0]
    dt = min(r[2] for r in refs)
    total = max(headon.lammps_steps(int(r[3] * r[2] / dt)) for r in refs)
    t_cross = 0.4 * min(r[3] * r[2] for r in refs)  # within the shortest contact
    R = float(case.get("radius", 0.6e-6))
    alone = []
    for v0 in args.v0:
        attached = lammps(args, case, v0, dt, total)[1]
        alone.append((lammps.v_end, attached))
    extra = {"half_box": repr(8.0 * R + max(map(abs, drifts)) * total * dt)}
    for k, (v0, u) in enumerate(zip(args.v0, drifts), start=1):
        extra[f"p{k}"] = f"{repr(-u * t_cross)} {repr((k - 2.5) * 4.0 * R)} {repr(R)}"
        extra[f"w{k}"] = f"vx {repr(u)} vy 0 vz {repr(-v0)}"
    failures = 0
    for np in (1, 2):
        options = wall_variables(args, case, args.v0[0], dt, total, np, extra.items())
        cmd = ([] if np == 1 else headon.MPIRUN + ["-np", str(np)]) + [args.lmp, "-in",
                                                                       os.path.join(args.input, "in.wall_row")]
        run = subprocess.run(cmd + options, capture_output=True, text=True, cwd=args.work)
        m = re.search(r"ROW (\S+) (\S+) (\S+) (\S+) attached=(\d+)", run.stdout)
        ranks = re.findall(r"RANKS (\d) (\d) (\d) (\d)", run.stdout)
        if run.returncode != 0 or not m or len(ranks) != 2:
            sys.exit(f"LAMMPS failed ({run.returncode}):\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
        ends = [float(m.group(k + 1)) for k in range(4)]
        same = all(c == a[0] for c, a in zip(ends, alone)) and int(m.group(5)) == sum(a[1] for a in alone)
        moved = np == 1 or all(a != b for a, b in zip(*ranks))
        failures += not (same and moved)
        print(f"{np} rank(s), ranks {ranks[0]} -> {ranks[1]}: " + ", ".join(
            f"v0 {v0:g}: vz {c:.17g} ({'=' if c == a[0] else '!= ' + repr(a[0])})"
            for v0, c, a in zip(args.v0, ends, alone)) + f": {'identical' if same and moved else 'FAIL'}")
    return failures


def parse_common(p):
    """The options every wall test takes, parsed; the work directory made, the case read."""
    p.add_argument("--fstyle", default="")
    p.add_argument("--microimpact", required=True)
    p.add_argument("--lmp", required=True)
    p.add_argument("--input", default=os.path.dirname(os.path.abspath(__file__)))
    p.add_argument("--work", default=".")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    with open(args.case, "rb") as fh:
        case = tomllib.load(fh)
    print(f"{args.check}: {args.case} {args.fstyle}")
    return args, case


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("check", choices=["agree", "ranks", "restart", "mirror", "row", "budget", "cylinder"])
    p.add_argument("case")
    p.add_argument("--v0", type=lambda s: [float(x) for x in s.split(",")], required=True)
    p.add_argument("--bound", type=float, default=1e-9)
    p.add_argument("--work-bound", type=float, default=1e-5, help="agree: on |W_damping difference| / E_in")
    p.add_argument("--at", type=lambda s: [float(x) for x in s.split(",")], default=[0.5])
    p.add_argument("--closure", type=float, default=2e-5, help="budget: on |lost - works| / E_in")
    args, case = parse_common(p)
    return 1 if {"agree": agree, "ranks": ranks, "restart": restart, "mirror": mirror, "row": row,
                 "budget": budget, "cylinder": cylinder}[args.check](args, args.case, case) else 0


if __name__ == "__main__":
    sys.exit(main())
