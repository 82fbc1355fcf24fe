"""`vehdyn fmu`: a scenario's vehicle as an FMI 2.0 co-simulation FMU (built with pythonfmu).

The FMU holds a small slave script with the scenario's name (a TOML scenario file is packed
into its resources) and runs vehicle_fmu.stepper with the vehdyn of the Python that loads it:
inputs `steering` (or a rack force), `throttle`, `brake`; outputs stepper.OUTPUTS; the
communication step a whole number of the scenario's solver steps.
"""

from __future__ import annotations

import hashlib
import shutil
import tempfile
from pathlib import Path

from ..errors import InputError

SLAVE = '''"""vehdyn vehicle FMU: {description}"""

from pathlib import Path

from pythonfmu import Fmi2Slave

from vehdyn.cosim.slave_variables import register_reals
from vehdyn.vehicle_fmu.stepper import INPUTS, OUTPUTS, VehicleStepper

SCENARIO = {scenario!r}
IN_RESOURCES = {in_resources!r}
OVERRIDES = {overrides!r}
RACK_FORCE = {rack_force!r}


class VehdynVehicle(Fmi2Slave):
    """{description}"""

    author = "vehdyn"
    description = {description!r}

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        register_reals(self, INPUTS, OUTPUTS)
        self._stepper = None
        self._stop = None

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        if start_time != 0.0:  # the scenario's run starts at 0
            raise ValueError(f"vehdyn vehicle FMUs start at t = 0 s, not {{start_time:g}} s")
        self._stop = stop_time

    def exit_initialization_mode(self):
        scenario = str(Path(self.resources) / SCENARIO) if IN_RESOURCES else SCENARIO
        stop = None if self._stop is None else self._stop + 1.0
        self._stepper = VehicleStepper(scenario, list(OVERRIDES), stop_time=stop,
                                       rack_force=RACK_FORCE)
        self._publish()

    def do_step(self, current_time, step_size):
        try:
            self._stepper.advance(current_time, step_size, self.steering, self.throttle,
                                  self.brake)
        except RuntimeError as exc:
            self.log(str(exc))
            return False
        self._publish()
        return True

    def terminate(self):
        if self._stepper is not None:
            self._stepper.close()

    def _publish(self):
        for name, value in self._stepper.outputs().items():
            setattr(self, name, value)
'''


def build_vehicle_fmu(scenario: str, out: Path, overrides: list[str] | None = None,
                      rack_force: bool = False) -> Path:
    """Build the FMU of a scenario's vehicle at out (a .fmu path) and return it; with
    rack_force its `steering` input is a force on the rack [N] (stepper.VehicleStepper).

    Raises:
        InputError: the scenario does not load, or pythonfmu is not installed
    """
    from ..scenario import load_scenario

    spec, _ = load_scenario(scenario, overrides)  # bad input fails here, in one line
    try:
        from pythonfmu.builder import FmuBuilder
    except ImportError:
        raise InputError('building an FMU needs pythonfmu: pip install "vehdyn[fmu]"',
                         key="fmu") from None
    path = Path(scenario)
    in_resources = path.suffix == ".toml" and path.is_file()
    # the script is imported by its file name: two vehicle FMUs in one process need two names
    digest = hashlib.sha1(repr((scenario, overrides, rack_force)).encode()).hexdigest()[:12]
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / f"vehdyn_vehicle_{digest}.py"
        script.write_text(SLAVE.format(description=f"vehdyn vehicle of {spec.name}",
                                       scenario=path.name if in_resources else scenario,
                                       in_resources=in_resources,
                                       overrides=list(overrides or []),
                                       rack_force=rack_force))
        files = [path] if in_resources else []
        built = Path(FmuBuilder.build_FMU(script, tmp, project_files=files))
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(built), out)
    return out
