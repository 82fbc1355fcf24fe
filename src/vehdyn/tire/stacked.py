"""Several tyre parameter sets as one, with an array (one entry per wheel) for every value.

The force law and the tread dynamics are elementwise numpy, so a car with different front and
rear tyres is still evaluated in one vectorised call per step (a second call would double the
per-call overhead, which dominates for a handful of wheels).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from .dynamics import TreadParameters
from .params import TireParameters
from .tmeasy import DirectionCurve, TMeasyParameters


def _stack(values):
    """Arrays from per-wheel scalars, or a tuple of arrays from per-wheel (at FzN, at 2 FzN)."""
    if isinstance(values[0], tuple):
        return tuple(np.array(v, float) for v in zip(*values, strict=True))
    return np.array(values, float)


def _stack_dataclass(items):
    cls = type(items[0])
    out = {}
    for f in fields(cls):
        vals = [getattr(i, f.name) for i in items]
        out[f.name] = _stack_dataclass(vals) if isinstance(vals[0], DirectionCurve) \
            else _stack(vals)
    return cls(**out)


@dataclass(frozen=True)
class StackedTires:
    """The tyre values TireSet reads, as (n,) arrays, for n wheels with their own tyres.

    Attributes:
        unloaded_radius [m], vertical_stiffness [N/m], vertical_damping [N*s/m], mu0 [-]
    """

    unloaded_radius: np.ndarray
    vertical_stiffness: np.ndarray
    vertical_damping: np.ndarray
    mu0: np.ndarray
    _law: TMeasyParameters
    _tread: TreadParameters

    @classmethod
    def of(cls, tires: list[TireParameters]) -> StackedTires:
        """Stack the parameter sets of n wheels (wheel order)."""
        return cls(*(np.array([getattr(t, k) for t in tires], float)
                     for k in ("unloaded_radius", "vertical_stiffness", "vertical_damping",
                               "mu0")),
                   _stack_dataclass([t.law() for t in tires]),
                   _stack_dataclass([t.tread() for t in tires]))

    def law(self) -> TMeasyParameters:
        """Force-law parameters with array values."""
        return self._law

    def tread(self) -> TreadParameters:
        """Tread parameters with array values."""
        return self._tread
