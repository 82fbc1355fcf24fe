"""A vehdyn vehicle as an FMI 2.0 co-simulation FMU: a stepper that advances the Exudyn run
between communication points, and the builder of the FMU (pythonfmu)."""
