#!/usr/bin/env python3
"""A case file whose path holds a quote, a backslash and a tab: `run --json` and `thresholds
--json` are still JSON, and their provenance names the path byte for byte.

    check_json_path.py MICROIMPACT CASE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

mi, case, work = sys.argv[1:4]
folder = os.path.join(work, 'we"ird\\dir\tname')
os.makedirs(folder, exist_ok=True)
path = os.path.join(folder, "case.toml")
shutil.copyfile(case, path)
for args in (["run", path, "--v0", "1", "--json"], ["thresholds", path, "--json"]):
    p = subprocess.run([mi, *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{args[0]}: exit status {p.returncode}\n{p.stderr}")
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        sys.exit(f"{args[0]} --json is not JSON: {e}\n{p.stdout[:400]}")
    if doc["provenance"]["case"] != path:
        sys.exit(f"{args[0]}: provenance case {doc['provenance']['case']!r}, expected {path!r}")
print("both reports parse; the path reads back as given")
