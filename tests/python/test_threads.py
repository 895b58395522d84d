"""Python threads: sweeps and impacts release the GIL, run at the same time, and give the same
numbers as one at a time."""
import threading
import time

import pytest

import microimpact
from conftest import COR_CASES

CURVES = [p for p in COR_CASES if p.stem in ("cor_pf500_d015", "cor_pf500_d035")]


def run_in_threads(work):
    """work(i) on two threads started together; their results, and the progress events of both
    in the order they happened."""
    events, results, errors = [], [None, None], []
    start = threading.Barrier(2)

    def thread(i):
        try:
            start.wait()
            results[i] = work(i, lambda done, total: events.append(i))
        except BaseException as e:  # noqa: B902 - reported below
            errors.append(e)

    threads = [threading.Thread(target=thread, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results, events


def test_two_threads_sweeping_at_once_give_the_serial_results():
    cases = [microimpact.Case.from_file(p) for p in CURVES]
    serial = [case.sweep(jobs=1) for case in cases]
    together, events = run_in_threads(lambda i, progress: cases[i].sweep(jobs=1, progress=progress))
    for alone, parallel in zip(serial, together):
        assert all(alone[k].tobytes() == parallel[k].tobytes() for k in alone)
    assert set(events) == {0, 1}


def sized_to_last(call, seconds):
    """call(k) for k = 1, 2, 4, ... until one lasts `seconds`: that k. The work adapts to the
    machine's speed, so the test below holds on a fast machine as on a slow one."""
    k = 1
    while True:
        begin = time.perf_counter()
        call(k)
        if time.perf_counter() - begin >= seconds:
            return k
        k *= 2


@pytest.mark.filterwarnings("ignore::microimpact.MicroimpactWarning")
@pytest.mark.parametrize("work", ["sweep", "thresholds", "run", "scatter"])
def test_python_threads_run_while_the_module_works(work):
    """Another Python thread keeps running during a sweep, a threshold search, one long
    impact and a scatter: the GIL is released. (Were it held, the other thread, waking every 10 ms, could not
    take it back before the call returned, and would tick at most once during it.) Each call is
    sized to last at least 0.5 s here (50 ticks when the GIL is free), however fast the machine."""
    case = microimpact.Case.from_file(CURVES[0])
    calls = {"sweep": lambda k: case.replace(n_points=50 * k).sweep(jobs=1, progress=False),
             "thresholds": lambda k: case.replace(n_points=50 * k).thresholds(jobs=1, progress=False),
             "run": lambda k: case.replace(n_hertz=250_000 * k).run(1.0),
             "scatter": lambda k: case.replace(n_points=50).scatter({"damping": ("uniform", 0.1, 0.2)}, k, 1,
                                                                    jobs=1, progress=False)}
    k = sized_to_last(calls[work], 0.5)
    ticks, done = [], threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        time.sleep(0.05)
        before = len(ticks)
        calls[work](k)
        during = len(ticks) - before
    finally:
        done.set()
        ticker.join()
    assert during >= 5, f"the other thread ticked {during} times during the call"


def test_the_same_case_in_two_threads():
    case = microimpact.Case.from_file(CURVES[0])
    (a, b), _ = run_in_threads(lambda i, progress: case.sweep(jobs=1, progress=progress))
    assert all(a[k].tobytes() == b[k].tobytes() for k in a)
    reports, _ = run_in_threads(lambda i, progress: case.run(1.0))
    assert reports[0] == reports[1]
    found, _ = run_in_threads(lambda i, progress: case.thresholds(jobs=1, progress=progress))
    assert found[0] == found[1]
    scattered, _ = run_in_threads(lambda i, progress: case.scatter({"damping": ("uniform", 0.1, 0.2)}, 4, 1, jobs=1,
                                                                    progress=progress))
    assert scattered[0] == scattered[1] and scattered[0] == case.scatter({"damping": ("uniform", 0.1, 0.2)}, 4, 1)
