"""`vehdyn view --out F.html`: one self-contained HTML file with a three.js scene of a result
(bodies as simple meshes, play, pause and scrub, orbit and follow cameras, a plot of a chosen
channel with a cursor synchronised with the scene). three.js is inlined from the copy shipped
in this package (three/, version THREE_VERSION, MIT licence), so the page opens offline.

Coordinates in the page are the scene's (ISO 8855, z up) less the main body's start position
on the ground (x, y), so that float32 keeps millimetres on long runs.
"""

from __future__ import annotations

import base64
import html
import json
from importlib import resources
from pathlib import Path

import numpy as np
import xarray as xr

from .frames import SceneFrames
from .render import DEFAULT_CHANNELS
from .scene import GROUND

THREE_VERSION = "0.170.0"
"""the three.js release shipped in animation/three (npm package three@0.170.0)"""


def _floats(values) -> str:
    """base64 of little-endian float32 values (NaN kept)."""
    return base64.b64encode(np.asarray(values, "<f4").tobytes()).decode("ascii")


def _asset(name: str) -> str:
    return resources.files(__package__).joinpath(name).read_text(encoding="utf-8")


def _shifted(points, origin: np.ndarray) -> list:
    return (np.asarray(points, float) - origin).round(5).tolist()


def scene_data(scene: xr.Dataset, data: xr.Dataset, channel: str | None) -> dict:
    """Everything the page draws, as plain JSON types (see the page's script)."""
    frames = SceneFrames(scene)
    names = frames.names
    index = {n: i for i, n in enumerate(names)}
    start = frames.position[0, frames.main]
    origin = np.array([start[0], start[1], 0.0])

    def body_index(name) -> int:
        return -1 if str(name) == GROUND else index[str(name)]

    def table(prefix: str) -> list[dict]:
        keys = [k for k in scene.data_vars if k.startswith(prefix + ".")]
        if not keys:
            return []
        rows = zip(*(scene[k].values for k in keys), strict=True)
        return [{k.split(".", 1)[1]: _plain(v) for k, v in zip(keys, row, strict=True)}
                for row in rows]

    boxes = [{**b, "body": index[b["body"]]} for b in table("box")]
    cylinders = [{**c, "body": index[c["body"]]} for c in table("cylinder")]
    rods = [{**r, "body": index[r["body"]]} for r in table("rod")]
    links = []
    for k in table("link"):
        ends = {}
        for end in ("0", "1"):
            b = body_index(k[f"body{end}"])
            point = np.asarray(k[f"point{end}"], float)
            ends[f"body{end}"] = b
            ends[f"point{end}"] = _shifted(point, origin) if b < 0 else point.tolist()
        links.append({"kind": k["kind"], "name": k["name"], **ends})
    x0, x1, y0, y1 = frames.road.extent
    channels = _channel_table(data)
    chosen = channel or next((c for c in DEFAULT_CHANNELS.get(str(data.attrs.get("kind")), ())
                              if c in channels), next(iter(channels), ""))
    return {
        "title": f"{data.attrs.get('scenario', '')} ({data.attrs.get('model', '')})",
        "bodies": names, "main": frames.main, "size": frames.size(),
        "time": _floats(frames.time), "position": _floats(frames.position - origin),
        "orientation": _floats(frames.orientation), "origin": origin.tolist(),
        "boxes": boxes, "cylinders": cylinders, "rods": rods, "links": links,
        "extent": [x0 - origin[0], x1 - origin[0], y0 - origin[1], y1 - origin[1]],
        "zones": [{"x0": a - origin[0], "x1": b - origin[0], "y0": c - origin[1],
                   "y1": d - origin[1], "mu": mu} for a, b, c, d, mu in frames.road.zones],
        "obstacle_faces": [_shifted(f, origin) for f in frames.road.obstacle_faces],
        "cones": _shifted(scene["cone.position"].values, origin)
        if "cone.position" in scene else [],
        "cone_height": float(scene["cone.position"].attrs.get("height", 0.5))
        if "cone.position" in scene else 0.5,
        "channel_time": _floats(data["time"].values), "channels": channels,
        "channel": chosen}


def _plain(value):
    """A numpy value as a JSON type."""
    array = np.asarray(value)
    if array.dtype.kind in "US O":
        return str(value)
    return array.tolist()


def _channel_table(data: xr.Dataset) -> dict:
    """Every channel over time: units, description, values (base64 float32)."""
    out = {}
    for name, variable in data.data_vars.items():
        if variable.dims == ("time",) and variable.dtype.kind in "fiub":
            out[str(name)] = {"units": str(variable.attrs.get("units", "")),
                              "description": str(variable.attrs.get("description", "")),
                              "values": _floats(variable.values)}
    return out


def viewer_html(scene: xr.Dataset, data: xr.Dataset, channel: str | None = None) -> str:
    """The viewer page of a result's scene and channels."""
    payload = json.dumps(scene_data(scene, data, channel), allow_nan=False,
                         separators=(",", ":")).replace("</", "<\\/")
    page = _asset("viewer.html")
    title = html.escape(f"vehdyn: {data.attrs.get('scenario', 'result')}")
    for key, value in (("__THREE_VERSION__", THREE_VERSION), ("__TITLE__", title),
                       ("__THREE_LICENSE__", _asset("three/LICENSE")),
                       ("__DATA__", payload), ("__THREE__", _asset("three/three.module.min.js"))):
        page = page.replace(key, value, 1)
    return page


def write_viewer(scene: xr.Dataset, data: xr.Dataset, path: Path,
                 channels: list[str] | None = None) -> Path:
    """Write the viewer page (the first of `channels` plotted at the start) to path."""
    path.write_text(viewer_html(scene, data, channels[0] if channels else None),
                    encoding="utf-8")
    return path
