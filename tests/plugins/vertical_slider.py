"""A suspension template written outside vehdyn: the wheel carrier slides vertically on the
car body (a prismatic joint along z), a coil spring and a damper along the slide. Camber and
toe stay zero over the travel and the wheel centre moves straight up: easy to check."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from vehdyn.components.suspension.elements import add_coil_spring, add_damper
from vehdyn.components.suspension.template import (
    AxleContext,
    Corner,
    IndependentSuspension,
    MassPoint,
    SuspensionParameters,
    side_points,
)
from vehdyn.components.wheel import WheelParameters, add_wheel
from vehdyn.core.assembly import add_prismatic, add_rigid_body, body_inertia
from vehdyn.units import Length, Mass, PrincipalInertia


class VerticalSliderParameters(SuspensionParameters):
    """Carrier on a vertical slide (left side)."""

    template: Literal["vertical_slider"] = "vertical_slider"
    spring_height: Annotated[Length, Field(gt=0.0)]
    """length of the spring above the wheel centre [m]"""
    carrier_mass: Annotated[Mass, Field(gt=0.0)]
    carrier_inertia: PrincipalInertia


class VerticalSlider(IndependentSuspension):
    tag = "vertical_slider"
    parameters = VerticalSliderParameters
    steerable = False

    def build_side(self, axle: AxleContext, params: VerticalSliderParameters,
                   side: int) -> Corner:
        name = axle.corner_name(side)
        p = side_points(params, side)
        centre = p["wheel_centre"]
        top = centre + [0.0, 0.0, params.spring_height]
        carrier = add_rigid_body(axle.mbs, f"carrier_{name}", centre,
                                 body_inertia(params.carrier_mass, params.carrier_inertia),
                                 axle.gravity)
        wheel, bearing = add_wheel(axle.mbs, name, carrier, centre, axle.wheel, axle.gravity)
        slide = add_prismatic(axle.mbs, axle.chassis, carrier, centre, [0.0, 0.0, 1.0],
                              name=f"slide_{name}")
        spring = add_coil_spring(axle.mbs, carrier, axle.chassis, centre, top, params.spring,
                                 axle.preloads[name], f"spring_{name}", axle.keep_alive)
        damper = add_damper(axle.mbs, carrier, axle.chassis, centre, top, params.damper,
                            f"damper_{name}", axle.keep_alive)
        return Corner(name, side, carrier, wheel, {"slide": slide}, spring, damper,
                      params.spring, p, bearing)

    def side_mass_points(self, params: VerticalSliderParameters,
                         wheel: WheelParameters) -> list[MassPoint]:
        return [MassPoint(params.carrier_mass, params.wheel_centre),
                MassPoint(wheel.mass, params.wheel_centre)]
