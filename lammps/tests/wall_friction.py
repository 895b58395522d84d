#!/usr/bin/env python3
"""Oblique impacts of one spinning sphere on a planar wall with fix wall/microimpact's friction
keywords (docs/lammps.md, "Walls", "Friction at the wall").

    wall_friction.py run      --angles A,... --bound B [--fstyle ...]   against `microimpact run`'s
                              oblique impact on the plane (adhesion, yield, every friction term)
    wall_friction.py granular --angles A,...   against LAMMPS's own fix wall/gran granular in the
                              non-adhesive, non-yielding, undamped limit, in the same lmp
    wall_friction.py budget   --angles A       every mechanism acting: the energy budget closes
    wall_friction.py restart  --angles A --at F,F   restart files written in mid-contact, 1 or 2
                              ranks; and the atom crossing the ranks' boundary in contact: to the bit

Common options: --microimpact BIN --lmp BIN (lmp_microimpact) --work DIR, CASE the normal law's
keys (cases/cor_pf500_d035.toml). The wall is the zplane lo wall at 0, the atom touches it at step
0 moving at -v_n in z and v_t = v_n tan(angle) in x. Exit status 1 when a check fails.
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
import wall

# The friction of the tests: illustrative values, from no paper (as in oblique.py). The spins:
# about y, the rolling axis (run's `spin`, t x n), and about z, the normal (run's `normal_spin`
# is about n = -z, from the atom to the wall).
FRICTION = {"friction": 0.3, "tangential_damping": 0.3, "rolling_stiffness": 1.0, "rolling_damping": 1e-9,
            "rolling_friction": 0.05, "twisting_marshall": 1}
SPIN, NORMAL_SPIN, V_N = 2e5, 1e5, 1.0
WORKS = ["W_damping", "W_t_damping", "W_sliding", "W_t_spring", "W_rolling", "W_twisting"]


def words(k):
    """The fix's friction keywords for the case keys k."""
    out = f"tangential mindlin {k['tangential_damping']!r} {k['friction']!r}"
    if k.get("friction_adhesion") == 0:
        out += " adhesion off"
    return out + f" rolling sds {k['rolling_stiffness']!r} {k['rolling_damping']!r} {k['rolling_friction']!r} twisting marshall"


def write_case(args, name, keys):
    path = os.path.join(args.work, name)
    with open(path, "w") as fh:
        fh.writelines(f"{k} = {v!r}\n" for k, v in keys.items())
    return path


def impact(args, case, friction, angle, extra=(), np=1, script="in.wall", spins=(SPIN, NORMAL_SPIN)):
    """The LAMMPS run of the oblique impact: {vx, vz, wx, wy, wz, cor, attached, works...}, the
    reference's dt and steps (of the normal impact: the oblique one has the same normal motion).
    spins: about the rolling axis y and the normal (run's `spin` and `normal_spin`)."""
    normal = write_case(args, "normal.toml", case)
    cor, outcome, dt, steps = headon.reference(args, normal, V_N)
    v_t = V_N * math.tan(math.radians(angle))
    variables = {"drift": repr(v_t), "omega": f"0 {spins[0]!r} {-spins[1]!r}"}
    variables.update(dict(extra))
    fargs = argparse.Namespace(**{**vars(args), "fstyle": f"{args.fstyle} {words(friction)}"})
    result = wall.lammps(fargs, case, V_N, dt, variables.pop("nsteps", headon.lammps_steps(steps)), np,
                         variables.items(), script=script)
    if result is None:
        return None, dt, steps
    out = {"cor": result[0], "attached": result[1], "rank": result[2][0]}
    v = re.search(r"RESULT .* v=(\S+),(\S+),(\S+)", headon.run_lammps.stdout)
    w = re.search(r"FRICTION w=(\S+),(\S+),(\S+)", headon.run_lammps.stdout)
    out.update(vx=float(v.group(1)), vz=float(v.group(3)), wx=float(w.group(1)), wy=float(w.group(2)),
               wz=float(w.group(3)))
    out.update({k: float(x) for k, x in re.findall(r" (E_in|E_out|W_\w+)=(\S+)", headon.run_lammps.stdout)})
    return out, dt, steps


def against_run(args, case):
    """microimpact run on the same case (docs/model.md section 13: its normal is fixed, as the
    wall's is): the normal COR, v_t and both spins after the impact, velocities scaled by v_t_in,
    spins by v_t_in/R, within --bound (docs/lammps.md: the normal law's bound of wall.agree, as
    the tangential motion is the same velocity Verlet with the same half-step slip velocity)."""
    R, failures = float(case.get("radius", 0.6e-6)), 0
    for angle in args.angles:
        v_t = V_N * math.tan(math.radians(angle))
        keys = {**case, **FRICTION, "tangential_velocity": v_t, "spin": SPIN, "normal_spin": NORMAL_SPIN}
        out = subprocess.run([args.microimpact, "run", write_case(args, "oblique.toml", keys), "--v0", repr(V_N),
                              "--json"], check=True, capture_output=True, text=True).stdout
        ref = json.loads(out)
        lmp, _, _ = impact(args, case, FRICTION, angle)
        pairs = [("COR", ref["cor"], lmp["cor"], 1.0), ("v_t", ref["v_t_out"], lmp["vx"], v_t),
                 ("spin", ref["spin_out"], lmp["wy"], v_t / R),
                 ("normal spin", ref["normal_spin_out"], -lmp["wz"], v_t / R)]
        rebound = ref["outcome"] == "rebound" and lmp["attached"] == 0
        failures += not rebound
        for name, a, b, scale in pairs:
            diff = abs(a - b) / scale
            ok = diff <= args.bound
            failures += not ok
            print(f"{angle:>4g} deg {name:>11}: microimpact run {a:>24.17g}  LAMMPS {b:>24.17g}  |diff|/scale "
                  f"{diff:.3e} {'ok' if ok else 'FAIL'}")
    print(f"bound {args.bound:g}, rebound in both: {'PASS' if not failures else 'FAIL'}")
    return failures


def granular(args, case):
    """LAMMPS's fix wall/gran granular (hertz, mindlin_rescale, rolling sds, twisting marshall) in
    the limit where both laws are the same (docs/lammps.md, "Friction at the wall"): the atom's
    velocities and spins after the impact, velocities scaled by v_t_in, spins by v_t_in/R,
    within --bound (rounding: the same forces and lever arms, in another order of operations).
    No spin about the normal: the twisting conventions differ (docs/lammps.md, "Limits"). The
    stiffnesses are given to wall/gran as numbers, written here again from the formulas: its
    `hertz/material` and `mindlin NULL` derive others at a wall in LAMMPS 29 Sep 2021."""
    R, E, nu, failures = float(case.get("radius", 0.6e-6)), 75e9, 0.17, 0
    limit = {"adhesion_force": 0.0, "hamaker": 0.0}
    friction = {**FRICTION, "tangential_damping": 0.0, "rolling_damping": 0.0, "friction_adhesion": 0}
    # Hertz (Johnson 1985, sec. 4.2): F = 4/3 E* sqrt(R) h^1.5, 1/E* = 2 (1 - nu^2)/E for a wall
    # of the atom's material; Mindlin (1949): k_t = 8 G* a, 1/G* = 2 (2 - nu)/G, G = E/(2 (1 + nu)).
    k_n = 4.0 / 3.0 * E / (2.0 * (1.0 - nu * nu))
    k_t = 8.0 / (2.0 * (2.0 - nu) / (E / (2.0 * (1.0 + nu))))
    gran = f"hertz {k_n!r} 0 damping velocity tangential mindlin_rescale {k_t!r} 0 {friction['friction']!r} " \
           f"rolling sds {friction['rolling_stiffness']!r} 0 {friction['rolling_friction']!r} twisting marshall"
    for angle in args.angles:
        ours, _, _ = impact(args, limit, friction, angle, spins=(SPIN, 0.0))
        theirs, _, _ = impact(args, limit, friction, angle, {"wall_gran": gran}.items(), script="in.wall_gran",
                              spins=(SPIN, 0.0))
        v_t = V_N * math.tan(math.radians(angle))
        for key in ("vx", "vz", "wx", "wy", "wz"):
            diff = abs(ours[key] - theirs[key]) / (v_t / R if key[0] == "w" else v_t)
            failures += not diff <= args.bound
            print(f"{angle:>4g} deg {key}: microimpact {ours[key]:>24.17g} wall/gran {theirs[key]:>24.17g} "
                  f"|diff|/scale {diff:.3e} {'ok' if diff <= args.bound else 'FAIL'}")
    print(f"fix wall/microimpact against fix wall/gran within {args.bound:g}: {'PASS' if not failures else 'FAIL'}")
    return failures


def budget(args, case):
    """Elastic, non-adhesive (no hysteresis of the normal law), every dissipation acting: the
    kinetic energy lost (translational and rotational) less the works f_ID[4..9] within 1e-3
    E_in (microimpact run's bound, cli.oblique.budget), falling by at least 1.7 when dt halves
    (the tangential motion is first order in dt); every work non-zero, the contact ended."""
    limit = {"adhesion_force": 0.0, "hamaker": 0.0, "damping": 0.35}
    residuals, ok = [], True
    for n in (2000, 4000):
        b, _, _ = impact(args, {**limit, "n_hertz": n}, FRICTION, args.angles[0])
        residuals.append(b["E_in"] - b["E_out"] - sum(b[w] for w in WORKS))
        print(f"n_hertz {n}: " + ", ".join(f"{w} {b[w] / b['E_in']:.4g}" for w in ["E_out"] + WORKS) +
              f" (of E_in = {b['E_in']:.6e} J); residual {residuals[-1] / b['E_in']:.3e} E_in")
        ok = ok and abs(residuals[-1]) <= 1e-3 * b["E_in"] and all(b[w] != 0.0 for w in WORKS) and b["attached"] == 0
    ratio = abs(residuals[0] / residuals[1])
    ok = ok and ratio >= 1.7
    print(f"bound 1e-3 E_in, contact ended, every work non-zero; the residual falls by {ratio:.2f} per halving of dt "
          f"(required >= 1.7): {'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


def restart(args, case):
    """Restart files written at fractions --at of the contact on 1 or 2 ranks, read on 1 or 2:
    velocities and spins of the uninterrupted run to the bit; then the atom crosses the boundary
    of 2 ranks in mid-contact (its friction history moves with it): the same bits."""
    angle, keys = args.angles[0], ("vx", "vz", "wx", "wy", "wz")
    whole, dt, steps = impact(args, case, FRICTION, angle)
    print("uninterrupted: " + " ".join(f"{k}={whole[k]:.17g}" for k in keys))
    failures = 0
    for at in (max(1, int(f * steps)) for f in args.at):
        for np_w, np_r in ((1, 1), (2, 2), (1, 2), (2, 1)):
            rfile = f"wall_friction.{np_w}.restart"
            impact(args, case, FRICTION, angle, {"write_at": str(at), "restart_file": rfile}.items(), np_w)
            cont, _, _ = impact(args, case, FRICTION, angle, {"restart_file": rfile}.items(), np_r, "in.wall_restart")
            same = all(cont[k] == whole[k] for k in keys)
            failures += not same
            print(f"step {at} (branch {headon.reference.branches[at]}): written on {np_w}, read on {np_r}: "
                  f"{'identical' if same else 'DIFFERENT ' + str(cont)}")
    # The ranks' boundary where the atom is at the first --at of the contact (x about v_t t; it
    # moves at 1 m/s, so LAMMPS is made to exchange atoms at every step, not only after skin/2).
    half_box = 8.0 * float(case.get("radius", 0.6e-6))
    x_cross = args.at[0] * steps * dt * V_N * math.tan(math.radians(angle))
    moved, _, _ = impact(args, case, FRICTION, angle, {"xsplit": repr((x_cross + half_box) / (2 * half_box)),
                                                       "check": "no"}.items(), 2)
    migrated = headon.run_lammps.start_ranks == (0, 0) and moved["rank"] == 1
    same = all(moved[k] == whole[k] for k in keys)
    failures += not (same and migrated)
    print(f"across the ranks' boundary in contact: rank 0 -> {moved['rank']}: "
          f"{'identical' if same and migrated else 'FAIL ' + str(moved)}")
    return failures + refused_without_friction(args, case, dt, steps)


def refused_without_friction(args, case, dt, steps):
    """A restart file with the friction histories read by the fix without the friction keywords
    stops LAMMPS with one ERROR line naming the fix and the cure."""
    options = wall.wall_variables(args, case, V_N, dt, headon.lammps_steps(steps),
                                  extra={"restart_file": "wall_friction.1.restart"}.items())
    run = subprocess.run([args.lmp, "-in", os.path.join(args.input, "in.wall_restart")] + options,
                         capture_output=True, text=True, cwd=args.work)
    expected = ("ERROR on proc 0: fix wall wall/microimpact: the restart file has 64 wall history values per atom, "
                "this fix 18: give the fix the friction keywords it had when the file was written")
    ok = run.returncode != 0 and expected in run.stdout + run.stderr
    print(f"read without the friction keywords: {'refused' if ok else 'FAIL: ' + (run.stdout + run.stderr)[-2000:]}")
    return 0 if ok else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("check", choices=["run", "granular", "budget", "restart"])
    p.add_argument("case")
    p.add_argument("--angles", type=lambda s: [float(x) for x in s.split(",")], default=[45.0])
    p.add_argument("--at", type=lambda s: [float(x) for x in s.split(",")], default=[0.2, 0.6])
    p.add_argument("--bound", type=float, default=1e-9)
    args, case = wall.parse_common(p)
    return 1 if {"run": against_run, "granular": granular, "budget": budget,
                 "restart": restart}[args.check](args, case) else 0


if __name__ == "__main__":
    sys.exit(main())
