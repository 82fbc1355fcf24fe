"""Element outputs sampled by Exudyn's own sensors during a run.

A sensor stores its samples inside Exudyn (C++) at the output period, so a channel that needs
an element's output (a joint's reaction, a spring's force) costs no Python call per sample. A
sample at the end of a step is the state the next step's pre-step function records, so the
samples line up with the recorder's times.
"""

from __future__ import annotations

import exudyn as exu
import numpy as np
from exudyn.itemInterface import SensorObject

Output = tuple[int, exu.OutputVariableType]
"""(object number, output variable)"""


class OutputSensors:
    """One Exudyn sensor per (object, output); add before mbs.Assemble(). The dynamic solve
    samples them at the recorded period (core.solver.dynamic_settings).

    Args:
        mbs: the Exudyn MainSystem being built
        outputs: the (object, output) pairs to sample (repeats are sampled once)
    """

    def __init__(self, mbs, outputs: list[Output]):
        self.sensors: dict[Output, int] = {}
        for key in outputs:
            if key not in self.sensors:
                self.sensors[key] = int(mbs.AddSensor(SensorObject(
                    objectNumber=key[0], outputVariableType=key[1], storeInternal=True,
                    writeToFile=False)))

    def at(self, mbs, times: np.ndarray, tolerance: float) -> dict[Output, np.ndarray]:
        """Each output at the given times [s], (n_times, width); NaN where the sensor has no
        sample within tolerance [s] of a time (a run that ended early)."""
        out = {}
        for key, sensor in self.sensors.items():
            data = np.atleast_2d(np.asarray(mbs.GetSensorStoredData(sensor), dtype=float))
            values = np.full((len(times), max(data.shape[1] - 1, 1)), np.nan)
            if data.shape[1] > 1 and len(data):
                i = np.clip(np.searchsorted(data[:, 0], times - tolerance), 0, len(data) - 1)
                hit = np.abs(data[i, 0] - times) <= tolerance
                values[hit] = data[i[hit], 1:]
            out[key] = values
        return out
