"""A test FMU: the EPS slave that fails in doStep from t = 0.3 s (for the master's error path)."""

from vehdyn.eps.fmu_slave import VehdynEps


class FailingEps(VehdynEps):
    """Fails from 0.3 s."""

    def do_step(self, current_time: float, step_size: float) -> bool:
        if current_time >= 0.3:
            return False
        return super().do_step(current_time, step_size)
