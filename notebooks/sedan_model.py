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
# # The CarDyn-style sedan: model, kinematic curves, a first manoeuvre
#
# Nine rigid bodies after CarDyn (seed 002): the car body, two McPherson wheel carriers, two
# semi-trailing arms and four wheels, plus the rack of the steering system, all constrained in
# Exudyn; TMeasy tyres with first-order dynamics. Parameters: `models/sedan.toml` (BMW E90
# 330i-like, sources in the file).

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np

from vehdyn.simulation import open_model_at_rest, open_scenario
from vehdyn.vehicles.car.kinematics import KinematicsRig

# %% [markdown]
# ## The model at rest
# The static solve trims the spring preloads so that the design ride height is the static
# equilibrium; the wheel loads must then sum to the weight.

# %%
sim = open_model_at_rest("sedan")
info = sim.info()
print("bodies:", [b["name"] for b in info["bodies"]])
print("DOF:", info["dof"], info["dof_split"], "+ first-order states", info["first_order_states"])
print("static wheel loads [N]:", {k: round(v, 1) for k, v in info["static_wheel_loads"].items()})
print("weight [N]:", round(info["total_mass"] * 9.81, 1))

# %% [markdown]
# ## Kinematic curves
# On the kinematics rig the body is held, the wheel centres are pushed through +-60 mm of
# travel, and the steering wheel is turned; Exudyn's static solver closes the loops.

# %%
rig = KinematicsRig(sim.model)
travel = np.linspace(-0.06, 0.06, 13)
g = rig.travel_sweep(travel)
fig, ax = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
for k, name in ((0, "front left"), (2, "rear left")):
    ax[0].plot(np.degrees(g.toe[:, k]), 1e3 * travel, label=name)
    ax[1].plot(np.degrees(g.camber[:, k]), 1e3 * travel, label=name)
    ax[2].plot(1e3 * (g.wheel_centre[:, k, 0] - rig.design[k, 0]), 1e3 * travel, label=name)
for a, x in zip(ax, ("steer (toe) angle, left + [deg]", "camber, top out + [deg]",
                     "wheel-centre x shift [mm]"), strict=True):
    a.set_xlabel(x)
    a.set_ylabel("wheel travel, bump + [mm]")
    a.grid(alpha=0.3)
    a.legend()
print(f"overall steering ratio: {rig.steering_ratio():.2f}")

# %% [markdown]
# ## A first manoeuvre: a steering step at 80 km/h
# The shipped scenario drives 10 s straight before the step; here it starts after 0.5 s.

# %%
run = open_scenario("sedan_straight_step_steer", ["driver.steering.start=0.5",
                                                  "solver.end_time=3.0"])
res = run.run()
print(res.kpis.round(4))
ds = res.data
fig, ax = plt.subplots(1, 2, figsize=(12, 4), constrained_layout=True)
ax[0].plot(ds["time"], np.degrees(ds["chassis.yaw_rate"]), label="yaw rate [deg/s]")
ax[0].plot(ds["time"], ds["chassis.ay"], label="ay [m/s^2]")
ax[0].plot(ds["time"], np.degrees(ds["chassis.roll"]), label="roll [deg]")
ax[0].legend()
ax[0].set_xlabel("time [s]")
ax[0].set_ylabel("yaw rate [deg/s], ay [m/s^2], roll [deg]")
for c in ("FL", "FR", "RL", "RR"):
    ax[1].plot(ds["time"], ds[f"wheel_{c}.fz"], label=c)
ax[1].set_xlabel("time [s]")
ax[1].set_ylabel("vertical tyre force Fz [N]")
ax[1].legend()
