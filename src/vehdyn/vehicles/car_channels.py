"""Result channels of a car run, from the recorded coordinates and loads (SI, rad).

Frames: global ISO 8855 (x forward at the start, y left, z up); "vehicle frame" is the car
body's frame (x forward, y left, z up at design). Angles: roll, pitch, yaw are the ISO 8855
z-y-x sequence (roll right side down +, pitch nose down +, yaw left +). Lie-group nodes store
the rotation vector as coordinates and the body-frame angular velocity as velocity coordinates.
Body-mount forces (CarDyn Figs. 5-6) are Exudyn's constraint and connector forces: links in
tension positive; the McPherson top mount in the joint frame (x along the strut, y, z across),
the trailing-arm pivot in its joint frame (x along the pivot axis).
"""

from __future__ import annotations

import exudyn as exu
import numpy as np
import xarray as xr
from scipy.spatial.transform import Rotation

from ..core.recorder import Recorder
from .car import CORNERS, Car

OV = exu.OutputVariableType


def _mount_items(car: Car):
    """(channel, unit, description, object, output, component, sign) of every mount force."""
    out = []
    for n in ("FL", "FR"):
        m = car.corners[n].mounts
        out += [(f"tie_rod_{n}.force", "N", f"tie rod {n} force, tension +", m["tie_rod"],
                 OV.Force, None, -1.0),
                (f"lca_front_{n}.force", "N", f"lower arm front link {n}, tension +",
                 m["lca_front"], OV.Force, None, -1.0),
                (f"lca_rear_{n}.force", "N", f"lower arm rear link {n}, tension +",
                 m["lca_rear"], OV.Force, None, -1.0),
                (f"top_mount_{n}.fy", "N", f"strut top mount {n} force across the strut (y)",
                 m["top_mount"], OV.ForceLocal, 1, 1.0),
                (f"top_mount_{n}.fz", "N", f"strut top mount {n} force across the strut (z)",
                 m["top_mount"], OV.ForceLocal, 2, 1.0)]
    for n in ("RL", "RR"):
        pivot = car.corners[n].mounts["pivot"]
        for k, axis in enumerate("xyz"):
            out.append((f"pivot_{n}.f{axis}", "N", f"trailing-arm pivot {n} force, joint {axis}",
                        pivot, OV.ForceLocal, k, 1.0))
        for k, axis in enumerate("yz"):
            out.append((f"pivot_{n}.m{axis}", "N*m",
                        f"trailing-arm pivot {n} moment, joint {axis}", pivot, OV.TorqueLocal,
                        k + 1, 1.0))
    for n in CORNERS:
        c = car.corners[n]
        for part, items in (("spring", c.spring), ("damper", c.damper)):
            for item in items:
                out.append((f"{part}_{n}.force", "N",
                            f"{part} {n} force along its line, compression +", item,
                            OV.ForceLocal, None, -1.0))
    s = car.steering
    # the constraint holds the wheel against the self-aligning torque: its reaction is the
    # driver's torque, left +
    out += [("steering.wheel_torque", "N*m", "driver's steering-wheel torque (angle input), "
             "left +", s.angle_constraint, OV.Force, None, -1.0),
            ("steering.shaft_torque", "N*m", "steering-shaft torque, left +", s.shaft,
             OV.Force, None, -1.0)]
    return out


def mount_forces(mbs, car: Car) -> np.ndarray:
    """Current values of all mount channels (order of _mount_items; parts of one element
    are summed into one channel by car_channels)."""
    vals = []
    for _, _, _, obj, ov, comp, sign in _mount_items(car):
        try:
            v = mbs.GetObjectOutput(obj, ov)
        except (RuntimeError, ValueError):  # inactive element (e.g. the angle constraint)
            v = 0.0
        vals.append(sign * float(v if comp is None else v[comp]))
    return np.array(vals)


SIDESLIP_MIN_SPEED = 0.3
"""speed over ground below which the car stands and has no sideslip angle [m/s]"""


def sideslip(vx: np.ndarray, vy: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Angle of the CG velocity to the body x axis over time, atan2(vy, vx) unwrapped so that
    a spinning car keeps counting (no jump at +-90 or +-180 deg) [rad]; nan where the speed
    over ground is below SIDESLIP_MIN_SPEED.

    Args:
        vx, vy: CG velocity in the vehicle frame [m/s]; speed: speed over ground [m/s]
    """
    out = np.full(np.shape(vx), np.nan)
    moving = speed >= SIDESLIP_MIN_SPEED
    out[moving] = np.unwrap(np.arctan2(vy[moving], vx[moving]))
    return out


def car_channels(mbs, car: Car, rec: Recorder, steering_mode: str = "angle") -> xr.Dataset:
    """All channels of a run as a Dataset over time [s], with units and descriptions; with
    torque input the steering-wheel torque is the driver's command."""
    ch: dict[str, tuple[np.ndarray, str, str]] = {}
    i = int(mbs.GetNodeODE2Index(car.chassis.node))
    pos = car.chassis.position + rec.q[:, i:i + 3]
    r = Rotation.from_rotvec(rec.q[:, i + 3:i + 6])
    yaw, pitch, roll = r.as_euler("ZYX").T
    yaw = np.unwrap(yaw)  # a spinning car keeps counting turns
    v_body = r.inv().apply(rec.v[:, i:i + 3])
    a_body = r.inv().apply(rec.a[:, i:i + 3])
    w_body = rec.v[:, i + 3:i + 6]
    for k, axis in enumerate("xyz"):
        ch[f"chassis.{axis}"] = (pos[:, k], "m", f"car body CG {axis}, global")
    for name, val, what in (("roll", roll, "right side down +"), ("pitch", pitch, "nose down +"),
                            ("yaw", yaw, "to the left +")):
        ch[f"chassis.{name}"] = (val, "rad", f"car body {name} angle (ISO 8855, {what})")
    for k, name in enumerate(("roll_rate", "pitch_rate", "yaw_rate")):
        ch[f"chassis.{name}"] = (w_body[:, k], "rad/s", f"car body {name.replace('_', ' ')}, "
                                 "body frame")
    ch["chassis.vx"] = (v_body[:, 0], "m/s", "CG velocity, vehicle frame x")
    ch["chassis.vy"] = (v_body[:, 1], "m/s", "CG velocity, vehicle frame y")
    speed = np.hypot(rec.v[:, i], rec.v[:, i + 1])
    ch["chassis.speed"] = (speed, "m/s", "speed over ground of the CG (road plane)")
    ch["chassis.sideslip"] = (sideslip(v_body[:, 0], v_body[:, 1], speed), "rad",
                              "sideslip angle at the CG: of its velocity to the body x axis, "
                              "left +, counting on through turns; nan while the car stands")
    ch["chassis.ax"] = (a_body[:, 0], "m/s^2", "CG acceleration, vehicle frame x")
    ch["chassis.ay"] = (a_body[:, 1], "m/s^2", "CG acceleration, vehicle frame y")
    _steering_channels(ch, mbs, car, rec, pos, r)
    _wheel_channels(ch, mbs, car, rec, r)
    _mount_channels(ch, car, rec)
    if steering_mode == "torque":
        ch["steering.wheel_torque"] = (rec.extras["steering"][:, 0], "N*m",
                                       "driver's steering-wheel torque (torque input), left +")
    sp = car.steering.params
    ch["steering.rack_force"] = (ch["steering.shaft_torque"][0] * (1.0 + sp.power_assist_gain)
                                 / sp.pinion_radius, "N", "axial force of pinion and assist on "
                                 "the rack, steering left +")
    data = {k: xr.DataArray(v, dims="time", attrs={"units": u, "description": d})
            for k, (v, u, d) in ch.items()}
    return xr.Dataset(data, coords={"time": ("time", rec.time, {"units": "s",
                                                                "description": "simulated time"})})


def _steering_channels(ch, mbs, car: Car, rec: Recorder, chassis_pos, r: Rotation) -> None:
    s = car.steering
    j = int(mbs.GetNodeODE2Index(s.rack.node))
    rack = s.rack.position + rec.q[:, j:j + 3]
    rel = r.inv().apply(rack - chassis_pos)[:, 1] - (s.rack.position - car.chassis.position)[1]
    inputs = rec.extras["steering"]
    ch["steering.wheel_angle"] = (rec.q[:, int(mbs.GetNodeODE2Index(s.wheel_node))], "rad",
                                  "steering-wheel angle, left +")
    ch["steering.rack_travel"] = (rel, "m", "rack travel relative to the body, to the left +")
    ch["steering.throttle"] = (inputs[:, 1], "1", "throttle pedal [0, 1]")
    ch["steering.brake"] = (inputs[:, 2], "1", "brake pedal [0, 1]")
    ch["engine.torque"] = (inputs[:, 3], "N*m", "engine torque (first-order lag)")


def _wheel_channels(ch, mbs, car: Car, rec: Recorder, r_chassis: Rotation) -> None:
    tire = rec.extras["tire"]  # (n, 7, 4): fx fy fz mz sx vx vy
    drive = rec.extras["drive"]
    for k, n in enumerate(CORNERS):
        c = car.corners[n]
        i = int(mbs.GetNodeODE2Index(c.wheel.node))
        r_w = Rotation.from_rotvec(rec.q[:, i + 3:i + 6])
        axis_body = r_chassis.inv().apply(r_w.apply([0.0, 1.0, 0.0]))
        side = 1.0 if n.endswith("L") else -1.0
        omega = (r_w.apply(rec.v[:, i + 3:i + 6]) * r_w.apply([0.0, 1.0, 0.0])).sum(axis=1)
        ch[f"wheel_{n}.steer_angle"] = (np.arctan2(-axis_body[:, 0], axis_body[:, 1]), "rad",
                                        f"wheel {n} steer (toe) angle to the body, left +")
        ch[f"wheel_{n}.camber"] = (-side * np.arcsin(np.clip(axis_body[:, 2], -1, 1)), "rad",
                                   f"wheel {n} camber to the body, top outwards +")
        for m, (q, u, d) in enumerate((("fx", "N", "longitudinal tyre force"),
                                       ("fy", "N", "lateral tyre force"),
                                       ("fz", "N", "vertical tyre force"),
                                       ("mz", "N*m", "tyre self-aligning torque"))):
            ch[f"wheel_{n}.{q}"] = (tire[:, m, k], u, f"wheel {n} {d}, contact frame")
        ch[f"wheel_{n}.omega"] = (omega, "rad/s", f"wheel {n} spin rate, rolling forward +")
        ch[f"wheel_{n}.slip"] = (tire[:, 4, k], "1", f"wheel {n} longitudinal slip (Rill), "
                                 "driving +")
        ch[f"wheel_{n}.slip_angle"] = (np.arctan2(tire[:, 6, k], np.abs(tire[:, 5, k])), "rad",
                                       f"wheel {n} slip angle atan(vy/|vx|) of the contact "
                                       "point (ISO 8855)")
        ch[f"wheel_{n}.drive_torque"] = (drive[:, k], "N*m", f"wheel {n} drive torque")
        ch[f"wheel_{n}.brake_torque"] = (drive[:, 4 + k], "N*m",
                                         f"wheel {n} brake torque on the wheel")


def _mount_channels(ch, car: Car, rec: Recorder) -> None:
    values = rec.extras["mounts"]
    for m, (name, unit, desc, *_rest) in enumerate(_mount_items(car)):
        if name in ch:  # a second part (nonlinear) of the same spring or damper
            ch[name] = (ch[name][0] + values[:, m], unit, desc)
        else:
            ch[name] = (values[:, m], unit, desc)
