"""Car scenario files: which car, which road, which driver, which wind, which solver."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field

from . import resources
from .components.aero import WindSpec
from .config import COMMAND_LINE, Strict, apply_overrides, read_toml, validate
from .core.solver import SolverParameters
from .driver.spec import DriverSpec
from .errors import InputError
from .road.surface import CosineBumpRoad, FlatRoad, MuSplitRoad, TrapezoidBumpRoad
from .tire.params import load_tire
from .units import Acceleration, Length, Real, Speed
from .vehicles.car_params import CarParameters


class RoadSpec(Strict):
    """Road under the car: 'flat' (uniform mu), 'mu_split' (mu_left for y > split_y, mu_right
    below, from x_start), 'bump' (an obstacle across y_min..y_max: a cosine bump of `length`,
    or a trapezoid with ramps of `ramp` and a flat top of `length`)."""

    kind: Literal["flat", "mu_split", "bump"] = "flat"
    shape: Literal["cosine", "trapezoid"] = "cosine"
    ramp: Annotated[Length, Field(gt=0.0)] = 0.1
    """ramp length of a trapezoid obstacle [m]"""
    mu: Annotated[Real, Field(gt=0.0)] = 1.0
    """friction coefficient of the (left) surface [-]"""
    mu_right: Annotated[Real, Field(gt=0.0)] = 0.05
    split_y: Length = 0.0
    x_start: Length = 0.0
    """where the split or the bump starts [m]"""
    length: Annotated[Length, Field(gt=0.0)] = 0.5
    """bump length along x [m]"""
    height: Length = 0.05
    """bump height [m]"""
    y_min: Length = -1e3
    y_max: Length = 1e3

    def build(self):
        """The road surface object."""
        if self.kind == "mu_split":
            return MuSplitRoad(mu0=self.mu, mu_left=self.mu, mu_right=self.mu_right,
                               split_y=self.split_y, x_start=self.x_start)
        if self.kind == "bump" and self.shape == "trapezoid":
            return TrapezoidBumpRoad(mu0=self.mu, x_start=self.x_start, length=self.length,
                                     bump_height=self.height, y_min=self.y_min,
                                     y_max=self.y_max, ramp=self.ramp)
        if self.kind == "bump":
            return CosineBumpRoad(mu0=self.mu, x_start=self.x_start, length=self.length,
                                  bump_height=self.height, y_min=self.y_min, y_max=self.y_max)
        return FlatRoad(mu0=self.mu)


class CarScenario(Strict):
    """A car manoeuvre on a road with a driver."""

    kind: Literal["car"] = "car"
    name: str
    description: str = ""
    model: str
    solver: SolverParameters = SolverParameters(step=1e-3, end_time=5.0, output_period=0.01,
                                                static_equilibrium=True)
    initial_speed: Annotated[Speed, Field(ge=0.0)] = 0.0
    """forward speed at the start [m/s] (wheels rolling freely)"""
    driver: DriverSpec = DriverSpec()
    road: RoadSpec = RoadSpec()
    wind: WindSpec = WindSpec()
    gravity: Annotated[Acceleration, Field(gt=0.0)] = 9.81
    model_overrides: list[str] = []
    """'key.path=value' changes to the model for this scenario (e.g. an asymmetric brake)"""


def load_car_model(name_or_path: str | Path, overrides: list[str] | None = None,
                   base: Path | None = None, command_line: list[str] | None = None,
                   overrides_source: str | None = None) -> CarParameters:
    """Validated car parameters from a built-in name or a TOML path.

    Args:
        overrides: 'key=value' changes to the model from a file (a scenario's
            model_overrides; errors name the model file)
        command_line: changes given on the command line, applied after them (errors name
            the command line and the key with its 'model.' prefix)
        overrides_source: where `overrides` come from, for their errors (default: the model)
    """
    path = resources.resolve_model(name_or_path, base)
    data = apply_overrides(read_toml(path), overrides or [], overrides_source or str(path))
    data = apply_overrides(data, command_line or [], COMMAND_LINE)
    params = validate(CarParameters, data, str(path), prefix="model.",
                      overrides=command_line)
    for key in ("front_wheels", "rear_wheels"):  # fail at load, naming the key
        try:
            load_tire(getattr(params, key).tire)
        except InputError as exc:
            raise InputError(exc.one_line(), source=str(path), key=f"{key}.tire") from None
    return params


def load_car_scenario(path: Path, scen_over: list[str], model_over: list[str]
                      ) -> tuple[CarScenario, CarParameters]:
    """Scenario and car parameters, overrides applied."""
    data = apply_overrides(read_toml(path), scen_over, COMMAND_LINE)
    scenario = validate(CarScenario, data, str(path), base=path.parent, overrides=scen_over)
    model_path = resources.model_of_scenario(scenario.model, path)
    return scenario, load_car_model(model_path, scenario.model_overrides, base=path.parent,
                                    command_line=model_over,
                                    overrides_source=f"{path}: model_overrides")


def car_at_rest(model: str, scen_over: list[str], model_over: list[str]
                ) -> tuple[CarScenario, CarParameters]:
    """A scenario holding a car at rest on a flat road (for info and dae)."""
    params = load_car_model(model, command_line=model_over)
    data = apply_overrides({"name": "at_rest", "model": model}, scen_over, COMMAND_LINE)
    return validate(CarScenario, data, COMMAND_LINE), params
