"""The interface of a co-simulation unit: named real inputs and outputs, advanced over macro
steps with its inputs held (zero-order hold), as an FMI 2.0 co-simulation slave is."""

from __future__ import annotations

from typing import Protocol


class CoSimUnit(Protocol):
    """A subsystem with its own solver.

    Attributes:
        inputs, outputs: the names of its real inputs and outputs (SI)
    """

    inputs: tuple[str, ...]
    outputs: tuple[str, ...]

    def setup(self, start_time: float, start: dict[str, float]) -> None:
        """Initialise at start_time [s] with start values of inputs or parameters by name."""
        ...

    def set_inputs(self, values: dict[str, float]) -> None:
        """Inputs for the next step, held over it."""
        ...

    def do_step(self, time: float, step: float) -> None:
        """Advance from time [s] by step [s]."""
        ...

    def get_outputs(self) -> dict[str, float]:
        """Outputs at the current time."""
        ...

    def terminate(self) -> None:
        """Release what the unit holds."""
        ...
