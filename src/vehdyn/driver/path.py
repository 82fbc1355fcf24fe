"""Reference paths for a path-following driver: straight line, circle, ISO 3888 course, table.

A path is a polyline in the driver's course frame: origin at the car's CG at the start, x along
its initial heading, y to the left (ISO 8855). Arc length s runs along the polyline.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, model_validator

from ..config import Strict
from ..units import Length, Real
from .course_line import plan_line
from .iso_tracks import ConeCourse, iso3888_1, iso3888_2
from .table import read_columns, unit_factor


class ReferencePath:
    """A polyline with arc length and a projection that walks forward from the last match.

    Args:
        x, y: points [m], at least 2, consecutive points distinct
    """

    def __init__(self, x, y):
        self.x, self.y = np.asarray(x, float), np.asarray(y, float)
        seg = np.hypot(np.diff(self.x), np.diff(self.y))
        if self.x.size < 2 or np.any(seg <= 0.0):
            raise ValueError("a path needs >= 2 distinct consecutive points")
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self._hint: int | None = None

    @property
    def length(self) -> float:
        """Arc length of the whole path [m]."""
        return float(self.s[-1])

    def project(self, x: float, y: float, window: int = 40) -> float:
        """Arc length [m] of the point of the path nearest to (x, y) [m], searched in a
        window of segments around the previous match (a car moves on along its path; the
        first call searches the whole path)."""
        if self._hint is None:
            lo, hi = 0, self.x.size - 1
        else:
            lo = max(0, self._hint - 2)
            hi = min(self.x.size - 1, self._hint + window)
        ax, ay = self.x[lo:hi], self.y[lo:hi]
        dx, dy = self.x[lo + 1:hi + 1] - ax, self.y[lo + 1:hi + 1] - ay
        u = np.clip(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
        d2 = (ax + u * dx - x) ** 2 + (ay + u * dy - y) ** 2
        k = int(np.argmin(d2))
        self._hint = lo + k
        return float(self.s[lo + k] + u[k] * (self.s[lo + k + 1] - self.s[lo + k]))

    def point(self, s: float) -> tuple[float, float]:
        """Point at arc length s [m] (the end points continue straight beyond the ends)."""
        if s > self.s[-1]:
            return self._extend(-1, -2, s - self.s[-1])
        if s < 0.0:
            return self._extend(0, 1, -s)
        return float(np.interp(s, self.s, self.x)), float(np.interp(s, self.s, self.y))

    def _extend(self, end: int, prev: int, dist: float) -> tuple[float, float]:
        dx, dy = self.x[end] - self.x[prev], self.y[end] - self.y[prev]
        n = math.hypot(dx, dy)
        return float(self.x[end] + dist * dx / n), float(self.y[end] + dist * dy / n)

    def lateral_offset(self, x: float, y: float) -> float:
        """Signed distance of (x, y) [m] to the path, left of it + [m] (moves the hint)."""
        s = self.project(x, y)
        px, py = self.point(s)
        tx, ty = self.point(s + 0.1)
        n = math.hypot(tx - px, ty - py)
        return ((tx - px) * (y - py) - (ty - py) * (x - px)) / n


class PathTable(Strict):
    """Path points from two columns of a CSV file."""

    file: str
    """CSV path; relative paths are read from the scenario's folder"""
    x_column: str = "x"
    y_column: str = "y"
    unit: str = "m"
    _points: tuple = PrivateAttr(default=((), ()))

    def load(self, base: Path | None) -> None:
        """Read the points; ValueError naming what is wrong."""
        frame = read_columns(self.file, (self.x_column, self.y_column), base)
        factor = unit_factor(self.unit, "m")
        self._points = (frame[self.x_column].to_numpy() * factor,
                        frame[self.y_column].to_numpy() * factor)

    @property
    def points(self) -> tuple[np.ndarray, np.ndarray]:
        """x, y [m]."""
        return self._points


class PathSpec(Strict):
    """The reference path of a lateral driver (course frame: the car's start, x ahead).

    kind: 'straight' (the line y = offset), 'circle' (radius, turning to the left with a
    positive radius, `laps` times, starting tangentially at the origin), 'iso3888_2' or
    'iso3888_1' (the lane centres of the cone course; its entry gate `course_start` ahead,
    sized by the car's width), 'table' (x and y columns of a CSV, in `unit`).
    """

    kind: Literal["straight", "circle", "iso3888_2", "iso3888_1", "table"] = "straight"
    offset: Length = 0.0
    """lateral position of a straight path [m]"""
    radius: Length = 100.0
    """of a circle, positive to the left [m]"""
    laps: Annotated[Real, Field(gt=0.0)] = 3.0
    course_start: Annotated[Length, Field(ge=0.0, le=1000.0)] = 40.0
    """distance from the start to the entry gate of an ISO course [m]"""
    vehicle_width: Annotated[Length, Field(gt=0.0)] | None = None
    """width the ISO course is sized by; None = the car's overall width [m]"""
    line: Literal["planned", "centre"] = "planned"
    """ISO course: a line planned through the cones for the car's body (course_line), or the
    lane centres joined by quintic blends"""
    margin: Annotated[Length, Field(ge=0.0)] = 0.12
    """cone clearance the planned line keeps [m]"""
    table: PathTable | None = None
    """the points of kind 'table'"""

    @model_validator(mode="after")
    def _consistent(self, info: ValidationInfo):
        if (self.kind == "table") != (self.table is not None):
            raise ValueError("kind = 'table' and a [table] go together")
        if self.kind == "circle" and self.radius == 0.0:
            raise ValueError("a circle needs a radius")
        if self.table is not None:
            self.table.load((info.context or {}).get("base"))
        return self

    def course(self, width: float) -> ConeCourse | None:
        """The ISO cone course in its own frame (entry gate at x = 0; it lies `course_start`
        ahead of the car's start), None for other kinds."""
        if self.kind not in ("iso3888_2", "iso3888_1"):
            return None
        build = iso3888_2 if self.kind == "iso3888_2" else iso3888_1
        return build(self.vehicle_width or width)

    @property
    def plans_line(self) -> bool:
        """True when building the path plans a line through cones (seconds, unless cached)."""
        return self.kind in ("iso3888_2", "iso3888_1") and self.line == "planned"

    def build(self, footprint: tuple[float, float, float], progress=None) -> ReferencePath:
        """The polyline for a car whose body reaches (ahead, behind, width) about its CG [m];
        progress(fraction) is called while a line through cones is planned."""
        width = footprint[2]
        if self.kind == "straight":
            return ReferencePath([-10.0, 1e4], [self.offset, self.offset])
        if self.kind == "circle":
            r = self.radius
            phi = np.linspace(0.0, 2.0 * math.pi * self.laps, int(720 * self.laps) + 1)
            return ReferencePath(abs(r) * np.sin(phi), r * (1.0 - np.cos(phi)))
        if self.kind == "table":
            return ReferencePath(*self.table.points)
        course = self.course(width)
        if self.line == "planned":
            x, y, _ = plan_line(course, *footprint, margin=self.margin,
                                lead=self.course_start + 10.0, progress=progress)
        else:
            x, y = course.centreline(lead_in=self.course_start + 10.0, lead_out=100.0)
        x = x + self.course_start
        # the car starts on y = 0: join the line's entry position smoothly over the approach
        s = np.clip(x / (0.75 * self.course_start), 0.0, 1.0)
        y = y * (s**3 * (10.0 - 15.0 * s + 6.0 * s**2)) if self.course_start > 0 else y
        return ReferencePath(x, y)
