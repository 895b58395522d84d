#!/usr/bin/env python3
"""Helpers that were written several times are defined once (label structure): a definition of
one of them in a second file of cpp/ (or of its old name) fails, naming where each one is.

    check_helpers.py ROOT
"""
import re
import sys
from pathlib import Path

# name -> the layer that holds it (the lowest that needs it), and old names that must not return.
HELPERS = {
    "shortest": ("cpp/kernels/", ()),   # numbers in messages: the shortest text that reads back
    "got": ("cpp/kernels/", ()),        # " (got VALUE)", the end of every layer's words for a rule
    "json_string": ("cpp/io/", ("json_quoted",)),  # a JSON string literal
    "finite": ("cpp/core/", ()),        # |x| <= DBL_MAX, also under -ffinite-math-only
    "csv_real": ("cpp/io/", ("field",)),  # a real as a CSV field: empty where undefined or not finite
    "json_bool": ("cpp/io/", ("boolean",)),  # a flag as JSON: true or false
}
root = Path(sys.argv[1]).resolve()
problems = []
sources = sorted(p for p in (root / "cpp").rglob("*") if p.suffix in (".cpp", ".hpp"))
for name, (layer, aliases) in HELPERS.items():
    for spelling in (name, *aliases):
        definition = re.compile(r"^[ \t]*(?:inline\s+)?[\w:<>]+\s+" + spelling + r"\([^;]*\)\s*\{", re.M)
        found = [f"{p.relative_to(root)}:{text.count(chr(10), 0, m.start()) + 1}"
                 for p in sources for text in [p.read_text(encoding="utf-8")] for m in definition.finditer(text)]
        if spelling != name and found:
            problems.append(f"{spelling}, the old name of {name}, is defined again: {', '.join(found)}")
        elif spelling == name and (len({f.split(":")[0] for f in found}) != 1 or not found[0].startswith(layer)):
            problems.append(f"{name} must be defined in one file of {layer} (overloads beside each other): "
                            f"defined at {', '.join(found) or 'nowhere'}")
print("\n".join(problems) if problems else f"{', '.join(HELPERS)}: each defined once")
sys.exit(1 if problems else 0)
