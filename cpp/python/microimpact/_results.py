"""The results of one impact, a sweep, a threshold search, a scatter and reproduce (docs/python.md,
"Results"): typed objects made from what _core returns, the JSON documents read in _records."""

import collections.abc
import dataclasses
import datetime
from typing import Dict, List, Optional

import numpy as np

from . import _core
from ._records import ImpactWarning, Provenance, _MappingRecord as _Record, _record

#: The columns of Case.sweep(), those of the CSV of `microimpact sweep` in its order: name -> unit.
COLUMNS = {name: unit for name, unit in _core.COLUMNS}
_EXTRA = dict(init=True, default=None)  # members beside the document's (not in its mapping)


def _quantity(x, unit, digits=6):
    return "-" if x is None else f"{x:.{digits}g} {unit}".rstrip()


@_record
class RunReport(_Record):
    """One impact (docs/model.md section 4.2): the members of ``microimpact run --json``, JSON
    null as None; ``trace`` the trajectory with trace=True (TRACE_COLUMNS), else None."""
    v0: float
    cor: Optional[float]
    outcome: str
    yielded: bool
    h_U: Optional[float]
    F_U: Optional[float]
    F_HA: Optional[float]
    h_A: Optional[float]
    contact_time: Optional[float]
    steps: int
    E_in: Optional[float]
    E_out: Optional[float]
    W_damping: Optional[float]
    W_contact: Optional[float]
    W_contact_closed_form: Optional[float]
    W_plastic: Optional[float]
    W_adhesion: Optional[float]
    failure: Optional[str]
    provenance: Provenance
    trace: Optional[Dict[str, np.ndarray]] = dataclasses.field(**_EXTRA)

    def __str__(self):
        head = f"impact at v0 = {self.v0:.6g} m/s ({self.provenance.integrator}): {self.outcome}"
        if self.failure:
            head += f" ({self.failure})"
        lines = [head + ("" if self.cor is None else f", COR = {self.cor:.6g}"),
                 f"  yielded: {'yes' if self.yielded else 'no'}, contact time {_quantity(self.contact_time, 's')}, "
                 f"{self.steps} steps",
                 f"  energy in {_quantity(self.E_in, 'J')}, out {_quantity(self.E_out, 'J')}; work of damping "
                 f"{_quantity(self.W_damping, 'J')}, plastic {_quantity(self.W_plastic, 'J')}, adhesion "
                 f"{_quantity(self.W_adhesion, 'J')}"]
        return "\n".join(lines)

    def __repr__(self):
        return f"<RunReport v0={self.v0!r} outcome={self.outcome!r} cor={self.cor!r}>"


@_record
class Sticking(_Record):
    """A critical sticking velocity: the outcomes below and above it, and whether it coincides
    with the yield velocity (docs/model.md section 6.2)."""
    v0: float
    below: str
    above: str
    coincides_with_yield: bool


@_record
class Thresholds(_Record):
    """The thresholds of a COR curve (``microimpact thresholds --json``): every critical sticking
    velocity, the yield velocity (None: never yields on the grid, 0: at any velocity), the
    impacts of the search; ``v0`` the velocities of the sweep, None for the case's grid."""
    sticking_velocities: List[float]
    yield_velocity: Optional[float]
    sticking: List[Sticking]
    impacts: int
    warnings: List[ImpactWarning]
    provenance: Provenance
    v0: Optional[np.ndarray] = dataclasses.field(**_EXTRA)

    def __repr__(self):
        return f"<Thresholds sticking_velocities={self.sticking_velocities!r} yield_velocity={self.yield_velocity!r}>"


@_record
class Percentiles(_Record):
    p05: Optional[float]
    p25: Optional[float]
    p50: Optional[float]
    p75: Optional[float]
    p95: Optional[float]


@_record
class Band(_Record):
    """The COR over the samples at one grid velocity (bands.csv)."""
    v0: float
    samples_used: int
    unfinished: int
    failed: int
    cor: Optional[Percentiles]
    p_stick: Optional[float]
    p_stick_se: Optional[float]
    nominal_cor: Optional[float]


@_record
class ThresholdSpread(_Record):
    """A threshold over the samples (thresholds.csv): the samples of each class, the
    percentiles over the located ones, the nominal case's value and class."""
    located: int
    below_grid: int
    none_on_grid: int
    undetermined: int
    percentiles: Optional[Percentiles]
    nominal: Optional[float]
    nominal_status: str
    further_transitions: Optional[int] = None


@_record
class Scatter(_Record):
    """The scatter of a material (``microimpact scatter --json``): the bands, the thresholds
    ``v_c`` and ``v_Y`` over the samples, the provenance with the sampling; ``band_table``
    (bands.csv) and ``sample_table`` (samples.csv) as numpy arrays."""
    bands: List[Band]
    thresholds: Dict[str, ThresholdSpread]
    provenance: Provenance
    band_table: Dict[str, np.ndarray] = dataclasses.field(**_EXTRA)
    sample_table: Dict[str, np.ndarray] = dataclasses.field(**_EXTRA)

    def __repr__(self):
        return f"<Scatter of {self.provenance.samples} samples over {len(self.bands)} velocities>"


class Sweep(collections.abc.Mapping):
    """A COR curve: the columns of ``microimpact sweep`` (COLUMNS) as numpy arrays, one element
    per velocity, as attributes (``sweep.cor``) and as a mapping (``sweep["cor"]``);
    ``attrs`` its provenance: program, version, case (a Case), options, date (UTC)."""

    __slots__ = ("_columns", "attrs")

    def __init__(self, columns, attrs):
        object.__setattr__(self, "_columns", columns)
        object.__setattr__(self, "attrs", attrs)

    def __getitem__(self, name):
        return self._columns[name]

    def __iter__(self):
        return iter(self._columns)

    def __len__(self):
        return len(self._columns)

    def __getattr__(self, name):
        try:
            return object.__getattribute__(self, "_columns")[name]
        except KeyError:
            raise AttributeError(f"'Sweep' object has no attribute {name!r}") from None

    def __setattr__(self, name, value):
        raise AttributeError("a Sweep is read-only")

    def __reduce__(self):
        return Sweep, (self._columns, self.attrs)  # pickle, multiprocessing

    def __dir__(self):
        return list(super().__dir__()) + list(self._columns)

    def __repr__(self):
        return f"<Sweep of {len(self._columns['v0'])} velocities of {self.attrs['case']!r}>"

    def to_frame(self):
        """The columns as a pandas DataFrame (its ``attrs`` these); ImportError without pandas."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Sweep.to_frame needs pandas (Debian: python3-pandas; pip: pandas)") from e
        frame = pandas.DataFrame(dict(self._columns))
        frame.attrs.update(self.attrs)
        return frame


@dataclasses.dataclass(frozen=True)
class Reproduction:
    """The numbers of ``microimpact reproduce`` (its tables; no figures), by case name:
    ``curves`` each COR curve of CASES/cor_*.toml (a Sweep: curves/<case>.csv), ``thresholds``
    its Thresholds (curves/<case>.thresholds.csv), ``trajectories`` each impact of
    CASES/traj_*.toml at its v0 (a RunReport with its ``trace``: trajectories/<case>.trace.csv);
    ``diagnostics`` the warnings met (each also warned) and ``attrs`` the provenance (as a
    Sweep's, case None)."""
    curves: Dict[str, Sweep]
    thresholds: Dict[str, Thresholds]
    trajectories: Dict[str, RunReport]
    diagnostics: List[str]
    attrs: Dict[str, object]

    def __repr__(self):
        return f"<Reproduction of {len(self.curves)} curves and {len(self.trajectories)} trajectories>"


def sweep_attrs(case, options):
    """The provenance of a Sweep (the program, its version, the case, the options, the date)."""
    return {"program": "microimpact", "version": _core.__version__, "case": case, "options": dict(options),
            "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}


def sweep_keys(case, v0):
    """The keys of `case` with the velocities `v0` as its grid (--v0-list): the grid keys out."""
    keys = {k: v for k, v in case.given.items() if k not in ("v_min", "v_max", "n_points", "grid", "velocities")}
    keys["velocities"] = v0
    return keys

