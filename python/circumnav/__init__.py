"""circumnav: vector-field guidance of fixed-wing UAVs that circle a moving
target, from Python.

The compiled core is circumnav's own (the library behind the ``circumnav``
command line), so every number here is the command line's number:

>>> import numpy as np, circumnav as cn
>>> s = cn.Scenario.preset("seed-pulse")
>>> s["guidance.g"] = 2.0
>>> u, v = cn.field(s, "gvf-sum", np.linspace(-3, 3, 5), 0.0)
>>> report = cn.run(s)
>>> [law["law"] for law in report["laws"]]
['gvf-sum', 'gvf-normalized', 'lyapunov']

Functions
---------
``Scenario``          a scenario file or preset; parameters by key path
``field``             a law's field (or part) on numpy arrays
``run``               fly a scenario: ``circumnav run --json``'s report, series on demand,
                      laws written in Python beside the built-in ones
``batch``, ``basin``  many flights at once; basins of convergence
``singular_points``   where the field vanishes or jumps
``sweep_csv``, ``merge_csv``, ``sweep_points``, ``sweep_rows``
                      sweeps, whole or by shard, for any distributed engine

Long calls release the GIL and stop on Ctrl-C (``KeyboardInterrupt``).
"""

from __future__ import annotations

import csv as _csv
import io as _io

import numpy as _np

from ._core import (
    Scenario,
    ScenarioError,
    __version__,
    basin,
    batch,
    merge_csv,
    names,
    presets,
    run,
    singular_points,
    sweep_csv,
    sweep_points,
)
from . import _core

__all__ = [
    "Scenario",
    "ScenarioError",
    "__version__",
    "basin",
    "batch",
    "field",
    "merge_csv",
    "names",
    "presets",
    "run",
    "singular_points",
    "sweep_csv",
    "sweep_points",
    "sweep_rows",
]

_FLOATS = (_np.dtype(_np.float32), _np.dtype(_np.float64))


def _points(a, name):
    """An array of points: numpy arrays keep their dtype (which must be
    float32 or float64); Python numbers and lists become float64."""
    if isinstance(a, _np.ndarray):
        if a.dtype not in _FLOATS:
            raise TypeError(
                f"{name} has dtype {a.dtype}: expected float32 or float64 "
                f"(e.g. {name}.astype(numpy.float64))"
            )
        return a
    try:
        return _np.asarray(a, dtype=_np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name}: expected an array of numbers ({e})") from None


def field(scenario, law, x, y, t=0.0, part="total", out=None):
    """The guidance field of ``law`` at the points ``(x, y)`` at time ``t``.

    ``scenario`` is a :class:`Scenario`, a scenario file's path or a preset's
    name; ``law`` one of ``names()["law"]``; ``part`` one of
    ``names()["part"]`` (``total``: the law's unit vector plus the
    obstacles' repulsion, Eq. 22; ``law``: the law's own vector; the GVF
    laws' ``convergence``, ``circulation`` and ``time-varying``; and
    ``repulsion``). The target is where the scenario's target path has it at
    ``t``.

    ``x`` and ``y`` are arrays of any shapes that broadcast together, both
    float32 or both float64 (the result has that dtype; Python numbers and
    lists are float64). Returns ``(u, v)``, two arrays of the broadcast
    shape. With ``out=(u, v)`` (two writeable C-contiguous arrays of that
    shape and dtype) the result is written into them and they are returned,
    sparing the allocation, as numpy's ``out=``. The evaluation runs on
    every core with the GIL released; the result is the same whatever the
    thread count, and never NaN.
    """
    x = _points(x, "x")
    y = _points(y, "y")
    if x.dtype != y.dtype:
        raise TypeError(
            f"x is {x.dtype} and y is {y.dtype}: pass both as float32 or both as float64"
        )
    if x.shape != y.shape:
        try:
            x, y = _np.broadcast_arrays(x, y)
        except ValueError:
            raise ValueError(
                f"x of shape {x.shape} and y of shape {y.shape} do not broadcast together"
            ) from None
    return _core._field(scenario, law, part, x, y, float(t), out)


def sweep_rows(text):
    """The rows of a sweep CSV (from :func:`sweep_csv` or
    :func:`merge_csv`) as dicts by column, numbers as floats (``None`` where
    the cell is empty); the leading ``#`` comment (provenance) is skipped."""
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    rows = []
    for row in _csv.DictReader(_io.StringIO("\n".join(lines))):
        out = {}
        for k, v in row.items():
            if v == "":
                out[k] = None
                continue
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = v
        rows.append(out)
    return rows
