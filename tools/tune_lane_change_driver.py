"""Tune the closed-loop driver of the ISO 3888-2 lane change for the largest cone clearance.

    python tools/tune_lane_change_driver.py [--scenario sedan_double_lane_change] [--jobs 2]
        [--set key=value ...]

The lane change is run at the edge of what the car can do, so the driver's preview time,
prediction time and characteristic speed are tuned for the car: a coarse grid over preview and
prediction first (the clearance is a rough function of them: 0.01 s moves it by centimetres),
then Nelder-Mead on all three from the best grid point. Prints the best values and their
clearance; the scenario file is not changed (copy the values into it).
"""

from __future__ import annotations

import argparse
import itertools
import os
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from scipy.optimize import minimize

KEY = "driver.path_following."
NAMES = ("preview_time", "prediction_time", "characteristic_speed")


def clearance(args: tuple[str, list[str], tuple[float, float, float]]) -> float:
    """Smallest cone clearance [m] (negative: a cone is down) of one run with the values."""
    from vehdyn.core.exudyn_output import quiet_exudyn
    from vehdyn.errors import SimulationError
    from vehdyn.simulation import run

    scenario, extra, values = args
    sets = [f"{KEY}{k}={float(v)!r}" for k, v in zip(NAMES, values, strict=True)]
    try:
        with quiet_exudyn():
            kpis = run(scenario, [*extra, *sets]).kpis
    except SimulationError:
        return -1.0
    return float(kpis["min_cone_clearance"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="sedan_double_lane_change")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--set", dest="extra", action="append", default=[])
    args = ap.parse_args()
    from vehdyn.scenario import load_scenario

    scenario, _ = load_scenario(args.scenario, args.extra)
    start = scenario.driver.path_following
    speed = start.characteristic_speed
    grid = [(p, c, speed) for p, c in itertools.product(
        start.preview_time + np.arange(-0.04, 0.041, 0.02),
        start.prediction_time + np.arange(-0.04, 0.041, 0.02)) if c >= 0.0]
    with ProcessPoolExecutor(args.jobs) as pool:
        scores = list(pool.map(clearance, [(args.scenario, args.extra, g) for g in grid]))
    best = grid[int(np.argmax(scores))]
    print(f"grid best: {dict(zip(NAMES, best, strict=True))} clearance {max(scores):.4f} m")
    result = minimize(lambda x: -clearance((args.scenario, args.extra, tuple(x))), best,
                      method="Nelder-Mead", options={"maxfev": 40, "xatol": 1e-3, "fatol": 1e-4,
                                                     "initial_simplex": [
                                                         best, np.add(best, (0.01, 0, 0)),
                                                         np.add(best, (0, 0.01, 0)),
                                                         np.add(best, (0, 0, 1.0))]})
    best = dict(zip(NAMES, np.round(result.x, 4), strict=True))
    print(f"best: {best} clearance {-result.fun:.4f} m ({result.nfev} runs)")


if __name__ == "__main__":
    main()
