"""The study's one table (Parquet, pyarrow): a row per case with its parameters, KPIs,
status, error message, wall time, the vehdyn version and the scenario's hash.

Columns: `case_id`, the swept key paths (`model.torsion_bar.stiffness`), the KPIs by name
(`rms_hull_vertical_acceleration`), `status` (ok, diverged, invalid, error), `error` (one line,
empty when ok), `wall_time` [s], `vehdyn_version`, `scenario_hash`, `worker` (host:pid) and
`result_file` (the case's netCDF file, or empty). SI units; the unit of each column is in the
file's metadata (`units`, JSON), read back with :func:`read_units`.

The file is rewritten whole (a temporary file renamed over it), so a reader or a crash never
sees half a table.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pandas as pd

from ..config import COMMAND_LINE
from ..errors import InputError

META_UNITS, META_SCENARIO, META_HASH = b"units", b"scenario", b"scenario_hash"
TRAILING = ["status", "error", "wall_time", "vehdyn_version", "scenario_hash", "worker",
            "result_file"]
"""columns after the parameters and KPIs"""


def rows_frame(rows: list[dict], parameter_keys: list[str], kpi_names: list[str]
               ) -> pd.DataFrame:
    """The rows as a DataFrame in the table's column order."""
    columns = ["case_id", *parameter_keys, *kpi_names, *TRAILING]
    frame = pd.DataFrame(rows, columns=columns)
    for name in kpi_names:
        frame[name] = frame[name].astype(float)
    return frame


def write_table(path: Path, frame: pd.DataFrame, units: dict[str, str], scenario: str,
                scenario_hash: str) -> None:
    """Write the table atomically (temporary file in the same folder, then renamed)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta.update({META_UNITS: json.dumps({k: u for k, u in units.items() if k in frame}),
                 META_SCENARIO: scenario.encode(), META_HASH: scenario_hash.encode()})
    table = table.replace_schema_metadata(meta)
    partial = path.with_name(f".{path.name}.partial")
    pq.write_table(table, partial)
    os.replace(partial, path)


def read_table(path: str | Path) -> pd.DataFrame:
    """A study's table as a DataFrame (one row per case)."""
    import pyarrow.parquet as pq

    try:
        return pq.read_table(path).to_pandas()
    except FileNotFoundError:
        raise InputError("file not found", source=str(path)) from None
    except Exception as exc:  # pyarrow raises several types for a file that is not Parquet
        raise InputError(f"not a readable Parquet table ({type(exc).__name__})",
                         source=str(path)) from None


def read_units(path: str | Path) -> dict[str, str]:
    """The SI unit of each column of a study's table (from its metadata)."""
    import pyarrow.parquet as pq

    meta = pq.read_schema(path).metadata or {}
    return json.loads(meta.get(META_UNITS, b"{}"))


def previous_rows(path: Path, scenario_hash: str, parameter_keys: list[str]) -> pd.DataFrame:
    """The rows of an earlier run of the same study at path (empty when there is no file);
    InputError when the file holds another scenario's or other parameters' cases."""
    if not path.exists():
        return pd.DataFrame()
    frame = read_table(path)
    if frame.empty:
        return frame
    hashes = set(frame.get("scenario_hash", pd.Series(dtype=str)))
    if hashes != {scenario_hash}:
        raise InputError(f"{path} holds the cases of another scenario or other settings "
                         f"(scenario hash {', '.join(sorted(map(str, hashes)))}, this study "
                         f"{scenario_hash}): give a new --out", source=COMMAND_LINE, key="--out")
    missing = [k for k in ["case_id", *parameter_keys] if k not in frame]
    if missing:
        raise InputError(f"{path} has no column {missing[0]!r}: it holds another study "
                         "(other parameters); give a new --out", source=COMMAND_LINE,
                         key="--out")
    return frame
