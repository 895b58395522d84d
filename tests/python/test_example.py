"""examples/fig3b.py runs, draws fig. 3b with matplotlib, and its numbers are those of
docs/figures/ (`microimpact reproduce`) bit for bit; without matplotlib it prints them."""
import os
import subprocess
import sys

import numpy as np

from conftest import SOURCE, csv_table

EXAMPLE = SOURCE / "examples" / "fig3b.py"
FIGURES = SOURCE / "docs" / "figures"


def run_example(out, *python_args):
    done = subprocess.run([sys.executable, *python_args, str(EXAMPLE), "--out", str(out)], capture_output=True,
                          text=True, env=os.environ)
    assert done.returncode == 0, done.stderr
    return done.stdout


def assert_same_numbers(ours, committed):
    _, header, columns = csv_table(ours.read_text())
    _, committed_header, committed_columns = csv_table(committed.read_text())
    assert header == committed_header
    for name, a, b in zip(header, columns, committed_columns):
        if name in ("case", "kind", "from", "to", "coincides_with_yield"):
            assert a == b, name
        else:
            assert np.array([float(x) if x else np.nan for x in a]).tobytes() == \
                   np.array([float(x) if x else np.nan for x in b]).tobytes(), name


def test_the_example_draws_fig3b_with_the_committed_numbers(scratch):
    out = run_example(scratch)
    assert (scratch / "fig3b.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert_same_numbers(scratch / "fig3b.csv", FIGURES / "fig3b.csv")
    assert_same_numbers(scratch / "fig3b.marks.csv", FIGURES / "fig3b.marks.csv")
    assert "cor_pf500_d015: v_Y = 0.1399 m/s" in out
    assert sorted(p.name for p in scratch.iterdir()) == ["fig3b.csv", "fig3b.marks.csv", "fig3b.png"]


def test_without_matplotlib_the_example_prints_the_numbers(scratch):
    # A Python in which `import matplotlib` fails, as where it is not installed.
    hide = "import sys, runpy; sys.modules['matplotlib'] = None; sys.argv = sys.argv[1:]; " \
           "runpy.run_path(sys.argv[0], run_name='__main__')"
    out = run_example(scratch, "-c", hide)
    assert "matplotlib is not installed" in out and "v0[m/s],cor_pf500_d000[-]" in out
    assert sorted(p.name for p in scratch.iterdir()) == ["fig3b.csv", "fig3b.marks.csv"]
    assert_same_numbers(scratch / "fig3b.csv", FIGURES / "fig3b.csv")
