"""`vehdyn view --out F.glb`: the scene as a glTF 2.0 binary for Blender and other viewers.

One node per body, named after it, with its shapes and skeleton rods as a mesh, and one
animation that moves every body node (translation and rotation samplers, linear, at the
output steps); one more node, 'road', holds the ground, obstacles and cones. The massless
links and springs change length, so they are not rigid nodes and are left out.

Axes: glTF is y up with +z forward; the scene's ISO 8855 (x forward, y left, z up) maps as
(x, y, z) -> (y, z, x), a proper rotation, so a vehicle arrives upright, nose along +z.
"""

from __future__ import annotations

import json
import struct
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.colors import to_rgb

from .frames import SceneFrames, cylinder_faces
from .render import CONE_COLOUR, GROUND_COLOUR, LINE_STYLE, OBSTACLE_COLOUR

TO_GLTF = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
"""glTF coordinates of ISO 8855 ones: (x, y, z) -> (y, z, x)"""
ROD_RADIUS = 0.015
"""drawn radius of a skeleton rod [m]"""
FLOAT, TRIANGLES, ARRAY_BUFFER = 5126, 4, 34962


def to_gltf_quaternion(q: np.ndarray) -> np.ndarray:
    """glTF rotations (..., 4) as (x, y, z, w) in glTF axes of ISO quaternions (w, x, y, z)."""
    q = np.asarray(q, float)
    vector = q[..., 1:] @ TO_GLTF.T
    return np.concatenate([vector, q[..., :1]], axis=-1)


def triangles(faces: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (n, 3) and flat normals (n, 3) of the faces' fan triangles (ISO axes)."""
    vertices, normals = [], []
    for face in faces:
        normal = np.cross(face[1] - face[0], face[2] - face[0])
        length = np.linalg.norm(normal)
        if len(face) < 3 or length == 0.0:
            continue
        for i in range(1, len(face) - 1):
            vertices += [face[0], face[i], face[i + 1]]
            normals += [normal / length] * 3
    return np.array(vertices).reshape(-1, 3), np.array(normals).reshape(-1, 3)


class GlbBuilder:
    """Collects the JSON and the binary buffer of a glTF 2.0 file."""

    def __init__(self):
        self.doc: dict = {"asset": {"version": "2.0", "generator": "vehdyn"},
                          "buffers": [{"byteLength": 0}], "bufferViews": [], "accessors": [],
                          "materials": [], "meshes": [], "nodes": [], "animations": [],
                          "scenes": [{"nodes": []}], "scene": 0}
        self.binary = bytearray()
        self._materials: dict[tuple, int] = {}

    def accessor(self, values: np.ndarray, kind: str, with_bounds: bool = False,
                 vertex_data: bool = False) -> int:
        """An accessor of float32 values (n, width) of type kind ('SCALAR', 'VEC3', ...);
        vertex data gets its buffer view marked as such."""
        data = np.ascontiguousarray(values, "<f4")
        while len(self.binary) % 4:
            self.binary.append(0)
        view = {"buffer": 0, "byteOffset": len(self.binary), "byteLength": data.nbytes}
        if vertex_data:
            view["target"] = ARRAY_BUFFER
        self.doc["bufferViews"].append(view)
        self.binary += data.tobytes()
        rows = data.reshape(len(data), -1)
        accessor = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": FLOAT,
                    "count": len(rows), "type": kind}
        if with_bounds:
            accessor.update(min=rows.min(axis=0).tolist(), max=rows.max(axis=0).tolist())
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def material(self, colour: str, opacity: float = 1.0) -> int:
        key = (colour, round(opacity, 3))
        if key not in self._materials:
            material = {"name": f"{colour} {opacity:g}", "doubleSided": True,
                        "pbrMetallicRoughness": {"baseColorFactor": [*to_rgb(colour), opacity],
                                                 "metallicFactor": 0.0, "roughnessFactor": 0.8}}
            if opacity < 1.0:
                material["alphaMode"] = "BLEND"
            self.doc["materials"].append(material)
            self._materials[key] = len(self.doc["materials"]) - 1
        return self._materials[key]

    def mesh(self, name: str, groups: dict[tuple[str, float], list[np.ndarray]]) -> int | None:
        """A mesh of polygon groups by (colour, opacity), ISO axes [m]; None when empty."""
        primitives = []
        for (colour, opacity), faces in groups.items():
            vertices, normals = triangles(faces)
            if not len(vertices):
                continue
            primitives.append({"attributes": {
                "POSITION": self.accessor(vertices @ TO_GLTF.T, "VEC3", True, True),
                "NORMAL": self.accessor(normals @ TO_GLTF.T, "VEC3", vertex_data=True)},
                "material": self.material(colour, opacity), "mode": TRIANGLES})
        if not primitives:
            return None
        self.doc["meshes"].append({"name": name, "primitives": primitives})
        return len(self.doc["meshes"]) - 1

    def node(self, name: str, mesh: int | None, translation=None, rotation=None) -> int:
        node: dict = {"name": name}
        if mesh is not None:
            node["mesh"] = mesh
        if translation is not None:
            node["translation"] = [float(v) for v in translation]
        if rotation is not None:
            node["rotation"] = [float(v) for v in rotation]
        self.doc["nodes"].append(node)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)
        return len(self.doc["nodes"]) - 1

    def glb(self) -> bytes:
        """The file's bytes: header, JSON chunk, binary chunk."""
        while len(self.binary) % 4:
            self.binary.append(0)
        self.doc["buffers"][0]["byteLength"] = len(self.binary)
        doc = {k: v for k, v in self.doc.items() if v != []}
        text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
        text += b" " * (-len(text) % 4)
        total = 12 + 8 + len(text) + 8 + len(self.binary)
        return b"".join([struct.pack("<4sII", b"glTF", 2, total),
                         struct.pack("<I4s", len(text), b"JSON"), text,
                         struct.pack("<I4s", len(self.binary), b"BIN\0"), bytes(self.binary)])


def body_groups(frames: SceneFrames, body: int) -> dict[tuple[str, float], list[np.ndarray]]:
    """A body's faces in its own frame by (colour, opacity): shapes and skeleton rods."""
    groups: dict[tuple[str, float], list[np.ndarray]] = {}
    for part in frames.parts:
        if part.body == body:
            groups.setdefault((part.colour, part.opacity), []).extend(part.faces)
    rod_colour = LINE_STYLE["rod"][0]
    for b, end in frames.rods:
        length = float(np.linalg.norm(end))
        if b == body and length > 0.0:
            groups.setdefault((rod_colour, 1.0), []).extend(
                cylinder_faces(end / 2.0, end / length, ROD_RADIUS, length, segments=6))
    return groups


def road_groups(frames: SceneFrames) -> dict[tuple[str, float], list[np.ndarray]]:
    """Ground, obstacles and cones (global, ISO axes [m]) by (colour, opacity)."""
    x0, x1, y0, y1 = frames.road.extent
    ground = np.array([[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]])
    return {(GROUND_COLOUR, 1.0): [ground], (OBSTACLE_COLOUR, 1.0): frames.road.obstacle_faces,
            (CONE_COLOUR, 1.0): frames.road.cone_faces}


def glb_bytes(scene: xr.Dataset) -> bytes:
    """The glTF 2.0 binary of a scene (see the module)."""
    frames = SceneFrames(scene)
    keep = np.concatenate([[True], np.diff(frames.time) > 0.0])  # strictly increasing times
    time = frames.time[keep]
    builder = GlbBuilder()
    times = builder.accessor(time - time[0], "SCALAR", with_bounds=True)
    channels, samplers = [], []
    for b, name in enumerate(frames.names):
        position = frames.position[keep, b] @ TO_GLTF.T
        rotation = to_gltf_quaternion(frames.orientation[keep, b])
        node = builder.node(name, builder.mesh(name, body_groups(frames, b)), position[0],
                            rotation[0])
        for path, values, kind in (("translation", position, "VEC3"),
                                   ("rotation", rotation, "VEC4")):
            samplers.append({"input": times, "output": builder.accessor(values, kind),
                             "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": node,
                                                                       "path": path}})
    builder.node("road", builder.mesh("road", road_groups(frames)))
    builder.doc["animations"].append({"name": "run", "channels": channels,
                                      "samplers": samplers})
    return builder.glb()


def write_glb(scene: xr.Dataset, path: Path) -> Path:
    """Write the scene's glTF 2.0 binary to path."""
    path.write_bytes(glb_bytes(scene))
    return path
