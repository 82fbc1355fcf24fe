"""Accuracy of every shipped scenario at its shipped step against a reference at a finer step.

    python benchmarks/accuracy_table.py [--factor 4] [--jobs 2] [--only sedan_step_steer_20 ...]
        [--set solver.coupling=explicit] [--step-scale 4] [--save runs.json] [--load runs.json]

Runs each scenario of `scenarios/` twice, at its own `solver.step` and at step / factor (the
reference), and prints per KPI the value at the step, the reference and the difference. A KPI
passes when it is within 1 % of the reference; for a reference near zero the difference is
taken relative to the KPI's floor (its unit's smallest meaningful size, FLOORS), so that a
noise-level value (the yaw of a straight stop, 1e-5 rad) cannot fail on its own. Counts (cones
hit, lanes missed) must agree exactly. `--step-scale` multiplies every scenario's step first
(to try a larger step before shipping it). `--save` keeps the runs (KPIs, units, stats) as JSON;
`--load` prints the table of saved runs without running them again. The driver acts at the
period it has at the shipped step in both runs (driver.sample_period: part of the model).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

TOLERANCE = 0.01
"""relative KPI difference allowed against the reference [-]"""

FLOORS = {"rad": 1e-3, "rad/s": 1e-3, "m": 0.01, "m/s": 0.01, "m/s^2": 0.01, "s": 0.005,
          "N": 10.0, "N*m": 1.0, "1": 1e-3, "": 1e-3, "rad/s/rad": 1e-3, "m/s^2/rad": 1e-2,
          "rad/rad": 1e-3, "rad/(m/s^2)": 1e-4, "km/h": 0.036, "Hz": 0.01}
"""the smallest meaningful size of a KPI by unit: below it the difference is taken relative
to the floor (0.005 s: the recorder's output period; the rest about 1/1000 of a typical value)"""

COUNTS = ("cones_hit", "lanes_missed")


def shipped_scenarios() -> list[str]:
    root = Path(__file__).resolve().parents[1] / "scenarios"
    return sorted(p.stem for p in root.glob("*.toml"))


def run_in_child(job: tuple[str, float, float, list[str]]) -> dict:
    """run_one in a child process (a crash there costs one run, not the table)."""
    name, scale, coarse, extra = job
    done = subprocess.run([sys.executable, __file__, "--job", name, repr(scale), repr(coarse),
                           *extra],
                          capture_output=True, text=True)
    if done.returncode == 0:
        return json.loads(done.stdout.strip().splitlines()[-1])
    why = (done.stderr.strip().splitlines() or [f"exit code {done.returncode}"])[-1]
    return {"scenario": name, "scale": scale, "failed": why[:200]}


def run_one(name: str, scale: float, coarse: float, extra: list[str]) -> dict:
    """Run a scenario with the step scaled by `scale` (the compared run's by `coarse`); KPIs,
    units and stats."""
    from vehdyn.core.exudyn_output import quiet_exudyn
    from vehdyn.scenario import load_scenario
    from vehdyn.simulation import open_scenario

    scenario, _ = load_scenario(name, extra)
    step, compared = scenario.solver.step * scale, scenario.solver.step * coarse
    # the driver acts at his period at the compared step in both runs: it is part of the model
    period = max(1, round(scenario.driver.sample_period / compared)) * compared
    extra = [*extra, f"driver.sample_period={period!r}"]
    try:
        with quiet_exudyn():
            res = open_scenario(name, [*extra, f"solver.step={step!r}"]).run()
    except Exception as exc:  # a run that fails is a row of the table, not the end of it
        return {"scenario": name, "step": step, "scale": scale, "failed": str(exc)[:200]}
    return {"scenario": name, "step": step, "scale": scale, "complete": res.complete,
            "kpis": {k: float(v) for k, v in res.kpis.items()},
            "units": dict(res.kpi_units), "stats": {k: float(v) for k, v in res.stats.items()},
            "notes": list(res.notes)}


def difference(name: str, value: float, ref: float, unit: str) -> float:
    """The KPI's difference from the reference, relative to |ref| or its floor [-]."""
    if math.isnan(value) and math.isnan(ref):
        return 0.0
    if math.isnan(value) or math.isnan(ref):
        return math.inf
    if name in COUNTS:
        return 0.0 if value == ref else math.inf
    return abs(value - ref) / max(abs(ref), FLOORS.get(unit, 1e-3))


def table(runs: list[dict]) -> tuple[list[str], int, int]:
    """Lines of the table, KPIs compared and KPIs within the tolerance."""
    by = {(r["scenario"], r["scale"]): r for r in runs}
    lines, compared, passed = [], 0, 0
    for name in sorted({r["scenario"] for r in runs}):
        scales = sorted(s for (n, s) in by if n == name)
        if len(scales) < 2:
            continue
        ref, run = by[(name, scales[0])], by[(name, scales[-1])]
        failed = [r for r in (ref, run) if "failed" in r]
        if failed:
            lines.append(f"{name}: !! failed at step x {failed[0]['scale']:g}: "
                         f"{failed[0]['failed']}")
            compared += 1
            continue
        lines.append(f"{name}: step {run['step'] * 1e3:g} ms (wall {run['stats']['wall_time']:.2f}"
                     f" s, RTF {run['stats']['real_time_factor']:.3f}, Newton "
                     f"{run['stats']['newton_iterations_per_step']:.2f}/step) against "
                     f"{ref['step'] * 1e3:g} ms")
        for key, value in run["kpis"].items():
            r = ref["kpis"].get(key, math.nan)
            unit = run["units"].get(key, "")
            d = difference(key, value, r, unit)
            compared += 1
            ok = d <= TOLERANCE
            passed += ok
            lines.append(f"  {'  ' if ok else '!!'} {key:42s} {value:14.6g} {r:14.6g} {unit:10s} "
                         f"{100 * d:8.3f} %")
    return lines, compared, passed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--factor", type=float, default=4.0, help="reference step = step / factor")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", nargs="*", default=None, help="scenario names (default: all)")
    ap.add_argument("--step-scale", type=float, default=1.0,
                    help="multiply each scenario's step by this before comparing")
    ap.add_argument("--set", dest="overrides", action="append", default=[],
                    help="key=value for every run, e.g. solver.coupling=explicit")
    ap.add_argument("--save", type=Path, default=None)
    ap.add_argument("--load", type=Path, default=None)
    ap.add_argument("--job", nargs="+", help=argparse.SUPPRESS)  # name scale coarse overrides
    args = ap.parse_args(argv)
    if args.job:
        print(json.dumps(run_one(args.job[0], float(args.job[1]), float(args.job[2]),
                                 args.job[3:])))
        return 0
    if args.load:
        runs = json.loads(args.load.read_text())
    else:
        names = args.only or shipped_scenarios()
        jobs = [(n, s * args.step_scale, args.step_scale, args.overrides) for n in names
                for s in (1.0 / args.factor, 1.0)]
        jobs.sort(key=lambda j: j[1])  # the slow fine-step runs first: the pool ends evenly
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            runs = list(pool.map(run_in_child, jobs))
        if args.save:
            args.save.write_text(json.dumps(runs, indent=1))
    lines, compared, passed = table(runs)
    print(f"{os.cpu_count()} cores; KPIs at the shipped step against step / {args.factor:g}; "
          f"!! marks a difference over {100 * TOLERANCE:g} %")
    print("\n".join(lines))
    print(f"{passed} of {compared} KPIs within {100 * TOLERANCE:g} %")
    return 0 if passed == compared else 1


if __name__ == "__main__":
    sys.exit(main())
