"""microimpact.reproduce: the numbers of `microimpact reproduce --no-figures` bit for bit (every
curve's columns and thresholds, every trajectory's steps), and its refusals of a cases directory
with the command line's words."""
import csv
import warnings

import numpy as np
import pytest

import microimpact
from conftest import CASES, COR_CASES, GUARDS, TRAJ_CASES, bits, cli, cli_lines


def table(path):
    """The rows of a CSV table of the command line, its # provenance lines left out."""
    return list(csv.DictReader(line for line in path.read_text().splitlines() if not line.startswith("#")))


def real(text):
    return float("nan") if text == "" else float(text)  # 17 digits: the double itself


def header(column):
    unit = microimpact.COLUMNS[column]
    return f"{column}[{unit}]" if unit else column


def same_bits(values, texts):
    return [bits(float(x)) for x in values] == [bits(real(t)) for t in texts]


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce") / "out"
    cli("reproduce", "--no-figures", "--cases", CASES, "--out", out, "--jobs", "2")
    return microimpact.reproduce(CASES, jobs=2, progress=False), out


def test_every_curve_is_the_command_lines_bit_for_bit(both):
    found, out = both
    assert list(found.curves) == [p.stem for p in COR_CASES]
    for name, curve in found.curves.items():
        rows = table(out / "curves" / f"{name}.csv")
        assert len(curve.v0) == len(rows), name
        for column in ("v0", "cor", "h_U", "E_out"):
            assert same_bits(curve[column], [r[header(column)] for r in rows]), (name, column)
        assert list(curve.outcome) == [r["outcome"] for r in rows], name
        assert curve.attrs["case"].path == str(CASES / f"{name}.toml")


def test_every_threshold_is_the_command_lines(both):
    found, out = both
    assert list(found.thresholds) == [p.stem for p in COR_CASES]
    for name, th in found.thresholds.items():
        rows = table(out / "curves" / f"{name}.thresholds.csv")
        assert same_bits([np.nan if th.yield_velocity is None else th.yield_velocity], [rows[0]["v0[m/s]"]]), name
        sticking = [r for r in rows if r["kind"] == "sticking"]
        assert same_bits(th.sticking_velocities, [r["v0[m/s]"] for r in sticking]), name
        assert [(s.below, s.above, s.coincides_with_yield) for s in th.sticking] == \
            [(r["from"], r["to"], r["coincides_with_yield"] == "1") for r in sticking], name
        assert th.provenance["command"] == "reproduce"


def test_every_trajectory_is_the_command_lines_step_for_step(both):
    found, out = both
    assert list(found.trajectories) == [p.stem for p in TRAJ_CASES]
    for name, impact in found.trajectories.items():
        rows = table(out / "trajectories" / f"{name}.trace.csv")
        for column, unit in (("t", "s"), ("h", "m"), ("v", "m/s"), ("F", "N")):
            assert same_bits(impact.trace[column], [r[f"{column}[{unit}]"] for r in rows]), (name, column)
        assert list(impact.trace["branch"]) == [r["branch"] for r in rows], name
        assert same_bits([impact.cor], [table(out / "trajectories" / f"{name}.csv")[0][header("cor")]]), name


@pytest.mark.parametrize("make", [lambda tmp: tmp / "missing", lambda tmp: tmp], ids=["missing", "empty"])
def test_a_bad_cases_directory_is_refused_with_the_command_lines_words(tmp_path, make):
    cases = make(tmp_path)
    done = cli("reproduce", "--no-figures", "--cases", cases, "--out", tmp_path / "out", expect=2)
    with pytest.raises(ValueError) as refused:
        microimpact.reproduce(cases)
    assert [str(refused.value)] == cli_lines(done.stderr, "error")
    assert not (tmp_path / "out").exists()


def test_a_failed_curve_fails_with_the_command_lines_words(tmp_path):
    (tmp_path / "cor_no_tail.toml").write_text((GUARDS / "no_tail.toml").read_text())
    done = cli("reproduce", "--no-figures", "--cases", tmp_path, "--out", tmp_path / "out", expect=3)
    with pytest.warns(microimpact.NumericalFailureWarning):
        with pytest.raises(microimpact.NumericalFailure) as refused:
            microimpact.reproduce(tmp_path)
    assert [str(refused.value)] == cli_lines(done.stderr, "error")


@pytest.mark.parametrize("lines, expect, raised", [("tail_eps = 1\nv0 = 0.015\n", 3, microimpact.NumericalFailure),
                                                  ("max_steps = 1500\nv0 = 1\n", 1, RuntimeError)],
                         ids=["failed", "unfinished"])
def test_a_stopped_trajectory_fails_with_the_command_lines_words(tmp_path, lines, expect, raised):
    """A trajectory is one impact: failed or unfinished it is no result (study trajectory_stop)."""
    (tmp_path / "traj_stopped.toml").write_text(lines)
    done = cli("reproduce", "--no-figures", "--cases", tmp_path, "--out", tmp_path / "out", expect=expect)
    assert not (tmp_path / "out").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the impact's own warning, as run gives it
        with pytest.raises(raised) as refused:
            microimpact.reproduce(tmp_path)
    assert [str(refused.value)] == cli_lines(done.stderr, "error")


def test_the_progress_counts_the_cases_done(tmp_path):
    for path in (COR_CASES[0], TRAJ_CASES[0]):
        (tmp_path / path.name).write_text(path.read_text())
    calls = []
    found = microimpact.reproduce(tmp_path, progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (2, 2) and all(total == 2 for _, total in calls)
    assert list(found.curves) == [COR_CASES[0].stem] and list(found.trajectories) == [TRAJ_CASES[0].stem]
