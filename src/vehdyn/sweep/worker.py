"""One case of a parameter study, as a worker process runs it: its own Exudyn system built
from the validated scenario and model, the run, and a plain record of what came out.

The worker never raises for a case: bad parameters, a diverging solver or any other failure
become the record's status and one-line error, so that one case never stops a study.
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError, SimulationError, one_line

OK, DIVERGED, INVALID, ERROR = "ok", "diverged", "invalid", "error"
"""statuses of a case: finished; the solver failed (or the run stopped early); its
parameters were rejected; anything else (a bug, a worker that kept dying)"""


@dataclass(frozen=True)
class CaseSpec:
    """What a worker needs to run one case.

    Attributes:
        case_id: the case's identity (hash of the scenario and its values)
        scenario: validated scenario (vehdyn.scenario.Scenario), or None when invalid
        model: the vehicle's validated parameters, or None when invalid
        values: the swept values, key path -> value [SI]
        keep_result: return the run's netCDF bytes as well
        invalid: the one-line error of parameters the client already rejected
    """

    case_id: str
    scenario: Any
    model: Any
    values: dict[str, Any]
    keep_result: bool = False
    invalid: str = ""


@dataclass
class CaseRecord:
    """What came out of a case: status, error, KPIs (SI) and their units, wall time [s], the
    vehdyn version that ran it, and the result's netCDF bytes when asked for."""

    case_id: str
    values: dict[str, Any]
    status: str
    error: str = ""
    kpis: dict[str, float] = field(default_factory=dict)
    kpi_units: dict[str, str] = field(default_factory=dict)
    wall_time: float = 0.0
    version: str = ""
    worker: str = ""
    netcdf: bytes | None = None
    """the run's netCDF file as bytes (when asked for), until the client writes it"""
    result_file: str = ""
    """where the client wrote the netCDF file ('' when not kept)"""


def run_case(spec: CaseSpec, progress=None) -> CaseRecord:
    """Build and run one case; never raises (a failure is the record's status).

    Args:
        spec: the case
        progress: callable(fraction of the simulated time) or None
    """
    from .. import __version__

    start = time.perf_counter()
    record = CaseRecord(spec.case_id, dict(spec.values), OK, version=__version__,
                        worker=f"{os.uname().nodename}:{os.getpid()}")
    if spec.invalid:
        record.status, record.error = INVALID, spec.invalid
        return record
    try:
        with contextlib.redirect_stdout(io.StringIO()):  # Exudyn prints; stdout stays clean
            result = _simulate(spec, progress)
        _keep(record, result, spec.keep_result)
    except InputError as exc:
        record.status, record.error = INVALID, exc.one_line()
    except SimulationError as exc:
        record.status, record.error = DIVERGED, one_line(str(exc))
    except Exception as exc:  # noqa: BLE001 - one case must not stop the study
        record.status, record.error = ERROR, one_line(f"{type(exc).__name__}: {exc}")
    record.wall_time = time.perf_counter() - start
    return record


def _simulate(spec: CaseSpec, progress):
    from ..simulation import Simulation

    return Simulation(spec.scenario, spec.model, progress=progress).run()


def _keep(record: CaseRecord, result, keep_result: bool) -> None:
    record.kpis = {k: float(v) for k, v in result.kpis.items()}
    record.kpi_units = dict(result.kpi_units)
    if keep_result:
        record.netcdf = _netcdf_bytes(result)


def _netcdf_bytes(result) -> bytes:
    """The result as the bytes of a netCDF file (written in the worker, sent to the client)."""
    with tempfile.TemporaryDirectory(prefix="vehdyn-case-") as folder:
        path = Path(folder) / "case.nc"
        result.to_netcdf(path)
        return path.read_bytes()
