"""The particle core: weight functions, lattices, neighbour search, potentials, integrators,
runs and their diagnostics."""
