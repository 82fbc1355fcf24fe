import math

import numpy as np
import pytest

from vehdyn.config import validate
from vehdyn.driver.signals import AngleSignal, PedalSignal
from vehdyn.errors import InputError


def test_sine_runs_its_periods_then_returns_to_the_value():
    s = AngleSignal(shape="sine", value=0.1, amplitude=0.5, start=1.0, frequency=0.5, periods=1)
    assert s(1.5) == pytest.approx(0.1 + 0.5 * math.sin(math.pi * 0.5))
    assert s(2.0) == pytest.approx(0.1, abs=1e-12)
    assert s(3.5) == 0.1


def test_sine_with_dwell_holds_the_negative_peak():
    s = AngleSignal(shape="sine_dwell", amplitude=1.0, start=0.0, frequency=0.7, dwell=0.5)
    peak = 0.25 / 0.7
    assert s(peak) == pytest.approx(1.0)
    t_dwell = 0.75 / 0.7
    for t in np.linspace(t_dwell, t_dwell + 0.5, 5):
        assert s(t) == pytest.approx(-1.0)
    assert s(1.0 / 0.7 + 0.5) == pytest.approx(0.0, abs=1e-9)
    assert s(5.0) == 0.0


def test_table_maps_units_sign_and_offset(tmp_path):
    (tmp_path / "run.csv").write_text("time,swa\n0,2\n1,12\n2,-8\n")
    data = {"shape": "table", "start": 1.0,
            "table": {"file": "run.csv", "column": "swa", "unit": "deg", "scale": -1.0,
                      "offset": 2.0}}
    s = validate(AngleSignal, data, "x", base=tmp_path)
    assert s(1.0) == pytest.approx(0.0)
    assert s(1.5) == pytest.approx(-math.radians(5.0))  # halfway to -(12 - 2) deg
    assert s(3.0) == pytest.approx(math.radians(10.0))
    assert s(9.0) == pytest.approx(math.radians(10.0))  # the last value is held


def test_brake_pressure_becomes_a_pedal_through_full_scale(tmp_path):
    (tmp_path / "p.csv").write_text("t_ms,p\n0,0\n1000,60\n")
    data = {"shape": "table", "table": {"file": "p.csv", "column": "p", "unit": "bar",
                                        "time_column": "t_ms", "time_unit": "ms",
                                        "full_scale": "120 bar"}}
    s = validate(PedalSignal, data, "x", base=tmp_path)
    assert s(1.0) == pytest.approx(0.5)
    assert s(0.5) == pytest.approx(0.25)


@pytest.mark.parametrize("table, match", [
    ({"file": "missing.csv", "column": "a"}, "not found"),
    ({"file": "run.csv", "column": "nope"}, "no column"),
    ({"file": "run.csv", "column": "swa", "unit": "bar"}, "is not a unit of angle"),
])
def test_bad_tables_name_the_key(tmp_path, table, match):
    (tmp_path / "run.csv").write_text("time,swa\n0,1\n1,2\n")
    with pytest.raises(InputError, match=match) as err:
        validate(AngleSignal, {"shape": "table", "table": table}, "scen.toml", base=tmp_path)
    assert "table" in err.value.one_line() or "scen.toml" in err.value.one_line()
