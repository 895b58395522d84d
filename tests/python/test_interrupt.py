"""Ctrl-C: SIGINT to a Python process in the middle of a long sweep, threshold search or scatter raises
KeyboardInterrupt once the impacts under way have finished; the work does not run on to its
end, and the module goes on working."""
import signal
import subprocess
import sys
import textwrap

import pytest

from conftest import CASES

# Work that no machine finishes before the signal lands: the finest grid a case allows (minutes
# of impacts, about 1e3 times the latency of a stop), or 12000 scatter samples of the paper's
# grid of 120 velocities each (as many impacts, and a threshold search per sample). The signal is
# sent on the work's first progress call, never after a delay.
POINTS = 1_000_000
SAMPLES = 12000
CHILD = textwrap.dedent(f"""
    import sys
    import threading
    import time
    import microimpact

    what, callback, mode = sys.argv[2:5]
    case = microimpact.Case.from_file(sys.argv[1])
    if what == "scatter":     # as many samples, each a curve of the paper's grid and its thresholds
        work = lambda **kw: case.scatter({{"damping": ("uniform", 0.3, 0.4)}}, {SAMPLES}, 1, **kw)
    else:
        work = getattr(case.replace(n_points={POINTS}), what)
    seen = {{}}
    if callback == "python":   # Python code runs in the callback, where the signal shows too
        def progress(done, total):
            seen[done] = total
    else:                       # no Python code runs in it: only the module's own check sees the signal
        progress = seen.__setitem__

    def announce():             # another thread: Python runs signal handlers on the main thread only
        while not seen:
            time.sleep(0.01)
        print("running", flush=True)

    threading.Thread(target=announce, daemon=True).start()
    try:
        work(jobs=2, progress=progress)
        print("finished after", max(seen), flush=True)
    except KeyboardInterrupt:
        print("interrupted after", max(seen), flush=True)
        if mode == "uncaught":
            raise
        small = microimpact.Case(v_min=0.1, v_max=1.0, n_points=5).sweep()
        print("then a sweep of", len(small["cor"]), "impacts")
""")


def interrupt(what, callback, mode):
    """Start the child, send SIGINT once its work is running; its exit status and lines."""
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(CASES / "cor_pf500_d035.toml"), what, callback, mode],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = child.stdout.readline()
    assert first == "running\n", first + child.stderr.read()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=600)
    return child.returncode, out.splitlines(), err


def assert_stopped_before_the_end(lines, what):
    assert lines[0].startswith("interrupted after "), f"not interrupted: {lines}"
    total = SAMPLES if what == "scatter" else POINTS
    assert int(lines[0].split()[2]) < total, f"the work ran to its end: {lines}"


@pytest.mark.parametrize("what", ["sweep", "thresholds", "scatter"])
@pytest.mark.parametrize("callback", ["c", "python"])
def test_ctrl_c_stops_the_work_and_the_module_goes_on(what, callback):
    rc, lines, err = interrupt(what, callback, "caught")
    assert rc == 0, err
    assert_stopped_before_the_end(lines, what)
    assert lines[-1] == "then a sweep of 5 impacts"


def test_an_uncaught_ctrl_c_ends_python_as_ctrl_c_does():
    rc, lines, err = interrupt("sweep", "c", "uncaught")
    assert rc == -signal.SIGINT and "KeyboardInterrupt" in err, (rc, lines, err)
    assert_stopped_before_the_end(lines, "sweep")
