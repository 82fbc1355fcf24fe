"""Measured data in model terms: time in seconds from the case's origin, columns in SI with the
model's sign conventions (ISO 8855)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ..driver.table import first_time, read_columns
from ..units import unit_factor
from .case import ColumnMap, DataSpec


def si_factor(unit: str) -> float:
    """Factor from `unit` to its SI base unit (deg -> rad, km/h -> m/s) [-]; ValueError for
    an unknown unit."""
    return unit_factor(unit)


def measured_time(frame: pd.DataFrame, spec: DataSpec, origin: float | None = None
                  ) -> np.ndarray:
    """Time of every row [s], aligned to the simulation; with time_from_first_row counted
    from `origin` (the file's first time, default the frame's first row)."""
    raw = frame[spec.time_column].to_numpy(dtype=float)
    if spec.time_from_first_row:
        raw = raw - (raw[0] if origin is None else origin)
    return raw * si_factor(spec.time_unit) + spec.time_offset


def column_si(frame: pd.DataFrame, cmap: ColumnMap) -> np.ndarray:
    """A column in SI with the model's sign: scale * (value - offset) * unit."""
    return cmap.scale * (frame[cmap.column].to_numpy(dtype=float) - cmap.offset) * \
        si_factor(cmap.unit)


def read_measurement(path: Path, spec: DataSpec, maps: list[ColumnMap]
                     ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Time [s] and the mapped columns [SI] of the data file (rows with gaps dropped)."""
    columns = tuple(dict.fromkeys([spec.time_column, *(m.column for m in maps)]))
    frame = read_columns(str(path), columns, None)
    origin = first_time(str(path), spec.time_column, None)  # the same origin as the replay
    return measured_time(frame, spec, origin), {m.column: column_si(frame, m) for m in maps}
