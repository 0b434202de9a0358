# Configuration of the SPAM phase-stability study; every key is described in
# config/schema.yaml (validated at start-up) and in README.md.

# Lattice sums of the paper's Figs 1-3: a sweep over range h x lattice x weight function.
lattice_sums:
  kernels: [lucy, smooth]
  lattices: [square, triangular, hexagonal]
  h:
    min: 2.0    # the paper's range: 2 to 5 (units of (V/N)^(1/2))
    max: 5.0
    count: 301  # grid step 0.01: holds the paper's h = 2, 2.1 and 3 exactly
  mass: 1.0     # particle mass m (number density is always 1)
