"""The validation report's text: a summary that fits the page, units on the scalar checks, and
each reference labelled by what it is (measurement, regression reference, model)."""

from __future__ import annotations

import re

import matplotlib.figure
import numpy as np
import pandas as pd
import pytest
import xarray as xr

from vehdyn.results import Result
from vehdyn.validation.case import DataSpec
from vehdyn.validation.report import table_lines, write_html
from vehdyn.validation.runner import CaseResult, CheckResult, ComparisonResult

METRICS = ("iso_overall", "iso_corridor", "iso_phase", "iso_magnitude", "iso_slope", "nrmse",
           "correlation", "peak_value_error", "peak_time_error")


def comparison_case(name: str, kind: str) -> CaseResult:
    """A passed case comparing the yaw rate [rad/s] with data of the given reference_kind."""
    t = np.linspace(0.0, 2.0, 201)
    r = 0.3 * (1.0 - np.exp(-3.0 * t))
    ds = xr.Dataset({"chassis.yaw_rate": ("time", r, {"units": "rad/s"})}, coords={"time": t})
    comp = ComparisonResult("chassis.yaw_rate", dict.fromkeys(METRICS, 0.95), [], t, r, r)
    return CaseResult(name, "pass", comparisons=[comp], result=Result(ds, pd.Series(dtype=float)),
                      reference=DataSpec(file="reference.csv", source="vehdyn's own run",
                                         reference_kind=kind))


@pytest.fixture
def results() -> list[CaseResult]:
    checks = [CheckResult("pt91.bounce_hz", 0.745, 0.743, 0.015, "hand calculation"),
              CheckResult("pt91.obstacle.crossing_interval_error", 0.028, 0.0, 0.05, "kinematics")]
    return [comparison_case("step_steer_regression", "regression"),
            comparison_case("single_track_limit", "model"),
            comparison_case("replayed_record", "measurement"),
            CaseResult("pt91_references", "pass", checks=checks)]


@pytest.fixture
def overlay_legends(monkeypatch) -> list[list[str]]:
    """The legend texts of every figure saved during the test."""
    legends, save = [], matplotlib.figure.Figure.savefig

    def keep(fig, *args, **kwargs):
        legends.append([t.get_text() for ax in fig.axes for t in ax.get_legend().get_texts()])
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    return legends


def test_the_summary_is_a_table_in_a_scrolling_box_one_row_per_case(results, tmp_path):
    page = write_html(results, tmp_path).read_text(encoding="utf-8")
    assert "<pre>" not in page  # the console table, wider than the page
    assert re.search(r"\.scroll\{overflow-x:auto\}", page)
    summary = page[page.index("<h1>"):page.index("<h2")]
    assert summary.count("<div class='scroll'><table>") == 1
    assert summary.count("<tr>") == 1 + len(results)
    assert max(row.count("<td") for row in summary.split("<tr>")) == 5


def test_scalar_checks_show_their_units(results, tmp_path):
    page = write_html(results, tmp_path).read_text(encoding="utf-8")
    row = page[page.index("<td class='text'>pt91.bounce_hz</td>"):]
    row = row[:row.index("</tr>")]
    assert "<td class='text'>Hz</td><td>0.745</td><td>0.743</td><td>&plusmn; 0.015</td>" in row
    lines = table_lines(results)
    assert any("pt91.bounce_hz" in line and "0.745 Hz (expected 0.743 +- 0.015 Hz)" in line
               for line in lines)
    assert any("crossing_interval_error" in line and "0.028 (expected 0 +- 0.05)" in line
               for line in lines)  # a dimensionless quantity


def test_references_are_labelled_by_what_they_are(results, tmp_path, overlay_legends):
    page = write_html(results, tmp_path).read_text(encoding="utf-8")
    for name, label in (("step_steer_regression", "regression reference"),
                        ("single_track_limit", "model reference"),
                        ("replayed_record", "measured")):
        section = page[page.index(f"<h2 id='{name}'>"):]
        section = section[:section.index("<img")]
        assert f"Compared with: {label} (reference.csv)" in section
    assert overlay_legends == [["regression reference", "simulated"],
                               ["model reference", "simulated"], ["measured", "simulated"]]


def test_the_reference_kind_is_a_measurement_unless_told_and_checked():
    assert DataSpec(file="x.csv").reference_kind == "measurement"
    with pytest.raises(ValueError, match="reference_kind"):
        DataSpec(file="x.csv", reference_kind="guess")
