"""The race-track replay (validation/racetrack_replay) at its shipped step and at half of it:
wall time per window and the ISO/TS 18571 ratings of both, so that the step's error is seen
against the model's (python benchmarks/racetrack_replay.py [--windows 0,3,5]).

Needs the record (racetrack_sideslip_part1.csv) in $VEHDYN_VALIDATION_DATA or in
shared/validation-data beside the checkout."""

from __future__ import annotations

import argparse
import time

from vehdyn.validation.case import load_case
from vehdyn.validation.runner import run_case

CHANNELS = ("chassis.yaw_rate", "chassis.ay", "chassis.sideslip", "chassis.ax")


def ratings(case, windows: list[int], extra: list[str]) -> tuple[dict, float]:
    """{(window, channel): rating} and the wall time of the runs [s]."""
    start = time.perf_counter()
    result = run_case(case, extra, only_windows=windows)
    if result.status == "error":
        raise SystemExit(f"{case.name}: {result.message}")
    return ({(c.window, c.channel): c.metrics["iso_overall"] for c in result.comparisons},
            time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--windows", default="0,1,2,3,4,5,6,7,8")
    args = parser.parse_args()
    windows = [int(w) for w in args.windows.split(",")]
    case = load_case("racetrack_replay")
    if case.data_path() is None:
        raise SystemExit(f"skipped: {case.data_missing_message()}")
    shipped, t_shipped = ratings(case, windows, [])
    fine, t_fine = ratings(case, windows, ["solver.step=0.0025", "driver.sample_period=0.0025"])
    print(f"wall time: shipped step {t_shipped:.1f} s, half step {t_fine:.1f} s for "
          f"{len(windows)} windows of 30 s (RTF {t_shipped / (30 * len(windows)):.3f} and "
          f"{t_fine / (30 * len(windows)):.3f})")
    print(f"{'window':8s}" + "".join(f"{c:>28s}" for c in CHANNELS))
    worst = 0.0
    for w in windows:
        cells = []
        for c in CHANNELS:
            a, b = shipped[(w, c)], fine[(w, c)]
            worst = max(worst, abs(a - b))
            cells.append(f"{a:8.3f} / {b:.3f} ({a - b:+.3f})")
        print(f"w{w:<7d}" + "".join(f"{x:>28s}" for x in cells))
    print(f"largest rating difference shipped - half step: {worst:.4f}")


if __name__ == "__main__":
    main()
