"""microimpact from Python: the normal impact of an adhesive, elastic-plastic micro-particle.

The same core library as the ``microimpact`` program, numbers in and typed results out::

    import microimpact
    case = microimpact.Case.from_file("cases/cor_pf500_d035.toml")
    report = case.run(v0=1.0)            # a RunReport: report.cor, report.outcome, ...
    curve = case.sweep()                 # a Sweep: the columns of `microimpact sweep` as numpy arrays
    print(report.cor, curve.cor.max(), case.thresholds().yield_velocity)

Every number is the command line's, bit for bit; every refusal is its message (ValueError or
TypeError), every warning its warning (``warnings.warn``). SI units throughout. The API is
described in docs/python.md, the model and every case key in docs/model.md.
"""

import collections.abc
import numbers
import os
import warnings

import numpy as np

from . import _core, _keys
from ._fit import Correlation, FitResult, Param, fit_arguments as _fit_arguments, fit_result as _fit_result, \
    max_iterations_argument as _max_iterations
from ._progress import progress_callback as _progress, run_with_bar as _run_with_bar
from ._records import ImpactWarning, Provenance, parse as _parse
from ._results import COLUMNS, Band, Percentiles, Reproduction, RunReport, Scatter, Sticking, Sweep, Thresholds, \
    ThresholdSpread, sweep_attrs as _sweep_attrs, sweep_keys as _sweep_keys
from ._scatter import vary_texts as _vary_texts

__version__ = _core.__version__
__all__ = ["Case", "RunReport", "Sweep", "Thresholds", "Sticking", "Scatter", "Band", "ThresholdSpread", "Percentiles",
           "FitResult", "Param", "Correlation", "Reproduction", "reproduce", "Provenance", "ImpactWarning", "MicroimpactWarning",
           "NumericalFailureWarning", "NumericalFailure", "KEYS", "COLUMNS", "TRACE_COLUMNS", "THRESHOLD_CLASSES"]

KEYS = _keys.KEYS
#: The columns of Case.run(trace=True).trace (the trace table of docs/formats.md): name -> unit.
TRACE_COLUMNS = {"step": "", "t": "s", "h": "m", "v": "m/s", "F": "N", "F_d": "N", "branch": ""}
#: The classes of a sample's threshold in Case.scatter (docs/model.md section 11.3).
THRESHOLD_CLASSES = tuple(_core.THRESHOLD_CLASSES)
_OUTCOMES = np.array(_core.OUTCOMES)
_BRANCHES = np.array(_core.BRANCHES)
_THRESHOLD_CLASSES = np.array(THRESHOLD_CLASSES)


class MicroimpactWarning(UserWarning):
    """What the command line prints as ``microimpact: warning: ...`` or ``note: ...``."""


class NumericalFailureWarning(MicroimpactWarning):
    """An impact broke a validity check of docs/model.md section 4.3: it is marked ``failed``
    and has no COR (the command line writes its outputs and exits with status 3)."""


class NumericalFailure(RuntimeError):
    """A threshold search met a failed impact, so no threshold is given (the command line
    exits with status 3)."""


def _warn(notices, stacklevel=2):
    """Each notice as a warning; stacklevel as warnings.warn's, counted from the caller of
    _warn (2, for a Case method: the line of the user's code that called it)."""
    for kind, text in notices:
        category = NumericalFailureWarning if kind == "failure" else MicroimpactWarning
        warnings.warn(text, category, stacklevel=stacklevel + 1)


def _raise_search_error(error):
    """What stopped a threshold search (_core's search_error), raised as the command line fails."""
    if error is not None:
        kind, message = error
        raise (NumericalFailure if kind == "failure" else RuntimeError)(message)


def _check_type(name, value, kind):
    if kind is int and (isinstance(value, bool) or not isinstance(value, numbers.Integral)):
        raise TypeError(f"{name}: expected an integer, got {type(value).__name__}")
    if kind is not int and not isinstance(value, kind):
        raise TypeError(f"{name}: expected {kind.__name__}, got {type(value).__name__}")
    return value


def _jobs(jobs):
    return int(_check_type("jobs", jobs, int))  # its range: study's, in _core


def _velocities(v0):
    if v0 is None:
        return None
    a = np.asarray(v0)
    if a.dtype.kind not in "iuf":
        raise TypeError(f"v0: expected a sequence of numbers, got {a.dtype} values")
    if a.ndim != 1:
        raise ValueError("v0: a sweep takes a sequence of velocities (one impact: case.run(v0))")
    return a.astype(np.float64)


def _made(data, stacklevel=3):
    case = Case.__new__(Case)
    case._set(data, stacklevel)
    return case


def _restore_case(given, source):
    return _made(_core.case_from_keys(given, source))


class Case(collections.abc.Mapping):
    """A case: the keys of a case file (docs/model.md section 1.1), validated, with its derived
    constants. ``Case(**keys)`` takes the case-file key names (None or an absent key: its
    default; ``Case(**case)`` is the case again); ``Case.from_file(path)`` reads a case file.
    Both refuse what the command line refuses, with its words (TypeError for an unknown key or
    a value of the wrong type, ValueError for a value outside its range). A case is
    read-only: its keys as attributes (``case.damping``) or as a mapping (``case["damping"]``,
    ``dict(case)``); ``case.replace(damping=0.2)`` makes another; ``case.to_toml()`` and
    ``case.to_file(path)`` write it as a case file."""

    __slots__ = ("_data", "_values")

    def __init__(self, **keys):
        self._set(_core.case_from_keys(_keys.without_implied(keys)), 2)

    __init__.__signature__ = _keys.signature()
    __init__.__doc__ = ("Case(*, KEY=VALUE, ...): the keys, each with its kind, unit, default, valid range and "
                        "meaning (docs/model.md section 1.1; the oblique keys of section 13 are taken too):\n")

    @classmethod
    def from_file(cls, path):
        """The case of a case file (``cases/*.toml`` or any file in the language of docs/model.md
        section 1.3). FileNotFoundError or OSError when it cannot be read."""
        return _made(_core.case_from_file(os.fspath(path)))

    def __reduce__(self):
        # pickle, copy, multiprocessing: the keys given and the file they came from.
        return _restore_case, (self.given, self.path or "")

    def _set(self, data, stacklevel):
        object.__setattr__(self, "_data", data)
        object.__setattr__(self, "_values", data.values())
        _warn(data.notices(), stacklevel + 1)

    def __setattr__(self, name, value):
        raise AttributeError(f"a Case is read-only: case.replace({name}=...) makes another")

    def __getattr__(self, name):
        if not name.startswith("_") and name in self._values:
            return self._values[name]
        raise AttributeError(f"'Case' object has no attribute {name!r}")

    def __getitem__(self, key):
        return self._values[key]

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)

    def __dir__(self):
        return list(super().__dir__()) + list(self._values)

    def __repr__(self):
        if self.path is not None:
            return f"Case.from_file({self.path!r})"
        return "Case(" + ", ".join(f"{k}={v!r}" for k, v in self.given.items()) + ")"

    @property
    def path(self):
        """The case file, as given to from_file; None for a case made from keywords."""
        return self._data.source or None

    @property
    def given(self):
        """The keys given (in the file or as keywords), in their order, with their values."""
        return self._data.given()

    @property
    def derived(self):
        """The derived constants of docs/model.md section 1.2 that every table's header lists:
        E_star [Pa], k_H [N/m^1.5], h_Y [m], F_Y [N], kappa_p [-], p_vdW [Pa], gamma [J/m^2],
        s_c [m]; None where undefined (h_Y, F_Y, kappa_p of an elastic case)."""
        return self._data.derived()

    def replace(self, **changes):
        """Another case: the keys given here with these changed (None removes a key), read as
        Case(**keys). Keys not given keep following their defaults (substrate_young the
        particle's young, ...)."""
        keys = dict(self.given)
        keys.update(changes)
        return _made(_core.case_from_keys({k: v for k, v in keys.items() if v is not None}))

    def to_toml(self):
        """The case as a case file (docs/model.md section 1.3): the keys given, in their order,
        each value as the shortest text that reads back to it; Case.from_file reads it back
        to an equal case."""
        lines = [f"# a case of microimpact {__version__} (Case.to_toml)"]
        lines += [f"{key} = {_case_value(value)}" for key, value in self.given.items()]
        return "\n".join(lines) + "\n"

    def to_file(self, path, overwrite=False):
        """Writes to_toml() as the file `path`, whole or not at all; an existing file is kept
        (FileExistsError) unless overwrite=True. OSError when it cannot be written."""
        _check_type("overwrite", overwrite, bool)
        _core.write_case_file(os.fspath(path), self.to_toml(), overwrite)

    def check(self):
        """What ``microimpact check`` checks, without simulating: the pre-run checks of a sweep
        over the grid and, with a v0 key, of an impact at v0 (ValueError; warnings as warned)."""
        _warn(_core.check(self._data))

    def run(self, v0=None, integrator="reference", trace=False):
        """One impact at v0 [m/s] (default: the case's v0 key) with the reference scheme
        (docs/model.md section 5, the Fortran's to the bit) or the adaptive one (section 8).
        Returns a RunReport: the members of ``microimpact run --json`` as typed attributes
        (None for null) and, with trace=True (reference only), ``report.trace``: a dict of numpy
        arrays, one entry per step from step 0 (TRACE_COLUMNS). An impact that fails a validity
        check (docs/model.md section 4.3) has outcome "failed", no COR, and a
        NumericalFailureWarning."""
        _check_type("integrator", integrator, str)
        _check_type("trace", trace, bool)
        text, trace_arrays, notices = _core.run(self._data, v0, integrator, trace)
        if trace_arrays is not None:
            trace_arrays["branch"] = _BRANCHES[trace_arrays["branch"]]
        report = _parse(text, RunReport, trace=trace_arrays)
        _warn(notices)
        return report

    def sweep(self, v0=None, jobs=0, progress=None, as_frame=False):
        """The COR curve: one reference impact per velocity of the case's grid (v_min, v_max,
        n_points), or of the velocities v0 [m/s] if given, on `jobs` threads (0: all cores;
        the results do not depend on it). Returns a Sweep: the columns of ``microimpact sweep``
        (COLUMNS) as numpy arrays, float64 (NaN for null), ``outcome`` str, ``yielded`` bool,
        ``steps`` int64, and its provenance ``attrs``; with as_frame=True its to_frame(), a
        pandas DataFrame. Failed impacts are marked (outcome "failed", NaN) with a
        NumericalFailureWarning. Ctrl-C stops it between impacts (KeyboardInterrupt)."""
        jobs = _jobs(jobs)
        _check_type("as_frame", as_frame, bool)
        if as_frame:
            import pandas  # noqa: F401 (before the work: ImportError at once if pandas is missing)
        velocities = _velocities(v0)
        bar = _progress(progress, "sweep " + self._label())
        table, notices = _run_with_bar(bar, lambda: _core.sweep(self._data, velocities, jobs, bar))
        table["outcome"] = _OUTCOMES[table["outcome"]]
        _warn(notices)
        curve = Sweep(table, _sweep_attrs(self, {"v0": velocities, "jobs": jobs, "integrator": "reference"}))
        return curve.to_frame() if as_frame else curve

    def thresholds(self, v0=None, jobs=0, progress=None):
        """Every critical sticking velocity and the yield velocity (docs/model.md section 6.2),
        located to 1e-6 relative, from the sweep over the case's grid or over the velocities
        v0 [m/s] (ascending; as ``thresholds --v0-list``): a Thresholds with the members of
        ``microimpact thresholds --json`` and ``v0``. NumericalFailure when an impact of the
        search failed, RuntimeError when one ended unfinished; Ctrl-C stops it between impacts."""
        jobs = _jobs(jobs)
        data = self._data
        if v0 is not None:
            velocities = _velocities(v0)
            data = self._with_grid(velocities)
        bar = _progress(progress, "thresholds " + self._label())
        text, notices, error = _run_with_bar(bar, lambda: _core.thresholds(data, jobs, bar))
        _warn(notices)
        _raise_search_error(error)
        return _parse(text, Thresholds, v0=None if v0 is None else velocities)

    def scatter(self, vary, samples, seed, integrator="adaptive", jobs=0, progress=None):
        """The scatter of a material (docs/model.md section 11), as ``microimpact scatter``:
        `samples` cases drawn with GSL's mt19937 seeded by `seed` (1 to 4294967295), each real
        key of `vary` from its distribution, one COR curve over the case's grid and one
        threshold search per sample, with `integrator` ("adaptive", the command's default, or
        "reference"), on `jobs` threads (the results do not depend on it). `vary`: a dict
        {key: (distribution, a, b)} or {key: "distribution:a:b"}, or a list of the command
        line's "KEY=DIST" (normal:MEAN:SD, lognormal:MEDIAN:SIGMA, uniform:LO:HI). Returns a
        Scatter with the members of ``microimpact scatter --json`` (bands, thresholds,
        provenance), ``band_table`` (bands.csv as numpy arrays) and ``sample_table``
        (samples.csv). Failed impacts are counted, with a NumericalFailureWarning; Ctrl-C
        stops it between samples."""
        texts = _vary_texts(vary)
        samples = int(_check_type("samples", samples, int))
        seed = int(_check_type("seed", seed, int))
        _check_type("integrator", integrator, str)
        jobs = _jobs(jobs)
        bar = _progress(progress, "scatter " + self._label())
        text, table, bands, notices = _run_with_bar(
            bar, lambda: _core.scatter(self._data, texts, samples, seed, integrator, jobs, bar))
        _warn(notices)
        for name in ("v_c_status", "v_Y_status"):
            table[name] = _THRESHOLD_CLASSES[table[name]]
        return _parse(text, Scatter, sample_table=table, band_table=bands)

    def fit(self, data, free, bounds=None, integrator="adaptive", starts=8, seed=1, jobs=0, max_iterations=100,
            progress=None, sigma=None):
        """Fits the keys `free` (a list, or the command line's "KEY,KEY") to measured COR data
        (docs/model.md section 12), as ``microimpact fit CASE --data ... --json``: `data` is the
        path of a COR data file (docs/formats.md), a mapping or a pandas DataFrame with the
        columns v0 [m/s], cor [-] and optionally sigma [-]; `bounds` a dict {key: (lo, hi)} in
        the key's unit (the defaults otherwise); integrator, starts, seed, jobs, max_iterations
        as the command's flags (the result does not depend on jobs); progress: None or a
        callable (iterations done, 0), called after solver iterations; sigma: None (the data's
        sigma, else one pooled estimate) or "binned" (``--sigma binned``). Returns a FitResult
        (success, message, params, correlation, chi2_reduced, the best-fit case, the fitted curve
        and its 95 % band, ...; str(result) is the command line's report). A fit
        that did not converge, or with keys the data do not determine, warns
        (MicroimpactWarning) as the command line does. Refusals are ValueError with the
        command's words; Ctrl-C stops it after a solver iteration."""
        args = _fit_arguments(data, free, bounds, integrator, starts, seed) + (_jobs(jobs),)
        if progress is not None and not callable(progress):
            raise TypeError(f"progress: expected None or a callable (done, total), got {type(progress).__name__}")
        if sigma is not None and not isinstance(sigma, str):
            raise TypeError(f"sigma: expected None or \"binned\", got {type(sigma).__name__}")
        text, report, points, curve_source, notices = _core.fit(self._data, *args, _max_iterations(max_iterations), sigma or "",
                                                 progress)
        _warn([("warning", w) for w in notices])
        return _fit_result(text, self, notices, points, curve_source, report)

    def _with_grid(self, velocities):
        """The case's data with `velocities` as its grid; the list's rules refuse them named as
        the argument v0 (``v0[2]: ...``), not as a key of the case's file."""
        keys = _sweep_keys(self, velocities.tolist())
        try:
            _core.case_from_keys(keys)
        except ValueError as e:
            text = str(e)
            raise ValueError("v0" + text[len("velocities"):] if text.startswith("velocities") else text) from None
        return _core.case_from_keys(keys, self._data.source)

    def _label(self):
        return os.path.splitext(os.path.basename(self.path))[0] if self.path else "case"


Case.__init__.__doc__ += _keys.key_lines(Case())
Case.__doc__ += "\n\n" + Case.__init__.__doc__


def reproduce(cases_dir, jobs=0, progress=None):
    """The numbers of ``microimpact reproduce --cases CASES_DIR`` (its tables; no figures):
    every COR curve of CASES_DIR/cor_*.toml with its thresholds, then every trajectory of
    CASES_DIR/traj_*.toml at its v0, `jobs` curves at once (0: all cores; the results do not
    depend on it); progress: None, True, False or a callable (cases done, cases). Returns a
    Reproduction. A directory that cannot be read or has no such case files, or a case the
    command line refuses: ValueError with its words; a failed impact of a curve:
    NumericalFailure (RuntimeError for an unfinished one of a search), as the command line
    fails. Ctrl-C stops it between impacts."""
    cases_dir = os.fspath(cases_dir)
    jobs = _jobs(jobs)
    bar = _progress(progress, "reproduce")
    curves, trajectories, notices, error = _run_with_bar(bar, lambda: _core.reproduce(cases_dir, jobs, bar))
    _warn(notices)
    _raise_search_error(error)
    options = {"v0": None, "jobs": jobs, "integrator": "reference"}
    sweeps, thresholds, impacts = {}, {}, {}
    for name, data, table, text in curves:
        case = _made(data)
        table["outcome"] = _OUTCOMES[table["outcome"]]
        sweeps[name], thresholds[name] = Sweep(table, _sweep_attrs(case, options)), _parse(text, Thresholds)
    for name, _, text, trace in trajectories:
        trace["branch"] = _BRANCHES[trace["branch"]]
        impacts[name] = _parse(text, RunReport, trace=trace)
    attrs = _sweep_attrs(None, {"cases_dir": cases_dir, "jobs": jobs})
    return Reproduction(sweeps, thresholds, impacts, [text for _, text in notices], attrs)


def _case_value(value):
    """A value in the case language: repr's shortest round-trip text of a float (always with
    a point or an exponent, so a real stays a real), an int, a word in quotes, a list."""
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, list):
        return "[" + ", ".join(repr(float(x)) for x in value) + "]"
    return repr(value)
