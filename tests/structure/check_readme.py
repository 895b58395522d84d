#!/usr/bin/env python3
"""The README is a front page (label structure): at most 10240 bytes (the reference lives in
docs/), and every relative link of README.md and docs/*.md resolves to a file or folder of the
repository (a #fragment is not checked), and no page holds a placeholder left for a number
to be filled in (`@NAME@`, as a merge once left "@ERRN@ bad inputs" in docs/lammps.md).

    check_readme.py ROOT
"""
import re
import sys
from pathlib import Path

LIMIT = 10240
root = Path(sys.argv[1]).resolve()
LINK = re.compile(r"\]\(([^)\s]+)\)")
PLACEHOLDER = re.compile(r"@[A-Z][A-Z0-9_]*@")
problems = []
size = (root / "README.md").stat().st_size
if size > LIMIT:
    problems.append(f"README.md: {size} bytes, more than {LIMIT}: move reference material to docs/")
for page in [root / "README.md", *sorted((root / "docs").glob("*.md"))]:
    in_code = False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        if line.lstrip().startswith("```"):
            in_code = not in_code
        for mark in PLACEHOLDER.findall(line):
            problems.append(f"{page.relative_to(root)}:{number}: placeholder {mark}, never filled in")
        if in_code:
            continue
        for target in LINK.findall(line):
            if re.match(r"[a-z]+:", target) or target.startswith("#"):
                continue  # https:, mailto:, a section of the same page
            path = target.split("#")[0]
            if not (page.parent / path).exists():
                problems.append(f"{page.relative_to(root)}:{number}: link to {target}, which does not exist")
print("\n".join(problems) if problems else f"README.md: {size} bytes; every relative link resolves")
sys.exit(1 if problems else 0)
