"""The result of Case.fit (docs/python.md, "Fitting"): the members of `microimpact fit --json`
as typed records, and the FitResult made of them as scipy and lmfit users expect it."""

import dataclasses
import threading
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import _core
from ._records import Provenance, _Record, _record, parse


@_record
class Param(_Record):
    """A fitted key: its value, standard error and 95 % interval (None where the data do not
    determine it: ``undetermined_reason`` says why), its bounds, scale and start."""
    value: float
    stderr: Optional[float]
    ci95: Optional[Tuple[float, ...]]
    determined: bool
    undetermined_reason: Optional[str]
    at_bound: bool
    bounds: Tuple[float, ...]
    scale: str
    start: float
    name: str = dataclasses.field(default="")

    @property
    def interval(self):
        """The 95 % interval (lo, hi), or None."""
        return self.ci95

    def __repr__(self):
        return f"<Param {self.name} = {self.value!r} +/- {self.stderr!r}>"


@_record
class SigmaBin(_Record):
    v0_range: Tuple[float, ...]
    points: int
    residuals: int
    sigma: float
    floored: bool


@_record
class Combination(_Record):
    keys: List[str]
    scales: List[str]
    exponents: List[float]
    stderr: float


@_record
class ThresholdInterval(_Record):
    threshold: str
    value: float
    ci95: Optional[Tuple[float, ...]]
    stderr_ln: Optional[float]
    extrapolated: bool
    method: str
    gradient_ln: Dict[str, float]
    reason: Optional[str]


@_record
class FitThresholds(_Record):
    sticking_velocities: List[float]
    yield_velocity: Optional[float]
    intervals: List[ThresholdInterval]


@_record
class Point(_Record):
    v0: float
    cor: float
    sigma: float
    model: float
    residual: float
    outcome: str
    yielded: bool
    stuck_both: bool
    near_yield_jump: bool
    at_sticking_threshold: bool


@_record
class Request(_Record):
    data: Optional[str]
    sigma: Optional[str]
    integrator: str
    method: str
    starts: int
    seed: int
    max_iterations: int


@_record
class FitDocument(_Record):
    """Every member of ``microimpact fit --json`` (docs/formats.md, "Fit outputs"), typed."""
    parameters: Dict[str, Param]
    chi2: float
    chi2_reduced: Optional[float]
    sigma_given: bool
    sigma_source: str
    sigma_bins: List[SigmaBin]
    n: int
    p: int
    n_stuck_both: int
    dof: int
    quantile: Optional[float]
    keys: List[str]
    correlation: List[List[Optional[float]]]
    covariance_scaled: List[List[float]]
    degenerate: bool
    undetermined: List[str]
    determined_combinations: List[Combination]
    thresholds: Optional[FitThresholds]
    predicted_decrease: Optional[float]
    converged: bool
    stop_reason: str
    iterations: int
    total_iterations: int
    starts: int
    probes: int
    screened: int
    invalid_points: int
    yield_cells: int
    impacts: int
    points: List[Point]
    request: Request
    provenance: Provenance
    thresholds_reason: Optional[str] = None


@dataclasses.dataclass(frozen=True)
class Correlation:
    """The correlation of the fitted keys: ``matrix`` (NaN where a key is not determined),
    its rows and columns the keys ``names``; ``correlation["a", "b"]`` one entry."""
    matrix: np.ndarray
    names: Tuple[str, ...]

    def __getitem__(self, pair):
        a, b = pair
        return self.matrix[self.names.index(a), self.names.index(b)]


@dataclasses.dataclass(frozen=True, repr=False)
class FitResult:
    """The fit (docs/model.md section 12) as scipy's OptimizeResult and lmfit's MinimizerResult
    have it: ``success`` (the solver converged), ``message``, ``params`` (key -> Param),
    ``correlation``, ``chi2``, ``chi2_reduced``; the best-fit ``case``; ``points`` the data
    with the model at each point as numpy arrays; ``curve`` the fitted curve and its pointwise 95 %
    band on a fine grid as numpy arrays (``v0``, ``cor``, ``band_lo``, ``band_hi``: the columns of
    ``fit --out``'s fit_curve.csv), computed when first asked for (its 200 x 121 impacts are what
    ``fit --out`` adds to ``fit``); ``document`` every member of ``fit --json``; ``report`` (and
    ``str(result)``) the readable report ``microimpact fit`` prints."""
    success: bool
    message: str
    params: Dict[str, Param]
    correlation: Correlation
    chi2: float
    chi2_reduced: Optional[float]
    case: object
    points: Dict[str, np.ndarray]
    document: FitDocument
    report: str

    def __post_init__(self):
        # _core's FitCurveSource until the curve is computed (then None), the curve, and the lock
        # that makes threads asking at once compute it once.
        for name, value in (("_curve_source", None), ("_curve", None), ("_lock", threading.Lock())):
            object.__setattr__(self, name, value)

    @property
    def curve(self):
        """The fitted curve and its 95 % band (fit_curve.csv's columns), computed once, on first use."""
        with self._lock:
            if self._curve is None and self._curve_source is not None:  # None for a FitResult made by hand
                object.__setattr__(self, "_curve", _core.fit_curve(self._curve_source))
                object.__setattr__(self, "_curve_source", None)
        return self._curve

    def __getstate__(self):
        # The core's source does not pickle: the pickle holds the curve, computed if need be.
        return dict(self.__dict__, _curve=self.curve, _curve_source=None, _lock=None)

    def __setstate__(self, state):
        self.__dict__.update(state, _lock=threading.Lock())

    def __str__(self):
        return self.report

    def __repr__(self):
        values = ", ".join(f"{k}={p.value:.6g}" for k, p in self.params.items())
        return f"<FitResult success={self.success} {values} chi2_reduced={self.chi2_reduced!r}>"


def _points(table):
    """fit.csv's columns as _core hands them back (io's fit_point_columns), the outcome by name."""
    return {name: np.array([_core.OUTCOMES[c] for c in a]) if name == "outcome" else a for name, a in table.items()}


def _message(doc, warnings):
    state = "converged" if doc.converged else "did not converge"
    return f"{state} ({doc.stop_reason})" + "".join(f"; {w}" for w in warnings)


def best_case(start, doc):
    """The start case with each free key at its fitted value, as fitted.toml has it: a free
    young (poisson) without a given substrate_young (substrate_poisson) keeps the substrate
    at the start's, as the fit did (docs/formats.md, "Fit outputs")."""
    changes = {k: p.value for k, p in doc.parameters.items()}
    for substrate, particle in (("substrate_young", "young"), ("substrate_poisson", "poisson")):
        if particle in changes and substrate not in start.given:
            changes[substrate] = start[substrate]
    return start.replace(**changes)


def fit_result(text, start, warnings, points, curve_source, report):
    """The FitResult of the JSON text, the points, the curve's source and the report of _core.fit
    for the case `start`."""
    doc = parse(text, FitDocument)
    if doc.request.data == "":
        object.__setattr__(doc.request, "data", None)  # columns given, no file
    for k, p in doc.parameters.items():
        object.__setattr__(p, "name", k)
    params = dict(doc.parameters)
    matrix = np.array([[np.nan if x is None else x for x in row] for row in doc.correlation], dtype=np.float64)
    result = FitResult(doc.converged, _message(doc, warnings), params, Correlation(matrix, tuple(doc.keys)), doc.chi2,
                       doc.chi2_reduced, best_case(start, doc), _points(points), doc, report)
    object.__setattr__(result, "_curve_source", curve_source)
    return result
