"""Speed of the manoeuvre library (issue 5): the ISO 3888-2 double lane change and, in the same
run, a step steer on vehdyn and on a published pure-Python peer.

    pip install commonroad-vehicle-models      # the peer (BSD-3), optional
    python benchmarks/manoeuvres.py [--runs 3]

Prints for the double lane change the wall time, the real-time factor (wall / simulated; the
target of the issue is <= 0.2) and the one-off time of planning the driving line; then the same
3 s step steer at 80 km/h (30 deg steering wheel / 16.8 = 1.79 deg road wheel, 0.15 s ramp at
1 s) on the sedan (9 bodies, TMeasy, Exudyn, 1 ms) and on the commonroad multibody model
(29 states, vehicle 2 = BMW 320i, scipy LSODA rtol 1e-6) and the ratio of their wall times.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from peer_commonroad import run_peer_step_steer

from vehdyn.simulation import open_scenario

STEP_STEER = ["initial_speed='80 km/h'", "speed_control.speed='80 km/h'",
              "driver.steering.amplitude='30 deg'", "driver.steering.start=1.0",
              "solver.end_time=3.0"]


def best(runs: int, fn) -> tuple[float, object]:
    """Median wall time [s] of `runs` calls of fn (which returns (wall, payload))."""
    out = [fn() for _ in range(runs)]
    return statistics.median(w for w, _ in out), out[-1][1]


def vehdyn_run(name: str, overrides: list[str]) -> tuple[float, object]:
    res = open_scenario(name, overrides).run()
    return res.stats["wall_time"], res


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    t0 = time.perf_counter()
    open_scenario("sedan_double_lane_change", ["solver.end_time=0.01"]).run()
    print(f"line planning and one 10 ms run: {time.perf_counter() - t0:.1f} s (once per car)")
    wall, res = best(args.runs, lambda: vehdyn_run("sedan_double_lane_change", []))
    sim = res.stats["simulated_time"]
    print(f"double lane change: wall {wall:.2f} s for {sim:.2f} s, RTF {wall / sim:.3f} "
          f"(target <= 0.2), Newton {res.stats['newton_iterations_per_step']:.2f}/step, "
          f"cones hit {res.kpis.cones_hit:.0f}")
    wall, res = best(args.runs, lambda: vehdyn_run("sedan_step_steer_20", STEP_STEER))
    gain = res.kpis.yaw_rate_steady_state / math.radians(30 / 16.8)
    print(f"vehdyn step steer: wall {wall:.3f} s, RTF {wall / 3.0:.3f}, "
          f"steady yaw rate {res.kpis.yaw_rate_steady_state:.4f} rad/s ({gain:.2f} 1/s per "
          "road-wheel rad)")
    peer_wall, peer = best(args.runs, lambda: (lambda p: (p.wall_time, p))(
        run_peer_step_steer()))
    print(f"commonroad mb + LSODA: wall {peer_wall:.3f} s, RTF {peer_wall / 3.0:.3f}, "
          f"{peer.n_states} states, {peer.n_rhs} model calls, steady yaw rate "
          f"{peer.yaw_rate[-1]:.4f} rad/s")
    print(f"wall-time ratio vehdyn / peer: {wall / peer_wall:.1f}")


if __name__ == "__main__":
    main()
