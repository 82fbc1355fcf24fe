"""The errors a run raises survive a process boundary (a worker pool pickles them)."""

import pickle

from vehdyn.errors import SimulationError


def test_simulation_error_pickles_with_its_time_and_partial_result():
    error = SimulationError("step too large", 1.25, partial={"t": [0.0, 1.25]}, interrupted=True)
    back = pickle.loads(pickle.dumps(error))
    assert (back.message, back.time, back.partial, back.interrupted) == (
        "step too large", 1.25, {"t": [0.0, 1.25]}, True)
    assert str(back) == str(error)
