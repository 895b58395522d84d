#!/usr/bin/env python3
"""The kernels hold only the rules they throw (label structure; issue 21). A DEM engine links the
kernels alone, so a rule that only a layer above throws (the scheme's options, the velocity grid,
the pre-run checks: the core's RunRule) lives in that layer, with its words. Fails when an
enumerator of the kernels' Rule is thrown by no source of cpp/kernels/src (parameter_error.cpp,
which words them, aside), or when the code of cpp/kernels or lammps/src names a rule of the core's RunRule.

    check_rules.py ROOT
"""
import re
import sys
from pathlib import Path

KERNEL_RULES = "cpp/kernels/include/microimpact/kernels/parameter_error.hpp"
CORE_RULES = "cpp/core/include/microimpact/core/run_error.hpp"
root = Path(sys.argv[1]).resolve()
problems = []


def enumerators(path, name):
    """The enumerators of `enum class NAME` in the file, in order ([] if it has none)."""
    text = (root / path).read_text(encoding="utf-8") if (root / path).exists() else ""
    body = re.search(r"enum\s+class\s+" + name + r"\s*\{(.*?)\};", text, re.S)
    if not body:
        problems.append(f"{path}: no enum class {name}")
        return []
    return re.findall(r"^\s*(\w+)\s*[,=}]?", re.sub(r"//[^\n]*", "", body.group(1)), re.M)


def sources(folder):
    return sorted(p for p in (root / folder).rglob("*") if p.suffix in (".cpp", ".hpp", ".h"))


kernel_rules = enumerators(KERNEL_RULES, "Rule")
core_rules = enumerators(CORE_RULES, "RunRule")
thrown = set()
for path in sources("cpp/kernels/src"):
    if path.name != "parameter_error.cpp":
        for statement in re.findall(r"throw\s+ParameterError\([^;]*;", path.read_text(encoding="utf-8")):
            thrown.update(re.findall(r"\bRule::(\w+)", statement))
for rule in kernel_rules:
    if rule not in thrown:
        problems.append(f"{KERNEL_RULES}: Rule::{rule} is thrown by no source of cpp/kernels/src: "
                        f"a rule of a layer above belongs there (the core's: RunRule in {CORE_RULES})")
core_name = re.compile(r"\bRunRule\b|\bRule::(?:" + "|".join(core_rules or ["(?!)"]) + r")\b")
for path in sources("cpp/kernels") + sources("lammps/src"):
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if core_name.search(line.split("//", 1)[0]):  # code, not a comment that points to the core
            problems.append(f"{path.relative_to(root)}:{number}: a rule of the core in the kernels: {line.strip()}")
print("\n".join(problems) if problems else
      f"the kernels throw each of their {len(kernel_rules)} rules and name none of the core's {len(core_rules)}")
sys.exit(1 if problems else 0)
