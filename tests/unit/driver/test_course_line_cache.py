"""The planned line through the cones is cached on disk per course, car and planner; a corrupt
or unwritable cache is ignored, never an error."""

import json

import numpy as np
import pytest

from vehdyn.driver import course_line
from vehdyn.driver.iso_tracks import iso3888_1, iso3888_2

FOOT = (2.1, 2.4, 1.8)


@pytest.fixture
def planner(monkeypatch, tmp_path):
    """The planner with an empty memory, the cache in tmp_path and a counted stand-in solver
    (the real one takes seconds; what is tested here is the cache around it)."""
    calls = []

    def solve(course, footprint, margin, progress=None):
        calls.append((course.name, footprint, margin))
        if progress is not None:
            progress(0.5)
            progress(1.0)
        n = len(course.lanes)
        holds = [0.5 * (lane.y_left + lane.y_right) for lane in course.lanes]
        pairs = list(zip(course.lanes[:-1], course.lanes[1:], strict=True))
        starts = [a.x_end for a, _ in pairs]
        lengths = [b.x_start - a.x_end for a, b in pairs]
        assert len(holds + starts + lengths) + 1 == 3 * n - 1
        return tuple(holds + starts + lengths + [0.25]), 0.01

    monkeypatch.setattr(course_line, "_solve", solve)
    monkeypatch.setattr(course_line, "_PLANS", {})
    monkeypatch.setenv(course_line.CACHE_ENV, str(tmp_path))
    return calls


def plan(course, margin=0.06, progress=None):
    return course_line.plan_line(course, *FOOT, margin=margin, progress=progress)


def test_a_planned_line_is_read_back_from_disk_by_a_new_process(planner, tmp_path):
    course = iso3888_2(1.8)
    reports = []
    x, y, cost = plan(course, progress=reports.append)
    assert reports == [0.5, 1.0] and len(planner) == 1
    assert len(list(tmp_path.glob("course_line_*.json"))) == 1
    course_line._PLANS.clear()  # what a new process starts with
    reports.clear()
    x2, y2, cost2 = plan(course, progress=reports.append)
    assert len(planner) == 1 and reports == []  # no planning, no progress
    assert np.array_equal(y2, y) and cost2 == cost


def test_the_key_tells_courses_cars_margins_and_planner_versions_apart(planner, monkeypatch):
    a, b = iso3888_2(1.8), iso3888_1(1.8)
    keys = {course_line.plan_key(a, FOOT, 0.06), course_line.plan_key(b, FOOT, 0.06),
            course_line.plan_key(iso3888_2(1.9), FOOT, 0.06),
            course_line.plan_key(a, (2.2, 2.4, 1.8), 0.06),
            course_line.plan_key(a, FOOT, 0.05)}
    monkeypatch.setattr(course_line, "PLANNER_VERSION", course_line.PLANNER_VERSION + 1)
    keys.add(course_line.plan_key(a, FOOT, 0.06))
    assert len(keys) == 6


@pytest.mark.parametrize("content", ["{not json", '{"key": "x"}', "[]",
                                     '{"key": "%s", "parameters": [1, 2], "cost": 0}',
                                     '{"key": "%s", "parameters": [NaN, 1, 1, 1, 1, 1, 1, 1],'
                                     ' "cost": 0}'])
def test_a_corrupt_cache_file_is_planned_again_and_replaced(planner, tmp_path, content):
    course = iso3888_2(1.8)
    key = course_line.plan_key(course, FOOT, 0.06)
    path = tmp_path / f"course_line_{key}.json"
    path.write_text(content.replace("%s", key) if "%s" in content else content)
    _, y, _ = plan(course)
    assert len(planner) == 1 and np.all(np.isfinite(y))
    assert json.loads(path.read_text())["key"] == key


def test_an_unwritable_cache_is_no_error(planner, tmp_path, monkeypatch):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    monkeypatch.setenv(course_line.CACHE_ENV, str(blocker / "cache"))  # under a file
    _, y, _ = plan(iso3888_2(1.8))
    assert len(planner) == 1 and np.all(np.isfinite(y))


def test_the_cache_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv(course_line.CACHE_ENV, str(tmp_path / "mine"))
    assert course_line.cache_folder() == tmp_path / "mine"
    monkeypatch.delenv(course_line.CACHE_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert course_line.cache_folder() == tmp_path / "xdg" / "vehdyn"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert course_line.cache_folder() == tmp_path / "home" / ".cache" / "vehdyn"
