"""What Case.fit needs besides the core (docs/python.md, "Fitting"): the arguments of
`microimpact fit` from Python values, with the command line's words where it has some, and
its result, a FitResult made from the JSON of `microimpact fit --json` (_fit_records)."""

import collections.abc
import numbers
import os

import numpy as np

from ._fit_records import Correlation, FitResult, Param, fit_result


def _expect(name, value, kind):
    if isinstance(value, bool) or not isinstance(value, kind):
        raise TypeError(f"{name}: expected {kind.__name__}, got {type(value).__name__}")
    return value


def _free(free):
    if isinstance(free, str):
        return [key.strip(" \t") for key in free.split(",")]  # the command line's KEY,KEY (or KEY, KEY)
    return [_expect("free", key, str) for key in free]


def _bounds(bounds):
    if bounds is None:
        return {}
    if not isinstance(bounds, collections.abc.Mapping):
        raise TypeError(f"bounds: expected a dict {{key: (lo, hi)}}, got {type(bounds).__name__}")
    out = {}
    for key, b in bounds.items():
        _expect("bounds", key, str)
        if isinstance(b, (str, bytes)) or not isinstance(b, collections.abc.Sequence) or len(b) != 2:
            raise TypeError(f"bounds: {key}: expected (lo, hi), got {b!r}")
        out[key] = tuple(float(_expect(f"bounds: {key}", x, numbers.Real)) for x in b)
    return out


def _frame_columns(data):
    """A pandas DataFrame as the mapping of its columns (without importing pandas)."""
    if type(data).__name__ == "DataFrame" and hasattr(data, "columns"):
        return {name: data[name].to_numpy() for name in data.columns}
    return data


def _columns(data):
    """v0, cor, sigma (empty when absent) as lists of floats."""
    data = _frame_columns(data)
    if not isinstance(data, collections.abc.Mapping):
        raise TypeError(f"data: expected a path, a mapping or a DataFrame with v0, cor (and sigma), got {type(data).__name__}")
    for name in data:
        if name not in ("v0", "cor", "sigma"):
            raise ValueError(f"data: {name}: not a column of COR data (v0, cor, sigma)")
    columns = []
    for name in ("v0", "cor", "sigma"):
        if name not in data:
            if name != "sigma":
                raise ValueError(f"data: no column {name}")
            columns.append([])
            continue
        a = np.asarray(data[name])
        if a.dtype.kind not in "iuf" or a.ndim != 1:
            raise TypeError(f"data: {name}: expected a sequence of numbers")
        columns.append(a.astype(np.float64).tolist())
    return columns


def max_iterations_argument(n):
    """An int (study checks its range, with the command line's words)."""
    return int(_expect("max_iterations", n, numbers.Integral))


def fit_arguments(data, free, bounds, integrator, starts, seed):
    """(data_path, columns, free, bounds, integrator, starts, seed) for _core.fit: a path
    (columns None) or the columns (path empty)."""
    free, bounds = _free(free), _bounds(bounds)
    _expect("integrator", integrator, str)
    # Their ranges: study's, after the data, as the command line checks them.
    starts, seed = int(_expect("starts", starts, numbers.Integral)), int(_expect("seed", seed, numbers.Integral))
    if isinstance(data, (str, os.PathLike)):
        return os.fspath(data), None, free, bounds, integrator, starts, seed
    return "", _columns(data), free, bounds, integrator, starts, seed
