"""Case.run: the report of `microimpact run --json`, key for key and bit for bit, the trace of
`run --trace`, and the command line's refusals and warnings."""
import json

import numpy as np
import pytest

import microimpact
from conftest import COR_CASES, GUARDS, TRAJ_CASES, cli, cli_json, cli_lines, csv_reals, csv_table, same_value

IMPACTS = [(path, None) for path in TRAJ_CASES] + [(path, v0) for path in COR_CASES for v0 in (0.05, 0.3, 1.0, 10.0, 50.0)]

# An impact of tests/guards/data/no_tail.toml that gains energy (validity.failed_run_exit_3).
FAILING_V0 = 0.011660562120594511

# The types of the report's values: numbers are floats (None for null) but these.
NOT_FLOATS = {"outcome": str, "yielded": bool, "steps": int, "failure": (str, type(None)), "provenance": dict}


def assert_same_report(report, expected):
    """Every key of `microimpact run --json` (in its order) with the same value, bit for bit."""
    assert list(report) == list(expected)
    for key, value in expected.items():
        if key == "provenance":
            assert_same_provenance(report[key], value)
        else:
            assert same_value(report[key], value), (key, report[key], value)
            assert isinstance(report[key], NOT_FLOATS.get(key, (float, type(None)))), key


def assert_same_provenance(provenance, expected):
    assert list(provenance) == list(expected)
    for key, value in expected.items():
        if key == "inputs":
            assert list(provenance[key]) == list(value)
            assert all(same_value(provenance[key][k], v) for k, v in value.items()), key
        else:
            assert provenance[key] == value, key


@pytest.mark.parametrize("path, v0", IMPACTS, ids=lambda x: getattr(x, "stem", str(x)))
def test_every_paper_impact_is_the_command_lines_report(path, v0):
    args = [] if v0 is None else ["--v0", v0]
    expected = cli_json("run", path, *args, "--json")
    report = microimpact.Case.from_file(path).run(v0)
    assert_same_report(report, expected)
    assert report.cor == report["cor"] and report.trace is None


@pytest.mark.parametrize("path, v0", [(TRAJ_CASES[0], None), (COR_CASES[0], 1.0), (COR_CASES[-1], 0.3)],
                         ids=lambda x: getattr(x, "stem", str(x)))
def test_the_adaptive_integrator_is_the_command_lines_too(path, v0):
    args = [] if v0 is None else ["--v0", v0]
    expected = cli_json("run", path, *args, "--integrator", "adaptive", "--json")
    assert_same_report(microimpact.Case.from_file(path).run(v0, integrator="adaptive"), expected)


def test_the_trace_is_the_command_lines_trace_as_numpy_arrays(scratch):
    path = TRAJ_CASES[0]
    cli("run", path, "--trace", scratch / "trace.csv")
    _, header, columns = csv_table((scratch / "trace.csv").read_text())
    report = microimpact.Case.from_file(path).run(trace=True)
    trace = report.trace
    assert list(trace) == [h.split("[", 1)[0] for h in header] == list(microimpact.TRACE_COLUMNS)
    n = report.steps + 1
    for name, array in trace.items():
        assert array.shape == (n,), name
    assert trace["step"].dtype == np.int64 and trace["branch"].dtype.kind == "U"
    assert all(trace[k].dtype == np.float64 for k in ("t", "h", "v", "F", "F_d"))
    assert trace["step"].tolist() == [int(s) for s in columns[0]]
    for i, name in enumerate(("t", "h", "v", "F", "F_d"), start=1):
        assert trace[name].tobytes() == np.array(csv_reals(columns[i])).tobytes(), name
    assert trace["branch"].tolist() == columns[6]
    assert_same_report(report, cli_json("run", path, "--json"))


def test_arguments_are_checked(scratch):
    case = microimpact.Case.from_file(COR_CASES[0])
    with pytest.raises(ValueError, match=r'^integrator: "rk4": expected reference or adaptive$'):
        case.run(1.0, integrator="rk4")
    with pytest.raises(ValueError, match=r'^trace: only available with integrator reference \(the trace is of the fixed-step scheme\)$'):
        case.run(1.0, integrator="adaptive", trace=True)
    with pytest.raises(ValueError, match=f"^v0: not given, and {COR_CASES[0]} has no v0 key$"):
        case.run()
    with pytest.raises(ValueError, match="^v0: not given, and the case has no v0 key$"):
        microimpact.Case().run()
    with pytest.raises(TypeError, match="^v0: expected a number, got str$"):
        case.run("1")
    with pytest.raises(TypeError, match="^trace: expected bool, got int$"):
        case.run(1.0, trace=1)


@pytest.mark.parametrize("v0", ["-1", "0", "nan", "1e6", "1e-101"])
def test_a_bad_v0_is_refused_as_the_key_v0_is(v0, scratch):
    path = scratch / "v0.toml"
    path.write_text(f"v0 = {v0}\n")
    [message] = cli_lines(cli("check", path, expect=2).stderr, "error")
    with pytest.raises(ValueError) as refused:
        microimpact.Case.from_file(COR_CASES[0]).run(float(v0))
    assert str(refused.value) == message.replace(str(path), str(COR_CASES[0]), 1)


def test_warnings_are_the_command_lines(scratch):
    path = [p for p in COR_CASES if p.stem == "cor_pf150_d000"][0]
    done = cli("run", path, "--v0", "50", "--json")
    with pytest.warns(microimpact.MicroimpactWarning) as caught:
        report = microimpact.Case.from_file(path).run(50.0)
    assert [str(w.message) for w in caught] == cli_lines(done.stderr, "warning")
    assert {w.filename for w in caught} == {__file__}
    assert_same_report(report, json.loads(done.stdout))


def test_an_unfinished_impact_has_no_cor_and_a_warning():
    path = GUARDS / "budget_1500.toml"
    done = cli("run", path, "--v0", "1", "--json")
    with pytest.warns(microimpact.MicroimpactWarning, match="unfinished after max_steps = 1500") as caught:
        report = microimpact.Case.from_file(path).run(1.0)
    assert report.outcome == "unfinished" and report.cor is None and report.E_out is None
    assert [str(w.message) for w in caught] == cli_lines(done.stderr, "warning")
    assert_same_report(report, json.loads(done.stdout))


def test_a_numerical_failure_is_a_report_marked_failed_and_a_warning():
    path = GUARDS / "no_tail.toml"
    done = cli("run", path, "--v0", FAILING_V0, "--json", expect=3)
    with pytest.warns(microimpact.NumericalFailureWarning) as caught:
        report = microimpact.Case.from_file(path).run(FAILING_V0)
    assert report.outcome == "failed" and report.cor is None and report.failure == "energy_gain"
    assert [str(w.message) for w in caught] == cli_lines(done.stderr, "error")
    assert_same_report(report, json.loads(done.stdout))


def test_a_keyword_case_has_no_file_in_its_provenance():
    report = microimpact.Case(damping=0.35, v0=1.0).run()
    assert report.provenance["case"] is None and report.provenance["inputs"]["damping"] == 0.35
    assert report.provenance["command"] == "run" and report.provenance["integrator"] == "reference"
