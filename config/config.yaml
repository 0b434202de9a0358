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

# Molecular-dynamics scenes (Figs 4-5): each named entry is one run of a perturbed lattice.
# Add a scene by adding an entry; `<<: *fig4` copies fig4's keys and the lines below override.
scenes:
  fig4: &fig4
    lattice: hexagonal
    cells: [4, 3]         # 4 x 3 rectangular cells = 48 particles, box 6.08 x 7.90 > 2h
    kernel: lucy
    h: 3.0
    mass: 1.0
    coefficients: {rho: 1.0, grad: 0.0}   # a_rho, a_grad of Phi
    rho0: null            # null: the perfect lattice's site density (stress-free start)
    integrator: rk4
    dt: 0.05
    steps: 40000
    stride: 100           # save a frame every 100 steps
    seed: 1
    displacement_rms: 0.02
    skin: 0.3             # Verlet skin of the pair list
  fig5:
    <<: *fig4
    coefficients: {rho: 1.0, grad: 1.0}
  fig5_long:
    <<: *fig4
    coefficients: {rho: 1.0, grad: 1.0}
    steps: 500000
    stride: 500

# Melting: the criterion and the replica runs behind the melting-time table.
melting:
  threshold: 1.0                  # melted when rms_bond_change >= threshold x bond length b
  report_thresholds: [0.1, 0.5, 1.0]   # melting times are reported at each of these too
  replicas:
    scenes: [fig4, fig5, fig5_long]
    seeds: [1, 2, 3, 4, 5]
    cells: [[4, 3], [8, 6]]       # the smallest box > 2h, and one twice as wide and tall

# Lattice dynamics and elastic theory (Section IV): no simulation needed.
lattice_dynamics:
  kernel: lucy
  lattices: [square, triangular, hexagonal]
  h: {min: 2.0, max: 5.0, count: 31}
  dispersion_h: 3.0         # h of the phonon dispersion figure (fig6)
  points_per_segment: 40    # k points per segment of the high-symmetry path
  coefficients: {rho: 1.0, grad: 1.0, curv: 1.0}   # a of each term where it is switched on
  cells:                    # periodic cells whose zero modes are counted (odd and even sides)
    odd: {square: [9, 9], triangular: [9, 5], hexagonal: [7, 5]}
    even: {square: [10, 10], triangular: [10, 6], hexagonal: [8, 6]}
