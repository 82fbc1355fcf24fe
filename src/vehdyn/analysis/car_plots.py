"""Standard figure of a car run: speed and pedals, yaw rate and lateral acceleration, body
angles, steering, wheel loads, path (with the cones of an ISO course), tie-rod and spring
forces."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .plot_style import label_axes

CORNERS = ("FL", "FR", "RL", "RR")


def plot_car(result, path: Path) -> None:
    """Write the six-panel figure of a car result to `path` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ds = result.data
    t = ds["time"].values
    fig, ax = plt.subplots(4, 2, figsize=(13, 14), constrained_layout=True)
    ax[0, 0].plot(t, ds["chassis.speed"] * 3.6, label="speed over ground [km/h]")
    ax[0, 0].plot(t, 100 * ds["steering.throttle"], label="throttle [%]")
    ax[0, 0].plot(t, 100 * ds["steering.brake"], label="brake [%]")
    label_axes(ax[0, 0], "(a) speed and pedals", "t [s]", "")
    ax[0, 1].plot(t, np.degrees(ds["chassis.yaw_rate"]), label="yaw rate [deg/s]")
    ax[0, 1].plot(t, ds["chassis.ay"], label="ay [m/s^2]")
    label_axes(ax[0, 1], "(b) yaw rate and lateral acceleration", "t [s]", "")
    ax[1, 0].plot(t, np.degrees(ds["chassis.roll"]), label="roll")
    ax[1, 0].plot(t, np.degrees(ds["chassis.pitch"]), label="pitch")
    ax[1, 0].plot(t, np.degrees(ds["chassis.sideslip"]), label="sideslip")
    label_axes(ax[1, 0], "(c) body angles", "t [s]", "[deg]")
    ax[1, 1].plot(t, np.degrees(ds["steering.wheel_angle"]) / 10, label="steering wheel / 10")
    for c in ("FL", "FR"):
        ax[1, 1].plot(t, np.degrees(ds[f"wheel_{c}.steer_angle"]), label=f"road wheel {c}")
    label_axes(ax[1, 1], "(d) steering", "t [s]", "[deg]")
    for c in CORNERS:
        ax[2, 0].plot(t, ds[f"wheel_{c}.fz"] / 1e3, label=c)
    label_axes(ax[2, 0], "(e) vertical tyre forces", "t [s]", "Fz [kN]")
    _plot_path(ax[2, 1], ds)
    for c in ("FL", "FR"):
        ax[3, 0].plot(t, ds[f"tie_rod_{c}.force"] / 1e3, label=f"tie rod {c}")
    label_axes(ax[3, 0], "(g) steering rod forces (tension +)", "t [s]", "[kN]")
    for c in CORNERS:
        ax[3, 1].plot(t, ds[f"spring_{c}.force"] / 1e3, label=c)
    label_axes(ax[3, 1], "(h) spring forces (compression +)", "t [s]", "[kN]")
    title = f"{ds.attrs.get('scenario', '')} ({ds.attrs.get('model', '')})"
    if not result.complete:
        title += " (PARTIAL: solver stopped early)"
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_path(ax, ds) -> None:
    """CG path, the cones of an ISO course when there is one."""
    ax.plot(ds["chassis.x"], ds["chassis.y"], label="CG")
    if "course_cones_x" in ds.attrs:
        ax.plot(ds.attrs["course_cones_x"], ds.attrs["course_cones_y"], "^", color="tab:orange",
                markersize=4, label="cones")
    ax.set_aspect("equal", adjustable="datalim")
    label_axes(ax, "(f) path of the CG", "x [m]", "y [m]", legend="course_cones_x" in ds.attrs)

