"""The installed Python package, imported from the prefix: its report of one impact must be
the installed program's (`microimpact run --json`), key for key and bit for bit.

    python_consumer.py CASE EXPECTED_JSON SITE     (PYTHONPATH=SITE, run_install_test.cmake)
"""
import json
import struct
import sys

import microimpact

case_path, expected_path, site = sys.argv[1:4]
if not microimpact.__file__.startswith(site):
    sys.exit(f"microimpact imported from {microimpact.__file__}, not from the prefix {site}")
expected = json.load(open(expected_path))
report = microimpact.Case.from_file(case_path).run(1.0)


def same(a, b):
    if isinstance(b, float) or isinstance(a, float):
        return a is not None and b is not None and struct.pack("<d", a) == struct.pack("<d", b)
    return a == b


differ = [k for k in expected if k != "provenance" and not same(report[k], expected[k])]
if list(report) != list(expected) or differ:
    sys.exit(f"the installed package differs from microimpact run --json: keys {list(report)}, values {differ}")
print(f"{microimpact.__file__}: outcome {report.outcome}, COR {report.cor!r}, {report.steps} steps, as microimpact run")
