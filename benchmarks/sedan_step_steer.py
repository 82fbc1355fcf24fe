"""Speed of the car (issue 4): 10 s straight at 80 km/h, then a steering step, at 1 ms.

    python benchmarks/sedan_step_steer.py [--runs 3] [--profile]

Prints wall time, real-time factor (wall / simulated), Newton iterations per step and, with
--profile, where the wall time goes: Exudyn's solver (C++) versus the Python pre-step, split
into the tyre evaluation and the rest. Target of the issue: real-time factor <= 0.2.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import statistics

from vehdyn.simulation import open_scenario


def run_once():
    return open_scenario("sedan_straight_step_steer").run()


def profile() -> None:
    prof = cProfile.Profile()
    prof.enable()
    res = run_once()
    prof.disable()
    stats = pstats.Stats(prof)
    total = res.stats["wall_time"]

    def cumulative(fragment: str) -> float:
        return max((v[3] for k, v in stats.stats.items() if fragment in f"{k[0]}:{k[2]}"),
                   default=0.0)

    pre_step = cumulative("simulation.py:__call__")
    tyres = cumulative("exudyn_tires.py:apply")
    print(f"profiled wall {total:.2f} s: Python pre-step {pre_step / total:.0%} "
          f"(tyres {tyres / total:.0%}), Exudyn and the rest {1 - pre_step / total:.0%}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--profile", action="store_true")
    args = ap.parse_args()
    walls = []
    for _ in range(args.runs):
        res = run_once()
        walls.append(res.stats["wall_time"])
        print(f"wall {res.stats['wall_time']:.2f} s, RTF {res.stats['real_time_factor']:.3f}, "
              f"Newton {res.stats['newton_iterations_per_step']:.2f}/step")
    sim_time = res.stats["simulated_time"]
    med = statistics.median(walls)
    print(f"median wall {med:.2f} s for {sim_time:.2f} s simulated: RTF {med / sim_time:.3f} "
          "(target <= 0.2)")
    if args.profile:
        profile()


if __name__ == "__main__":
    main()
