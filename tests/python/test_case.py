"""Cases: read from files and made from keywords through the one key table, refused with the
command line's words, readable as attributes and as a mapping."""
import json
import subprocess
import warnings

import numpy as np
import pytest

import microimpact
from conftest import CASES, CLI, SOURCE, cli, cli_lines, same_value

ALL_CASE_FILES = sorted(SOURCE.glob("cases/**/*.toml")) + sorted(SOURCE.glob("tests/**/*.toml"))


def header_values(comments, prefix):
    """`# PREFIX NAME[UNIT] = VALUE` lines of a table header: NAME -> text."""
    out = {}
    for line in comments:
        if line.startswith(prefix) and " = " in line:
            name, value = line[len(prefix):].split(" = ", 1)
            out[name.split("[", 1)[0]] = value
    return out


def header_number(text):
    return None if text in ("null", "") else float(text)


@pytest.mark.parametrize("path", sorted(CASES.glob("**/*.toml")), ids=lambda p: p.stem)
def test_every_key_and_constant_as_the_command_line_reads_it(path, scratch):
    out = scratch / "report.csv"
    cli("run", path, "--v0", "1", "--out", out)
    comments = out.read_text().splitlines()
    inputs = header_values(comments, "# input: ")
    case = microimpact.Case.from_file(path)
    assert list(case) == list(inputs) == list(microimpact.KEYS)
    for key, text in inputs.items():
        if microimpact._keys.KINDS[key] == "word":  # pull_off may be absent: null, None
            assert case[key] == (None if text == "null" else text)
        elif microimpact._keys.KINDS[key] == "integer":
            assert case[key] == int(text) and type(case[key]) is int
        elif microimpact._keys.KINDS[key] == "velocity list":
            expected = None if text == "null" else [float(t) for t in text.strip("[]").split(",")]
            assert case[key] == expected
            assert expected is None or all(same_value(a, b) for a, b in zip(case[key], expected))
        else:
            assert same_value(case[key], header_number(text)) or (case[key] is None and text == "null"), key
    derived = header_values(comments, "# ")
    for name, value in case.derived.items():
        expected = header_number(derived[name])
        assert (value is None and expected is None) or same_value(value, expected), name


@pytest.mark.parametrize("path", sorted(CASES.glob("**/*.toml")), ids=lambda p: p.stem)
def test_keywords_make_the_same_case_as_the_file(path):
    from_file = microimpact.Case.from_file(path)
    from_keys = microimpact.Case(**from_file.given)
    assert all(same_value(from_file[k], from_keys[k]) or from_file[k] == from_keys[k] for k in microimpact.KEYS)
    assert from_keys.path is None and from_file.path == str(path)


def test_keys_as_attributes_and_as_a_mapping():
    case = microimpact.Case(damping=0.35, yield_strength=500e6)
    assert case.damping == case["damping"] == 0.35
    assert case.yield_strength == 5e8 and case.mass is None and case.adhesion_law == "tomas"
    assert dict(case)["n_points"] == 120 and len(case) == len(microimpact.KEYS) and "radius" in case
    assert case.given == {"damping": 0.35, "yield_strength": 5e8}
    assert repr(case) == "Case(damping=0.35, yield_strength=500000000.0)"
    with pytest.raises(AttributeError, match="has no attribute 'dampin'"):
        case.dampin
    with pytest.raises(AttributeError, match="read-only"):
        case.damping = 0.1
    assert microimpact.Case().given == {}


def test_a_case_pickles_and_copies_with_its_file(scratch):
    import copy
    import pickle
    case = microimpact.Case.from_file(CASES / "cor_pf500_d035.toml")
    for again in (pickle.loads(pickle.dumps(case)), copy.deepcopy(case)):
        assert again == case and again.path == case.path and again.given == case.given
    keywords = microimpact.Case(damping=0.2)
    assert pickle.loads(pickle.dumps(keywords)).path is None


def test_the_substrate_follows_the_particle_unless_given():
    assert microimpact.Case(young=1e9, poisson=0.3).substrate_young == 1e9
    assert microimpact.Case(young=1e9, poisson=0.3).substrate_poisson == 0.3
    case = microimpact.Case(young=1e9, substrate_young=2e9)
    assert case.substrate_young == 2e9
    assert case.replace(young=3e9).substrate_young == 2e9
    assert case.replace(substrate_young=None).substrate_young == 1e9
    assert microimpact.Case(young=1e9).replace(young=4e9).substrate_young == 4e9


def test_python_numbers_of_the_right_kind_are_taken():
    case = microimpact.Case(radius=np.float64(1e-6), mass=np.float32(0.5) * 1e-14, n_points=np.int64(7),
                            young=100_000_000_000, v0=1)
    assert type(case.young) is float and case.young == 1e11 and case.n_points == 7 and case.v0 == 1.0
    assert case.mass == float(np.float32(0.5) * 1e-14)


@pytest.mark.parametrize("keys, message", [
    ({"radius_um": 0.6}, r"^radius_um: unknown key \(expected one of: radius, mass, density, "),
    ({"Radius": 0.6}, r"^Radius: unknown key"),
    ({"radius": "1e-6"}, r"^radius: expected a number, got str$"),
    ({"damping": True}, r"^damping: expected a number, got bool$"),
    ({"n_points": 12.0}, r"^n_points: expected an integer, got float \(write the number as an int"),
    ({"max_steps": 1e9}, r"^max_steps: expected an integer, got float"),
    ({"n_points": True}, r"^n_points: expected an integer, got bool"),
    ({"adhesion_law": 1}, r'^adhesion_law: expected a string \("tomas" or "plastic-core"\), got int$'),
    ({"radius": [1e-6]}, r"^radius: expected a number, got list$"),
    ({"grid": 1}, r'^grid: expected a string \("log" or "linear"\), got int$'),
    ({"velocities": "0.1, 1"}, r"^velocities: expected a sequence of velocities \(velocities=\[0.1, 0.5, 2\]\), got str$"),
    ({"velocities": 0.1}, r"^velocities: expected a sequence of velocities"),
    ({"velocities": np.ones((2, 2))}, r"^velocities: expected a sequence of velocities"),
    ({"velocities": [0.1, "1"]}, r"^velocities\[2\]: expected a number, got str$"),
])
def test_unknown_keys_and_wrong_types_are_type_errors_naming_the_key(keys, message):
    with pytest.raises(TypeError, match=message):
        microimpact.Case(**keys)


# Values the reader refuses: the same message from a file and from keywords (after "FILE: ").
BAD_VALUES = [
    "radius = -1e-6", "radius = 1", "poisson = 0.5", "substrate_poisson = -1", "mass = 0",
    "yield_strength = 6e7", 'adhesion_law = "johnson"', "tail_eps = 0", "tail_eps = 2",
    "n_points = 1", "n_hertz = 49", "damping = 2.5", "mass = 1e-320", "v_min = 1\nv_max = 0.5",
    "mass = 1e-15\ndensity = 2000", "density2 = 2000", "adhesion_force = 1", "v0 = -1", "v0 = nan",
    "young = inf", "n_points = 1000001", "hamaker = 1e-16",
    'grid = "cubic"', "velocities = [1, 0.5]", "velocities = [0.1, -1]", "velocities = [0.1]",
    "velocities = [0.1, 1]\nv_min = 0.01", 'velocities = [0.1, 1]\ngrid = "linear"',
]


def keywords(text):
    out = {}
    for line in text.splitlines():
        key, value = (part.strip() for part in line.split("=", 1))
        if value.startswith("["):
            out[key] = [float(x) for x in value.strip("[]").split(",") if x.strip()]
        else:
            out[key] = value.strip('"') if value.startswith('"') else (int(value) if value.lstrip("-").isdigit()
                                                                      else float(value))
    return out


def test_a_list_grid_from_keywords():
    path = CASES / "grids" / "cor_pf300_d000_list.toml"
    listed = microimpact.Case(**dict(microimpact.Case.from_file(path).given))
    assert listed.grid == "list" and listed.n_points == len(listed.velocities) and listed.v_max == listed.velocities[-1]
    assert microimpact.Case(velocities=np.array([0.1, 1.0])).velocities == [0.1, 1.0]
    assert microimpact.Case().velocities is None and microimpact.Case(velocities=None).grid == "log"
    with pytest.raises(ValueError, match=r"^velocities: must hold at least 2 velocities \(got 0\)$"):
        microimpact.Case(velocities=[])


@pytest.mark.parametrize("text", BAD_VALUES, ids=lambda t: t.replace("\n", ";"))
def test_value_errors_have_the_command_lines_words(text, scratch):
    path = scratch / "bad.toml"
    path.write_text(text + "\n")
    [message] = cli_lines(cli("check", path, expect=2).stderr, "error")
    with pytest.raises(ValueError) as from_file:
        microimpact.Case.from_file(path)
    assert str(from_file.value) == message
    with pytest.raises(ValueError) as from_keys:
        microimpact.Case(**keywords(text))
    assert f"{path}: {from_keys.value}" == message


@pytest.mark.parametrize("path", ALL_CASE_FILES, ids=lambda p: str(p.relative_to(SOURCE)))
def test_every_case_file_gets_the_verdict_of_microimpact_check(path):
    done = subprocess.run([CLI, "check", str(path)], capture_output=True, text=True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            microimpact.Case.from_file(path).check()
            verdict, message = 0, None
        except (ValueError, OSError) as e:
            verdict, message = 2, str(e)
    assert verdict == done.returncode, done.stderr
    if verdict == 2:
        assert [message] == cli_lines(done.stderr, "error")
    said = [str(w.message) for w in caught if issubclass(w.category, microimpact.MicroimpactWarning)]
    assert said == cli_lines(done.stderr, "note") + cli_lines(done.stderr, "warning")


def test_files_that_cannot_be_read(scratch):
    missing = scratch / "missing.toml"
    with pytest.raises(FileNotFoundError, match=f"^{missing}: cannot open: No such file or directory$"):
        microimpact.Case.from_file(missing)
    with pytest.raises(IsADirectoryError, match=f"^{scratch}: cannot open: is a directory$"):
        microimpact.Case.from_file(scratch)
    [message] = cli_lines(cli("check", "/dev/zero", expect=2).stderr, "error")
    with pytest.raises(ValueError) as not_a_case:
        microimpact.Case.from_file("/dev/zero")
    assert str(not_a_case.value) == message
    with pytest.raises(TypeError):
        microimpact.Case.from_file(42)


def test_a_nul_in_the_file_name_is_refused_not_cut(scratch):
    # The C library would open the name up to the NUL: the good file before it.
    good = scratch / "a.toml"
    good.write_text("damping = 0.1\n")
    for path in (f"{good}\x00junk", f"{good}\x00".encode()):
        with pytest.raises(ValueError, match=rf"^{good}\\x00(junk)?: cannot open: the file name holds a NUL character$"):
            microimpact.Case.from_file(path)


@pytest.mark.parametrize("keys, error, message", [
    ({"adhesion_law": "\udcff"}, ValueError, r'^adhesion_law: unknown value "\\udcff" \(expected "tomas" or "plastic-core"\)$'),
    ({"grid": "lo\udcffg"}, ValueError, r'^grid: unknown value "lo\\udcffg" \(expected "log" or "linear"\)$'),
    ({"\udcff": 1.0}, TypeError, r"^\\udcff: unknown key \(expected one of: radius, "),
])
def test_text_that_is_not_utf8_is_a_value_or_type_error_with_a_message(keys, error, message):
    # A lone surrogate (what os.fsdecode makes of a byte that is not UTF-8) shown escaped,
    # not pybind11's internal cast error.
    with pytest.raises(error, match=message):
        microimpact.Case(**keys)


def test_the_default_mass_note_is_a_warning():
    note = r"^mass: not given, so the default 1\.8e-15 kg is used"
    for make in (lambda: microimpact.Case(radius=1e-6), lambda: microimpact.Case().replace(radius=1e-6)):
        with pytest.warns(microimpact.MicroimpactWarning, match=note) as caught:
            make()
        assert caught[0].filename == __file__  # the caller's line, not the module's
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        microimpact.Case(radius=1e-6, density=2000.0)


def test_literature_keys_set_the_model_inputs():
    # docs/model.md section 1.5: E_star = 2 effective_modulus; DMT F_H0 = 2 pi R w; the keys
    # they replace read as None and are refused together with them.
    case = microimpact.Case(effective_modulus=38.6e9, surface_energy=0.004, pull_off="dmt")
    assert case.derived["E_star"] == 2 * 38.6e9
    assert case["young"] is None and case["adhesion_force"] is None and case["hamaker"] is None
    assert case["pull_off"] == "dmt" and case["surface_energy"] == 0.004
    with pytest.raises(ValueError, match=r"^effective_modulus: cannot be given together with young: "):
        microimpact.Case(effective_modulus=38.6e9, young=75e9)
    with pytest.raises(TypeError, match=r"^pull_off: expected a string \("):
        microimpact.Case(surface_energy=0.004, pull_off=1)


def test_oblique_cases_are_the_command_lines_run_only():
    # docs/python.md: the module simulates head-on impacts; an oblique case is refused, not run head-on.
    case = microimpact.Case(friction=0.3, impact_angle=30.0)
    case.check()  # valid, as `microimpact check` says
    for simulate in (lambda: case.run(v0=1.0), lambda: case.sweep(), lambda: case.thresholds()):
        with pytest.raises(ValueError, match="impact_angle: an oblique impact key: only `microimpact run`"):
            simulate()
    assert "friction" not in microimpact.KEYS and case["friction"] == 0.3 and case.impact_angle == 30.0


def key_table_rows():
    """`microimpact check --keys`: the rows (key, unit, default, valid, meaning) after its header."""
    lines = cli("check", "--keys").stdout.splitlines()
    assert lines[0] == "# key\tunit\tdefault\tvalid\tmeaning"
    return [line.split("\t") for line in lines[1:]]


def test_check_keys_lists_the_key_table_that_help_case_shows():
    """The command line's key table is the core's (the one behind _core.KEYS and help(Case)):
    the same keys in the same order with the same units, ranges and meanings, the defaults the
    empty case's; beyond them only the oblique keys, which Python does not simulate."""
    rows = key_table_rows()
    assert all(len(row) == 5 for row in rows) and len({row[0] for row in rows}) == len(rows)
    from microimpact import _core
    head_on = [row for row in rows if row[0] in microimpact.KEYS]
    assert [(k, u, v, m) for k, u, _, v, m in head_on] == [(k, u, v, m) for k, u, _, m, v in _core.KEYS]
    defaults = microimpact.Case()
    for key, _, default, _, _ in head_on:
        assert (None if default == "absent" else json.loads(default)) == defaults[key], key
    oblique = [row[0] for row in rows if row[0] not in microimpact.KEYS]
    assert "friction" in oblique and "impact_angle" in oblique
    for key in oblique:
        assert f"`{key}`" in (SOURCE / "docs" / "model.md").read_text(encoding="utf-8")


def test_docs_cli_md_names_every_key_for_a_new_case():
    text = (SOURCE / "docs" / "cli.md").read_text(encoding="utf-8")
    section = text.split("## A new case", 1)[1].split("\n## ", 1)[0]
    missing = [key for key, *_ in key_table_rows() if f"`{key}`" not in section]
    assert missing == []
