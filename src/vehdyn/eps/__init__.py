"""Electric power steering (seed 001): parameters, equations and its co-simulation unit."""
