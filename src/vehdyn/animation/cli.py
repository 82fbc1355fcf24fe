"""Commands `vehdyn animate` (GIF, MP4) and `vehdyn view` (HTML viewer, glTF), registered
on the main command line by vehdyn.cli."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..config import COMMAND_LINE
from ..console import EXIT_FAILED, fail, progress_bar, user_errors, writable_output
from ..errors import InputError, did_you_mean

ResultArgument = Annotated[Path, typer.Argument(help="result file (.nc) of vehdyn run --out")]
ChannelOption = Annotated[list[str] | None, typer.Option(
    "--channel", help="channel to overlay (repeat for more; default: the kind's usual ones)")]


def register(app: typer.Typer) -> None:
    """Add the commands to the main app."""
    app.command("animate")(animate_command)
    app.command("view")(view_command)


def _channels(data, names: list[str] | None, path: Path) -> list[str] | None:
    """The chosen channels, checked against the result (InputError naming a missing one)."""
    for name in names or []:
        if name not in data.data_vars:
            hint = did_you_mean(name, list(data.data_vars))
            raise InputError(f"{name!r} is not a channel of {path}{hint}",
                             source=COMMAND_LINE, key="--channel")
    return names or None


def _positive(value: float, option: str) -> None:
    if not value > 0.0:
        raise InputError(f"expected a positive number, got {value:g}", source=COMMAND_LINE,
                         key=option)


def _size(text: str) -> tuple[int, int]:
    """'720x480' as (width, height) [pixel], both even and 64..4096."""
    width, _, height = text.lower().partition("x")
    try:
        size = (int(width), int(height))
    except ValueError:
        size = (0, 0)
    if not all(64 <= s <= 4096 for s in size):
        raise InputError(f"expected WIDTHxHEIGHT in pixels (64 to 4096), e.g. 720x480, got "
                         f"{text!r}", source=COMMAND_LINE, key="--size")
    return size[0] // 2 * 2, size[1] // 2 * 2


def animate_command(
        result: ResultArgument,
        out: Annotated[Path, typer.Option(
            help="the animation (.gif or .mp4), or a still at --start (.png)")],
        view: Annotated[str, typer.Option(help="side, top, rear, iso or chase")] = "iso",
        fps: Annotated[float, typer.Option(help="frames per second of playback")] = 20.0,
        channel: ChannelOption = None,
        speed: Annotated[float, typer.Option(
            help="simulated seconds per second of playback")] = 1.0,
        start: Annotated[float | None, typer.Option(help="first simulated time [s]")] = None,
        end: Annotated[float | None, typer.Option(help="last simulated time [s]")] = None,
        size: Annotated[str, typer.Option(help="picture WIDTHxHEIGHT [pixel]")] = "720x480",
        quiet: Annotated[bool, typer.Option("--quiet", help="no progress on stderr")] = False,
) -> None:
    """Render a result as a GIF or MP4 (or a PNG still) without a screen: the bodies, the
    road's obstacles and cones, the time and chosen channels overlaid."""
    from .frames import SceneFrames
    from .io import read_result_file
    from .render import VIEWS, animate

    with user_errors():
        if view not in VIEWS:
            raise InputError(f"expected one of {', '.join(VIEWS)}{did_you_mean(view, VIEWS)}",
                             source=COMMAND_LINE, key="--view")
        _positive(fps, "--fps")
        _positive(speed, "--speed")
        pixels = _size(size)
        writable_output(out, (".gif", ".mp4", ".png"), "--out")
        data, scene = read_result_file(result)
        names = _channels(data, channel, result)
        frames = SceneFrames(scene)
        t0, t1 = frames.duration
        if (start is not None and start > t1) or (end is not None and end < t0) or (
                start is not None and end is not None and end < start):
            raise InputError(f"the window misses the run ({t0:g} to {t1:g} s)",
                             source=COMMAND_LINE, key="--start/--end")
        update, close = progress_bar(quiet, "rendering")
        try:
            count = animate(frames, data, out, view, fps, names, speed, start, end, pixels,
                            update)
        except OSError as exc:
            raise fail(f"could not write {out} ({exc.strerror or exc})", EXIT_FAILED) from None
        finally:
            close()
    what = "picture" if out.suffix == ".png" else "animation"
    typer.echo(f"{what}: {out} ({count} frame{'s' if count > 1 else ''}, {view} view)")


def view_command(
        result: ResultArgument,
        out: Annotated[Path, typer.Option(
            help="the viewer (.html, opens offline) or a glTF 2.0 binary (.glb)")],
        channel: ChannelOption = None,
) -> None:
    """Write a 3-D viewer of a result: one self-contained HTML file (three.js inlined; play,
    pause, scrub, orbit and follow cameras, a channel plot with a synchronised cursor), or
    a glTF 2.0 binary with one animated node per body (Blender and other viewers)."""
    from .io import read_result_file

    with user_errors():
        writable_output(out, (".html", ".glb"), "--out")
        data, scene = read_result_file(result)
        names = _channels(data, channel, result)
        try:
            if out.suffix == ".glb":
                from .gltf import write_glb

                write_glb(scene, out)
            else:
                from .viewer import write_viewer

                write_viewer(scene, data, out, names)
        except OSError as exc:
            raise fail(f"could not write {out} ({exc.strerror or exc})", EXIT_FAILED) from None
    typer.echo(f"{'glTF' if out.suffix == '.glb' else 'viewer'}: {out}")
