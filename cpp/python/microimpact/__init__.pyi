# Type stubs of the package microimpact (__init__.py and its modules; docs/python.md): the public
# API. Case.__init__'s keywords and the Case docstring's key list are the key table's (python.stubs
# checks them against it).
import os
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any, Literal, overload

import numpy as np
import numpy.typing as npt

__version__: str
__all__: list[str]

KEYS: dict[str, str]
COLUMNS: dict[str, str]
TRACE_COLUMNS: dict[str, str]
THRESHOLD_CLASSES: tuple[str, ...]

_Progress = bool | Callable[[int, int], object] | None
_Columns = dict[str, npt.NDArray[Any]]
_Data = str | os.PathLike[str] | Mapping[str, Sequence[float] | npt.ArrayLike] | Any  # Any: a pandas DataFrame

class MicroimpactWarning(UserWarning): ...
class NumericalFailureWarning(MicroimpactWarning): ...
class NumericalFailure(RuntimeError): ...

class _Record:
    def as_dict(self) -> dict[str, Any]: ...

class _MappingRecord(_Record, Mapping[str, Any]):
    def __getitem__(self, name: str) -> Any: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...

class Provenance(_MappingRecord):
    program: str
    version: str
    implementation: str
    command: str
    case: str | None
    integrator: str | None
    v0_list: str | None
    vary: list[str] | None
    seed: int | None
    generator: str | None
    samples: int | None
    draws: Any
    inputs: dict[str, Any]
    derived: dict[str, float] | None

class ImpactWarning(_MappingRecord):
    kind: str
    v0: float
    value: float
    limit: float

class RunReport(_MappingRecord):
    v0: float
    cor: float | None
    outcome: str
    yielded: bool
    h_U: float | None
    F_U: float | None
    F_HA: float | None
    h_A: float | None
    contact_time: float | None
    steps: int
    E_in: float | None
    E_out: float | None
    W_damping: float | None
    W_contact: float | None
    W_contact_closed_form: float | None
    W_plastic: float | None
    W_adhesion: float | None
    failure: str | None
    provenance: Provenance
    trace: _Columns | None

class Sweep(Mapping[str, npt.NDArray[Any]]):
    attrs: dict[str, Any]
    v0: npt.NDArray[np.float64]
    cor: npt.NDArray[np.float64]
    outcome: npt.NDArray[np.str_]
    yielded: npt.NDArray[np.bool_]
    steps: npt.NDArray[np.int64]
    def __init__(self, columns: _Columns, attrs: dict[str, Any]) -> None: ...
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def __getattr__(self, name: str) -> npt.NDArray[Any]: ...
    def to_frame(self) -> Any: ...

class Sticking(_MappingRecord):
    v0: float
    below: str
    above: str
    coincides_with_yield: bool

class Thresholds(_MappingRecord):
    sticking_velocities: list[float]
    yield_velocity: float | None
    sticking: list[Sticking]
    impacts: int
    warnings: list[ImpactWarning]
    provenance: Provenance
    v0: npt.NDArray[np.float64] | None

class Reproduction:
    curves: dict[str, Sweep]
    thresholds: dict[str, Thresholds]
    trajectories: dict[str, RunReport]
    diagnostics: list[str]
    attrs: dict[str, Any]
    def __init__(self, curves: dict[str, Sweep], thresholds: dict[str, Thresholds],
                 trajectories: dict[str, RunReport], diagnostics: list[str], attrs: dict[str, Any]) -> None: ...

class Percentiles(_MappingRecord):
    p05: float | None
    p25: float | None
    p50: float | None
    p75: float | None
    p95: float | None

class Band(_MappingRecord):
    v0: float
    samples_used: int
    unfinished: int
    failed: int
    cor: Percentiles | None
    p_stick: float | None
    p_stick_se: float | None
    nominal_cor: float | None

class ThresholdSpread(_MappingRecord):
    located: int
    below_grid: int
    none_on_grid: int
    undetermined: int
    percentiles: Percentiles | None
    nominal: float | None
    nominal_status: str
    further_transitions: int | None

class Scatter(_MappingRecord):
    bands: list[Band]
    thresholds: dict[str, ThresholdSpread]
    provenance: Provenance
    band_table: _Columns
    sample_table: _Columns

class Param(_Record):
    name: str
    value: float
    stderr: float | None
    ci95: tuple[float, ...] | None
    determined: bool
    undetermined_reason: str | None
    at_bound: bool
    bounds: tuple[float, ...]
    scale: str
    start: float
    @property
    def interval(self) -> tuple[float, ...] | None: ...

class Correlation:
    matrix: npt.NDArray[np.float64]
    names: tuple[str, ...]
    def __init__(self, matrix: npt.NDArray[np.float64], names: tuple[str, ...]) -> None: ...
    def __getitem__(self, pair: tuple[str, str]) -> float: ...

class FitResult:
    success: bool
    message: str
    params: dict[str, Param]
    correlation: Correlation
    chi2: float
    chi2_reduced: float | None
    case: Case
    points: _Columns
    document: Any
    report: str
    def __init__(self, success: bool, message: str, params: dict[str, Param], correlation: Correlation, chi2: float,
                 chi2_reduced: float | None, case: Case, points: _Columns, document: Any, report: str) -> None: ...
    @property
    def curve(self) -> _Columns: ...

class Case(Mapping[str, Any]):
    """A case: the keys of a case file (docs/model.md section 1.1), validated. Case(*, KEY=VALUE, ...)
    takes the keys as keywords, each with its kind, unit, default, valid range (after ";": the rules
    that involve other keys) and meaning, as help(Case) lists them from the key table
    (cpp/core/src/case_keys.cpp; python.stubs checks this list against it):

        radius: real, m; default 6e-07; valid [1e-9, 1e-3]
            particle radius
        mass: optional real, kg; default absent; valid > 0; with radius R1, an implied density m1 / ((4/3) pi R1^3) in [1, 1e5] kg/m^3
            particle mass (absent: from density, else the default particle's)
        density: optional real, kg/m^3; default absent; valid [1, 1e5]; not with mass
            particle density: m1 = rho1 (4/3) pi R1^3
        radius2: optional real, m; default absent; valid [1e-9, 1]
            radius of the second body (absent: a plane)
        mass2: optional real, kg; default absent; valid > 0; with radius2 R2, an implied density m2 / ((4/3) pi R2^3) in [1, 1e5] kg/m^3
            mass of the second body (absent: a fixed body)
        density2: optional real, kg/m^3; default absent; valid [1, 1e5]; needs radius2; not with mass2
            density of the second body: m2 = rho2 (4/3) pi R2^3
        young: real, Pa; default 75000000000.0; valid [1e3, 1e13]
            particle Young's modulus
        poisson: real, dimensionless; default 0.17; valid (-1, 0.5)
            particle Poisson ratio
        substrate_young: real, Pa; default 75000000000.0; valid [1e3, 1e13]
            Young's modulus of the second body (absent: the particle's)
        substrate_poisson: real, dimensionless; default 0.17; valid (-1, 0.5)
            Poisson ratio of the second body (absent: the particle's)
        a0: real, m; default 3.36e-10; valid [1e-11, 1e-8]
            separation at zero force
        adhesion_force: real, N; default 5e-09; valid >= 0; adhesion alone must not press the contact in beyond R/2
            adhesion force of the unflattened contact (0: no adhesion)
        hamaker: real, J; default 3.216e-20; valid [0, 1e-17]
            Hamaker constant
        yield_strength: optional real, Pa; default absent; valid (0, 1e12]; kappa_p below the limit of the law (section 1.4)
            micro-yield strength (absent: purely elastic, never yields)
        damping: real, dimensionless; default 0.0; valid [0, 2]
            Tsuji damping factor alpha_d
        adhesion_law: word; default 'tomas'; valid one of "tomas", "plastic-core"
            pull-off after yield
        tail_eps: real, dimensionless; default 0.01; valid [1e-4, 1]
            detachment-tail cut-off: the fraction of the pull-off force left (1: no tail)
        effective_modulus: optional real, Pa; default absent; valid [1e3, 1e13]; not with young, poisson, substrate_young, substrate_poisson
            Johnson's effective modulus E*: sets E_star = 2 E*
        surface_energy: optional real, J/m^2; default absent; valid [0, 10]; needs pull_off; not with adhesion_force or work_of_adhesion
            surface energy gamma: with pull_off sets adhesion_force (and hamaker where absent)
        work_of_adhesion: optional real, J/m^2; default absent; valid [0, 20]; needs pull_off; not with adhesion_force or surface_energy
            work of adhesion w (2 gamma for like surfaces): as surface_energy
        pull_off: word; default absent; valid one of "dmt", "jkr", "tomas"; needs surface_energy or work_of_adhesion
            which pull-off force the surface energy gives
        restitution: optional real, dimensionless; default absent; valid [0.001867442731708021, 1]; the lower bound is the COR of damping = 2; not with damping
            COR of the adhesion-free, non-yielding contact: sets damping to its alpha_d
        n_hertz: integer; default 2000; valid integer in [50, 1e8]
            steps per Hertz contact time, at least
        n_gap: integer; default 20; valid integer in [1, 1e8]
            steps per a0 of travel at v_ref, at least
        max_steps: integer; default 100000000; valid integer in [1, 1e12]; at least half a contact time of steps (section 5.2)
            step budget of one impact
        v_min: real, m/s; default 0.01; valid finite, >= 1e-100; < v_max
            first velocity of a sweep
        v_max: real, m/s; default 50.0; valid finite, > 1e-100; > v_min; overlap guard (section 1.4)
            last velocity of a sweep
        n_points: integer; default 120; valid integer in [2, 1e6]
            velocities of a sweep, both ends included
        grid: word; default 'log'; valid one of "log", "linear"
            how the n_points velocities are spaced
        velocities: velocity list, m/s; default absent; valid 2 to 1e6 velocities, each finite, >= 1e-100, strictly ascending; overlap guard at the last (section 1.4); not with v_min, v_max, n_points or grid
            an explicit grid: the velocities of a sweep, as given
        v0: optional real, m/s; default absent; valid finite, >= 1e-100; overlap guard (section 1.4)
            impact velocity of a trajectory case (ignored by sweeps)
        (substrate_young and substrate_poisson follow young and poisson when not given; without mass and
        density the mass is the default particle's, 1.8e-15 kg, with a note for another radius)
    """

    def __init__(self, *, radius: float | None = None, mass: float | None = None, density: float | None = None,
                 radius2: float | None = None, mass2: float | None = None, density2: float | None = None,
                 young: float | None = None, poisson: float | None = None, substrate_young: float | None = None,
                 substrate_poisson: float | None = None, a0: float | None = None,
                 adhesion_force: float | None = None, hamaker: float | None = None,
                 yield_strength: float | None = None, damping: float | None = None, adhesion_law: str | None = None,
                 tail_eps: float | None = None, effective_modulus: float | None = None,
                 surface_energy: float | None = None, work_of_adhesion: float | None = None,
                 pull_off: str | None = None, restitution: float | None = None, n_hertz: int | None = None,
                 n_gap: int | None = None, max_steps: int | None = None, v_min: float | None = None,
                 v_max: float | None = None, n_points: int | None = None, grid: str | None = None,
                 velocities: Sequence[float] | npt.ArrayLike | None = None, v0: float | None = None,
                 **oblique_keys: float) -> None: ...
    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> Case: ...
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    @property
    def path(self) -> str | None: ...
    @property
    def given(self) -> dict[str, Any]: ...
    @property
    def derived(self) -> dict[str, float | None]: ...
    def replace(self, **changes: Any) -> Case: ...
    def to_toml(self) -> str: ...
    def to_file(self, path: str | os.PathLike[str], overwrite: bool = False) -> None: ...
    def check(self) -> None: ...
    def run(self, v0: float | None = None, integrator: str = "reference", trace: bool = False) -> RunReport: ...
    @overload
    def sweep(self, v0: Sequence[float] | npt.ArrayLike | None = None, jobs: int = 0, progress: _Progress = None,
              as_frame: Literal[False] = False) -> Sweep: ...
    @overload
    def sweep(self, v0: Sequence[float] | npt.ArrayLike | None = None, jobs: int = 0, progress: _Progress = None, *,
              as_frame: Literal[True]) -> Any: ...
    def thresholds(self, v0: Sequence[float] | npt.ArrayLike | None = None, jobs: int = 0,
                   progress: _Progress = None) -> Thresholds: ...
    def scatter(self, vary: Mapping[str, tuple[str, float, float] | str] | Sequence[str], samples: int, seed: int,
                integrator: str = "adaptive", jobs: int = 0, progress: _Progress = None) -> Scatter: ...
    def fit(self, data: _Data, free: Sequence[str] | str, bounds: Mapping[str, tuple[float, float]] | None = None,
            integrator: str = "adaptive", starts: int = 8, seed: int = 1, jobs: int = 0, max_iterations: int = 100,
            progress: Callable[[int, int], object] | None = None, sigma: str | None = None) -> FitResult: ...

def reproduce(cases_dir: str | os.PathLike[str], jobs: int = 0, progress: _Progress = None) -> Reproduction: ...
