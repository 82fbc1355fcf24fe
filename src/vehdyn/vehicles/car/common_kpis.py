"""Key figures of every car run, whatever the manoeuvre (pure functions on the channels); the
figures of a manoeuvre are in vehicles.car.kpis."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import xarray as xr

from ...analysis.iso_kpis import peak

KPI_UNITS = {
    "peak_yaw_rate": "rad/s",
    "peak_lateral_acceleration": "m/s^2",
    "peak_roll": "rad",
    "peak_sideslip": "rad",
    "peak_deceleration": "m/s^2",
    "final_speed": "m/s",
    "distance": "m",
}


def car_kpis(ds: xr.Dataset) -> tuple[pd.Series, list[str]]:
    """KPIs of every car run (see KPI_UNITS): signed peaks of yaw rate, lateral acceleration,
    roll and sideslip, the largest deceleration, the final speed over ground and the distance
    travelled by the CG; NaN and a note for a run of fewer than two samples."""
    if ds.sizes.get("time", 0) < 2:
        return (pd.Series(dict.fromkeys(KPI_UNITS, math.nan), dtype=float),
                ["car KPIs: the run recorded fewer than two samples"])
    x, y = ds["chassis.x"].values, ds["chassis.y"].values
    kpis = {
        "peak_yaw_rate": peak(ds["chassis.yaw_rate"].values),
        "peak_lateral_acceleration": peak(ds["chassis.ay"].values),
        "peak_roll": peak(ds["chassis.roll"].values),
        "peak_sideslip": peak(ds["chassis.sideslip"].values),
        "peak_deceleration": float(max(0.0, -np.min(ds["chassis.ax"].values))),
        "final_speed": float(ds["chassis.speed"].values[-1]),
        "distance": float(np.sum(np.hypot(np.diff(x), np.diff(y)))),
    }
    return pd.Series(kpis, dtype=float), []
