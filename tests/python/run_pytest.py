#!/usr/bin/env python3
"""Run one pytest file of tests/python for CTest: exit 77 (CTest's SKIP_RETURN_CODE) when
pytest, numpy or the module cannot be imported, so that a missing piece is never a PASS.

    run_pytest.py tests/python/test_X.py     (PYTHONPATH=<build>/python, as CTest sets it)
"""
import sys

missing = []
for module in ("pytest", "numpy", "microimpact"):
    try:
        __import__(module)
    except ImportError as e:
        missing.append(f"{module} ({e})")
if missing:
    print("SKIP: cannot import " + ", ".join(missing) + "; scripts/install-deps.sh installs them")
    sys.exit(77)

import pytest  # noqa: E402

# No cache or bytecode beside the sources: the tests write only into MICROIMPACT_SCRATCH.
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", "-W", "error::pytest.PytestUnraisableExceptionWarning",
                      *sys.argv[1:]]))
