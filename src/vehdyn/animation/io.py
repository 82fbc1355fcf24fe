"""Reading a result file back for pictures: its channels and its scene, with one-line errors
that name the file."""

from __future__ import annotations

from pathlib import Path

import xarray as xr

from ..errors import InputError
from ..paths import is_file
from .scene import GROUP


def read_result_file(path: Path) -> tuple[xr.Dataset, xr.Dataset]:
    """The channels and the scene of a netCDF file written by `vehdyn run --out` (both read
    into memory, the file closed); InputError naming the file when it is not one."""
    source = str(path)
    if path.suffix != ".nc":
        raise InputError("expected a netCDF result file (.nc) written by vehdyn run --out",
                         source=source)
    if not is_file(path):
        raise InputError("no such file", source=source)
    try:
        with xr.open_dataset(path, engine="h5netcdf") as data:
            data = data.load()
    except Exception as exc:  # noqa: BLE001 - h5py, OSError, ValueError: all unreadable
        raise InputError(f"not a readable netCDF file ({type(exc).__name__})",
                         source=source) from None
    try:
        with xr.open_dataset(path, engine="h5netcdf", group=GROUP) as scene:
            scene = scene.load()
    except Exception:  # noqa: BLE001 - the group is missing
        raise InputError("has no scene (body poses): write it again with vehdyn run --out "
                         "(vehdyn 0.1 results before the scene was added have none)",
                         source=source, key=GROUP) from None
    if "body.position" not in scene or scene.sizes.get("time", 0) == 0:
        raise InputError("the scene has no body poses (a run that stopped before its first "
                         "output step)", source=source, key=GROUP)
    return data, scene
