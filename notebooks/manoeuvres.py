# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     name: python3
#     display_name: Python 3
# ---

# %% [markdown]
# # The CarDyn test programme on the sedan
#
# The experiments of CarDyn (seed 002): ISO 7401 step steer at 15, 20 and 25 m/s, the ISO
# 3888-2 severe lane change with the closed-loop driver, a single obstacle, braking with
# asymmetric brake torque, a sudden crosswind; and ve-DYNA's mu-split braking without ABS
# (seed 000). Every run is a scenario file in `scenarios/`, also runnable as
# `vehdyn run <name>`. Some runs are shortened here to keep the notebook quick.

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np

from vehdyn.simulation import open_scenario
from vehdyn.vehicles.car.plots import car_figure


def run(name, *overrides):
    return open_scenario(name, list(overrides)).run()


# %% [markdown]
# ## ISO 7401 step steer
# Yaw rate after a steering-wheel step (0.15 s ramp), and the standard's characteristic values.

# %%
fig, ax = plt.subplots(1, 2, figsize=(12, 4))
for speed in (15, 20, 25):
    res = run(f"sedan_step_steer_{speed}")
    k = res.kpis
    t = res.data["time"].values
    ax[0].plot(t, np.degrees(res["chassis.yaw_rate"]), label=f"{speed} m/s")
    ax[1].plot(t, res["tie_rod_FL.force"] / 1e3, label=f"{speed} m/s")
    print(f"{speed} m/s: yaw-rate response time {k.yaw_rate_response_time:.3f} s, peak "
          f"response time {k.yaw_rate_peak_response_time:.3f} s, overshoot "
          f"{100 * k.yaw_rate_overshoot:.1f} %, gain {k.yaw_rate_gain:.3f} 1/s, steady ay "
          f"{k.lateral_acceleration_steady_state:.2f} m/s^2")
ax[0].set(xlabel="time [s]", ylabel="yaw rate [deg/s]", title="step steer (CarDyn Figs. 2-4)")
ax[1].set(xlabel="time [s]", ylabel="tie-rod force [kN]",
          title="left tie-rod force, tension + (Fig. 7)")
for a in ax:
    a.grid(alpha=0.3)
    a.legend()

# %% [markdown]
# ## ISO 3888-2 severe lane change, closed loop
# The driver plans a line through the cones for the car's body, then follows it with a
# preview, a reaction delay and a steering-rate limit. The sedan gets through clean at 60 and
# at the scenario's 70 km/h entry (the line asks for about 9 m/s^2 there).

# %%
for speed in ("60 km/h", "70 km/h"):
    res = run("sedan_double_lane_change", f"initial_speed='{speed}'", "solver.end_time=7.2",
              f"speed_control.speed='{speed}'")
    k = res.kpis
    print(f"{speed}: cones hit {k.cones_hit:.0f}, entry {3.6 * k.entry_speed:.1f} km/h, peak ay "
          f"{k.course_peak_lateral_acceleration:.2f} m/s^2, peak yaw rate "
          f"{np.degrees(k.course_peak_yaw_rate):.1f} deg/s, peak sideslip "
          f"{np.degrees(k.course_peak_sideslip):.2f} deg")

# %% [markdown]
# The standard figure of the 70 km/h run (`vehdyn run ... --plot`): panel (f) draws the body
# where it comes closest to a cone, with that clearance.

# %%
car_figure(res)

# %% [markdown]
# ## mu-split braking without ABS (ve-DYNA, seed 000)
# Left wheels on mu = 1, right wheels on mu = 0.05; full brake, steering fixed: the car spins.
# With the driver counter-steering it spins too: locked wheels have no side force to steer with.

# %%
fig, ax = plt.subplots(figsize=(6, 4))
for name in ("sedan_mu_split_braking", "sedan_mu_split_braking_driver"):
    res = run(name, "solver.end_time=3")
    print(f"{name}: yaw after braking {np.degrees(res.kpis.braking_yaw):.0f} deg, lateral "
          f"drift {res.kpis.braking_lateral_drift:.2f} m")
    ax.plot(res["time"], np.degrees(res["chassis.yaw"]), label=name)
ax.set(xlabel="time [s]", ylabel="yaw angle [deg]")
ax.legend()

# %% [markdown]
# ## Single obstacle, asymmetric braking, crosswind

# %%
res = run("sedan_obstacle")
fig, ax = plt.subplots(1, 3, figsize=(15, 4))
for c in ("FL", "FR", "RL", "RR"):
    ax[0].plot(res["time"], res[f"wheel_{c}.fz"] / 1e3, label=c)
ax[0].set(xlabel="time [s]", ylabel="vertical tyre force Fz [kN]",
          title="obstacle under the left wheels")
ax[0].legend()
res = run("sedan_asymmetric_braking")
print(f"asymmetric braking: yaw {np.degrees(res.kpis.braking_yaw):.1f} deg, drift "
      f"{res.kpis.braking_lateral_drift:.2f} m, stopping distance "
      f"{res.kpis.stopping_distance:.1f} m")
ax[1].plot(res["chassis.x"], res["chassis.y"])
ax[1].set(xlabel="x [m]", ylabel="y [m]", title="CG path braking, right brakes -30 %")
for name in ("sedan_crosswind", "sedan_crosswind_driver"):
    res = run(name)
    print(f"{name}: lateral deviation {res.kpis.final_lateral_position:.2f} m, peak yaw rate "
          f"{np.degrees(res.kpis.peak_yaw_rate):.2f} deg/s")
    ax[2].plot(res["time"], res["chassis.y"] - float(res["chassis.y"][0]), label=name)
ax[2].set(xlabel="time [s]", ylabel="lateral drift y [m]",
          title="20 m/s gust from the left at 1 s")
ax[2].legend()
