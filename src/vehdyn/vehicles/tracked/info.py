"""Structural summary of a built tracked vehicle (for `vehdyn info`)."""

from __future__ import annotations

import numpy as np

from ...core.dae import DaeReport
from ..structure import structure_info
from .assembly import TrackedVehicle


def tracked_info(mbs, vehicle: TrackedVehicle, dae: DaeReport) -> dict:
    """Counts and mass properties; the DAE report supplies n, m, rank and DOF."""
    out = structure_info(mbs, vehicle.params.name, vehicle.bodies, dae, _force_label)
    out["force_elements"]["RoadWheelGroundContact (vehdyn, disc vs profile)"] = \
        len(vehicle.stations)
    out["force_elements"]["DriveForce (vehdyn, speed controller)"] = 1
    cg_vehicle = np.asarray(out["cg_global"]) - vehicle.origin_global
    out.update({
        "cg_vehicle_frame": [float(x) for x in cg_vehicle],
        "design_wheel_loads": {s.geometry.name: float(f) for s, f in
                               zip(vehicle.stations, vehicle.design_loads, strict=True)},
        "static_restraint": "generic joint on hull x, y, yaw: static solve only",
        "units": {"mass": "kg", "cg_vehicle_frame": "m", "design_wheel_loads": "N"},
        "cg_check": bool(np.allclose(cg_vehicle, vehicle.params.hull.cg, atol=1e-9)),
    })
    return out


def _force_label(name: str, kind: str) -> str:
    """Readable label of a connector from its item name."""
    if name.startswith("torsion_") and name.endswith("_nonlinear"):
        return "bump/rebound stop (RSDA, symbolic characteristic)"
    if name.startswith("torsion_"):
        return "torsion bar (RSDA, linear + preload)"
    if name.startswith("damper_"):
        return "rotary hydraulic damper (RSDA)"
    if kind == "ConnectorCoordinateSpringDamper":
        return "static ground spring (static solve only)"
    return kind
