"""The EPS as an FMI 2.0 co-simulation FMU, built here with pythonfmu (never committed) and run
with fmpy by the master: the same run as the Python unit, bad FMUs as one-line input errors,
and an FMU that fails in doStep ends the run with the time reached and the partial result."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import vehdyn
from vehdyn.cli import app

pytestmark = pytest.mark.slow

HERE = Path(__file__).parent
ROOT = HERE.parents[1]


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    from pythonfmu.builder import FmuBuilder

    out = tmp_path_factory.mktemp("fmus")
    scripts = {"eps": ROOT / "src" / "vehdyn" / "eps" / "fmu_slave.py",
               "failing": HERE / "fmus" / "failing_eps.py", "other": HERE / "fmus" / "counter.py",
               "at_start": HERE / "fmus" / "failing_at_start.py"}
    built = {k: Path(FmuBuilder.build_FMU(v, out)) for k, v in scripts.items()}
    junk = out / "junk.fmu"
    junk.write_text("not a zip archive")
    return {**built, "junk": junk, "missing": out / "missing.fmu"}


def test_the_eps_fmu_gives_the_python_units_run_to_round_off(fmus):
    over = ["solver.end_time=2.1"]  # over the bump
    python = vehdyn.run("sedan_eps_circle_bump", over).data
    fmu = vehdyn.run("sedan_eps_circle_bump", [*over, f"eps.fmu={fmus['eps']}"]).data
    assert float(np.abs(python["eps.sensor_torque"].values).max()) > 1.0
    for name in python.data_vars:
        a, b = python[name].values, fmu[name].values
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * (np.abs(a).max() + 1e-30)), name


@pytest.mark.parametrize("which, says", [("missing", "not found"), ("junk", "is not an FMU"),
                                         ("other", "has no variable 'target_angle'")])
def test_a_bad_fmu_is_one_line_naming_it(fmus, which, says):
    res = CliRunner().invoke(app, ["run", "sedan_eps_circle_bump", "--set",
                                   f"eps.fmu={fmus[which]}"])
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "eps.fmu" in lines[0] and says in lines[0]


def test_an_fmu_failing_in_do_step_ends_the_run_with_the_partial_result(fmus, tmp_path):
    out = tmp_path / "partial.nc"
    res = CliRunner().invoke(app, ["run", "sedan_eps_circle_bump", "--set",
                                   f"eps.fmu={fmus['failing']}", "--out", str(out), "--quiet"])
    assert res.exit_code == 1
    line = res.stderr.strip().splitlines()[-1]
    assert "FailingEps.fmu failed in doStep at t = 0.3 s" in line and "step too large" not in line
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds.attrs["complete"] == 0
        assert 0.25 < float(ds["time"].values[-1]) < 0.3


def test_an_fmu_failing_at_the_first_exchange_is_a_run_error_not_an_internal_one(fmus, tmp_path):
    out = tmp_path / "partial.nc"
    res = CliRunner().invoke(app, ["run", "sedan_eps_circle_bump", "--set",
                                   f"eps.fmu={fmus['at_start']}", "--out", str(out), "--quiet"])
    assert res.exit_code == 1
    line = res.stderr.strip().splitlines()[-1]
    assert "FailingAtStart.fmu failed in doStep at t = 0 s" in line
    assert "internal error" not in res.stderr
