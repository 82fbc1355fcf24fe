"""Variables of vehdyn's pythonfmu slaves (the EPS unit, a vehicle): real inputs and outputs
registered by name, each starting at 0 (SI)."""

from __future__ import annotations

from pythonfmu import Fmi2Causality, Fmi2Slave, Real


def register_reals(slave: Fmi2Slave, inputs: tuple[str, ...], outputs: tuple[str, ...]) -> None:
    """Declare the slave's real inputs and outputs (attributes of the same names, 0.0)."""
    for names, causality in ((inputs, Fmi2Causality.input), (outputs, Fmi2Causality.output)):
        for name in names:
            setattr(slave, name, 0.0)
            slave.register_variable(Real(name, causality=causality))
