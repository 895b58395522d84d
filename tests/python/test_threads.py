"""Python threads: sweeps and impacts release the GIL, run at the same time, and give the same
numbers as one at a time."""
import threading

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
    # Each sweep reports its progress while it runs (a few times a second). Had a sweep held
    # the GIL, the other thread could not have started its own before the first ended, and
    # the events would come in two blocks; with the GIL released they interleave.
    first_of_1, last_of_0 = events.index(1), len(events) - 1 - events[::-1].index(0)
    assert first_of_1 < last_of_0, events


def test_the_same_case_in_two_threads():
    case = microimpact.Case.from_file(CURVES[0])
    (a, b), _ = run_in_threads(lambda i, progress: case.sweep(jobs=1, progress=progress))
    assert all(a[k].tobytes() == b[k].tobytes() for k in a)
    reports, _ = run_in_threads(lambda i, progress: case.run(1.0))
    assert reports[0] == reports[1]
    found, _ = run_in_threads(lambda i, progress: case.thresholds(jobs=1, progress=progress))
    assert found[0] == found[1]
