"""Standard figure of a tracked-vehicle obstacle run, after seed 003 Figs. 10-14.

Panels: (a) hull points in the x-z plane (Fig. 11), (b) right wheel centres over time, global
(Figs. 10, 12), (c) right wheel centres relative to the hull (Fig. 13), (d) hull pitch and roll,
(e) wheel ground forces, (f) PSD of the hull CG vertical displacement (Fig. 14).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...analysis.plot_style import label_axes, new_figure
from ...analysis.spectra import power_bandwidth

PSD_POWER_SHARE = 0.999
"""the PSD panel spans the frequencies that hold this share of the power [-]"""


def plot_tracked(result, path: Path) -> None:
    """Write the six-panel figure of a tracked-vehicle result to `path` (PNG)."""
    tracked_figure(result).savefig(path, dpi=110)


def tracked_figure(result):
    """The six-panel matplotlib Figure of a tracked-vehicle result."""
    ds = result.data
    t = ds["time"].values
    fig = new_figure(13, 11)
    ax = fig.subplots(3, 2)
    points = sorted({k.split(".")[0] for k in ds.data_vars if k[:1] == "P" and k.endswith(".x")})
    for p in points:
        ax[0, 0].plot(ds[f"{p}.x"], ds[f"{p}.z"], label=p)
    label_axes(ax[0, 0], "(a) hull points, x-z plane", "x (global) [m]", "height z [m]")

    right = sorted(k.split(".")[0] for k in ds.data_vars
                   if k.startswith("wheel_R") and k.endswith(".z"))
    for w in right:
        ax[0, 1].plot(t, ds[f"{w}.z"], label=w.removeprefix("wheel_"))
        ax[1, 0].plot(t, 1e3 * ds[f"{w}.z_rel"], label=w.removeprefix("wheel_"))
        ax[2, 0].plot(t, 1e-3 * ds[f"{w}.fz"], label=w.removeprefix("wheel_"))
    label_axes(ax[0, 1], "(b) right wheel centres, global", "time [s]",
               "centre height z [m]")
    label_axes(ax[1, 0], "(c) right wheel centres relative to hull", "time [s]",
               "travel from design (bump +) [mm]")
    label_axes(ax[2, 0], "(e) right wheel vertical ground force", "time [s]",
               "ground force F_z [kN]")

    ax[1, 1].plot(t, np.degrees(ds["hull.pitch"]), label="pitch (nose down +)")
    ax[1, 1].plot(t, np.degrees(ds["hull.roll"]), label="roll (right down +)")
    label_axes(ax[1, 1], "(d) hull attitude", "time [s]", "angle [deg]")

    _plot_psd(ax[2, 1], result.psd("hull.z"))
    title = f"{ds.attrs.get('model', '')} - {ds.attrs.get('scenario', '')}"
    if not result.complete:
        title += " (PARTIAL: solver stopped early)"
    fig.suptitle(title)
    return fig


def _plot_psd(ax, psd) -> None:
    """PSD over the frequencies that hold PSD_POWER_SHARE of the power (rounded up to 0.5 Hz),
    its y range from what is shown there."""
    f, p = psd["frequency"].values, psd.values
    f_top = power_bandwidth(f, p, PSD_POWER_SHARE)
    f_max = max(0.5, float(np.ceil(f_top / 0.5)) * 0.5)
    shown = (f > 0.0) & (f <= f_max)  # the 0 Hz bin is empty after detrending
    ax.semilogy(f[shown], p[shown])
    ax.set_xlim(0.0, f_max)
    positive = p[shown][p[shown] > 0.0]
    if positive.size:
        ax.set_ylim(0.5 * positive.min(), 2.0 * positive.max())
    label_axes(ax, f"(f) PSD of hull CG vertical displacement\n"
               f"({100 * PSD_POWER_SHARE:g} % of its power below {f_top:.2g} Hz)",
               "frequency [Hz]", "PSD of hull z [m^2/Hz]", legend=False)

