"""Parallel efficiency of a parameter study on a 2-worker Dask LocalCluster, and the wall time
of an identification with its finite differences on 2 workers against 1.

    python benchmarks/sweep_parallel.py [--cases 8] [--scenario pt91_random_road_c]
                                        [--skip-identify]

Sweep: the same cases on a LocalCluster of 1 worker and of 2 workers (each cluster started
and its workers warmed by one case first, so that start-up and numba's first load are not
counted); efficiency = T(1 worker) / (2 * T(2 workers)). Identification: `revsted_replay`
(needs VEHDYN_VALIDATION_DATA) in the process, on 1 worker and on 2 workers. Prints the load
average too: on a shared machine the figures are only as good as the idle cores.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from vehdyn.sweep import sweep  # noqa: E402
from vehdyn.sweep.cluster import dask_client  # noqa: E402


def _timed_sweep(scenario: str, cases: int, workers: int) -> tuple[float, float]:
    """(wall time of the sweep [s], sum of the cases' own wall times [s]) on a fresh,
    warmed LocalCluster of `workers` processes."""
    values = ",".join(f"{15e3 + 1e3 * i!r}" for i in range(cases))
    with dask_client(workers=workers) as client:
        warm = ",".join(f"{14e3 + 10.0 * i!r}" for i in range(workers))
        sweep(scenario, [f"model.torsion_bar.stiffness={warm}"],
              overrides=["solver.end_time=0.5"], client=client)
        t0 = time.perf_counter()
        outcome = sweep(scenario, [f"model.torsion_bar.stiffness={values}"], client=client)
        wall = time.perf_counter() - t0
    assert set(outcome.table["status"]) == {"ok"}, outcome.table["error"].tolist()
    return wall, float(outcome.table["wall_time"].sum())


def _timed_identify(workers: int | None) -> tuple[float, object]:
    from vehdyn.validation.case import load_case
    from vehdyn.validation.identify import identify

    case = load_case("revsted_replay")
    t0 = time.perf_counter()
    if workers is None:
        fit = identify(case)
    else:
        with dask_client(workers=workers) as client:
            t0 = time.perf_counter()  # the cluster's start not counted
            fit = identify(case, client=client)
    return time.perf_counter() - t0, fit


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=8)
    parser.add_argument("--scenario", default="pt91_random_road_c")
    parser.add_argument("--skip-identify", action="store_true")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} (1 min), "
          f"{len(os.sched_getaffinity(0))} cores")
    one, cpu_one = _timed_sweep(args.scenario, args.cases, 1)
    two, cpu_two = _timed_sweep(args.scenario, args.cases, 2)
    print(f"sweep {args.scenario}, {args.cases} cases: 1 worker {one:.2f} s (cases "
          f"{cpu_one:.2f} s), 2 workers {two:.2f} s (cases {cpu_two:.2f} s); speed-up "
          f"{one / two:.2f}, parallel efficiency {one / (2 * two):.3f}")
    print(f"load average after the sweeps: {os.getloadavg()[0]:.2f}")
    if args.skip_identify:
        return
    from vehdyn.validation.case import load_case

    if load_case("revsted_replay").data_path() is None:
        print("identification: skipped (revsted_replay's data are not on this machine; set "
              "VEHDYN_VALIDATION_DATA)")
        return
    times = {}
    for label, workers in (("in process", None), ("1 worker", 1), ("2 workers", 2)):
        times[label], fit = _timed_identify(workers)
        estimates = ", ".join(f"{e.key} = {e.value:.6g}" for e in fit.estimates)
        print(f"identify revsted_replay, {label}: {times[label]:.1f} s, {fit.evaluations} "
              f"simulations; {estimates}")
    print(f"identification speed-up 2 workers / 1 worker: "
          f"{times['1 worker'] / times['2 workers']:.2f}")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
