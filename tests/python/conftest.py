"""What the tests of the Python module share: the command line of the same build (MICROIMPACT),
the source tree (MICROIMPACT_SOURCE_DIR), and comparisons bit for bit. CTest sets both
variables (tests/python/CMakeLists.txt)."""
import json
import math
import os
import pathlib
import struct
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ["MICROIMPACT_SOURCE_DIR"])
CLI = os.environ["MICROIMPACT"]
CASES = SOURCE / "cases"
COR_CASES = sorted(CASES.glob("cor_*.toml"))
TRAJ_CASES = sorted(CASES.glob("traj_*.toml"))
GUARDS = SOURCE / "tests" / "guards" / "data"


def cli(*args, expect=0):
    """Run `microimpact ARGS`; its exit status must be `expect`."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == expect, f"microimpact {args}: exit {done.returncode}\n{done.stderr}"
    return done


def cli_lines(stderr, kind):
    """The texts of the command line's `microimpact: KIND: TEXT` lines on stderr."""
    prefix = f"microimpact: {kind}: "
    return [line[len(prefix):] for line in stderr.splitlines() if line.startswith(prefix)]


def cli_json(*args, expect=0):
    return json.loads(cli(*args, expect=expect).stdout)


def bits(x):
    return struct.pack("<d", x)


def same_value(a, b):
    """The same double bit for bit (NaN alike: every table writes NaN as null), or equal."""
    if isinstance(a, float) or isinstance(b, float):
        if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None:
            return False
        a, b = float(a), float(b)
        return (math.isnan(a) and math.isnan(b)) or bits(a) == bits(b)
    return a == b


def assert_same_json(value, expected, where, counts, key=""):
    """The same keys in the same order, the same values bit for bit, the keys in `counts` as
    int, other numbers as float (the case's inputs: test_run.py)."""
    if isinstance(expected, dict):
        assert list(value) == list(expected), where
        for k in expected:
            if k != "inputs":
                assert_same_json(value[k], expected[k], f"{where}.{k}", counts, k)
    elif isinstance(expected, list):
        assert len(value) == len(expected), where
        for i, (a, b) in enumerate(zip(value, expected)):
            assert_same_json(a, b, f"{where}[{i}]", counts, key)
    else:
        assert same_value(value, expected), (where, value, expected)
        if isinstance(expected, (int, float)) and not isinstance(expected, bool):
            assert isinstance(value, int if key in counts else float), where


def csv_table(text):
    """The comment lines and the columns of a CSV table of the command line (docs/formats.md)."""
    lines = text.splitlines()
    comments = [line for line in lines if line.startswith("#")]
    data = [line for line in lines if not line.startswith("#")]
    header = data[0].split(",")
    rows = [line.split(",") for line in data[1:]]
    return comments, header, [[row[i] for row in rows] for i in range(len(header))]


def csv_reals(texts):
    """A CSV column of reals as doubles; an empty field (null) is NaN."""
    return [float(t) if t else math.nan for t in texts]


def column_name(header_field):
    return header_field.split("[", 1)[0]


@pytest.fixture
def scratch(tmp_path):
    return tmp_path
