import pytest

from vehdyn.config import apply_overrides
from vehdyn.errors import InputError
from vehdyn.resources import resolve_model
from vehdyn.scenario import load_model, load_scenario


def test_overrides_parse_numbers_strings_and_create_nested_keys():
    out = apply_overrides({"a": {"b": 1}}, ["a.b=2.5", "a.c='3 m'", "d.e=true"], "x")
    assert out == {"a": {"b": 2.5, "c": "3 m"}, "d": {"e": True}}


def test_override_without_equals_sign_names_the_item():
    with pytest.raises(InputError, match="expected key.path=value"):
        apply_overrides({}, ["a.b"], "x")


def test_unknown_key_error_names_file_and_key_path(tmp_path):
    text = resolve_model("pt91").read_text().replace("[hull]\n", "[hull]\ncolour = 1\n")
    (tmp_path / "tank.toml").write_text(text)
    with pytest.raises(InputError) as err:
        load_model(tmp_path / "tank.toml")
    line = err.value.one_line()
    assert "tank.toml" in line and "hull.colour" in line and "unknown key" in line
    assert "\n" not in line


def test_an_override_error_names_the_command_line_and_keeps_the_model_prefix():
    with pytest.raises(InputError) as err:
        load_scenario("pt91_obstacle_right", ["model.hull.mass_totl=1"])
    assert err.value.one_line() == ("<command line>: model.hull.mass_totl: unknown key "
                                    "(did you mean 'mass_total'?)")


def test_negative_mass_is_rejected_with_key_path():
    with pytest.raises(InputError, match=r"hull\.mass_total.*greater than 0"):
        load_model("pt91", ["hull.mass_total=-1"])


def test_model_override_through_scenario_prefix():
    _, model = load_scenario("pt91_obstacle_right", ["model.torsion_bar.stiffness='20 kN*m/rad'"])
    assert model.torsion_bar.stiffness == pytest.approx(20000.0)


def test_missing_file():
    with pytest.raises(InputError, match="no such file"):
        load_scenario("does/not/exist.toml")


@pytest.mark.parametrize("step, asked, recorded", [(0.004, 0.005, 0.004), (0.004, 0.011, 0.012),
                                                   (0.001, 0.005, 0.005), (0.005, 0.001, 0.005)])
def test_output_period_is_a_whole_number_of_steps(step, asked, recorded):
    from vehdyn.core.solver import SolverParameters
    solver = SolverParameters(step=step, output_period=asked, end_time=1.0)
    assert solver.recorded_period == pytest.approx(recorded, rel=1e-12)
