"""vehdyn: multibody vehicle dynamics on the Exudyn engine.

    import vehdyn
    result = vehdyn.run("pt91_obstacle_right")        # built-in scenario name or TOML path
    result["hull.pitch"]                               # xarray channel, SI units
    result.kpis                                        # pandas Series
"""

from .errors import InputError, SimulationError
from .results import Result
from .scenario import load_model, load_scenario
from .simulation import Simulation, open_model_at_rest, open_scenario, run

run_scenario = run

__all__ = ["InputError", "Result", "Simulation", "SimulationError", "load_model",
           "load_scenario", "open_model_at_rest", "open_scenario", "run", "run_scenario"]
__version__ = "0.1.0"
