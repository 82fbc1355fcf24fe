"""Shared fixtures: one run of the flagship scenario per test session (it is the expensive bit)."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")

SOLUTION_FOLDER = Path("solution")
"""where Exudyn writes coordinatesSolution.txt unless solution.file.write is False"""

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


def _solution_files() -> dict[str, float]:
    """Files in Exudyn's solution folder of the working directory, with their times [s]."""
    if not SOLUTION_FOLDER.is_dir():
        return {}
    return {p.name: p.stat().st_mtime for p in SOLUTION_FOLDER.iterdir()}


@pytest.fixture(autouse=True)
def _writes_no_solution_file(request):
    """Fails the test that makes Exudyn write its solution file into the working folder (the
    repository when pytest runs there): every settings object needs solution.file.write off."""
    before = _solution_files()
    yield
    if _solution_files() != before:
        pytest.fail(f"{request.node.nodeid} wrote {SOLUTION_FOLDER}/ in {Path.cwd()}: a "
                    "SimulationSettings without solution.file.write = False", pytrace=False)


@pytest.fixture(scope="session")
def obstacle_run():
    """The shipped PT-91 obstacle crossing (20 s at the shipped step)."""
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
