"""Theory without simulation: lattice sums, lattice dynamics and elastic constants of the
perfect lattices."""
