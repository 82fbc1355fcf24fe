"""Parameter studies and optimisation on Dask, from a laptop to a cluster.

    from vehdyn.sweep import sweep, optimize
    outcome = sweep("pt91_obstacle_right", ["model.torsion_bar.stiffness=15e3:20e3:3"],
                    out="table.parquet")           # a LocalCluster, one worker per core
    outcome.table                                  # pandas: parameters, KPIs, status, ...

design (the cases of a design of experiments), worker (one case in a worker process),
table (the Parquet table), cluster (the Dask client), runner (the study), optimize
(differential evolution whose population runs on the same client).
"""

from .cluster import dask_client
from .design import Parameter, cases, parse_parameter
from .runner import SweepOutcome, sweep
from .table import read_table, read_units

__all__ = ["Parameter", "SweepOutcome", "cases", "dask_client", "parse_parameter",
           "read_table", "read_units", "sweep"]
