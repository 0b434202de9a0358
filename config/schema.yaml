$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the SPAM phase-stability study
type: object
additionalProperties: false
properties:
  lattice_sums:
    description: Lattice sums of Figs 1-3, swept over kernel x lattice x h
    type: object
    additionalProperties: false
    default: {}
    properties:
      kernels:
        description: weight functions to sum with
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
        default: [lucy, smooth]
      lattices:
        description: lattices (all at number density 1)
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/lattice"}
        default: [square, triangular, hexagonal]
      h:
        description: evenly spaced grid of the range h of the weight function
        type: object
        additionalProperties: false
        default: {}
        properties:
          min: {type: number, exclusiveMinimum: 0, default: 2.0, description: smallest h}
          max: {type: number, exclusiveMinimum: 0, default: 5.0, description: largest h (> min)}
          count: {type: integer, minimum: 2, default: 301, description: number of h values}
      mass:
        description: particle mass m
        type: number
        exclusiveMinimum: 0
        default: 1.0
  scenes:
    description: >-
      named MD scenes (perturbed-lattice runs); a name is 1-64 letters, digits, _ and - (it
      becomes part of a file name)
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties: {$ref: "#/$defs/scene"}
  melting:
    description: the melting criterion and the replica runs of the melting-time table
    type: object
    additionalProperties: false
    default: {}
    properties:
      threshold:
        description: melted when rms_bond_change >= threshold x nearest-neighbour distance
        type: number
        exclusiveMinimum: 0
        default: 1.0
      report_thresholds:
        description: further thresholds at which melting times are reported
        type: array
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        default: [0.1, 0.5, 1.0]
      stop_when_melted:
        description: scenes whose own run stops once it has melted at every threshold
        type: array
        items: {type: string}
        uniqueItems: true
        default: []
      replicas:
        type: object
        additionalProperties: false
        default: {}
        properties:
          scenes:
            type: array
            uniqueItems: true
            items: {type: string}
            default: [fig4, fig5, fig5_long]
          seeds:
            type: array
            items: {type: integer, minimum: 0}
            minItems: 1
            uniqueItems: true
            default: [1, 2, 3, 4, 5]
          cells:
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: array
              items: {type: integer, minimum: 1}
              minItems: 2
              maxItems: 2
            default: [[4, 3], [8, 6]]
  stability_map:
    description: >-
      stability verdicts of lattice dynamics, elastic theory and MD side by side, one model on
      both sides (kernel, coefficients, mass, h)
    type: object
    additionalProperties: false
    default: {}
    properties:
      kernels:
        description: weight functions of the theory verdicts (md.kernel is one of them)
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
        default: [lucy, smooth]
      lattices:
        description: lattices of the map's rows (theory and MD)
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/lattice"}
        default: [square, triangular, hexagonal]
      coefficients:
        description: a_rho and a_grad of every row (a_curv is swept), for theory and MD alike
        type: object
        additionalProperties: false
        default: {}
        properties:
          rho: {type: number, exclusiveMinimum: 0, default: 1.0}
          grad: {type: number, exclusiveMinimum: 0, default: 1.0}
      mass: {type: number, exclusiveMinimum: 0, default: 1.0, description: particle mass m}
      a_curv:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        default: [0.1, 0.3, 1.0, 3.0, 10.0]
      h:
        description: evenly spaced grid of the range h (md.h must be one of its values)
        type: object
        additionalProperties: false
        default: {}
        properties:
          min: {type: number, exclusiveMinimum: 0, default: 2.0}
          max: {type: number, exclusiveMinimum: 0, default: 5.0}
          count: {type: integer, minimum: 1, default: 13}
      cells:
        description: >-
          named periodic boxes per lattice (also the MD boxes); the labels become parts of
          file names
        type: object
        minProperties: 1
        default: {few_k: {}, all_k: {}}
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties: {$ref: "#/$defs/cells_per_lattice"}
      md:
        description: >-
          the map's MD at one kernel and h, an amplitude sweep at each point (omit for no MD
          verdicts)
        type: object
        additionalProperties: false
        required: [kernel, h, seeds, amplitudes, a_curv, run]
        properties:
          kernel: {$ref: "#/$defs/kernel"}
          h: {type: number, exclusiveMinimum: 0}
          seeds:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 0}
          amplitudes:
            description: rms of the initial random displacements, increasing
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          a_curv:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          run: {$ref: "#/$defs/swept_run"}
  energy_conservation:
    description: energy error with the curvature term, Lucy's function against the smooth one
    type: object
    additionalProperties: false
    required: [kernels, dts, duration, jump_duration, scene]
    properties:
      kernels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      dts:
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      duration: {type: number, exclusiveMinimum: 0}
      jump_duration: {type: number, exclusiveMinimum: 0}
      scene: {$ref: "#/$defs/scene"}
  timestep_stability:
    description: largest stable dt of each integrator (bisection) against the Hessian estimate
    type: object
    additionalProperties: false
    required: [integrators, potentials, kernels, coefficients, steps, blowup, rtol, linear_rms,
               scene]
    properties:
      integrators:
        description: integrators with a stable interval on the imaginary axis
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/stable_integrator"}
      potentials:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/potential"}
      kernels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      coefficients:
        $ref: "#/$defs/term_coefficients"
        required: [rho, grad, curv]
      steps: {type: integer, minimum: 1, description: length of each trial run}
      blowup:
        type: number
        exclusiveMinimum: 0
        description: unstable when |E - E0| > blowup |E0| (or non-finite)
      rtol:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        description: relative width of the final bisection bracket
      linear_rms:
        type: number
        exclusiveMinimum: 0
        description: rms displacement of the linear-limit runs
      scene: {$ref: "#/$defs/scene"}
  accuracy_vs_cost:
    description: energy and position error against wall-clock cost over a dt sweep
    type: object
    additionalProperties: false
    required: [scenes, integrators, dts, duration, frame_time, horizon, reference_dt,
               required_energy_error]
    properties:
      scenes:
        description: names of entries of `scenes`
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, pattern: "^[A-Za-z0-9_-]+$"}
      integrators:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/integrator"}
      dts:
        description: time steps, each dividing frame_time
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      duration: {type: number, exclusiveMinimum: 0, description: simulated time of each run}
      frame_time: {type: number, exclusiveMinimum: 0, description: time between energy samples}
      horizon:
        type: number
        exclusiveMinimum: 0
        description: time of the position error (a multiple of frame_time, at most duration)
      reference_dt: {type: number, exclusiveMinimum: 0, description: dt of the RK4 reference}
      required_energy_error:
        type: number
        exclusiveMinimum: 0
        description: the energy accuracy at which the integrators' costs are compared
  lattice_sum_convergence:
    description: lattice-sum errors against neighbours in range, and the force cost
    type: object
    additionalProperties: false
    required: [cost_h, cost_lattice, cost_cells, coefficients]
    properties:
      cost_h:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      cost_lattice: {$ref: "#/$defs/lattice"}
      cost_cells: {$ref: "#/$defs/cells"}
      coefficients: {$ref: "#/$defs/term_coefficients"}
  liquid_surface:
    description: thermostatted liquid slabs (surface tension), their convergence and drops (fig20)
    type: object
    additionalProperties: false
    required: [kernels, a_grad, temperatures, h, width, thickness, gap, tau, dt, equilibration,
               production, sample_time, blocks, seed, profile_bin, bond, running_fraction,
               convergence, drops]
    properties:
      kernels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      a_grad:
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, minimum: 0}
      temperatures:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      h: {type: number, exclusiveMinimum: 0}
      width: {type: integer, minimum: 1}
      thickness: {type: number, minimum: 1}
      gap: {type: number, minimum: 2}
      tau: {type: number, exclusiveMinimum: 0}
      dt: {type: number, exclusiveMinimum: 0}
      equilibration: {type: number, exclusiveMinimum: 0}
      production: {type: number, exclusiveMinimum: 0}
      sample_time: {type: number, exclusiveMinimum: 0}
      blocks: {type: integer, minimum: 2}
      seed: {type: integer, minimum: 0}
      profile_bin: {type: number, exclusiveMinimum: 0}
      bond: {type: number, exclusiveMinimum: 0}
      running_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
      convergence:
        type: object
        additionalProperties: false
        required: [kernel, a_grad, temperature, thicknesses, widths]
        properties:
          kernel: {$ref: "#/$defs/kernel"}
          a_grad: {type: number, minimum: 0}
          temperature: {type: number, exclusiveMinimum: 0}
          thicknesses:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 1}
          widths:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 1}
      drops:
        type: object
        additionalProperties: false
        required: [kernel, a_grad, temperature, radii, margin, core_depth]
        properties:
          kernel: {$ref: "#/$defs/kernel"}
          a_grad: {type: number, minimum: 0}
          temperature: {type: number, exclusiveMinimum: 0}
          radii:
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          margin: {type: number, minimum: 2}
          core_depth: {type: number, minimum: 0}
  free_surfaces:
    description: slabs (surface energy, fig13), drops and Laplace discs (fig14)
    type: object
    additionalProperties: false
    required: [surface_tension, drops, laplace]
    properties:
      surface_tension:
        type: object
        additionalProperties: false
        required: [lattices, kernels, h, a_grad, thickness, ftol, starts, displacement_rms]
        properties:
          lattices:
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/lattice"}
          kernels:
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/kernel"}
          h:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          a_grad:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0}
          thickness: {type: number, minimum: 1}
          ftol: {type: number, exclusiveMinimum: 0}
          starts: {type: integer, minimum: 0}
          displacement_rms: {type: number, exclusiveMinimum: 0}
      drops:
        type: object
        additionalProperties: false
        required: [lattice, cells, kernel, h, a_grad, margin, kinetic_energy, friction, dt,
                   steps, stride, seed]
        properties:
          lattice: {$ref: "#/$defs/lattice"}
          cells: {$ref: "#/$defs/cells"}
          kernel: {$ref: "#/$defs/kernel"}
          h: {type: number, exclusiveMinimum: 0}
          a_grad:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0}
          margin: {type: number, exclusiveMinimum: 0}
          kinetic_energy: {type: number, exclusiveMinimum: 0}
          friction: {type: number, minimum: 0}
          dt: {type: number, exclusiveMinimum: 0}
          steps: {type: integer, minimum: 1}
          stride: {type: integer, minimum: 1}
          seed: {type: integer, minimum: 0}
      laplace:
        type: object
        additionalProperties: false
        required: [lattice, kernel, h, a_grad, radii, margin]
        properties:
          lattice: {$ref: "#/$defs/lattice"}
          kernel: {$ref: "#/$defs/kernel"}
          h: {type: number, exclusiveMinimum: 0}
          a_grad: {type: number, exclusiveMinimum: 0}
          radii:
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          margin: {type: number, exclusiveMinimum: 0}
  kernel_transforms:
    description: the weight functions' 2D Fourier transforms (fig15)
    type: object
    additionalProperties: false
    required: [kernels]
    properties:
      kernels:
        description: weight functions to transform
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      kh_max:
        description: largest kh of the transforms
        type: number
        exclusiveMinimum: 0
        default: 60.0
      count:
        description: evenly spaced kh values from 0 to kh_max
        type: integer
        minimum: 2
        default: 1201
      h:
        description: the range h at which each lattice's reciprocal vectors |G| are marked (kh = |G|h)
        type: number
        exclusiveMinimum: 0
        default: 3.0
  pressure_stability:
    description: lattice dynamics away from the stress-free density (fig16)
    type: object
    additionalProperties: false
    required: [kernels, lattices, potentials, coefficients, h, rho0_ratio]
    properties:
      kernels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      lattices:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/lattice"}
      potentials:
        description: terms switched on (rho, rho_grad; the curvature terms are not swept)
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [rho, rho_grad]}
      coefficients: {$ref: "#/$defs/term_coefficients"}
      h:
        description: evenly spaced grid of the range h
        type: object
        additionalProperties: false
        required: [min, max, count]
        properties:
          min: {type: number, exclusiveMinimum: 0}
          max: {type: number, exclusiveMinimum: 0}
          count: {type: integer, minimum: 1}
      rho0_ratio:
        description: evenly spaced grid of rho0 / rho_s (< 1 compression, > 1 tension)
        type: object
        additionalProperties: false
        required: [min, max, count]
        properties:
          min: {type: number, exclusiveMinimum: 0}
          max: {type: number, exclusiveMinimum: 0}
          count: {type: integer, minimum: 1}
      zone_points:
        description: the Brillouin zone sampled on zone_points x zone_points wavevectors (a multiple of 6 holds every X, M, K)
        type: integer
        minimum: 2
        default: 24
  pairing_md:
    description: MD of compressed lattices, pairing against lattice dynamics (fig17)
    type: object
    additionalProperties: false
    required: [kernels, lattice, cells, h, rho0_ratio, seeds, run]
    properties:
      kernels:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/kernel"}
      lattice: {$ref: "#/$defs/lattice"}
      cells: {$ref: "#/$defs/cells"}
      h: {type: number, exclusiveMinimum: 0}
      a_rho: {type: number, exclusiveMinimum: 0, default: 1.0}
      rho0_ratio:
        description: rho0 / rho_s of the runs (< 1 compression)
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
      zone_points: {type: integer, minimum: 2, default: 24}
      run: {$ref: "#/$defs/md_run"}
      drop_a_grad:
        description: a_grad of fig14's drop run once per kernel (needs free_surfaces; left out, no drops)
        type: number
        minimum: 0
      drop_h:
        description: further ranges h of those drops (the clump counts per kernel and h)
        type: array
        uniqueItems: true
        default: []
        items: {type: number, exclusiveMinimum: 0}
  lattice_dynamics:
    description: lattice dynamics (Hessian, phonons) and elastic constants of perfect lattices
    type: object
    additionalProperties: false
    default: {}
    properties:
      kernel: {$ref: "#/$defs/kernel", default: lucy}
      lattices:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/lattice"}
        default: [square, triangular, hexagonal]
      h:
        type: object
        additionalProperties: false
        default: {}
        properties:
          min: {type: number, exclusiveMinimum: 0, default: 2.0}
          max: {type: number, exclusiveMinimum: 0, default: 5.0}
          count: {type: integer, minimum: 1, default: 31}
      dispersion_h: {type: number, exclusiveMinimum: 0, default: 3.0}
      points_per_segment: {type: integer, minimum: 2, default: 40}
      coefficients:
        type: object
        additionalProperties: false
        default: {}
        properties:
          rho: {type: number, exclusiveMinimum: 0, default: 1.0}
          grad: {type: number, exclusiveMinimum: 0, default: 1.0}
          curv: {type: number, exclusiveMinimum: 0, default: 1.0}
      cells:
        description: >-
          named periodic boxes per lattice, {label: {lattice: [nx, ny]}}, whose zero modes
          are counted; the labels become coordinate values
        type: object
        minProperties: 1
        default: {few_k: {}, all_k: {}}
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties: {$ref: "#/$defs/cells_per_lattice"}
$defs:
  # The allowed names of these four come from the registries of spamcore.core
  # (spamcore.config.with_registries): a new weight function is accepted at once.
  kernel: {description: "a weight function of spamcore.core.kernels.KERNELS"}
  lattice: {description: "a lattice of spamcore.core.lattices.LATTICES"}
  integrator: {description: "an integrator of spamcore.core.integrators.INTEGRATORS"}
  stable_integrator: {description: "an integrator with a stable interval (rk4, verlet)"}
  potential: {description: "the terms switched on, of spamcore.core.potentials.POTENTIALS"}
  name:
    description: a label that becomes part of a file name
    type: string
    pattern: "^[A-Za-z0-9_-]{1,64}$"
  cells_per_lattice:
    description: >-
      {lattice: [nx, ny]}; a lattice of the section left out takes its registry entry's box of
      the label (spamcore.core.lattices, `boxes`), if it has one
    type: object
    propertyNames: {$ref: "#/$defs/lattice"}
    additionalProperties: {$ref: "#/$defs/cells"}
  scene:
    type: object
    additionalProperties: false
    required: [lattice, cells, kernel, h, mass, coefficients, integrator, dt, steps, stride,
               seed, displacement_rms, skin]
    properties:
      lattice: {$ref: "#/$defs/lattice"}
      cells:
        description: rectangular cells nx, ny (the box must exceed 2h both ways)
        type: array
        items: {type: integer, minimum: 1}
        minItems: 2
        maxItems: 2
      kernel: {$ref: "#/$defs/kernel"}
      h: {type: number, exclusiveMinimum: 0, description: range of the weight function}
      mass: {type: number, exclusiveMinimum: 0}
      coefficients: {$ref: "#/$defs/term_coefficients"}
      rho0:
        description: target density; null for the perfect lattice's site density
        type: [number, "null"]
        exclusiveMinimum: 0
      integrator: {$ref: "#/$defs/integrator"}
      dt: {type: number, exclusiveMinimum: 0, description: time step}
      steps: {type: integer, minimum: 1, description: number of time steps}
      stride: {type: integer, minimum: 1, description: steps between saved frames}
      seed: {type: integer, minimum: 0, description: seed of the initial displacements}
      displacement_rms: {type: number, minimum: 0, description: rms initial displacement}
      skin: {type: number, minimum: 0, description: Verlet skin of the pair list}
  swept_run:
    description: how an MD run of an amplitude sweep is integrated (the sweep sets the rms)
    type: object
    additionalProperties: false
    required: [integrator, dt, steps, stride, skin]
    properties:
      integrator: {$ref: "#/$defs/integrator"}
      dt: {type: number, exclusiveMinimum: 0}
      steps: {type: integer, minimum: 1}
      stride: {type: integer, minimum: 1}
      skin: {type: number, minimum: 0}
  md_run:
    description: how an MD run from the perturbed perfect lattice is integrated
    type: object
    additionalProperties: false
    required: [integrator, dt, steps, stride, displacement_rms, skin]
    properties:
      integrator: {$ref: "#/$defs/integrator"}
      dt: {type: number, exclusiveMinimum: 0}
      steps: {type: integer, minimum: 1}
      stride: {type: integer, minimum: 1}
      displacement_rms: {type: number, minimum: 0}
      skin: {type: number, minimum: 0}
  term_coefficients:
    description: coefficients of the potential terms
    type: object
    additionalProperties: false
    required: [rho, grad]
    properties:
      rho: {type: number, minimum: 0, description: a_rho of 1/2 (rho - rho0)^2}
      grad: {type: number, minimum: 0, description: a_grad of 1/2 |grad rho|^2}
      curv:
        type: number
        minimum: 0
        default: 0
        description: a_curv of 1/2 (rho_xx - rho_yy)^2 + 2 rho_xy^2
  cells:
    type: array
    items: {type: integer, minimum: 1}
    minItems: 2
    maxItems: 2
