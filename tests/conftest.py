"""Shared fixtures: one run of the flagship scenario per test session (it is the expensive bit)."""

from __future__ import annotations

import os

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")

# CI explores the same examples every run (no flaky new finds); locally hypothesis varies them
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


@pytest.fixture(scope="session", autouse=True)
def _session_cache(tmp_path_factory):
    """Lines planned through cones are cached for this session, not in the user's cache."""
    if os.environ.get("VEHDYN_CACHE_DIR"):
        yield
        return
    os.environ["VEHDYN_CACHE_DIR"] = str(tmp_path_factory.mktemp("vehdyn_cache"))
    yield
    del os.environ["VEHDYN_CACHE_DIR"]


@pytest.fixture(scope="session")
def obstacle_run():
    """The shipped PT-91 obstacle crossing (20 s at the shipped 5 ms step)."""
    import vehdyn

    return vehdyn.run("pt91_obstacle_right")


@pytest.fixture(scope="session")
def pt91_static():
    """A PT-91 simulation at static equilibrium on level ground."""
    from vehdyn.scenario import scenario_at_rest
    from vehdyn.simulation import Simulation

    scenario, model = scenario_at_rest("pt91")
    sim = Simulation(scenario, model)
    sim.build()
    sim.solve_static()
    return sim
