"""The standard figures, read as matplotlib objects (not pixels): every axis names its quantity
and its unit; the lane-change path panel is zoomed on the course and draws the body at its
closest approach to a cone with the clearance of the KPI; the tank's PSD spans its content."""

from __future__ import annotations

import re

import matplotlib.figure
import numpy as np
import pytest

from vehdyn.simulation import open_scenario
from vehdyn.tire.params import load_tire
from vehdyn.tire.plots import plot_curves

QUANTITY_AND_UNIT = re.compile(r"^[^\[\s][^\[]*\[[^\]]+\]")
"""'quantity [unit]': a name, then the unit in brackets"""


@pytest.fixture
def saved_figures(monkeypatch):
    """The figures written by savefig during the test (whichever way they were made)."""
    figures, save = [], matplotlib.figure.Figure.savefig

    def keep(fig, *args, **kwargs):
        figures.append(fig)
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    return figures


def unlabelled_axes(fig) -> list[tuple[str, str, str]]:
    """(panel title, axis, label) of every shown axis without 'quantity [unit]'."""
    bad = []
    for ax in fig.axes:
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            label = axis.get_label_text()
            if axis.get_visible() and not QUANTITY_AND_UNIT.match(label):
                bad.append((ax.get_title(), name, label))
    return bad


def panel(fig, title_start: str):
    return next(ax for ax in fig.axes if ax.get_title().startswith(title_start))


@pytest.fixture(scope="module")
def lane_change():
    return open_scenario("sedan_double_lane_change", []).run()


@pytest.mark.slow
def test_car_axes_are_labelled_and_the_path_panel_shows_the_closest_cone(
        lane_change, saved_figures, tmp_path):
    lane_change.plot(tmp_path / "lane_change.png")
    (fig,) = saved_figures
    assert unlabelled_axes(fig) == []
    ds = lane_change.data
    path = panel(fig, "(f)")
    cones_x = np.asarray(ds.attrs["course_cones_x"])
    x0, x1 = path.get_xlim()
    assert x0 <= cones_x.min() and x1 >= cones_x.max()  # the whole course
    run_x = ds["chassis.x"].values
    assert run_x.min() < x0 - 10.0 and run_x.max() > x1  # but not the whole run
    # the body outline: a rectangle of the car's footprint
    body = next(line for line in path.get_lines() if line.get_label().startswith("body at"))
    corners = body.get_xydata()
    sides = np.hypot(*np.diff(corners, axis=0).T)
    length = ds.attrs["footprint_ahead"] + ds.attrs["footprint_behind"]
    np.testing.assert_allclose(sides, [length, ds.attrs["footprint_width"]] * 2, rtol=1e-9)
    # the clearance shown is the run's KPI (closest cone to the footprint)
    shown = f"clearance {100 * lane_change.kpis['min_cone_clearance']:.1f} cm"
    assert shown in [t.get_text() for t in path.texts]


@pytest.mark.slow
def test_tank_axes_are_labelled_and_the_psd_spans_where_the_power_is(
        obstacle_run, saved_figures, tmp_path):
    obstacle_run.plot(tmp_path / "pt91.png")
    (fig,) = saved_figures
    assert unlabelled_axes(fig) == []
    psd = obstacle_run.psd("hull.z")
    f, p = psd["frequency"].values, psd.values
    f_top = f[np.searchsorted(np.cumsum(p), 0.999 * p.sum())]  # 99.9 % of the power below
    ax = panel(fig, "(f)")
    f_max = ax.get_xlim()[1]
    assert f_top <= f_max <= f_top + 0.5
    shown = p[(f > 0.0) & (f <= f_max)]
    low, high = ax.get_ylim()
    assert 0.1 * shown.min() < low <= shown.min() and shown.max() <= high < 10 * shown.max()


def test_tyre_curve_axes_are_labelled(saved_figures, tmp_path):
    plot_curves(load_tire("passenger_225_40_R18"), tmp_path / "tire.png")
    (fig,) = saved_figures
    assert unlabelled_axes(fig) == []
