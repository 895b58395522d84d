"""Case.scatter: the report of `microimpact scatter --json` key for key and bit for bit on every
paper curve, its bands.csv and samples.csv as numpy arrays, the command line's refusals,
warnings and failures in its words."""
import json

import numpy as np
import pytest

import microimpact
from conftest import assert_same_json, COR_CASES, SOURCE, cli, cli_lines, column_name, csv_reals, csv_table, same_value

SCATTER_CASES = SOURCE / "tests" / "cli" / "data" / "scatter"
VARY = {"yield_strength": ("lognormal", 500e6, 0.3), "damping": "uniform:0.25:0.45"}
VARY_FLAGS = ["--vary", "yield_strength=lognormal:500000000.0:0.3", "--vary", "damping=uniform:0.25:0.45"]
# Elastic curves have no yield strength to vary.
VARY_ELASTIC = {"damping": ("uniform", 0.1, 0.2)}
VARY_ELASTIC_FLAGS = ["--vary", "damping=uniform:0.1:0.2"]


def cli_scatter(path, flags, out, *more, expect=0):
    done = cli("scatter", path, *flags, "--out", out, "--no-figures", "--json", *more, expect=expect)
    return done, json.loads(done.stdout)


def assert_same_columns(table, csv_text, statuses=()):
    """The numpy columns of a table are the CSV's, named as its header without units."""
    _, header, columns = csv_table(csv_text)
    assert list(table) == [column_name(h) for h in header]
    for (name, array), texts in zip(table.items(), columns):
        if name in statuses:
            assert array.tolist() == texts, name
        elif array.dtype == np.int64:
            assert array.tolist() == [int(t) if t else -1 for t in texts], name
        else:
            assert array.dtype == np.float64 and array.shape == (len(texts),), name
            assert array.tobytes() == np.array(csv_reals(texts)).tobytes(), name


# The counts of the report, ints; every other number is a float (the JSON writes 1 for 1.0).
COUNTS = {"samples_used", "unfinished", "failed", "located", "below_grid", "none_on_grid", "undetermined",
          "further_transitions", "seed", "samples", "made", "rejected"}


def assert_scatter_is_the_command_lines(report, expected, out):
    assert_same_json(report, expected, "scatter", COUNTS)
    assert_same_columns(report.band_table, (out / "bands.csv").read_text())
    assert_same_columns(report.sample_table, (out / "samples.csv").read_text(), ("v_c_status", "v_Y_status"))


@pytest.mark.filterwarnings("ignore::microimpact.MicroimpactWarning")
@pytest.mark.parametrize("path", COR_CASES, ids=lambda p: p.stem)
def test_every_paper_curve_is_the_command_lines_bit_for_bit(path, scratch):
    elastic = "elastic" in path.stem
    vary, flags = (VARY_ELASTIC, VARY_ELASTIC_FLAGS) if elastic else (VARY, VARY_FLAGS)
    _, expected = cli_scatter(path, flags + ["--samples", "6", "--seed", "11", "--jobs", "2"], scratch)
    report = microimpact.Case.from_file(path).scatter(vary, 6, 11, jobs=2)
    assert report.provenance["case"] == expected["provenance"]["case"] == str(path)
    assert_scatter_is_the_command_lines(report, expected, scratch)


def test_the_reference_integrator_and_the_text_form_of_vary(scratch):
    path = SCATTER_CASES / "small.toml"
    texts = ["yield_strength=lognormal:5e8:0.3", "damping=normal:0.35:0.02"]
    _, expected = cli_scatter(path, [f"--vary={t}" for t in texts] + ["--samples", "3", "--seed", "7",
                                                                      "--integrator", "reference"], scratch)
    report = microimpact.Case.from_file(path).scatter(texts, 3, 7, integrator="reference")
    assert report.provenance["integrator"] == "reference"
    assert_scatter_is_the_command_lines(report, expected, scratch)


def test_types_and_shapes():
    report = microimpact.Case.from_file(SCATTER_CASES / "small.toml").scatter(VARY, 5, 2)
    assert report.bands == report["bands"] and len(report.bands) == 12
    bands, samples = report.band_table, report.sample_table
    assert all(a.shape == (12,) for a in bands.values()) and all(a.shape == (5,) for a in samples.values())
    assert [k for k, a in bands.items() if a.dtype == np.int64] == ["samples_used", "unfinished", "failed"]
    assert samples["sample"].tolist() == [0, 1, 2, 3, 4] and samples["yield_strength"].dtype == np.float64
    assert set(samples["v_c_status"]) <= set(microimpact.THRESHOLD_CLASSES)
    assert isinstance(report.thresholds["v_c"]["located"], int) and isinstance(report.provenance["seed"], int)
    assert all(isinstance(b["p_stick"], float) for b in report.bands)


def test_the_results_do_not_depend_on_jobs_and_repeat_with_the_seed():
    case = microimpact.Case.from_file(SCATTER_CASES / "small.toml")
    one, two = case.scatter(VARY, 8, 5, jobs=1), case.scatter(VARY, 8, 5, jobs=2)
    assert json.dumps(one.as_dict()) == json.dumps(two.as_dict())
    assert all(one.sample_table[k].tobytes() == two.sample_table[k].tobytes() for k in one.sample_table)
    assert case.scatter(VARY, 8, 6).sample_table["damping"].tolist() != one.sample_table["damping"].tolist()


# (arguments of Case.scatter, the command line's flags for the same request)
REFUSED = [
    ({"vary": ["damping"]}, ["--vary", "damping"]),
    ({"vary": ["damping=gauss:1:2"]}, ["--vary", "damping=gauss:1:2"]),
    ({"vary": {"damping": ("normal", 0.3, -0.1)}}, ["--vary", "damping=normal:0.3:-0.1"]),
    ({"vary": {"radius_um": ("normal", 1, 0)}}, ["--vary", "radius_um=normal:1.0:0.0"]),
    ({"vary": {"n_points": ("uniform", 1, 2)}}, ["--vary", "n_points=uniform:1.0:2.0"]),
    ({"vary": {"v_max": ("uniform", 1, 2)}}, ["--vary", "v_max=uniform:1.0:2.0"]),
    ({"vary": ["damping=uniform:0.1:0.2", "damping=uniform:0.2:0.3"]},
     ["--vary", "damping=uniform:0.1:0.2", "--vary", "damping=uniform:0.2:0.3"]),
    ({"samples": 0}, ["--samples", "0"]),
    ({"samples": 2_000_000}, ["--samples", "2000000"]),
    ({"seed": 0}, ["--seed", "0"]),
    ({"seed": 2**32}, ["--seed", "4294967296"]),
    ({"jobs": -1}, ["--jobs", "-1"]),
    ({"vary": {"yield_strength": ("normal", 60e6, 50e6)}}, ["--vary", "yield_strength=normal:60000000.0:50000000.0"]),
]


@pytest.mark.parametrize("arguments, flags", REFUSED, ids=lambda x: str(x)[:40])
def test_refusals_are_the_command_lines(arguments, flags, scratch):
    path = SCATTER_CASES / "small.toml"
    request = {"vary": {"damping": ("uniform", 0.3, 0.4)}, "samples": 3, "seed": 1, **arguments}
    cli_flags = {"--vary": ["--vary", "damping=uniform:0.3:0.4"], "--samples": ["--samples", "3"],
                 "--seed": ["--seed", "1"]}
    for flag in cli_flags:
        if flag in flags:
            cli_flags[flag] = []
    done = cli("scatter", path, *sum(cli_flags.values(), []), *flags, expect=2)
    [message] = cli_lines(done.stderr, "error")
    with pytest.raises(ValueError) as refused:
        microimpact.Case.from_file(path).scatter(**request)
    assert str(refused.value) == message.replace("--", "", 1)


@pytest.mark.parametrize("arguments, error, message", [
    ({"vary": "damping=uniform:0.1:0.2"}, TypeError, "^vary: expected a dict"),
    ({"vary": {"damping": ("uniform", 0.1)}}, TypeError, r"^vary: damping: expected \(distribution, a, b\)"),
    ({"vary": {"damping": ("uniform", "0.1", 0.2)}}, TypeError, "^vary: damping: expected Real, got str$"),
    ({"vary": [1.0]}, TypeError, "^vary: expected str, got float$"),
    ({"samples": 3.0}, TypeError, "^samples: expected an integer, got float$"),
    ({"seed": True}, TypeError, "^seed: expected an integer, got bool$"),
    ({"seed": -1}, ValueError, r"^seed: must be an integer from 1 to 4294967295 \(gsl_rng_mt19937 uses 32 bits "
                               r"of the seed and takes 0 as its default 4357; got -1\)$"),
    ({"integrator": "rk4"}, ValueError, r'^integrator: "rk4": expected reference or adaptive$'),
])
def test_wrong_types_are_type_errors_naming_the_argument(arguments, error, message):
    request = {"vary": {"damping": ("uniform", 0.3, 0.4)}, "samples": 3, "seed": 1, **arguments}
    with pytest.raises(error, match=message):
        microimpact.Case.from_file(SCATTER_CASES / "small.toml").scatter(**request)


def test_unfinished_impacts_are_counted_with_the_command_lines_warnings(scratch):
    path = SCATTER_CASES / "unfinished.toml"
    flags = ["--vary", "damping=uniform:0:1.9", "--samples", "10", "--seed", "1", "--integrator", "reference"]
    done, expected = cli_scatter(path, flags, scratch)
    with pytest.warns(microimpact.MicroimpactWarning) as caught:
        report = microimpact.Case.from_file(path).scatter({"damping": ("uniform", 0, 1.9)}, 10, 1,
                                                          integrator="reference")
    assert [str(w.message) for w in caught] == cli_lines(done.stderr, "warning")
    assert sum(report.band_table["unfinished"]) > 0 and report.thresholds["v_c"]["undetermined"] > 0
    assert_scatter_is_the_command_lines(report, expected, scratch)


def test_failed_impacts_are_counted_and_said_as_a_numerical_failure(scratch):
    path = SCATTER_CASES / "failing.toml"
    flags = ["--vary", "damping=uniform:0:0.1", "--samples", "10", "--seed", "1", "--integrator", "reference"]
    done, expected = cli_scatter(path, flags, scratch, expect=3)
    with pytest.warns(microimpact.MicroimpactWarning) as caught:
        report = microimpact.Case.from_file(path).scatter({"damping": ("uniform", 0, 0.1)}, 10, 1,
                                                          integrator="reference")
    failures = [str(w.message) for w in caught if w.category is microimpact.NumericalFailureWarning]
    assert failures == cli_lines(done.stderr, "error")
    assert [str(w.message) for w in caught if w.category is not microimpact.NumericalFailureWarning] == \
        cli_lines(done.stderr, "warning")
    assert sum(report.band_table["failed"]) > 0
    assert_scatter_is_the_command_lines(report, expected, scratch)


def test_a_keyword_case_has_no_file_in_its_provenance():
    report = microimpact.Case(damping=0.35, v_min=0.05, v_max=2.0, n_points=4).scatter(VARY_ELASTIC, 2, 1)
    assert report.provenance["case"] is None and report.provenance["command"] == "scatter"
    assert report.provenance["samples"] == 2 and report.provenance["vary"] == ["damping=uniform:0.1:0.2"]
