"""Case runners for the sweep tests, shipped to the Dask workers by value (cloudpickle): a
worker that dies in the middle of its first case."""

import os
from pathlib import Path

from vehdyn.sweep.worker import run_case


class DiesOnce:
    """Run a case; the first call anywhere (marked by a file) kills its worker process at
    half the simulated time, as a crash in compiled code would."""

    def __init__(self, marker: Path):
        self.marker = str(marker)

    def __call__(self, spec):
        try:
            fd = os.open(self.marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            return run_case(spec)
        os.write(fd, spec.case_id.encode())
        os.close(fd)

        def die_halfway(fraction):
            if fraction > 0.5:
                os._exit(17)

        return run_case(spec, progress=die_halfway)
