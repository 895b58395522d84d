#!/usr/bin/env python3
"""Bad arguments to fix wall/microimpact stop LAMMPS with one ERROR line that names the argument
or key at fault and why; the good input runs (docs/lammps.md, "Walls").

    wall_errors.py LMP_MICROIMPACT in.wall_errors WORKDIR
"""
import os
import sys

from lammps_errors import check_inputs

FIX = r"fix wall wall/microimpact: "
CASES = [
    # name, -var overrides of in.wall_errors, regex of the ERROR line
    ("no walls given", {"wall": "zplane"}, FIX + r"expected `fix ID group wall/microimpact xplane\|yplane\|zplane lo hi"),
    ("unknown wall style", {"wall": "zcylinder 1e-6 NULL"}, FIX + r"wall style zcylinder: expected `fix ID group"),
    ("a position that is not a number", {"wall": "zplane 0nm NULL"}, FIX + r"lo: expected a position or NULL, got '0nm'"),
    ("both walls NULL", {"wall": "zplane NULL NULL"}, FIX + r"lo and hi are both NULL: no wall"),
    ("lo above hi", {"wall": "zplane 2e-6 1e-6"}, FIX + r"lo 2e-6 must be below hi 1e-6"),
    ("periodic in the wall's axis", {"boundary": "f f p"}, FIX + r"the box is periodic in z"),
    ("unknown key", {"wall": "zplane 0 NULL youngs 75e9"}, FIX + r"youngs: unknown key \(expected one of: young, "),
    ("value out of range", {"wall": "zplane 0 NULL damping 3"}, FIX + r"damping: must be <= 2"),
    ("a body key", {"wall": "zplane 0 NULL radius 1e-6"}, FIX + r"radius: not a pair_coeff key: radii and masses are the atoms'"),
    ("key without value", {"wall": "zplane 0 NULL damping"}, FIX + r"damping: no value"),
    ("bad damping velocity", {"wall": "zplane 0 NULL damping_velocity full"},
     FIX + r"damping_velocity full: expected half-step or predictor"),
    ("damping velocity given twice", {"wall": "zplane 0 NULL damping_velocity predictor damping_velocity half-step"},
     FIX + r"damping_velocity: given twice"),
    ("units lj", {"units": "lj"}, FIX + r"units lj: the contact law is written in SI units"),
    ("atom beyond the wall", {"wall": "zplane 1e-6 NULL"}, FIX + r"atom 1: its centre is beyond the wall at z = 1e-06"),
    ("adhesion overlap", {"wall": "zplane 0 NULL adhesion_force 1e-2"}, FIX + r"atom 1: adhesion_force: .*R/2"),
    # The friction keywords, pair_coeff's words and rules (friction_coeffs.hpp).
    ("friction out of range", {"wall": "zplane 0 NULL tangential mindlin 0 11"},
     FIX + r"friction: must be in \[0, 10\]: .* \(got 11\)"),
    ("a wrong tangential model", {"wall": "zplane 0 NULL tangential linear 0 0.3"},
     FIX + r"tangential: expected `tangential mindlin DAMPING MU \[adhesion on\|off\]`"),
    ("rolling without its friction", {"wall": "zplane 0 NULL rolling sds 1 0"}, FIX + r"rolling: expected `rolling sds K GAMMA MU`"),
    ("twisting without tangential", {"wall": "zplane 0 NULL twisting marshall"},
     FIX + r"twisting: needs `tangential mindlin ...`: Marshall's twisting constants are the tangential ones"),
]


def main():
    lmp, script, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    return check_inputs(lmp, script, work, CASES)


if __name__ == "__main__":
    sys.exit(main())
