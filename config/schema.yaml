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
        items: {type: string, enum: [lucy, smooth]}
        default: [lucy, smooth]
      lattices:
        description: lattices (all at number density 1)
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, enum: [square, triangular, hexagonal]}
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
