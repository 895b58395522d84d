"""Ctrl-C: SIGINT to a Python process in the middle of a long sweep or threshold search raises
KeyboardInterrupt once the impacts under way have finished; no new impact starts, and the
module goes on working."""
import os
import signal
import subprocess
import sys
import textwrap

import pytest

from conftest import CASES

# A long sweep: the paper's curve on a grid ten times as fine.
CHILD = textwrap.dedent("""
    import sys
    import microimpact

    case = microimpact.Case.from_file(sys.argv[1]).replace(n_points=12000)
    seen = []

    def progress(done, total):
        seen.append(done)
        if len(seen) == 2:            # running: the parent may interrupt now
            print("running", flush=True)

    try:
        getattr(case, sys.argv[2])(jobs=2, progress=progress)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted after", seen[-1], "of 12000 impacts", flush=True)
        if sys.argv[3] == "uncaught":
            raise
        small = microimpact.Case(v_min=0.1, v_max=1.0, n_points=5).sweep()
        print("then a sweep of", len(small["cor"]), "impacts")
""")


def interrupt(what, mode):
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(CASES / "cor_pf500_d035.toml"), what, mode],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ)
    assert child.stdout.readline() == "running\n"
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=600)
    return child.returncode, out, err


@pytest.mark.parametrize("what", ["sweep", "thresholds"])
def test_ctrl_c_stops_the_work_and_the_module_goes_on(what):
    rc, out, err = interrupt(what, "caught")
    assert rc == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("interrupted after ") and "finished" not in out, out
    assert int(lines[0].split()[2]) < 12000
    assert lines[1] == "then a sweep of 5 impacts"


def test_an_uncaught_ctrl_c_ends_python_as_ctrl_c_does():
    rc, out, err = interrupt("sweep", "uncaught")
    assert rc == -signal.SIGINT and "KeyboardInterrupt" in err, (rc, out, err)
