#!/usr/bin/env python3
"""Head-on impacts of two spheres in LAMMPS (pair_style microimpact) against `microimpact run`
on the same case file (docs/lammps.md, "Validation").

    headon.py agree   CASE --v0 V,V,... --bound B [--pstyle "damping_velocity predictor"]
    headon.py ranks   CASE --v0 V             1, 2 and 4 MPI ranks x newton on/off: the same COR
    headon.py restart CASE --v0 V --at F,F    restart files written at F x (the reference's steps), read back
    headon.py drift   CASE --v0 V --at F      a drifting pair migrates between 2 ranks at F x steps
    headon.py routes  CASE --v0 V --loader SO --plugin SO   every way of loading the plugin
    headon.py dtconv  CASE --v0 V             the half-step damping velocity's difference against dt
    headon.py budget  CASE --v0 V,V --bound B --closure C   compute pair microimpact's plastic and
                                              adhesive work against microimpact run's W_plastic, W_adhesion
    headon.py agree   CASE --types T1,T2 ...  atoms of two types, pair_coeff 1 1 and 2 2 from the
                                              type files, the pair 1 2 mixed; CASE must be their mix

Common options: --microimpact BIN --lmp BIN (lmp_microimpact) --input DIR (in.headon)
--work DIR. The case's radius, mass (or density) and radius2, mass2 (or density2) become the
atoms' diameters and masses, its other keys the pair_coeff line; a case without mass2 and
density2 is a fixed second body: atom 2 is frozen. Exit status 1 when a check fails.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tomllib

BODY_KEYS = {"radius", "mass", "density", "radius2", "mass2", "density2"}
RUN_KEYS = {"n_hertz", "n_gap", "max_steps", "v_min", "v_max", "n_points", "v0"}
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader"]


def sphere_mass(density, radius):
    """The kernels' expression, operation for operation: density * ((4/3) pi R^3)."""
    return density * ((4.0 / 3.0) * math.pi * (radius * radius * radius))


def bodies(case):
    R1 = float(case.get("radius", 0.6e-6))
    m1 = float(case["mass"]) if "mass" in case else (
        sphere_mass(float(case["density"]), R1) if "density" in case else 1.8e-15)
    R2 = float(case["radius2"])
    frozen = "mass2" not in case and "density2" not in case
    m2 = float(case["mass2"]) if "mass2" in case else (
        sphere_mass(float(case["density2"]), R2) if "density2" in case else sphere_mass(2000.0, R2))
    return R1, m1, R2, m2, frozen


def coeff_words(case):
    words = []
    for key, value in case.items():
        if key in BODY_KEYS or key in RUN_KEYS:
            continue
        words += [key, value if isinstance(value, str) else repr(float(value))]
    return " ".join(words)


DEFAULTS = {"young": 75e9, "poisson": 0.17}


def mixed_keys(t1, t2):
    """The keys of the unlike pair of two types by the mixing rules of docs/lammps.md
    ("Mixtures"), written here again from the rules, not from the pair style's code."""
    keys = {k: v for k, v in t1.items() if k not in ("surface_energy", "work_of_adhesion", "yield_strength")}
    for k in set(t1) | set(t2):
        if k not in ("young", "poisson", "surface_energy", "work_of_adhesion", "yield_strength") and t1.get(k) != t2.get(k):
            sys.exit(f"mixed_keys: the types differ in {k}, which has no mixing rule")
    keys.update(young=t1.get("young", DEFAULTS["young"]), poisson=t1.get("poisson", DEFAULTS["poisson"]),
                substrate_young=t2.get("young", DEFAULTS["young"]),
                substrate_poisson=t2.get("poisson", DEFAULTS["poisson"]))
    gamma = [t.get("surface_energy", t.get("work_of_adhesion", 0.0) / 2.0) for t in (t1, t2)]
    if gamma[0] and gamma[1]:
        keys["surface_energy"] = math.sqrt(gamma[0] * gamma[1])
    yields = [t["yield_strength"] for t in (t1, t2) if "yield_strength" in t]
    if yields:
        keys["yield_strength"] = min(yields)
    return keys


def check_mixture(case, types):
    """The case's material keys are the mix of the two types' (so `microimpact run` of the case
    is the reference for the mixed pair)."""
    material = {k: v for k, v in case.items() if k not in BODY_KEYS and k not in RUN_KEYS}
    expected = mixed_keys(*types)
    same = {k: float(v) if not isinstance(v, str) else v for k, v in material.items()} == \
        {k: float(v) if not isinstance(v, str) else v for k, v in expected.items()}
    print(f"case keys {material}\nmixed     {expected}: {'the same' if same else 'DIFFERENT'}")
    return same


def reference(args, case_path, v0):
    """COR, outcome, time step and steps of `microimpact run` (dt: t of step 1 of the trace)."""
    trace = os.path.join(args.work, "trace.csv")
    out = subprocess.run([args.microimpact, "run", case_path, "--v0", repr(v0), "--json", "--trace", trace],
                         check=True, capture_output=True, text=True).stdout
    cor = float(re.search(r'"cor": ([^,\n]+)', out).group(1))
    outcome = re.search(r'"outcome": "(\w+)"', out).group(1)
    steps = int(re.search(r'"steps": (\d+)', out).group(1))
    with open(trace) as fh:
        rows = [line for line in fh if line[0].isdigit()]
    dt = float(rows[1].split(",")[1])
    reference.branches = [row.rstrip().split(",")[-1] for row in rows]
    return cor, outcome, dt, steps


def lammps_variables(args, case, v0, dt, nsteps, np=1, newton="on", extra=()):
    """The -var options of in.headon for this case."""
    R1, m1, R2, m2, frozen = bodies(case)
    s_c = float(case.get("a0", 0.336e-9)) * (1.0 / math.sqrt(float(case.get("tail_eps", 0.01))) - 1.0)
    variables = {"R1": repr(R1), "R2": repr(R2), "m1": repr(m1), "m2": repr(m2), "frozen": str(int(frozen)),
                 "v0": repr(v0), "dt": repr(dt), "nsteps": str(nsteps), "coeffs": coeff_words(case),
                 "pstyle": args.pstyle, "newton": newton, "skin": repr(2.0 * s_c), "procs": f"{np} 1 1"}
    if args.types:
        variables.update(ntypes="2", coeffs=coeff_words(args.types[0]), coeffs2=coeff_words(args.types[1]))
    variables.update(dict(extra))
    options = ["-log", "none", "-echo", "none", "-nocite"]
    for k, v in variables.items():
        options += ["-var", k, v]
    return options


def run_lammps(args, cmd, np=1, env=None):
    """COR, attached contacts at the end, and the end ranks of the two atoms (start ranks in
    run_lammps.start_ranks) of one LAMMPS run; None for a run that writes a restart file."""
    cmd = ([] if np == 1 else MPIRUN + ["-np", str(np)]) + cmd
    run = subprocess.run(cmd, capture_output=True, text=True, cwd=args.work, env=env)
    m = re.search(r"RESULT cor=(\S+) attached=(\d+) yielded=(\d+) proc1=(\d+) proc2=(\d+)", run.stdout)
    if run.returncode == 0 and "System init for write_restart" in run.stdout and not m:
        return None
    if run.returncode != 0 or not m:
        sys.exit(f"LAMMPS failed ({run.returncode}): {' '.join(cmd)}\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
    start = re.search(r"RANKS atom1=(\d+) atom2=(\d+)", run.stdout)
    run_lammps.start_ranks = (int(start.group(1)), int(start.group(2))) if start else None
    run_lammps.stdout = run.stdout
    return float(m.group(1)), int(m.group(2)), (int(m.group(4)), int(m.group(5)))


def lammps(args, case, v0, dt, nsteps, np=1, newton="on", extra=(), script="in.headon"):
    """run_lammps of lmp_microimpact on in.headon (or another input of this directory)."""
    options = lammps_variables(args, case, v0, dt, nsteps, np, newton, extra)
    return run_lammps(args, [args.lmp, "-in", os.path.join(args.input, script)] + options, np)


def lammps_steps(steps):
    """Steps for LAMMPS: the reference's (it stops when the pair is free or stuck) and more."""
    return steps + max(200, steps // 5)


def agree(args, case_path, case):
    failures = 0 if not args.types or check_mixture(case, args.types) else 1
    print(f"{'v0 [m/s]':>10} {'microimpact COR':>22} {'LAMMPS COR':>22} {'|difference|':>12} outcome")
    for v0 in args.v0:
        cor, outcome, dt, steps = reference(args, case_path, v0)
        cor_l, attached, _ = lammps(args, case, v0, dt, lammps_steps(steps))
        outcome_l = "stick" if attached else "rebound"
        diff = abs(cor_l - cor) if outcome_l == "rebound" else 0.0
        ok = outcome_l == outcome and diff <= args.bound
        failures += not ok
        print(f"{v0:>10g} {cor:>22.17g} {cor_l if attached == 0 else 0.0:>22.17g} {diff:>12.3e} "
              f"{outcome}/{outcome_l} {'ok' if ok else 'FAIL'}")
    print(f"bound |COR_LAMMPS - COR_microimpact| <= {args.bound:g}: {'PASS' if not failures else 'FAIL'}")
    return failures


def ranks(args, case_path, case):
    v0 = args.v0[0]
    cor, outcome, dt, steps = reference(args, case_path, v0)
    results = []
    for np in (1, 2, 4):
        for newton in ("on", "off"):
            cor_l, attached, procs = lammps(args, case, v0, dt, lammps_steps(steps), np, newton)
            apart = np == 1 or procs[0] != procs[1]
            results.append((np, newton, cor_l, attached, procs, apart))
            print(f"np={np} newton={newton:3} COR={cor_l:.17g} attached={attached} atoms on ranks {procs}")
    first = results[0][2:4]
    same = all(r[2:4] == first for r in results)
    apart = all(r[5] for r in results)
    print(f"microimpact COR {cor:.17g} ({outcome}); identical on every rank count and newton setting: "
          f"{same}; atoms on different ranks: {apart}")
    return 0 if same and apart and abs(first[0] - cor) <= args.bound else 1


def restart(args, case_path, case):
    """Restart files written at fractions of the reference's steps (mid-contact: compressed,
    unloading, in the tail) on 1 or 2 ranks with newton on, read on 1 or 2 ranks with newton
    on or off: the COR of the continued run is the uninterrupted run's, to the bit."""
    v0 = args.v0[0]
    cor, outcome, dt, steps = reference(args, case_path, v0)
    total = lammps_steps(steps)
    whole, attached, _ = lammps(args, case, v0, dt, total)
    print(f"uninterrupted: COR={whole:.17g} attached={attached} (microimpact {cor:.17g} {outcome})")
    failures = 0
    for at in (max(1, int(f * steps)) for f in args.at):
        for np_write, np_read, newton_read in ((1, 1, "on"), (2, 2, "off"), (1, 2, "off"), (2, 1, "on")):
            rfile = f"headon.{np_write}.restart"
            lammps(args, case, v0, dt, total, np_write, "on", {"write_at": str(at), "restart_file": rfile}.items())
            cor_r, att_r, _ = lammps(args, case, v0, dt, total, np_read, newton_read,
                                     {"restart_file": rfile}.items(), script="in.headon_restart")
            ok = (cor_r, att_r) == (whole, attached)
            failures += not ok
            print(f"step {at} (branch {reference.branches[at]}): written on {np_write} rank(s), read on {np_read} (newton {newton_read}): "
                  f"COR={cor_r:.17g} attached={att_r} {'identical' if ok else 'DIFFERENT'}")
    return failures


def drift(args, case_path, case):
    """Both atoms drift at 256 m/s (a power of two: the relative velocity stays exact) on 2
    ranks whose boundary atom 2 crosses in mid-contact: the history moves with it (copied,
    not negated), and the COR is the resting pair's to rounding."""
    v0, u = args.v0[0], 256.0
    cor, outcome, dt, steps = reference(args, case_path, v0)
    total = lammps_steps(steps)
    R1, _, R2, _, _ = bodies(case)
    half_box = 4.0 * (R1 + R2) + 2.0 * u * total * dt
    x_cross = R2 + u * args.at[0] * steps * dt
    extra = {"drift": repr(u), "half_box": repr(half_box), "xsplit": repr((x_cross + half_box) / (2.0 * half_box))}
    rest, attached, _ = lammps(args, case, v0, dt, total)
    print(f"at rest: COR={rest:.17g} attached={attached} (microimpact {cor:.17g} {outcome}); atom 2 crosses the "
          f"ranks' boundary at step {int(args.at[0] * steps)} (branch {reference.branches[int(args.at[0] * steps)]})")
    failures = 0
    for newton in ("on", "off"):
        moved, att_m, procs = lammps(args, case, v0, dt, total, 2, newton, extra.items())
        migrated = run_lammps.start_ranks == (0, 0) and procs[1] == 1
        ok = abs(moved - rest) <= args.bound and att_m == attached and migrated
        failures += not ok
        print(f"drifting, 2 ranks, newton {newton}: COR={moved:.17g} attached={att_m} atoms on ranks "
              f"{run_lammps.start_ranks} -> {procs}: "
              f"|difference| {abs(moved - rest):.3e} {'ok' if ok else 'FAIL'} (bound {args.bound:g})")
    return failures


def routes(args, case_path, case):
    """The ways to load the plugin into Debian's LAMMPS give the same COR, to the bit:
    lmp_microimpact; stock lmp with the `python` command (lammps/share/plugin_command.lmp) on 1
    and 2 ranks; the python3-lammps module (lammps/share/load_with_python_module.py). With
    --plugin-lmp instead: `plugin load` of a LAMMPS with the PLUGIN package, on 1 and 2 ranks."""
    v0 = args.v0[0]
    cor, outcome, dt, steps = reference(args, case_path, v0)
    total = lammps_steps(steps)
    share = os.path.join(os.path.dirname(args.input), "share")
    headon = os.path.join(args.input, "in.headon")
    paths = ["-var", "plugin_loader", args.loader, "-var", "plugin", args.plugin, "-var", "headon", headon,
             "-var", "share", share]
    runs = [("lmp_microimpact", [args.lmp, "-in", headon], 1)]
    if args.plugin_lmp:
        for np in (1, 2):
            runs.append((f"LAMMPS with PLUGIN, plugin load, {np} rank(s)",
                         [args.plugin_lmp, "-in", os.path.join(args.input, "in.headon_plugin")] + paths, np))
        return compare_routes(args, case, v0, cor, outcome, dt, total, runs)
    for np in (1, 2):
        runs.append((f"Debian lmp + python command, {np} rank(s)",
                     [args.stock_lmp, "-in", os.path.join(args.input, "in.headon_python")] + paths, np))
    module = ["/usr/bin/python3", os.path.join(share, "load_with_python_module.py"), args.loader, args.plugin, headon]
    # Without mpi4py nothing but the script finalizes MPI, so the route runs with mpi4py hidden
    # whether the machine has it or not, and once more with it where it is installed.
    runs.append(("python3-lammps module, 2 ranks, no mpi4py", module, 2, without_mpi4py(args.work)))
    if importable("mpi4py"):
        runs.append(("python3-lammps module, 2 ranks, mpi4py", module, 2))
    return compare_routes(args, case, v0, cor, outcome, dt, total, runs)


def importable(module):
    return subprocess.run(["/usr/bin/python3", "-c", f"import {module}"], capture_output=True).returncode == 0


def without_mpi4py(work):
    """An environment in which /usr/bin/python3 cannot import mpi4py, as on a machine without it."""
    shim = os.path.join(work, "no_mpi4py", "mpi4py")
    os.makedirs(shim, exist_ok=True)
    with open(os.path.join(shim, "__init__.py"), "w") as f:
        f.write('raise ImportError("mpi4py hidden by headon.py: the route must not need it")\n')
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [os.path.dirname(shim), env.get("PYTHONPATH")]))
    return env


def compare_routes(args, case, v0, cor, outcome, dt, total, runs):
    results = []
    for name, cmd, np, *env in runs:
        cor_l, attached, _ = run_lammps(args, cmd + lammps_variables(args, case, v0, dt, total, np), np, *env)
        results.append((cor_l, attached))
        print(f"{name:44} COR={cor_l:.17g} attached={attached}")
    same = all(r == results[0] for r in results)
    print(f"microimpact COR {cor:.17g} ({outcome}); every route the same: {same}")
    return 0 if same and abs(results[0][0] - cor) <= args.bound else 1


def dtconv(args, case_path, case):
    """The half-step damping velocity against microimpact's predictor: the COR difference is
    first order in dt (it falls by about 2 when dt halves, at least by --ratio), so it is the
    time discretisation's, not a different model; both tend to the adaptive integrator's COR."""
    v0 = args.v0[0]
    text = open(case_path).read()
    adaptive = subprocess.run([args.microimpact, "run", case_path, "--v0", repr(v0), "--json", "--integrator",
                               "adaptive"], check=True, capture_output=True, text=True).stdout
    converged = float(re.search(r'"cor": ([^,\n]+)', adaptive).group(1))
    diffs = []
    for n_hertz in (2000, 4000, 8000):
        refined = os.path.join(args.work, f"dt_{n_hertz}.toml")
        with open(refined, "w") as fh:
            fh.write(text + f"\nn_hertz = {n_hertz}\nn_gap = {n_hertz // 100}\n")
        cor, outcome, dt, steps = reference(args, refined, v0)
        cor_l, attached, _ = lammps(args, case, v0, dt, lammps_steps(steps))
        diffs.append(abs(cor_l - cor))
        print(f"n_hertz {n_hertz:5}: dt={dt:.4e} s  microimpact {cor:.12f}  LAMMPS {cor_l:.12f}  "
              f"|difference| {diffs[-1]:.3e}  (adaptive, converged: {converged:.12f})")
    ratios = [a / b for a, b in zip(diffs, diffs[1:])]
    ok = all(r >= args.ratio for r in ratios)
    print(f"the difference falls by {', '.join(f'{r:.2f}' for r in ratios)} per halving of dt "
          f"(required >= {args.ratio}): {'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


def budget(args, case_path, case):
    """Rebounds with yield and adhesion: the plastic and adhesive work of compute pair
    microimpact (c_ID[10], c_ID[11]) against W_plastic and W_adhesion of `microimpact run`
    (within --bound E_in), and the kinetic energy lost less the damping, plastic and adhesive
    works (within --closure E_in): nothing else takes energy in a head-on impact."""
    _, m1, _, m2, frozen = bodies(case)
    failures = 0
    for v0 in args.v0:
        _, outcome, dt, steps = reference(args, case_path, v0)
        run = json.loads(subprocess.run([args.microimpact, "run", case_path, "--v0", repr(v0), "--json"],
                                        check=True, capture_output=True, text=True).stdout)
        _, attached, _ = lammps(args, case, v0, dt, 2 * lammps_steps(steps), extra={"works": "1"}.items())
        w = works_line(run_lammps.stdout)
        for newton in ("on", "off") if args.ranks else ():  # the atoms on 2 ranks: each contact counted once
            lammps(args, case, v0, dt, 2 * lammps_steps(steps), 2, newton, {"works": "1"}.items())
            same = works_line(run_lammps.stdout) == w and run_lammps.start_ranks == (0, 1)
            failures += not same
            print(f"v0 {v0:g} m/s, 2 ranks, newton {newton}: the works of 1 rank to the bit: {same}")
        E_in = run["E_in"]
        lost = 0.5 * m1 * v0 * v0 - 0.5 * m1 * w["vx1"] ** 2 - (0.0 if frozen else 0.5 * m2 * w["vx2"] ** 2)
        closure = (lost - w["damping"] - w["plastic"] - w["adhesive"]) / E_in
        failures += not works_agree(args, v0, run, w, closure, "compute", outcome == "rebound" and not attached)
    print(f"bounds {args.bound:g} E_in (works), {args.closure:g} E_in (closure): {'PASS' if not failures else 'FAIL'}")
    return failures


def works_agree(args, v0, run, w, closure, source, rebound):
    """One line of a budget test: LAMMPS's plastic and adhesive works (from `source`) against
    `microimpact run`'s, within --bound E_in, and the closure within --closure E_in."""
    E_in = run["E_in"]
    d_p, d_a = (w["plastic"] - run["W_plastic"]) / E_in, (w["adhesive"] - run["W_adhesion"]) / E_in
    ok = rebound and run["yielded"] and max(abs(d_p), abs(d_a)) <= args.bound and abs(closure) <= args.closure
    print(f"v0 {v0:g} m/s: W_plastic {run['W_plastic']:.6e} J, {source} {w['plastic']:.6e} J ({d_p:+.2e} E_in); "
          f"W_adhesion {run['W_adhesion']:.6e} J, {source} {w['adhesive']:.6e} J ({d_a:+.2e} E_in); "
          f"lost - works {closure:+.2e} E_in {'ok' if ok else 'FAIL'}")
    return bool(ok)


def works_line(stdout):
    """The numbers of in.headon's WORKS line (works=1)."""
    return {k: float(v) for k, v in re.findall(r"(\w+)=(\S+)", stdout.split("WORKS", 1)[1].splitlines()[0])}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("check", choices=["agree", "ranks", "restart", "drift", "routes", "dtconv", "budget"])
    p.add_argument("case")
    p.add_argument("--v0", type=lambda s: [float(x) for x in s.split(",")], required=True)
    p.add_argument("--bound", type=float, default=1e-9)
    p.add_argument("--at", type=lambda s: [float(x) for x in s.split(",")], default=[0.5],
                   help="restart: fractions of the reference's steps at which restart files are written")
    p.add_argument("--pstyle", default="")
    p.add_argument("--ranks", action="store_true", help="budget: also on 2 ranks, newton on and off: the same works")
    p.add_argument("--closure", type=float, default=2e-5, help="budget: the bound on the budget's residual / E_in")
    p.add_argument("--ratio", type=float, default=1.7, help="dtconv: the least fall of the difference per halving")
    p.add_argument("--microimpact", required=True)
    p.add_argument("--lmp", required=True)
    p.add_argument("--input", default=os.path.dirname(os.path.abspath(__file__)))
    p.add_argument("--loader", help="routes: liblmp_plugin_loader.so")
    p.add_argument("--plugin", help="routes: microimpactplugin.so")
    p.add_argument("--stock-lmp", default="lmp", help="routes: Debian's lmp")
    p.add_argument("--plugin-lmp", help="routes: an lmp with the PLUGIN package (instead of Debian's routes)")
    p.add_argument("--types", type=lambda s: s.split(","),
                   help="agree: two toml files with the material keys of atom types 1 and 2 (atom 2 of type 2)")
    p.add_argument("--work", default=".")
    args = p.parse_args()
    if args.types:
        args.types = [tomllib.load(open(path, "rb")) for path in args.types]
    os.makedirs(args.work, exist_ok=True)
    with open(args.case, "rb") as fh:
        case = tomllib.load(fh)
    print(f"{args.check}: {args.case} {args.pstyle}")
    failures = {"agree": agree, "ranks": ranks, "restart": restart, "drift": drift,
                "routes": routes, "dtconv": dtconv, "budget": budget}[args.check](args, args.case, case)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
