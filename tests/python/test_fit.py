"""Case.fit: a FitResult whose document is `microimpact fit --json` key for key and bit for bit
on docs/fit.md's example (examples/fit), from the file, the columns and a DataFrame; its params,
correlation and best-fit case; a refusal in the command's words."""
import pickle
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import microimpact
from conftest import assert_same_json, SOURCE, bits, cli, cli_json, cli_lines, same_value

EXAMPLE = SOURCE / "examples" / "fit"
FREE = ["yield_strength", "damping"]
# The counts of fit.json (docs/formats.md, "Fit outputs"): ints; every other number a float.
COUNTS = {"n", "p", "n_stuck_both", "dof", "iterations", "total_iterations", "screened", "probes", "starts",
          "invalid_points", "yield_cells", "impacts", "seed", "max_iterations", "points", "residuals"}


def data_columns():
    lines = [l for l in (EXAMPLE / "data.csv").read_text().splitlines() if not l.startswith("#")][1:]
    v0, cor, sigma = zip(*([float(x) for x in l.split(",")] for l in lines))
    return {"v0": list(v0), "cor": list(cor), "sigma": list(sigma)}


@pytest.fixture(scope="module")
def expected():
    return cli_json("fit", EXAMPLE / "start.toml", "--data", EXAMPLE / "data.csv", "--free", ",".join(FREE),
                    "--jobs", "2", "--json")


@pytest.fixture(scope="module")
def result():
    return microimpact.Case.from_file(EXAMPLE / "start.toml").fit(str(EXAMPLE / "data.csv"), FREE, jobs=2)


def test_the_example_is_the_command_lines_bit_for_bit(result, expected):
    assert_same_json(result.document.as_dict(), expected, "fit", COUNTS)
    assert result.document.keys == FREE and result.document.converged and not result.document.degenerate


def test_a_fit_result_as_scipy_and_lmfit_users_expect(result, expected):
    """success, message, params by name (value, stderr, interval, determined), the correlation
    as a numpy matrix with its names, chi2_reduced: each the number of fit.json."""
    assert result.success is True and result.message.startswith("converged (")
    assert list(result.params) == FREE
    for key, param in result.params.items():
        want = expected["parameters"][key]
        assert param.name == key and bits(param.value) == bits(want["value"]) and param.determined
        assert bits(param.stderr) == bits(want["stderr"]) and param.interval == tuple(want["ci95"])
    assert result.params["yield_strength"].value == expected["parameters"]["yield_strength"]["value"]
    assert result.correlation.names == tuple(FREE) and result.correlation.matrix.shape == (2, 2)
    assert result.correlation.matrix.tobytes() == np.array(expected["correlation"], dtype=np.float64).tobytes()
    assert result.correlation["damping", "yield_strength"] == expected["correlation"][1][0]
    assert same_value(result.chi2_reduced, expected["chi2_reduced"]) and same_value(result.chi2, expected["chi2"])
    with pytest.raises(AttributeError):
        result.parameters  # noqa: B018 (the dict of the old API, indexed by position in the docs: gone)


@pytest.fixture(scope="module")
def fit_out(tmp_path_factory):
    """`fit --out DIR --no-figures` on the example: DIR and the report on stdout."""
    out = tmp_path_factory.mktemp("fit") / "out"
    done = cli("fit", EXAMPLE / "start.toml", "--data", EXAMPLE / "data.csv", "--free", ",".join(FREE), "--jobs", "2",
               "--out", out, "--no-figures")
    return out, done.stdout


@pytest.fixture(scope="module")
def out(fit_out):
    return fit_out[0]


def test_str_of_a_fit_result_is_the_command_lines_report(result, fit_out):
    """str(result) is what `microimpact fit` prints on stdout, byte for byte (nothing there is the
    terminal's: the progress line goes to stderr)."""
    report = fit_out[1]
    assert str(result) == result.report == report
    assert report.startswith(f"fit of {EXAMPLE / 'start.toml'} to {EXAMPLE / 'data.csv'}: ")
    assert "\nsolver: converged (" in report


def test_the_best_fit_case_is_the_command_lines_fitted_case(result, out):
    """result.case is fitted.toml of `fit --out` (the start case with the fitted values), and
    its impacts are the fit's model at every data point."""
    fitted = microimpact.Case.from_file(out / "fitted.toml")
    assert dict(result.case) == dict(fitted) and result.case.path is None
    model = [result.case.run(v0, integrator="adaptive") for v0 in result.points["v0"]]
    rebounds = result.points["outcome"] == "rebound"
    assert rebounds.sum() >= 10
    assert np.array([r.cor for r in model])[rebounds].tobytes() == result.points["model"][rebounds].tobytes()


def test_the_curve_and_band_are_the_command_lines_fit_curve_csv(result, out):
    """result.curve: the columns of fit_curve.csv (the fitted curve and its 95 % band on the
    fine grid), bit for bit; the band is about the curve."""
    lines = [l for l in (out / "fit_curve.csv").read_text().splitlines() if not l.startswith("#")]
    assert lines[0] == "v0[m/s],cor[-],band_lo[-],band_hi[-]"
    columns = np.array([[float(x) for x in l.split(",")] for l in lines[1:]]).T
    assert list(result.curve) == ["v0", "cor", "band_lo", "band_hi"]
    for name, column in zip(result.curve, columns):
        assert result.curve[name].dtype == np.float64 and result.curve[name].tobytes() == column.tobytes(), name
    curve = result.curve
    assert len(curve["v0"]) == 121 and np.all(np.diff(curve["v0"]) > 0)
    assert curve["v0"][0] < result.points["v0"].min() and curve["v0"][-1] > result.points["v0"].max()
    assert np.all(curve["band_lo"] <= curve["band_hi"])
    assert np.any(curve["band_lo"] < curve["band_hi"])  # a determined fit has a band of some width
    inside = (curve["band_lo"] <= curve["cor"]) & (curve["cor"] <= curve["band_hi"])
    assert inside.mean() >= 0.9, inside  # percentiles of draws about the optimum (not always at a jump)


def test_the_band_is_computed_when_the_curve_is_first_used_and_once(monkeypatch, out):
    """A plain Case.fit costs what `microimpact fit` without --out costs: the band's 200 x 121
    impacts (_core.fit_curve, counted here) run when result.curve is first asked for, once, also
    for threads asking at once; a pickle holds the curve, fit_curve.csv's bit for bit."""
    calls = []
    fit_curve = microimpact._core.fit_curve
    monkeypatch.setattr(microimpact._core, "fit_curve", lambda source: calls.append(source) or fit_curve(source))
    result = microimpact.Case.from_file(EXAMPLE / "start.toml").fit(str(EXAMPLE / "data.csv"), FREE, jobs=2)
    str(result), result.points, result.document, result.case
    assert calls == []
    curves = []
    threads = [threading.Thread(target=lambda: curves.append(result.curve)) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(calls) == 1 and all(c is curves[0] for c in curves) and result.curve is curves[0]
    again = pickle.loads(pickle.dumps(result))
    assert len(calls) == 1
    lines = [l for l in (out / "fit_curve.csv").read_text().splitlines() if not l.startswith("#")][1:]
    columns = np.array([[float(x) for x in l.split(",")] for l in lines]).T
    for name, column in zip(again.curve, columns):
        assert again.curve[name].tobytes() == column.tobytes(), name


def test_the_columns_and_a_data_frame_give_the_same_fit(expected, result):
    """The data as arrays (read back from the CSV's 17 digits) and as a pandas DataFrame fit
    alike; only request.data differs (None: no file), and the report names them `data`."""
    pandas = pytest.importorskip("pandas")
    case = microimpact.Case.from_file(EXAMPLE / "start.toml")
    expected = dict(expected, request=dict(expected["request"], data=None))
    for data in (data_columns(), pandas.DataFrame(data_columns())):
        by_columns = case.fit(data, "yield_strength,damping", jobs=1)
        assert by_columns.document.request.data is None
        assert_same_json(by_columns.document.as_dict(), expected, "fit", COUNTS)
        assert str(by_columns).startswith(f"fit of {EXAMPLE / 'start.toml'} to data: ")
        assert str(by_columns) == str(result).replace(f" to {EXAMPLE / 'data.csv'}: ", " to data: ", 1)


def test_a_data_frame_is_checked_as_a_mapping():
    pandas = pytest.importorskip("pandas")
    case = microimpact.Case.from_file(EXAMPLE / "start.toml")
    with pytest.raises(ValueError, match=r"^data: v: not a column of COR data \(v0, cor, sigma\)$"):
        case.fit(pandas.DataFrame({"v": [1.0, 2.0, 3.0], "cor": [0.5, 0.4, 0.3]}), ["damping"])
    with pytest.raises(ValueError, match=r"^data: cor\[1\]: must be <= 2 \(got 2.5\)"):
        case.fit(pandas.DataFrame({"v0": [1.0, 2.0, 3.0], "cor": [0.5, 2.5, 0.5]}), ["damping"])


def test_a_bound_of_a_key_not_free_is_refused_in_the_command_lines_words():
    done = cli("fit", EXAMPLE / "start.toml", "--data", EXAMPLE / "data.csv", "--free", "damping", "--bounds",
               "radius=1e-7:1e-6", expect=2)
    assert "--bounds: radius: not a free key (name it in --free)" in done.stderr
    case = microimpact.Case.from_file(EXAMPLE / "start.toml")
    with pytest.raises(ValueError, match=r"^bounds: radius: not a free key \(name it in free\)$"):
        case.fit(EXAMPLE / "data.csv", ["damping"], bounds={"radius": (1e-7, 1e-6)})
    with pytest.raises(ValueError, match=r"^data: cor\[1\]: must be <= 2 \(got 2.5\)"):
        case.fit({"v0": [1.0, 2.0, 3.0], "cor": [0.5, 2.5, 0.5]}, ["damping"])


def test_a_fit_that_did_not_converge_says_so():
    """One iteration per start: success is False, and a MicroimpactWarning says why it stopped
    (the command line's warning; it exits with status 4)."""
    case = microimpact.Case.from_file(EXAMPLE / "start.toml")
    with pytest.warns(microimpact.MicroimpactWarning, match=r"the fit did not converge \(iteration_limit\)"):
        report = case.fit(EXAMPLE / "data.csv", "yield_strength, damping", starts=1, max_iterations=1, jobs=2)
    assert report.success is False and report.document.stop_reason == "iteration_limit"
    assert report.message.startswith("did not converge (iteration_limit); the fit did not converge")
    assert list(report.params) == FREE  # "KEY, KEY" as the command line's --free
    cli("fit", EXAMPLE / "start.toml", "--data", EXAMPLE / "data.csv", "--free", "damping", "--starts", "1",
        "--max-iterations", "1", expect=4)


def test_keys_the_data_do_not_determine_warn():
    """sigma = 1e3: the data say nothing; no interval, a reason, and a warning."""
    lines = [l for l in (EXAMPLE / "data.csv").read_text().splitlines() if not l.startswith("#")][1:]
    v0, cor, _ = zip(*([float(x) for x in l.split(",")] for l in lines))
    case = microimpact.Case.from_file(EXAMPLE / "start.toml")
    with pytest.warns(microimpact.MicroimpactWarning, match=r"the data do not determine yield_strength, damping"):
        report = case.fit({"v0": v0, "cor": cor, "sigma": [1e3] * len(v0)}, FREE, jobs=2)
    assert report.success and report.document.degenerate
    for key in FREE:
        param = report.params[key]
        assert param.interval is None and param.stderr is None and not param.determined
        assert "standard error" in param.undetermined_reason
    assert np.isnan(report.correlation.matrix).all()


# SIGINT during a fit is a KeyboardInterrupt, and the module fits again after it. The signal
# comes from the fit's own first progress report, so the test does not depend on how fast
# the machine is; had it not stopped the fit, 1000 starts would run on for minutes.
CHILD = textwrap.dedent("""
    import os, signal, sys
    import microimpact
    case = microimpact.Case.from_file(sys.argv[1])
    reports = []
    def progress(done, total):
        if not reports:
            os.kill(os.getpid(), signal.SIGINT)
        reports.append(done)
    try:
        case.fit(sys.argv[2], ["yield_strength", "damping"], starts=1000, jobs=2, progress=progress)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted")
    print("then", case.fit(sys.argv[2], ["damping"], starts=1, jobs=2).success)
""")


def test_ctrl_c_during_a_fit_is_a_keyboard_interrupt():
    done = subprocess.run([sys.executable, "-c", CHILD, str(EXAMPLE / "start.toml"), str(EXAMPLE / "data.csv")],
                          capture_output=True, text=True, timeout=800)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == ["interrupted", "then True"]


def test_data_as_measured_warn_of_cor_above_one():
    """A file as issue 20's (headers v,e, tab-separated, COR values above 1): read, and the
    reader's note is a warning, as on the command line's stderr."""
    data = SOURCE / "tests" / "cli" / "data" / "fit" / "measured_v_e.tsv"
    case = microimpact.Case.from_file(SOURCE / "tests" / "cli" / "data" / "fit" / "start.toml")
    with pytest.warns(microimpact.MicroimpactWarning,
                      match=r"3 COR values above 1 \(measurement scatter\), the largest 1\.03 at v0 = 1\.34 m/s"):
        report = case.fit(str(data), ["damping"], jobs=2)
    assert report.document.n == 10


def test_binned_sigma_and_threshold_intervals_are_the_command_lines():
    """sigma="binned" is `--sigma binned`: the bins and the thresholds' intervals (delta method)
    bit for bit; too thin data are the command's refusal as a ValueError."""
    data = SOURCE / "tests" / "cli" / "data" / "fit"
    expected = cli_json("fit", data / "start.toml", "--data", data / "heteroscedastic.csv", "--free", "damping",
                        "--sigma", "binned", "--jobs", "2", "--json")
    case = microimpact.Case.from_file(data / "start.toml")
    report = case.fit(data / "heteroscedastic.csv", ["damping"], sigma="binned", jobs=2)
    doc = report.document
    assert_same_json(doc.as_dict(), expected, "fit", COUNTS)
    assert doc.sigma_source == "binned" and doc.request.sigma == "binned"
    assert len(doc.sigma_bins) >= 2 and all(isinstance(b.points, int) for b in doc.sigma_bins)
    intervals = doc.thresholds.intervals
    assert [t.threshold for t in intervals][-1] == "yield_velocity"
    for t in intervals:
        assert t.method == "delta" and t.ci95[0] < t.value < t.ci95[1]
    with pytest.raises(ValueError, match=r"good\.csv: sigma: 10 rebound points are too few for 2 velocity bins"):
        case.fit(data / "good.csv", ["damping"], sigma="binned")
    refused = r'^sigma: "robust": expected binned \(without sigma: the data\'s sigma column, else one pooled estimate\)$'
    with pytest.raises(ValueError, match=refused):  # the command line's words (study), named as Python names it
        case.fit(data / "good.csv", ["damping"], sigma="robust")


@pytest.mark.parametrize("argument, flag, value", [("starts", "--starts", 0), ("starts", "--starts", 1001),
                                                   ("max_iterations", "--max-iterations", 0),
                                                   ("max_iterations", "--max-iterations", 100001)])
def test_the_fits_counts_are_refused_in_the_command_lines_words(argument, flag, value):
    """starts and max_iterations are checked by study for both front ends: the same text, the
    argument named as each front end names it."""
    done = cli("fit", EXAMPLE / "start.toml", "--data", EXAMPLE / "data.csv", "--free", "damping", flag, value,
               expect=2)
    [message] = cli_lines(done.stderr, "error")
    with pytest.raises(ValueError) as refused:
        microimpact.Case.from_file(EXAMPLE / "start.toml").fit(EXAMPLE / "data.csv", ["damping"], **{argument: value})
    assert str(refused.value) == message.replace(flag, argument, 1)
