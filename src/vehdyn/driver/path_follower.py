"""Closed-loop lateral driver: preview (pure-pursuit) path following with a human-like
reaction delay and steering-rate limit.

The driver predicts where the car will be after a short prediction time, aims at the point of
the reference path one preview distance ahead of that and steers the road wheels so that a
circular arc tangent to the heading would reach it: curvature kappa = 2 y_p / d^2 (y_p lateral
offset of the aim point in the vehicle frame, d its distance), road-wheel angle
atan(l kappa (1 + (v/v_ch)^2)) with the wheelbase l and the understeer of a single-track model,
steering-wheel angle = gain * ratio * road-wheel angle. The command reaches the wheel after the
reaction delay and no faster than the steering-rate limit. Units: SI, rad.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from ..config import Strict
from ..units import Angle, AngularSpeed, Length, Real, Speed, Time
from .inputs import VehicleState
from .path import PathSpec, ReferencePath
from .single_track import SingleTrack


class PathFollowing(Strict):
    """Parameters of the lateral driver."""

    path: PathSpec = PathSpec()
    preview_time: Annotated[Time, Field(gt=0.0)] = 0.5
    """look-ahead distance per speed [s]"""
    min_preview: Annotated[Length, Field(gt=0.0)] = 4.0
    """shortest look-ahead distance (low speed) [m]"""
    law: Literal["pure_pursuit", "preview"] = "pure_pursuit"
    """'preview': optimal preview (MacAdam) on the driver's single-track model of the car, the
    wheel angle that best matches the path over the preview window; 'pure_pursuit': the arc
    to one aim point"""
    gain: Annotated[Real, Field(gt=0.0)] = 1.0
    """multiplies the steering angle (pure pursuit) or its correction (preview) [-]"""
    preview_points: Annotated[int, Field(ge=1, le=50)] = 10
    """preview law: points over the preview window [-]"""
    understeer_gradient: Real | None = None
    """preview law: the driver's idea of d(road-wheel angle)/d(a_y) [rad/(m/s^2)]; None =
    the single-track model from the tyres' cornering stiffness"""
    prediction_time: Annotated[Time, Field(ge=0.0)] = 0.15
    """the driver aims from where the car will be after this time (covers his delay and
    the car's lag) [s]"""
    characteristic_speed: Annotated[Speed, Field(gt=0.0)] = 25.0
    """the driver's idea of the car's understeer: steer per curvature grows with
    1 + (v / v_ch)^2 [m/s]"""
    steering_ratio: Annotated[Real, Field(gt=0.0)] = 16.0
    """the driver's idea of the steering-wheel per road-wheel angle [-]"""
    reaction_delay: Annotated[Time, Field(ge=0.0, le=2.0)] = 0.1
    """from seeing the state to the steering wheel moving [s]"""
    max_steering_rate: Annotated[AngularSpeed, Field(gt=0.0)] = 15.0
    """steering-wheel rate limit [rad/s] (15 rad/s = 860 deg/s, a fast human)"""
    max_steering_angle: Annotated[Angle, Field(gt=0.0)] = 9.4
    """steering-wheel angle limit (lock to lock / 2) [rad]"""


class PathFollower:
    """Run-time state of the lateral driver.

    Args:
        spec: driver parameters; wheelbase [m]; footprint: the body's reach ahead of and
        behind the CG and its width [m]; step: time step of the calls [s]
    """

    def __init__(self, spec: PathFollowing, wheelbase: float,
                 footprint: tuple[float, float, float], step: float,
                 model: SingleTrack | None = None):
        if spec.law == "preview" and model is None:
            raise ValueError("the preview law needs the driver's single-track model")
        if model is not None and spec.understeer_gradient is not None:
            model = model.with_understeer(spec.understeer_gradient)
        self.spec, self.wheelbase, self.footprint, self.model = spec, wheelbase, footprint, model
        # the delay queue in 4 blocks: command index and start time of each, then the new one
        self._queue: deque[float] = deque(maxlen=max(1, round(spec.reaction_delay / step)) + 1)
        n_queue = self._queue.maxlen
        self._blocks = [min(n_queue - 1, round(k * (n_queue - 1) / 4)) for k in range(1, 5)]
        self._starts = tuple([(i - 1) * step for i in self._blocks] + [spec.reaction_delay])
        n = spec.preview_points
        self._times = tuple(spec.reaction_delay + spec.preview_time * (k + 1) / n
                            for k in range(n))
        self.path: ReferencePath | None = None
        self.started = False
        self.origin = (0.0, 0.0, 0.0)
        self.angle = 0.0

    def prepare(self, progress=None) -> None:
        """Build the reference path now (planning a line through cones takes seconds),
        calling progress(fraction) while a line is planned."""
        if self.path is None:
            self.path = self.spec.path.build(self.footprint, progress)

    def _start(self, state: VehicleState) -> None:
        """The path's frame at the car's start, the delay queue full of its wheel angle."""
        self.prepare()
        self.started = True
        self.origin = (state.x, state.y, state.yaw)
        self.angle = state.steering_wheel_angle
        self._queue.extend([self.angle] * self._queue.maxlen)

    def course_frame(self, state: VehicleState) -> tuple[float, float, float]:
        """x, y [m] and yaw [rad] of the car in the course frame."""
        x0, y0, yaw0 = self.origin
        c, s = math.cos(yaw0), math.sin(yaw0)
        dx, dy = state.x - x0, state.y - y0
        return c * dx + s * dy, -s * dx + c * dy, state.yaw - yaw0

    def predicted_pose(self, state: VehicleState) -> tuple[float, float, float]:
        """Course-frame x, y [m] and yaw [rad] the car reaches after the prediction time if
        it keeps its speed, sideslip and yaw rate (the driver looks through his own delay)."""
        x, y, yaw = self.course_frame(state)
        tau = self.spec.prediction_time
        turn = state.yaw_rate * tau
        course = yaw + math.atan2(state.vy, abs(state.vx) + 1e-9) + 0.5 * turn
        dist = math.hypot(state.vx, state.vy) * tau
        return x + dist * math.cos(course), y + dist * math.sin(course), yaw + turn

    def target(self, state: VehicleState) -> float:
        """Steering-wheel angle the driver wants now [rad]."""
        if self.spec.law == "preview":
            return self.preview_target(state)
        return self.pursuit_target(state)

    def preview_target(self, state: VehicleState) -> float:
        """Optimal preview: the road-wheel angle, acting after the reaction delay and held,
        whose predicted lateral offsets best match the path at the preview times (least
        squares on the single-track model, in the frame of the path tangent at the car)."""
        sp, path = self.spec, self.path
        x, y, yaw = self.course_frame(state)
        s0 = path.project(x, y)
        x0, y0 = path.point(s0)
        x1, y1 = path.point(s0 + 0.5)
        heading = math.atan2(y1 - y0, x1 - x0)
        c, s = math.cos(heading), math.sin(heading)
        error = math.remainder(yaw - heading, 2.0 * math.pi)
        state_vec = np.array([-s * (x - x0) + c * (y - y0), error, state.vy, state.yaw_rate])
        v = max(abs(state.vx), 2.0)
        free, held, change = self.model.preview(round(v * 4.0) / 4.0, self._times,
                                                self._starts)
        stations = s0 + v * np.asarray(self._times)
        px, py = np.interp(stations, path.s, path.x), np.interp(stations, path.s, path.y)
        wanted = -s * (px - x0) + c * (py - y0)
        # the commands already queued reach the wheel during the delay: predict with them
        # (sampled at the block starts), then choose the new one, acting after the delay
        ratio = sp.steering_ratio
        applied = state.steering_wheel_angle / ratio
        queue = self._queue
        queued = np.array([queue[i] for i in self._blocks]) / ratio
        steps = np.diff(np.concatenate([[applied], queued]))
        miss = wanted - free @ state_vec - held * applied - steps @ change[:-1]
        last = change[-1]
        return ratio * (queued[-1] + sp.gain * float(last @ miss) / float(last @ last))

    def pursuit_target(self, state: VehicleState) -> float:
        """Steering-wheel angle that puts the car on the arc through the aim point [rad]: the
        arc is tangent to the (predicted) heading and its aim point lies one preview distance
        ahead on the path; the understeer factor 1 + (v/v_ch)^2 turns curvature into angle."""
        sp = self.spec
        x, y, yaw = self.predicted_pose(state)
        preview = max(sp.min_preview, sp.preview_time * abs(state.vx))
        px, py = self.path.point(self.path.project(x, y) + preview)
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = px - x, py - y
        curvature = 2.0 * (-s * dx + c * dy) / max(dx * dx + dy * dy, 1e-6)
        understeer = 1.0 + (state.vx / sp.characteristic_speed) ** 2
        return sp.gain * sp.steering_ratio * math.atan(self.wheelbase * curvature * understeer)

    def __call__(self, state: VehicleState, dt: float) -> float:
        """Steering-wheel angle for the step starting at state.time [rad]."""
        if not self.started:
            self._start(state)
        sp = self.spec
        self._queue.append(self.target(state))
        wanted = max(-sp.max_steering_angle, min(sp.max_steering_angle, self._queue[0]))
        limit = sp.max_steering_rate * dt
        self.angle += max(-limit, min(limit, wanted - self.angle))
        return self.angle
