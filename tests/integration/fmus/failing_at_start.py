"""A test FMU: the EPS slave that fails in its first doStep (t = 0)."""

from vehdyn.eps.fmu_slave import VehdynEps


class FailingAtStart(VehdynEps):
    """Fails at once."""

    def do_step(self, current_time: float, step_size: float) -> bool:
        return False
