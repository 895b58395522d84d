"""Every check of an argument is study's, written once for both front ends (issue 21): the same
bad value through the command line and through Python is refused for the same reason, the
flag (--seed) named as Python names the argument (seed)."""
import pytest

import microimpact
from conftest import SOURCE, cli, cli_lines

TINY = SOURCE / "tests" / "cli" / "data" / "tiny.toml"
SCATTER_CASE = SOURCE / "tests" / "cli" / "data" / "scatter" / "small.toml"
FIT = SOURCE / "examples" / "fit"


def refusal(*args):
    """The command line's one error line for `microimpact ARGS` (exit status 2)."""
    [message] = cli_lines(cli(*args, expect=2).stderr, "error")
    return message


def python_refusal(call):
    with pytest.raises(ValueError) as refused:
        call()
    return str(refused.value)


@pytest.mark.parametrize("seed", [-1, 0, 2**32, 2**63, 2**64, 2**70])
def test_the_scatter_seed_is_refused_alike(seed):
    flags = ["--vary", "damping=uniform:0.3:0.4", "--samples", "3"]
    message = refusal("scatter", SCATTER_CASE, *flags, "--seed", seed)
    got = python_refusal(lambda: microimpact.Case.from_file(SCATTER_CASE).scatter(
        {"damping": ("uniform", 0.3, 0.4)}, 3, seed))
    assert message == "--" + got
    assert got.startswith("seed: must be an integer from 1 to 4294967295 (gsl_rng_mt19937") and f"got {seed})" in got


@pytest.mark.parametrize("seed", [-3, 2**63, 2**64])
def test_the_fit_seed_is_refused_alike(seed):
    message = refusal("fit", FIT / "start.toml", "--data", FIT / "data.csv", "--free", "damping", "--seed", seed)
    got = python_refusal(lambda: microimpact.Case.from_file(FIT / "start.toml").fit(
        FIT / "data.csv", ["damping"], seed=seed))
    assert message == "--" + got == f"--seed: must be an integer from 0 to 9223372036854775807 (got {seed})"


FIT_FLAGS = ["fit", FIT / "start.toml", "--data", FIT / "data.csv", "--free", "damping"]
SCATTER_FLAGS = ["scatter", SCATTER_CASE, "--vary", "damping=uniform:0.3:0.4", "--seed", "1"]
BEYOND_64_BITS = [
    ("samples", [*SCATTER_FLAGS, "--samples", "0"],
     lambda v: microimpact.Case.from_file(SCATTER_CASE).scatter({"damping": ("uniform", 0.3, 0.4)}, v, 1)),
    ("jobs", ["sweep", TINY, "--jobs", "-1"], lambda v: microimpact.Case.from_file(TINY).sweep(jobs=v)),
    ("starts", [*FIT_FLAGS, "--starts", "0"],
     lambda v: microimpact.Case.from_file(FIT / "start.toml").fit(FIT / "data.csv", ["damping"], starts=v)),
    ("max_iterations", [*FIT_FLAGS, "--max-iterations", "0"],
     lambda v: microimpact.Case.from_file(FIT / "start.toml").fit(FIT / "data.csv", ["damping"], max_iterations=v)),
]


@pytest.mark.parametrize("argument, flags, call", BEYOND_64_BITS, ids=[b[0] for b in BEYOND_64_BITS])
@pytest.mark.parametrize("value", [2**64, -2**70])
def test_an_int_beyond_64_bits_is_refused_with_studys_range(argument, flags, call, value):
    """Python takes any int: beyond 64 bits it is refused with the range study refuses the
    command line's flag with (no copy of the range in the package)."""
    rule = refusal(*flags).replace(flags[-2], argument, 1).rsplit(" (got ", 1)[0]
    assert python_refusal(lambda: call(value)) == f"{rule} (got {value})"


@pytest.mark.parametrize("bounds, flags", [
    ({"radius": (1e-7, 1e-6)}, ["--bounds", "radius=1e-7:1e-6"]),
    ({"damping": (1.0, 0.5)}, ["--bounds", "damping=1:0.5"]),
    ({"damping": (-1.0, 1.0)}, ["--bounds", "damping=-1:1"]),
])
def test_the_bounds_are_refused_alike(bounds, flags):
    message = refusal("fit", FIT / "start.toml", "--data", FIT / "data.csv", "--free", "damping", *flags)
    got = python_refusal(lambda: microimpact.Case.from_file(FIT / "start.toml").fit(
        FIT / "data.csv", ["damping"], bounds=bounds))
    assert message == got.replace("bounds: ", "--bounds: ", 1).replace("(name it in free)", "(name it in --free)")


@pytest.mark.parametrize("free", ["radius_um", "n_points", "v_max", "damping,damping"])
def test_the_free_keys_are_refused_alike(free):
    message = refusal("fit", FIT / "start.toml", "--data", FIT / "data.csv", "--free", free)
    got = python_refusal(lambda: microimpact.Case.from_file(FIT / "start.toml").fit(FIT / "data.csv", free))
    assert message == "--" + got


@pytest.mark.parametrize("v0", ["-1", "0", "nan", "inf", "1e-101", "1e-200"])
def test_a_bad_v0_is_refused_alike(v0):
    """The speed's rule (core validate_speed) is study's check_impact for both front ends: a
    --v0 the case file would refuse as v0 is refused too, below 1e-100 m/s as well."""
    message = refusal("run", TINY, "--v0", v0)
    got = python_refusal(lambda: microimpact.Case.from_file(TINY).run(float(v0)))
    assert message == got.replace(": v0: ", ": --v0: ", 1)
    assert message.startswith(f"{TINY}: --v0: must be ")


def test_a_missing_v0_is_refused_alike():
    """run without v0 on a case without the key: study's impact_velocity for both front ends."""
    message = refusal("run", TINY)
    assert message == "--" + python_refusal(lambda: microimpact.Case.from_file(TINY).run())
    assert message == f"--v0: not given, and {TINY} has no v0 key"


def test_a_trace_needs_the_reference_scheme_alike(scratch):
    message = refusal("run", TINY, "--v0", "1", "--integrator", "adaptive", "--trace", scratch / "t.csv")
    got = python_refusal(lambda: microimpact.Case.from_file(TINY).run(1.0, integrator="adaptive", trace=True))
    assert message == got.replace("trace", "--trace", 1).replace("integrator", "--integrator", 1)
    assert not (scratch / "t.csv").exists()
