"""Extension without editing vehdyn: a suspension template and a vehicle kind defined in the
test folder (tests/plugins), registered at run time, built and run by vehdyn's runtime."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from plugins.block_kind import BlockKind
from plugins.vertical_slider import VerticalSlider
from vehdyn import registry
from vehdyn.cli import app
from vehdyn.resources import resolve_model
from vehdyn.scenario import load_model
from vehdyn.simulation import open_model_at_rest, open_scenario
from vehdyn.vehicles.car.kinematics import KinematicsRig

REAR_SLIDER = """[[axles]]
name = "rear"
drive_share = 1.0
brake_share = 0.34
[axles.suspension]
template = "vertical_slider"
wheel_centre = ["-2.75717 m", "0.7493 m", "0.306 m"]
spring_height = "0.3 m"
carrier_mass = "25 kg"
carrier_inertia = ["0.6 kg*m^2", "0.9 kg*m^2", "1.2 kg*m^2"]
[axles.suspension.spring]
stiffness = "30 kN/m"
[axles.suspension.damper]
damping = "3000 N*s/m"
[axles.wheel]
mass = "27.4 kg"
spin_inertia = "2.05 kg*m^2"
diametral_inertia = "1.1 kg*m^2"
tire = "passenger_255_35_R18"
"""

BLOCK = """kind = "block"
name = "block"
mass = "1000 kg"
inertia = ["400 kg*m^2", "1000 kg*m^2", "1200 kg*m^2"]
half_length = "1.5 m"
half_width = "0.8 m"
height = "0.5 m"
spring_stiffness = "50 kN/m"
spring_damping = "4 kN*s/m"
max_force = "5 kN"
drag = "200 N*s/m"
"""


@pytest.fixture
def plugins():
    registry.register("templates", "vertical_slider", VerticalSlider)
    registry.register("vehicle_kinds", "block", BlockKind)
    yield
    registry.unregister("templates", "vertical_slider")
    registry.unregister("vehicle_kinds", "block")


@pytest.fixture
def slider_car(tmp_path, plugins):
    """The sedan with its rear axle on the test's vertical-slider template."""
    text = resolve_model("sedan").read_text()
    rear = text.index('[[axles]]\nname = "rear"')
    steering = text.index("[steering]")
    path = tmp_path / "slider_car.toml"
    path.write_text(text[:rear] + REAR_SLIDER + "\n" + text[steering:])
    return path


def test_a_template_from_outside_builds_with_the_kinematics_it_promises(slider_car):
    params = load_model(slider_car)
    assert params.axle("rear").suspension.template == "vertical_slider"
    rig = KinematicsRig(params)
    travel = np.linspace(-0.05, 0.05, 5)
    g = rig.travel_sweep(travel)
    rear = [rig.corners.index("RL"), rig.corners.index("RR")]
    # straight up and down, no camber or toe change (a prismatic joint along z)
    dz = g.wheel_centre[:, rear, 2] - g.wheel_centre[2, rear, 2]
    assert dz == pytest.approx(np.column_stack([travel, travel]), abs=2e-5)
    assert np.abs(g.wheel_centre[:, rear, :2] - g.wheel_centre[2, rear, :2]).max() < 1e-9
    assert np.abs(g.camber[:, rear]).max() < 1e-9 and np.abs(g.toe[:, rear]).max() < 1e-9


def test_the_car_with_the_outside_template_stands_and_drives(slider_car, tmp_path):
    sim = open_model_at_rest(str(slider_car))
    sim.solve_static()
    weight = sim.model.total_mass * sim.scenario.gravity
    assert sim.static_wheel_loads().sum() == pytest.approx(weight, rel=1e-6)
    assert max(abs(x) for x in sim.vehicle.spring_extensions(sim.mbs).values()) < 1e-4
    res = open_scenario("sedan_step_steer_20", [f"model={slider_car}", "solver.end_time=2.5",
                                                "driver.steering.start=0.5"]).run()
    r, ay, v = (res[c].values[-1] for c in ("chassis.yaw_rate", "chassis.ay", "chassis.vx"))
    assert r > 0.0 and ay == pytest.approx(r * v, rel=0.05)  # steady turn to the left


def test_a_vehicle_kind_from_outside_runs_through_the_command_line(plugins, tmp_path):
    model = tmp_path / "block.toml"
    model.write_text(BLOCK)
    scen = tmp_path / "push.toml"
    scen.write_text(f'kind = "block"\nname = "push"\nmodel = "{model}"\ninitial_speed = 4.0\n'
                    '[speed_control]\nspeed = 5.0\nproportional_gain = 2.0\n'
                    'integral_gain = 1.0\n[solver]\nstep = "5 ms"\nend_time = "20 s"\n')
    out = tmp_path / "push.nc"
    res = CliRunner().invoke(app, ["run", str(scen), "--out", str(out), "--plot",
                                   str(tmp_path / "push.png"), "--quiet"])
    assert res.exit_code == 0, res.output
    sim = open_scenario(str(scen))
    result = sim.run()
    # the springs carry the weight: each compressed by m g / 4 k at rest
    z0 = result["block.z"].values[0]
    assert 0.5 - z0 == pytest.approx(1000 * 9.81 / (4 * 50e3), rel=1e-6)
    # the speed controller holds 5 m/s against the drag: net force zero at the end
    assert result.kpis["final_speed"] == pytest.approx(5.0, rel=2e-3)
    assert abs(result["drive.force"].values[-1]) < 0.01 * 200 * 5.0
    info = open_model_at_rest(str(model)).info()
    assert info["dof"] == 6 and info["n_bodies"] == 1
