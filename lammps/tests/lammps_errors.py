#!/usr/bin/env python3
"""Bad input to pair_style microimpact stops LAMMPS with one ERROR line that names the key
(pair_coeff) or the setting at fault; the good input runs (docs/lammps.md, "What is checked").
A second pair_coeff of a pair that drops keys of the first runs with one WARNING naming them;
fix wall/gran beside the pair style runs with one WARNING that it is LAMMPS's own physics.

    lammps_errors.py LMP_MICROIMPACT in.errors WORKDIR [PART/PARTS]
"""
import os
import re
import signal
import subprocess
import sys

CASES = [
    # name, -var overrides of in.errors, regex of the ERROR line
    ("negative modulus", {"coeffs": "pair_coeff * * young -1"},
     r"pair_coeff \* \*: young: must be a finite number > 0 \(got -1\)"),
    ("damping above its range", {"coeffs": "pair_coeff * * damping 3"}, r"pair_coeff \* \*: damping: must be <= 2"),
    ("not a number", {"coeffs": "pair_coeff * * young 75GPa"},
     r"pair_coeff \* \*: young: expected a number, got '75GPa'"),
    ("unknown key", {"coeffs": "pair_coeff * * youngs 75e9"}, r"pair_coeff \* \*: youngs: unknown key \(expected one of: young, "),
    ("key given twice", {"coeffs": "pair_coeff * * damping 0.1 damping 0.2"}, r"damping: given twice"),
    ("key without value", {"coeffs": "pair_coeff * * damping"}, r"pair_coeff \* \*: damping: no value"),
    ("a body key", {"coeffs": "pair_coeff * * radius 1e-6"}, r"radius: not a pair_coeff key: radii and masses are the atoms'"),
    ("an integration key", {"coeffs": "pair_coeff * * n_hertz 4000"}, r"n_hertz: not a pair_coeff key: the time step"),
    ("unknown adhesion law", {"coeffs": "pair_coeff * * adhesion_law jkr"}, r"adhesion_law: expected tomas or plastic-core"),
    ("adhesion law undefined", {"coeffs": "pair_coeff * * yield_strength 1e6"},
     r"pair_coeff \* \*: yield_strength: kappa_p = p_vdW/p_f = .* must be < 2/3"),
    ("adhesion overlap", {"coeffs": "pair_coeff * * adhesion_force 1e-2"},
     r"pair_coeff 1 1: adhesion_force: .*R/2.*\(radii 6e-07 and 6e-07 m\)"),
    ("types that do not mix", {"coeffs": "pair_coeff 1 1 a0 0.3e-9", "coeffs2": "pair_coeff 2 2 a0 0.4e-9"},
     r"no pair_coeff 1 2, and types 1 and 2 do not mix: a0: the two types give 3e-10 and 4e-10, and it has no "
     r"mixing rule: give pair_coeff I J for the pair"),
    ("a force and a surface energy do not mix",
     {"coeffs": "pair_coeff 1 1 adhesion_force 5e-9", "coeffs2": "pair_coeff 2 2 surface_energy 0.004 pull_off dmt"},
     r"types 1 and 2 do not mix: surface_energy: the two types give adhesion_force and a surface energy"),
    ("unknown pull-off rule", {"coeffs": "pair_coeff * * surface_energy 0.004 pull_off hertz"},
     r"pull_off: expected dmt, jkr or tomas, got 'hertz'"),
    ("surface energy without its rule", {"coeffs": "pair_coeff * * surface_energy 0.004"},
     r"pair_coeff \* \*: surface_energy: .*pull_off"),
    ("units lj", {"units": "lj"}, r"units lj: the contact law is written in SI units"),
    ("skin below the tail", {"skin": "1e-9"}, r"neighbor skin 1e-09 m < detachment-tail range s_c = 3.024e-09 m"),
    ("no ghost velocities", {"ghostvel": "no"}, r"requires ghost atoms to store velocities: use `comm_modify vel yes`"),
    ("atom too large", {"diameter": "4e-3"}, r"atom 1: radius: must be <= 1e-3 m"),
    ("bad pair_style option", {"pstyle": "damping_velocity full"}, r"damping_velocity full: expected half-step or predictor"),
    # the friction keywords (docs/lammps.md, "Tangential, rolling and twisting contact")
    ("friction above its range", {"coeffs": "pair_coeff * * tangential mindlin 0 11"},
     r"pair_coeff \* \*: friction: must be in \[0, 10\]"),
    ("tangential damping above its range", {"coeffs": "pair_coeff * * tangential mindlin 3 0.3"},
     r"pair_coeff \* \*: tangential_damping: must be in \[0, 2\]"),
    ("friction not a number", {"coeffs": "pair_coeff * * tangential mindlin 0 high"},
     r"pair_coeff \* \*: friction: expected a number, got 'high'"),
    ("another tangential model", {"coeffs": "pair_coeff * * tangential linear_history 0 0 0.3"},
     r"pair_coeff \* \*: tangential: expected `tangential mindlin DAMPING MU \[adhesion on\|off\]`"),
    ("tangential without its values", {"coeffs": "pair_coeff * * tangential mindlin 0.1"},
     r"pair_coeff \* \*: tangential: expected `tangential mindlin DAMPING MU"),
    ("adhesion neither on nor off", {"coeffs": "pair_coeff * * tangential mindlin 0 0.3 adhesion yes"},
     r"pair_coeff \* \*: tangential: expected `tangential mindlin DAMPING MU \[adhesion on\|off\]`"),
    ("tangential twice", {"coeffs": "pair_coeff * * tangential mindlin 0 0.3 tangential mindlin 0 0.2"},
     r"pair_coeff \* \*: tangential: given twice"),
    ("rolling stiffness zero", {"coeffs": "pair_coeff * * rolling sds 0 0 0.1"},
     r"pair_coeff \* \*: rolling_stiffness: must be a finite number >= 1e-300"),
    ("rolling without its values", {"coeffs": "pair_coeff * * rolling sds 1 0"},
     r"pair_coeff \* \*: rolling: expected `rolling sds K GAMMA MU`"),
    # effective_modulus is no pair_coeff key: E* alone gives no G* for the tangential spring (docs/lammps.md).
    ("friction with effective_modulus", {"coeffs": "pair_coeff * * effective_modulus 38.6e9 tangential mindlin 0 0.3"},
     r"pair_coeff \* \*: effective_modulus: unknown key \(expected one of: young, poisson, "),
    ("twisting without tangential", {"coeffs": "pair_coeff * * twisting marshall"},
     r"pair_coeff \* \*: twisting: needs `tangential mindlin \.\.\.`"),
    ("unlike types with different friction keywords", {"coeffs": "pair_coeff 1 1 tangential mindlin 0 0.3",
                                                        "coeffs2": "pair_coeff 2 2 tangential mindlin 0 0.5"},
     r"no pair_coeff 1 2, and types 1 and 2 do not mix: tangential: the two types give different tangential"),
    ("friction after the first run", {"coeffs": "pair_coeff * * damping 0.1",
                                      "between": "run 1",
                                      "coeffs2": "pair_coeff * * damping 0.1 tangential mindlin 0 0.3"},
     r"pair_coeff \* \*: friction keywords after the first run without them"),
]

FIRST = "pair_coeff 1 1 yield_strength 500e6 damping 0.35"
WARNINGS = [
    # name, -var overrides of in.errors, regex of the one WARNING line (None: no warning)
    ("one pair_coeff per pair", {"coeffs": FIRST, "coeffs2": "pair_coeff 2 * damping 0.35"}, None),
    ("the same keys again", {"coeffs": FIRST, "coeffs2": "pair_coeff * * damping 0.2 yield_strength 400e6"}, None),
    # The pair 1 2 given (by `2 *`) wins: types that would not mix run.
    ("an explicit pair_coeff 1 2", {"coeffs": "pair_coeff 1 1 a0 0.3e-9", "coeffs2": "pair_coeff 2 * a0 0.4e-9"}, None),
    ("keys dropped", {"coeffs": FIRST, "coeffs2": "pair_coeff * * damping 0.1"},
     r"pair_coeff \* \*: replaces the earlier pair_coeff of types 1 1; the keys it omits are reset to their "
     r"defaults: yield_strength \("),
    ("keys dropped, several pairs", {"coeffs": "pair_coeff * * yield_strength 500e6 damping 0.35",
                                     "coeffs2": "pair_coeff 1 * young 70e9"},
     r"pair_coeff 1 \*: replaces the earlier pair_coeff of types 1 1, 1 2; the keys it omits are reset to their "
     r"defaults: yield_strength, damping \("),
    ("friction keywords dropped", {"coeffs": "pair_coeff * * damping 0.1 tangential mindlin 0 0.3 twisting marshall",
                                   "coeffs2": "pair_coeff * * damping 0.1"},
     r"pair_coeff \* \*: replaces the earlier pair_coeff of types 1 1, 1 2, 2 2; the keys it omits are reset to "
     r"their defaults: tangential, twisting \("),
    ("fix wall/gran beside the pair style", {"walls": "fix floor all wall/gran hertz/history 1e5 NULL 0 NULL 0.5 0 "
                                                       "zplane -4e-6 NULL"},
     r"pair microimpact: fix wall/gran computes LAMMPS's own granular physics at the wall, not this contact law: "
     r"use fix wall/microimpact"),
    ("fix wall/microimpact beside the pair style", {"walls": "fix floor all wall/microimpact zplane -4e-6 NULL"}, None),
    ("unlike types with the same friction keywords", {"coeffs": "pair_coeff 1 1 tangential mindlin 0 0.3",
                                                       "coeffs2": "pair_coeff 2 2 tangential mindlin 0 0.3"}, None),
    ("friction keywords again", {"coeffs": "pair_coeff * * tangential mindlin 0 0.3 damping 0.1",
                                 "coeffs2": "pair_coeff * * damping 0.2 tangential mindlin 0.1 0.5"}, None),
]


def check_warning(lmp, script, work, name, overrides, regex):
    r = run(lmp, script, work, overrides)
    ours = ("WARNING: pair_coeff", "WARNING: pair microimpact")
    warnings = [line for line in (r.stdout + r.stderr).splitlines() if line.startswith(ours)]
    ran = r.returncode == 0 and "RESULT ran" in r.stdout
    ok = ran and (not warnings if regex is None else len(warnings) == 1 and re.search(regex, warnings[0]))
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {warnings if warnings else '(no warning)'}{'' if ran else ' (did not run)'}")
    if not ok:
        print(how_it_ended(r))
    return bool(ok)


def run(lmp, script, work, overrides, env=None):
    cmd = [lmp, "-in", script, "-log", "none", "-echo", "none", "-nocite"]
    for k, v in overrides.items():
        cmd += ["-var", k, v]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=work, env=env)


def how_it_ended(r, tail=1500):
    """A failed run's exit status (a signal by name) and the tails of its stdout and stderr:
    an empty stdout alone does not tell a refused input from a process killed before it flushed."""
    status = f"exit status {r.returncode}"
    if r.returncode < 0:
        status += f" (killed by signal {-r.returncode}: {signal.strsignal(-r.returncode)})"
    streams = [f"  -- {name}: {len(text)} characters{f', the last {tail}' if len(text) > tail else ''} --\n"
               f"{text[-tail:]}" for name, text in (("stdout", r.stdout), ("stderr", r.stderr))]
    return "\n".join([f"  {status}"] + streams)


def check_inputs(lmp, script, work, cases, warnings=(), good_input=True):
    """The good input runs (unless good_input is False), each case of `cases` stops with its
    ERROR line, each of `warnings` runs with its one WARNING (or none); prints one line per
    input, returns the exit status."""
    os.makedirs(work, exist_ok=True)
    failures = 0
    good = run(lmp, script, work, {}) if good_input else None
    if good is not None and (good.returncode != 0 or "RESULT ran" not in good.stdout):
        print(f"FAIL the good input does not run:\n{how_it_ended(good, 3000)}")
        failures += 1
    for name, overrides, regex in cases:
        r = run(lmp, script, work, overrides)
        errors = [line for line in (r.stdout + r.stderr).splitlines() if line.startswith("ERROR")]
        ok = r.returncode != 0 and len(errors) >= 1 and re.search(regex, errors[0]) is not None
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {errors[0] if errors else '(no ERROR line)'}")
        if not ok:
            print(how_it_ended(r))
    for name, overrides, regex in warnings:
        failures += not check_warning(lmp, script, work, name, overrides, regex)
    print(f"{len(cases) + len(warnings) + good_input - failures} passed, {failures} failed")
    return 1 if failures else 0


def main():
    """PART/PARTS (default 1/1) takes every PARTS-th input from the PART-th: one LAMMPS start costs
    up to 10 s on a bare machine (Open MPI's start), so the parts keep each test short."""
    lmp, script, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    part, parts = (int(k) for k in (sys.argv[4] if len(sys.argv) > 4 else "1/1").split("/"))
    return check_inputs(lmp, script, work, CASES[part - 1::parts], WARNINGS[part - 1::parts], part == 1)


if __name__ == "__main__":
    sys.exit(main())
