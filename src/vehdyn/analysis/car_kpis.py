"""Key figures of a car run (pure functions on the channels)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import xarray as xr

from .iso_kpis import peak

KPI_UNITS = {
    "peak_yaw_rate": "rad/s",
    "peak_lateral_acceleration": "m/s^2",
    "peak_roll": "rad",
    "peak_sideslip": "rad",
    "peak_deceleration": "m/s^2",
    "final_speed": "m/s",
    "final_yaw": "rad",
    "final_lateral_position": "m",
    "distance": "m",
    "final_yaw_rate_gain": "1/s",
    "peak_lateral_deviation": "m",
}


def yaw_rate_gain(ds: xr.Dataset, window: float = 0.5) -> float:
    """Yaw rate over road-wheel steer angle (mean of the front wheels), averaged over the last
    `window` seconds [1/s]; nan while the steering wheel is within 1 deg of centre."""
    t = ds["time"].values
    last = t >= t[-1] - window
    if abs(float(np.mean(ds["steering.wheel_angle"].values[last]))) < np.radians(1.0):
        return float("nan")
    steer = 0.5 * (ds["wheel_FL.steer_angle"].values + ds["wheel_FR.steer_angle"].values)
    delta = float(np.mean(steer[last]))
    return float(np.mean(ds["chassis.yaw_rate"].values[last])) / delta


def car_kpis(ds: xr.Dataset) -> tuple[pd.Series, list[str]]:
    """KPIs of a car run (see KPI_UNITS); NaN and a note for a run of fewer than two
    samples."""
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
        "final_speed": float(np.hypot(ds["chassis.vx"].values[-1], ds["chassis.vy"].values[-1])),
        "final_yaw": float(ds["chassis.yaw"].values[-1]),
        "final_lateral_position": float(y[-1] - y[0]),
        "distance": float(np.sum(np.hypot(np.diff(x), np.diff(y)))),
        "final_yaw_rate_gain": yaw_rate_gain(ds),
        "peak_lateral_deviation": peak(y - y[0]),
    }
    return pd.Series(kpis, dtype=float), []
