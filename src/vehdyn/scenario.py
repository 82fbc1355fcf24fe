"""Scenario files: which vehicle, which ground, which manoeuvre, which solver.

A scenario names its model (a built-in name or a path relative to the scenario file). Command
line overrides ``--set key.path=value`` change the scenario; ``--set model.key.path=value``
changes the model's parameters.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, model_validator

from . import resources
from .config import COMMAND_LINE, Strict, apply_overrides, read_toml, validate
from .core.solver import SolverParameters
from .errors import InputError
from .road import profile
from .units import Acceleration, Damping, Length, Speed, Stiffness
from .vehicles.tracked_params import TrackedVehicleParameters


class GroundProfileSpec(Strict):
    """A ground profile under one wheel track, along the global x axis.

    Shapes: 'flat'; 'step' (a vertical face at `position`, the ground stays `height` higher
    after it); 'ramp' (rises over `rise_length`, then stays higher); 'trapezoid' (rise, flat top,
    fall back to the original level; zero flank lengths give a rectangular block).
    """

    shape: Literal["flat", "step", "trapezoid", "ramp"] = "flat"
    position: Length = 0.0
    """x where the obstacle starts [m]"""
    height: Length = 0.0
    """obstacle height [m] (may be negative for a dip)"""
    rise_length: Annotated[Length, Field(ge=0.0)] = 0.0
    """horizontal length of the rising flank [m] (trapezoid, ramp)"""
    top_length: Annotated[Length, Field(ge=0.0)] = 0.0
    """length of the flat top [m] (trapezoid)"""
    fall_length: Annotated[Length, Field(ge=0.0)] = 0.0
    """horizontal length of the falling flank [m] (trapezoid)"""

    def build(self) -> profile.GroundProfile:
        """The polyline of this profile."""
        match self.shape:
            case "flat":
                return profile.flat(0.0)
            case "step":
                return profile.step(self.position, self.height)
            case "ramp":
                return profile.ramp(self.position, self.height, self.rise_length)
            case _:
                return profile.trapezoid(self.position, self.height, self.rise_length,
                                         self.top_length, self.fall_length)


class GroundSpec(Strict):
    """Ground under the left and right track, optionally per wheel (e.g. 'R3')."""

    left: GroundProfileSpec = GroundProfileSpec()
    right: GroundProfileSpec = GroundProfileSpec()
    wheels: dict[str, GroundProfileSpec] = {}

    def for_station(self, name: str) -> GroundProfileSpec:
        """Profile under the station 'L1'..'Rn'."""
        if name in self.wheels:
            return self.wheels[name]
        return self.left if name.startswith("L") else self.right


class SpeedControl(Strict):
    """PI controller of the hull speed acting through a longitudinal drive force."""

    speed: Annotated[Speed, Field(ge=0.0)]
    """target forward speed, also the initial speed [m/s]"""
    proportional_gain: Annotated[Damping, Field(ge=0.0)] = 2.0e5
    """drive force per speed error [N*s/m]"""
    integral_gain: Annotated[Stiffness, Field(ge=0.0)] = 2.0e5
    """drive force per integrated speed error [N/m]"""
    enabled: bool = True


class TrackedScenario(Strict):
    """A tracked vehicle driving over ground profiles at controlled speed."""

    kind: Literal["tracked"] = "tracked"
    name: str
    description: str = ""
    model: str
    solver: SolverParameters = SolverParameters()
    speed_control: SpeedControl
    ground: GroundSpec = GroundSpec()
    gravity: Annotated[Acceleration, Field(gt=0.0)] = 9.81
    """gravitational acceleration [m/s^2]"""
    points: list[str] = ["P1", "P2"]
    """hull points of the model to record"""
    initial_vertical_velocity: Speed = 0.0
    """initial vertical hull and wheel velocity [m/s], e.g. to excite free vibration"""

    @model_validator(mode="after")
    def _wheel_names(self):
        bad = [k for k in self.ground.wheels if not (k[:1] in "LR" and k[1:].isdigit())]
        if bad:
            raise ValueError(f"ground.wheels keys must look like 'L1' or 'R6', got {bad}")
        return self


def split_overrides(overrides: list[str]) -> tuple[list[str], list[str]]:
    """Separate 'model.*' overrides (for the vehicle file) from scenario overrides."""
    model = [o.removeprefix("model.") for o in overrides if o.startswith("model.")]
    scen = [o for o in overrides if not o.startswith("model.")]
    return scen, model


def load_model(name_or_path: str | Path, overrides: list[str] | None = None,
               base: Path | None = None) -> TrackedVehicleParameters:
    """Validated vehicle parameters from a built-in name or a TOML path."""
    path = resources.resolve_model(name_or_path, base)
    data = apply_overrides(read_toml(path), overrides or [], COMMAND_LINE)
    return validate(TrackedVehicleParameters, data, str(path), overrides=overrides,
                    prefix="model.")


def load_scenario(name_or_path: str | Path, overrides: list[str] | None = None
                  ) -> tuple[TrackedScenario, TrackedVehicleParameters]:
    """Scenario and its vehicle parameters, with 'key=value' overrides applied."""
    scen_over, model_over = split_overrides(overrides or [])
    path = resources.resolve_scenario(name_or_path)
    data = apply_overrides(read_toml(path), scen_over, COMMAND_LINE)
    scenario = validate(TrackedScenario, data, str(path), overrides=scen_over)
    model = load_model(resources.model_of_scenario(scenario.model, path), model_over)
    missing = [p for p in scenario.points if p not in model.points]
    if missing:
        raise InputError(f"hull points {missing} are not defined in the model's [points]",
                         source=str(path), key="points")
    n = model.stations_per_side
    bad = [k for k in scenario.ground.wheels if int(k[1:]) > n or int(k[1:]) < 1]
    if bad:
        raise InputError(f"the model has stations 1..{n}, got {bad}", source=str(path),
                         key="ground.wheels")
    return scenario, model


def scenario_at_rest(model: str, overrides: list[str] | None = None
                     ) -> tuple[TrackedScenario, TrackedVehicleParameters]:
    """A scenario that holds a model at rest on level ground (for info and dae)."""
    scen_over, model_over = split_overrides(overrides or [])
    params = load_model(model, model_over)
    data = apply_overrides({"name": "at_rest", "model": model, "points": [],
                            "speed_control": {"speed": 0.0, "enabled": False}},
                           scen_over, COMMAND_LINE)
    return validate(TrackedScenario, data, COMMAND_LINE), params
