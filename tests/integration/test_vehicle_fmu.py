"""`vehdyn fmu`: the vehicle of a scenario as an FMI 2.0 co-simulation FMU, run with fmpy by a
master that feeds it the scenario's own steering, gives the native run to round-off."""

import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import vehdyn
from vehdyn.cli import app
from vehdyn.resources import resolve_scenario
from vehdyn.scenario import load_scenario

pytestmark = pytest.mark.slow

OVER = ["solver.end_time=2.5"]


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory):
    """The sine with dwell as a scenario file of the user's (packed into the FMU)."""
    folder = tmp_path_factory.mktemp("scenario")
    target = folder / "my_sine.toml"
    shutil.copy(resolve_scenario("sedan_sine_with_dwell"), target)
    return target


def test_the_vehicle_fmu_replays_the_native_run(scenario_file, tmp_path):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu_path = tmp_path / "car.fmu"
    res = CliRunner().invoke(app, ["fmu", str(scenario_file), "--out", str(fmu_path),
                                   *sum((["--set", o] for o in OVER), [])])
    assert res.exit_code == 0, res.output
    native = vehdyn.run(str(scenario_file), OVER).data
    steering = load_scenario(str(scenario_file), OVER)[0].driver.steering
    md = read_model_description(str(fmu_path))
    refs = {v.name: v.valueReference for v in md.modelVariables}
    folder = extract(str(fmu_path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="car")
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=2.5)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t, h, rows = 0.0, 0.004, []  # the scenario's step: the driver's period
        while t < 2.5 - 1e-9:
            fmu.setReal([refs["steering"]], [steering(t + h)])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            rows.append(fmu.getReal([refs["x"], refs["y"], refs["yaw"], refs["vy"]]))
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    rows = np.array(rows)
    assert np.abs(rows[:, 2]).max() > 0.2  # it turned: the comparison means something
    for k, name in enumerate(("chassis.x", "chassis.y", "chassis.yaw", "chassis.vy")):
        expected = native[name].values[1:len(rows) + 1]
        assert np.allclose(rows[:, k], expected, rtol=0, atol=1e-9 * np.abs(expected).max()), name


def test_a_bad_scenario_or_output_is_one_line(tmp_path):
    for args in (["fmu", "nosuch", "--out", str(tmp_path / "a.fmu")],
                 ["fmu", "sedan_sine_with_dwell", "--out", str(tmp_path / "a.txt")]):
        res = CliRunner().invoke(app, args)
        assert res.exit_code == 2 and len(res.stderr.strip().splitlines()) == 1
    assert not list(Path(tmp_path).iterdir())
