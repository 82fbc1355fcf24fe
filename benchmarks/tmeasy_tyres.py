"""Benchmark of the TMeasy tyre: one evaluation of 4 tyres, and 10 s of the 4-tyre rig at 1 ms.

Measures (median of --runs):
  * the steady force law alone for 4 tyres (vehdyn.tire.tmeasy.steady_forces);
  * one full pre-step evaluation of 4 tyres on Exudyn wheels (contact geometry, slips, force
    law, tread dynamics, committing the tread states: TireSet.apply);
  * 10 s of the single-tyre rig with 4 wheels at a 1 ms step (wall time of the dynamic solve),
    and the share of it spent in the pre-step Python evaluation.

Run: python benchmarks/tmeasy_tyres.py --runs 3
"""

from __future__ import annotations

import argparse
import statistics
import timeit

import numpy as np

from vehdyn.tire import tmeasy as tm
from vehdyn.tire.params import load_tire
from vehdyn.tire.rig import build_rig, run_rig

LOADS = np.array([3000.0, 3500.0, 4000.0, 4500.0])
SLIPS = np.array([0.0, 0.02, -0.05, 0.1])
ANGLES = np.radians([0.0, 2.0, -3.0, 5.0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    tire = load_tire("passenger_225_40_R18")
    law = tire.law()
    sy = np.tan(ANGLES)
    timer = timeit.Timer(lambda: tm.steady_forces(law, LOADS, SLIPS, sy, length=0.1))
    n, _ = timer.autorange()
    law_us = min(timer.repeat(5, n)) / n * 1e6
    walls = [run_rig(tire, LOADS, 20.0, SLIPS, ANGLES, end_time=10.0, step=1e-3).wall_time
             for _ in range(args.runs)]
    apply_us = _apply_cost(tire)
    wall = statistics.median(walls)
    print("TMeasy, 4 tyres (passenger_225_40_R18)")
    print(f"  steady force law, one call for 4 tyres      {law_us:8.1f} us")
    print(f"  full pre-step evaluation of 4 tyres          {apply_us:8.1f} us")
    print(f"  4-tyre rig, 10 s at 1 ms: median wall        {wall:8.3f} s  (target <= 0.3 s)")
    print(f"  pre-step share of the rig's wall time        {apply_us * 1e4 / 1e6 / wall:8.1%}")


def _apply_cost(tire) -> float:
    """Time one full pre-step evaluation (TireSet.apply) of the 4 tyres on a built rig [us]."""
    rig = build_rig(tire, LOADS, 20.0, SLIPS, ANGLES)
    q = rig.mbs.systemData.GetODE2Coordinates()
    v = rig.mbs.systemData.GetODE2Coordinates_t()
    timer = timeit.Timer(lambda: rig.tires.apply(rig.mbs, 0.0, q, v))
    n, _ = timer.autorange()
    return min(timer.repeat(5, n)) / n * 1e6


if __name__ == "__main__":
    main()
