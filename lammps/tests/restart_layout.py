#!/usr/bin/env python3
"""Restart files of pair_style microimpact across history layouts (docs/lammps.md, "Restart
files"): a file this build writes mid-contact is read and runs on with its contact; a file of
a build before layout 2 (cases/layout1_contact.restart, the same input written by such a
build), whose contact histories lack the per-contact material slots, stops with one ERROR.

    restart_layout.py LMP_MICROIMPACT in.restart_layout WORKDIR
"""
import os
import sys

from lammps_errors import check_inputs, run

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = [
    ("a file of layout 1 with a contact", {"restart_file": os.path.join(HERE, "cases", "layout1_contact.restart")},
     r"pair microimpact: the restart file is of layout 1, written by a build before layout 2: its contact "
     r"histories lack the slots this build keeps per contact"),
]


def main():
    lmp, script, work = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    os.makedirs(work, exist_ok=True)
    written = run(lmp, script, work, {"write": "1"})
    if written.returncode != 0:
        print(f"FAIL writing the restart file:\n{written.stdout[-2000:]}")
        return 1
    return check_inputs(lmp, script, work, CASES)


if __name__ == "__main__":
    sys.exit(main())
