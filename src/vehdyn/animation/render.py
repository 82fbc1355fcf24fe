"""Headless animation frames with matplotlib (Agg): the scene projected by our own camera
(orthographic side, top, rear and iso views, a perspective chase view), faces shaded and
drawn back to front, time and chosen channels overlaid, with a plot of the channels and a
cursor below. GIF through Pillow, MP4 through imageio-ffmpeg (its own ffmpeg binary).

Views look at the main body (the chassis or hull) and follow it along the road; the road's
height stays where it was at the start so that heave and pitch show against the ground. The
side and rear views are level: the road is its profile line, the ground below it filled.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from .frames import SceneFrames

VIEWS = ("side", "top", "rear", "iso", "chase")
LIGHT = np.array([0.35, -0.45, 0.82]) / np.linalg.norm([0.35, -0.45, 0.82])
GROUND_COLOUR, GRID_COLOUR, ZONE_COLOUR = "#d9d4c7", "#b9b3a5", "#9fc3e6"
OBSTACLE_COLOUR, CONE_COLOUR = "#8c7b63", "#f07d1a"
LINE_STYLE = {"rod": ("#c8a03c", 2.2), "link": ("#8a6d1f", 1.6), "spring": ("#2f9e44", 1.6),
              "damper": ("#c92a2a", 1.6)}
"""colour and width [pt] of the segments by kind"""
GRID_SPACING = 2.0
"""road grid [m] (shows the speed)"""
NEAR = 0.3
"""perspective near plane [m]"""
CHASE = {"behind": 2.4, "above": 0.9, "ahead": 0.4, "focal": 1.3}
"""chase camera: eye behind and above the vehicle, target ahead of it (in vehicle sizes);
focal length over the screen half-width"""
DEFAULT_CHANNELS = {"car": ("steering.wheel_angle", "chassis.ay", "chassis.yaw_rate"),
                    "tracked": ("hull.pitch", "hull.z", "wheel_R3.fz")}
"""channels overlaid when none are chosen, by vehicle kind"""
MAX_CHANNELS = 4


@dataclass(frozen=True)
class Camera:
    """A camera: eye and target [m], up hint, perspective or orthographic with the half-width
    of the picture [m] (perspective: focal length over half-width [-])."""

    eye: np.ndarray
    target: np.ndarray
    up: np.ndarray
    perspective: bool
    scale: float

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Right, up and forward unit vectors of the view."""
        f = self.target - self.eye
        f = f / np.linalg.norm(f)
        r = np.cross(f, self.up)
        r /= np.linalg.norm(r)
        return r, np.cross(r, f), f

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Screen coordinates (n, 2) (half-width 1) and depth (n,) [m] of global points."""
        r, u, f = self.basis()
        d = points - self.eye
        x, y, depth = d @ r, d @ u, d @ f
        if self.perspective:
            safe = np.maximum(depth, 1e-6)
            return np.column_stack([x, y]) * (self.scale / safe)[:, None], depth
        return np.column_stack([x, y]) / self.scale, depth


def camera_for(view: str, frames: SceneFrames, position: np.ndarray, rotation: np.ndarray,
               ground_z: float) -> Camera:
    """The camera of a view at the current poses (position (body, 3) [m], rotation
    (body, 3, 3)); ground_z: height the orthographic views stay at [m]."""
    size = frames.size()
    main = position[frames.main]
    if view == "chase":
        heading = rotation[frames.main][:, 0] * [1.0, 1.0, 0.0]
        heading = heading / max(np.linalg.norm(heading), 1e-9)
        eye = main - CHASE["behind"] * size * heading + [0.0, 0.0, CHASE["above"] * size]
        target = main + CHASE["ahead"] * size * heading
        return Camera(eye, target, np.array([0.0, 0.0, 1.0]), True, CHASE["focal"])
    target = np.array([main[0], main[1], ground_z])
    direction, up, half = {
        "side": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0), 1.25 * size),
        "top": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), 3.5 * size),
        "rear": ((-1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.9 * size),
        "iso": ((0.9, -1.0, 0.75), (0.0, 0.0, 1.0), 1.6 * size)}[view]
    d = np.asarray(direction) / np.linalg.norm(direction)
    return Camera(target + 50.0 * size * d, target, np.asarray(up, float), False, half)


def _shade(colour: str, normal: np.ndarray) -> np.ndarray:
    """RGB of a face lit from LIGHT (both sides lit alike)."""
    from matplotlib.colors import to_rgb

    n = np.linalg.norm(normal)
    light = abs(float(normal @ LIGHT)) / n if n > 0 else 1.0
    return np.clip(np.asarray(to_rgb(colour)) * (0.8 + 0.3 * light), 0.0, 1.0)


def _clip_near(face: np.ndarray, depth: np.ndarray) -> np.ndarray | None:
    """The part of a polygon (global vertices) in front of the near plane, or None."""
    if np.all(depth >= NEAR):
        return face
    if np.all(depth < NEAR):
        return None
    out = []
    n = len(face)
    for i in range(n):
        a, b, da, db = face[i], face[(i + 1) % n], depth[i], depth[(i + 1) % n]
        if da >= NEAR:
            out.append(a)
        if (da >= NEAR) != (db >= NEAR):
            out.append(a + (NEAR - da) / (db - da) * (b - a))
    return np.array(out) if len(out) >= 2 else None


class Painter:
    """Draws frames of a scene on a matplotlib figure: the 3-D view above, the channels with
    a time cursor below (one axes each).

    Args:
        frames: the scene; view: one of VIEWS; channels: (name, times [s], values, unit)
        width, height: picture size [pixel]
    """

    def __init__(self, frames: SceneFrames, view: str, channels: list[tuple], width: int,
                 height: int):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.frames, self.view, self.channels = frames, view, channels
        dpi = 100  # no pyplot: no screen, the user's backend untouched
        self.figure = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        FigureCanvasAgg(self.figure)
        plots = len(channels)
        share = 0.0 if plots == 0 else min(0.12 * plots, 0.4)
        self.scene_axes = self.figure.add_axes((0.0, share, 1.0, 1.0 - share))
        self.scene_axes.set_axis_off()
        self.aspect = width / (height * (1.0 - share))
        self.cursors = []
        for k, (name, t, values, unit) in enumerate(channels):
            bottom = share * (plots - 1 - k) / plots
            ax = self.figure.add_axes((0.09, bottom + 0.035, 0.89, share / plots - 0.045))
            ax.plot(t, values, color="tab:blue", linewidth=1.0)
            ax.set_xlim(float(t[0]), float(t[-1]))
            ax.tick_params(labelsize=6, pad=1)
            ax.yaxis.get_offset_text().set_fontsize(6)
            ax.set_ylabel(f"[{unit or '-'}]", fontsize=6, labelpad=1)
            ax.text(0.005, 0.93, name, transform=ax.transAxes, fontsize=6, va="top")
            ax.grid(alpha=0.3)
            if k < plots - 1:
                ax.set_xticklabels([])
            self.cursors.append(ax.axvline(float(t[0]), color="tab:red", linewidth=1.0))
        p0, _ = frames.pose(frames.time[0])
        self.ground_z = float(p0[frames.main, 2])
        self._collections: list = []
        self.label = self.scene_axes.text(0.01, 0.98, "", transform=self.scene_axes.transAxes,
                                          va="top", fontsize=8, family="monospace")

    def draw(self, t: float) -> None:
        """Draw the frame at time t [s]."""
        from matplotlib.collections import PolyCollection

        for c in self._collections:
            c.remove()
        position, rotation = self.frames.pose(t)
        camera = camera_for(self.view, self.frames, position, rotation, self.ground_z)
        background = self._road_items(camera, position)
        items = self._body_items(camera, position, rotation)
        self._collections = []
        for layer, z in ((background, 1), (sorted(items, key=lambda i: -i[0]), 2)):
            if not layer:
                continue
            polys = [i[1] for i in layer]
            collection = PolyCollection(
                polys, facecolors=[i[2] for i in layer], edgecolors=[i[3] for i in layer],
                linewidths=[i[4] for i in layer], closed=True, zorder=z)
            self.scene_axes.add_collection(collection)
            self._collections.append(collection)
        self.scene_axes.set_xlim(-1.0, 1.0)
        self.scene_axes.set_ylim(-1.0 / self.aspect, 1.0 / self.aspect)
        for cursor in self.cursors:
            cursor.set_xdata([t, t])
        self.label.set_text(self._label(t))

    def _label(self, t: float) -> str:
        lines = [f"t = {t:7.3f} s   {self.view} view"]
        for name, time, values, unit in self.channels:
            value = float(np.interp(t, time, values))
            lines.append(f"{name} = {value:+.4g} {unit}")
        return "\n".join(lines)

    def _project_face(self, camera: Camera, face: np.ndarray):
        """(screen polygon, mean depth) of a global polygon, or None behind the camera."""
        _, depth = camera.project(face)
        if camera.perspective:
            face = _clip_near(face, depth)
            if face is None:
                return None
        screen, depth = camera.project(face)
        return screen, float(depth.mean())

    def _body_items(self, camera: Camera, position, rotation) -> list[tuple]:
        """(depth, polygon, face colour, edge colour, line width) of every body face, rod,
        link, obstacle face and cone face."""
        items = []
        faces = [(f, part.colour, part.opacity) for f, part in
                 self.frames.world_faces(position, rotation)]
        road = self.frames.road
        faces += [(f, OBSTACLE_COLOUR, 1.0) for f in road.obstacle_faces]
        faces += [(f, CONE_COLOUR, 1.0) for f in road.cone_faces]
        for face, colour, opacity in faces:
            projected = self._project_face(camera, face)
            if projected is None:
                continue
            normal = np.cross(face[1] - face[0], face[2] - face[0])
            shade = _shade(colour, normal)
            rgba = (*shade, opacity)
            edge = (*(0.7 * shade), 0.6 * opacity)  # a darker rim of the face's own colour
            items.append((projected[1], projected[0], rgba, edge, 0.3))
        for segment, kind in self.frames.segments(position, rotation):
            projected = self._project_face(camera, segment)
            if projected is None:
                continue
            colour, width = LINE_STYLE.get(kind, LINE_STYLE["link"])
            items.append((projected[1] - 0.02, projected[0], "none", colour, width))
        return items

    def _road_items(self, camera: Camera, position) -> list[tuple]:
        """The ground, friction zones and grid lines around the main body."""
        x0, x1, y0, y1 = self.frames.road.extent
        items = []
        if not camera.perspective and abs(camera.basis()[2][2]) < 1e-9:  # level: fill below
            horizon = camera.project(np.array([camera.target * [1.0, 1.0, 0.0]]))[0][0, 1]
            below = np.array([[-3.0, horizon], [3.0, horizon], [3.0, -3.0], [-3.0, -3.0]])
            items.append((0.0, below, GROUND_COLOUR, "none", 0.0))
        ground = np.array([[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]])
        for face, colour in [(ground, GROUND_COLOUR)] + [
                (np.array([[a, c, 0.002], [b, c, 0.002], [b, d, 0.002], [a, d, 0.002]]),
                 ZONE_COLOUR) for a, b, c, d, _ in self.frames.road.zones]:
            projected = self._project_face(camera, face)
            if projected is not None:
                items.append((0.0, projected[0], colour, "none", 0.0))
        main = position[self.frames.main]
        reach = 3.0 * self.frames.size()
        for axis, (lo, hi), (a0, a1) in ((0, (x0, x1), (y0, y1)), (1, (y0, y1), (x0, x1))):
            start = np.floor(max(lo, main[axis] - reach) / GRID_SPACING) * GRID_SPACING
            for v in np.arange(start, min(hi, main[axis] + reach), GRID_SPACING):
                line = np.array([[v, a0, 0.001], [v, a1, 0.001]]) if axis == 0 else \
                    np.array([[a0, v, 0.001], [a1, v, 0.001]])
                projected = self._project_face(camera, line)
                if projected is not None:
                    items.append((0.0, projected[0], "none", GRID_COLOUR, 0.6))
        return items

    def pixels(self) -> np.ndarray:
        """The drawn figure as RGB (height, width, 3) uint8."""
        self.figure.canvas.draw()
        return np.asarray(self.figure.canvas.buffer_rgba())[..., :3].copy()


def frame_times(start: float, end: float, fps: float, speed: float) -> np.ndarray:
    """Simulated times [s] of the frames: fps frames per second of playback at `speed`
    times real time, from start to end [s] (the end included)."""
    step = speed / fps
    n = int(np.floor((end - start) / step + 1e-9)) + 1
    return start + step * np.arange(n)


def chosen_channels(data: xr.Dataset, names: list[str] | None) -> list[tuple]:
    """(name, time [s], values, unit) of the chosen channels, or the kind's defaults that
    the result has (KeyError naming a channel it has not)."""
    if names:
        missing = [n for n in names if n not in data.data_vars]
        if missing:
            raise KeyError(missing[0])
    else:
        names = [n for n in DEFAULT_CHANNELS.get(str(data.attrs.get("kind", "")), ())
                 if n in data.data_vars]
    time = np.asarray(data["time"].values, float)
    return [(n, time, np.asarray(data[n].values, float), str(data[n].attrs.get("units", "")))
            for n in names[:MAX_CHANNELS]]


def render_frames(painter: Painter, times: np.ndarray) -> Iterator[np.ndarray]:
    """The pictures (height, width, 3) uint8 at the given times [s]."""
    for t in times:
        painter.draw(float(t))
        yield painter.pixels()


def gif_palette(samples: list[np.ndarray], colours: int = 96):
    """One adaptive palette (a Pillow image) of `colours` for all frames, from sample
    pictures side by side and a swatch of the drawing's own colours (so that small things,
    a cone or the cursor, keep theirs)."""
    from matplotlib.colors import to_rgb
    from PIL import Image

    height = samples[0].shape[0]
    own = [CONE_COLOUR, OBSTACLE_COLOUR, ZONE_COLOUR, "tab:red", "tab:blue",
           *(c for c, _ in LINE_STYLE.values())]
    shades = [np.asarray(to_rgb(c)) * k for c in own for k in (0.8, 0.95, 1.05)]
    block = height // len(shades) + 1
    swatch = np.repeat(np.clip(np.array(shades), 0, 1), block, axis=0)[:height]
    swatch = np.repeat((255 * swatch[:, None, :]).astype(np.uint8), 120, axis=1)
    montage = Image.fromarray(np.concatenate([*samples, swatch], axis=1))
    return montage.quantize(colors=colours, method=Image.Quantize.MEDIANCUT)


def write_gif(path: Path, pictures: Iterator[np.ndarray], fps: float, palette) -> int:
    """Write an animated GIF with one palette (gif_palette); the number of frames."""
    from PIL import Image

    images = [Image.fromarray(p).quantize(palette=palette, dither=Image.Dither.NONE)
              for p in pictures]
    if not images:
        raise ValueError("no frames to write")
    images[0].save(path, save_all=True, append_images=images[1:], loop=0, optimize=True,
                   duration=round(1000.0 / fps), disposal=1)
    return len(images)


def write_mp4(path: Path, pictures: Iterator[np.ndarray], fps: float) -> int:
    """Write an H.264 MP4 through imageio-ffmpeg's ffmpeg; the number of frames."""
    import imageio_ffmpeg

    first = next(pictures, None)
    if first is None:
        raise ValueError("no frames to write")
    height, width = first.shape[:2]
    writer = imageio_ffmpeg.write_frames(str(path), (width, height), fps=fps, quality=7,
                                         macro_block_size=2, pix_fmt_out="yuv420p")
    writer.send(None)
    count = 0
    try:
        for picture in _chain(first, pictures):
            writer.send(np.ascontiguousarray(picture))
            count += 1
    finally:
        writer.close()
    return count


def _chain(first: np.ndarray, rest: Iterator[np.ndarray]) -> Iterator[np.ndarray]:
    yield first
    yield from rest


def write_still(frames: SceneFrames, data: xr.Dataset, path: Path, view: str, t: float,
                channels: list[str] | None = None, size=(720, 480)) -> int:
    """Write one frame at time t [s] as a PNG (channels overlaid as in an animation); 1."""
    from PIL import Image

    painter = Painter(frames, view, chosen_channels(data, channels), *size)
    painter.draw(t)
    Image.fromarray(painter.pixels()).save(path, format="PNG")
    return 1


def animate(frames: SceneFrames, data: xr.Dataset, path: Path, view: str = "iso",
            fps: float = 20.0, channels: list[str] | None = None, speed: float = 1.0,
            start: float | None = None, end: float | None = None, size=(720, 480),
            progress: Callable[[float], None] | None = None) -> int:
    """Write a GIF or MP4 (by suffix) of the scene, or a PNG still at `start`; the number of
    frames.

    Args:
        frames: the scene; data: the result's channels; view: one of VIEWS
        fps: frames per second of playback [1/s]; speed: simulated over playback time [-]
        channels: channel names to overlay (None: the kind's defaults)
        start, end: simulated time window [s] (None: the whole run)
        size: picture width and height [pixel]; progress: callable(fraction) or None
    """
    t0, t1 = frames.duration
    if path.suffix == ".png":
        return write_still(frames, data, path, view, t0 if start is None else start,
                           channels, size)
    times = frame_times(max(t0, start if start is not None else t0),
                        min(t1, end if end is not None else t1), fps, speed)
    painter = Painter(frames, view, chosen_channels(data, channels), *size)
    pictures = render_frames(painter, times)
    if progress is not None:
        pictures = _reporting(pictures, len(times), progress)
    if path.suffix == ".mp4":
        return write_mp4(path, pictures, fps)
    samples = list(render_frames(painter, times[np.linspace(0, len(times) - 1, 4).astype(int)]))
    return write_gif(path, pictures, fps, gif_palette(samples))


def _reporting(pictures: Iterator[np.ndarray], total: int,
               progress: Callable[[float], None]) -> Iterator[np.ndarray]:
    for i, picture in enumerate(pictures):
        yield picture
        progress((i + 1) / total)
