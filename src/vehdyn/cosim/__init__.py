"""Co-simulation: units that advance on their own over fixed macro steps (Python objects or FMI
2.0 co-simulation FMUs) and the master that couples them with the vehicle."""
