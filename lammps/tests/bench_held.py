#!/usr/bin/env python3
"""The polydisperse benchmark compares like with like (docs/lammps.md, "Performance"):
bench.sh's packing (SYSTEMS=poly, a small one, one repeat) keeps every contact it starts with
to its last step with every pair style, on 1 and 2 ranks, so each style computes the same
contacts at every step. A benchmark, not a timed test: the speeds are not checked.

    bench_held.py BENCH_SH LMP_MICROIMPACT
"""
import os
import subprocess
import sys

N, STEPS = 300, 200


def main():
    bench, lmp = sys.argv[1], sys.argv[2]
    build = os.path.dirname(os.path.dirname(os.path.abspath(lmp)))  # bench.sh's BUILD_DIR/lammps/lmp_microimpact
    env = dict(os.environ, SYSTEMS="poly", REPEAT="1", NPOLY=str(N), POLY_STEPS=str(STEPS))
    out = subprocess.run(["bash", bench, build], env=env, capture_output=True, text=True)
    if out.returncode != 0:
        print(f"FAIL bench.sh exit {out.returncode}:\n{out.stdout}\n{out.stderr[-2000:]}")
        return 1
    print(out.stdout)
    rows = [line.split() for line in out.stdout.splitlines() if line.startswith("poly ")]
    if any(len(r) < 8 for r in rows):
        print("FAIL bench.sh does not give the contacts at the first and the last step")
        return 1
    counts = {(r[1], r[2]): (r[5], r[6]) for r in rows}
    if len(counts) != 8:  # 4 styles on 1 and 2 ranks
        print(f"FAIL expected 8 rows (4 styles, 1 and 2 ranks), got {len(counts)}")
        return 1
    bad = {k: v for k, v in counts.items() if v[0] != v[1]}
    for (style, np), (c0, c) in sorted(bad.items()):
        print(f"FAIL {style} on {np} ranks: {c0} contacts at the first step, {c} at the last")
    first = {float(c0) for c0, _ in counts.values()}
    if len(first) != 1 or min(first) < N - 1:
        print(f"FAIL contacts at the first step {sorted(first)}: not the packing's {N - 1} with every style")
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
