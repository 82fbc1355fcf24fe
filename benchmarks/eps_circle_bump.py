"""The EPS circle with a bump (seed 001): our values beside the paper's, EPS on against off,
and the co-simulation's convergence with the macro step.

    python benchmarks/eps_circle_bump.py [--plot out/eps_on_off.png] [--no-convergence]

1. Seed 001's quoted values (its model and its test car) beside ours for the left-front tie
   rod and tyre centre. The paper's test car was not its model, and ours is neither: a
   comparison, not a validation.
2. EPS on and off (--plot: tie-rod load, fore/aft and vertical tyre-centre acceleration,
   steering-wheel torque over time, like the seed's Figs. 7-10).
3. Macro steps 10, 5, 2.5, 1.25 ms against the monolithic EPS (eps.mode = 'monolithic': the
   same EPS inside the car's Exudyn system), at a 1.25 ms solver step: the largest difference
   of the tie-rod load, the sensor torque and the yaw rate over the run (about first order in
   the macro step when it converges).
"""

from __future__ import annotations

import argparse

import numpy as np

from vehdyn.core.exudyn_output import quiet_exudyn
from vehdyn.errors import SimulationError
from vehdyn.simulation import run

G = 9.81
PAPER = [  # seed 001, section 4: (what, time [s], simulation, test)
    ("tie-rod load FL, first valley [N]", 1.90, 2327.4, 2595.3),
    ("tie-rod load FL, first peak [N]", 1.92, 3337.7, 2405.5),
    ("tyre centre FL fore/aft, first valley [g]", None, 10.8, 6.7),
    ("tyre centre FL fore/aft, first peak [g]", None, 13.9, 11.1),
    ("tyre centre FL vertical, first peak [g]", 1.83, 5.5, 7.8),
    ("tyre centre FL vertical, first valley [g]", 1.935, 14.4, 18.4),
    ("tyre centre FL vertical, second peak [g]", 1.98, 11.2, 15.1),
]


def bump_figures(data) -> list[float]:
    """Ours for the rows of PAPER: extremes over the bump (1.8-2.1 s), magnitudes; the second
    vertical peak is the largest after 1.95 s."""
    t = data["time"].values
    m = (t > 1.8) & (t < 2.1)
    tie = data["tie_rod_FL.force"].values[m]
    ax = data["wheel_FL.ax"].values[m] / G
    az = data["wheel_FL.az"].values[m] / G
    later = data["wheel_FL.az"].values[(t > 1.95) & (t < 2.1)] / G  # after the first valley
    return [abs(tie.min()), tie.max(), abs(ax.min()), ax.max(), az.max(), abs(az.min()),
            float(later.max())]


def quiet(overrides):
    with quiet_exudyn():
        return run("sedan_eps_circle_bump", overrides)


def convergence() -> None:
    step = 0.00125
    base = ["solver.end_time=2.4", f"solver.step={step}", f"solver.output_period={step}"]
    ref = quiet([*base, "eps.mode=monolithic"]).data
    print(f"\nmacro step against the monolithic EPS (inside Exudyn; solver step {step * 1e3:g} "
          "ms), largest difference over the run:")
    print(f"{'H [ms]':>8} {'tie rod [N]':>12} {'sensor [N*m]':>13} {'yaw rate [rad/s]':>17}")
    for macro in (0.01, 0.005, 0.0025, 0.00125):
        try:
            d = quiet([*base, f"eps.macro_step={macro}"]).data
        except SimulationError as exc:
            print(f"{macro * 1e3:8g}  {exc}"[:100])
            continue
        diffs = [float(np.nanmax(np.abs(d[k].values - ref[k].values)))
                 for k in ("tie_rod_FL.force", "eps.sensor_torque", "chassis.yaw_rate")]
        print(f"{macro * 1e3:8g} {diffs[0]:12.4g} {diffs[1]:13.4g} {diffs[2]:17.4g}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plot", default=None)
    ap.add_argument("--no-convergence", action="store_true")
    args = ap.parse_args()
    on, off = (quiet([f"eps.parameters.enabled={e}"]) for e in ("true", "false"))
    ours_on, ours_off = bump_figures(on.data), bump_figures(off.data)
    print(f"{'':44s} {'seed sim':>9} {'seed test':>9} {'EPS on':>9} {'EPS off':>9}")
    for (what, _, sim, test), a, b in zip(PAPER, ours_on, ours_off, strict=True):
        print(f"{what:44s} {sim:9.1f} {test:9.1f} {a:9.1f} {b:9.1f}")
    t = on.data["time"].values
    i = int(np.argmin(np.abs(t - 1.5)))
    print(f"steady steering-wheel (sensor) torque at 1.5 s [N*m]: EPS on "
          f"{on.data['eps.sensor_torque'].values[i]:.2f}, off "
          f"{off.data['eps.sensor_torque'].values[i]:.2f}")
    print(f"wall time [s]: EPS on {on.stats['wall_time']:.2f}, off {off.stats['wall_time']:.2f}")
    if args.plot:
        plot(on.data, off.data, args.plot)
    if not args.no_convergence:
        convergence()


def plot(on, off, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("tie_rod_FL.force", 1.0, "tie-rod load FL [N]"),
              ("wheel_FL.ax", 1 / G, "tyre centre FL fore/aft [g]"),
              ("wheel_FL.az", 1 / G, "tyre centre FL vertical [g]"),
              ("eps.sensor_torque", 1.0, "steering-wheel torque [N*m]")]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 9), sharex=True)
    for ax, (name, scale, label) in zip(axes, panels, strict=True):
        for data, style, what in ((on, "-", "EPS on"), (off, "--", "EPS off")):
            ax.plot(data["time"].values, data[name].values * scale, style, label=what)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].legend()
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(1.6, 2.6)
    fig.suptitle("sedan on the 65.8 m circle over a 50.8 mm bump (seed 001 set-up)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"figure: {path}")


if __name__ == "__main__":
    main()
