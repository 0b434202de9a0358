"""Speed of the MD core against N: force evaluation, RK4 step, neighbour search.

Potential terms: a_ρ alone, a_ρ + a_∇ (the paper's Fig. 5) and a_ρ + a_∇ + a_c (curvature);
the curvature column's ratio to a_ρ + a_∇ is the cost of the curvature term.

Run:  python benchmarks/md_speed.py [--quick]
Writes results/benchmarks/md_speed.csv and md_speed.md and prints the table.  Single thread
(the kernels are serial numba); the fig4 scene (perturbed honeycomb, Lucy, h = 3) from its
4 x 3 box up to about 60 000 particles.  The neighbour search is timed for the cell list and
for scipy's cKDTree with periodic `boxsize`, the alternative the study considered.
"""

import argparse
import csv
import platform
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from spamcore import dynamics, integrators, kernels, neighbours, potentials, system

CELLS = [(4, 3), (8, 6), (16, 12), (32, 24), (64, 48), (128, 117)]
H, SKIN, DT = 3.0, 0.3, 0.05
OUT = Path("results/benchmarks")


def best_time(fn, min_seconds=1.0, repeats=15):
    """Best over `repeats` of the mean time of fn() over enough calls to last min_seconds."""
    fn()
    calls = 1
    while True:
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        if time.perf_counter() - start >= min_seconds / repeats:
            break
        calls *= 2
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


TERMS = {"rho": (0.0, 0.0), "rho_grad": (1.0, 0.0), "rho_grad_curv": (1.0, 1.0)}


def setup(cells, terms):
    s = system.perturbed_lattice("hexagonal", cells, 0.02, 1)
    rho0 = dynamics.stress_free_rho0(s, "lucy", H)
    a_grad, a_curv = TERMS[terms]
    pot = dynamics.DensityPotential("lucy", H, 1.0, a_grad, rho0, a_curv)
    ii, jj = neighbours.pair_list(s.positions, s.box, H + SKIN)
    return s, pot, ii, jj


def force_time(s, pot, ii, jj):
    force = np.empty_like(s.positions)
    args = (s.positions, s.box, s.masses, ii, jj, kernels.LUCY, H, pot.coefficients, pot.rho0,
            force, potentials.pair_workspace(ii.size))
    return best_time(lambda: potentials.forces(*args))


def rk4_step_time(s, pot, ii, jj, steps=20):
    pos, vel = s.positions.copy(), s.velocities.copy()
    force = np.empty_like(pos)
    potentials.forces(pos, s.box, s.masses, ii, jj, kernels.LUCY, H, pot.coefficients,
                      pot.rho0, force, potentials.pair_workspace(ii.size))
    ref = pos.copy()

    def run():
        integrators.advance(pos, vel, force, s.masses, s.box, kernels.LUCY, H, pot.coefficients,
                            pot.rho0, integrators.RK4, DT, steps, ii, jj, ref, SKIN, 1.0, 1e9,
                            1.0)

    return best_time(run) / steps


def kdtree_pairs(pos, box, cutoff):
    return cKDTree(np.mod(pos, box), boxsize=box).query_pairs(cutoff, output_type="ndarray")


def main(quick=False):
    s, pot, ii, jj = setup(CELLS[0], "rho_grad")  # warm up: JIT caches and CPU clocks
    rk4_step_time(s, pot, ii, jj)
    rows = []
    for cells in CELLS[:4] if quick else CELLS:
        for terms in TERMS:
            s, pot, ii, jj = setup(cells, terms)
            n = len(s.masses)
            row = {"n_particles": n, "cells": f"{cells[0]}x{cells[1]}", "potential": terms,
                   "pairs_per_particle": len(ii) / n,
                   "us_per_particle_force_eval": 1e6 * force_time(s, pot, ii, jj) / n,
                   "us_per_particle_rk4_step": 1e6 * rk4_step_time(s, pot, ii, jj) / n}
            if terms == "rho":
                row["us_per_particle_cell_list"] = 1e6 * best_time(
                    lambda s=s: neighbours.pair_list(s.positions, s.box, H + SKIN)) / n
                row["us_per_particle_ckdtree"] = 1e6 * best_time(
                    lambda s=s: kdtree_pairs(s.positions, s.box, H + SKIN)) / n
            rows.append(row)
            print({k: round(v, 4) if isinstance(v, float) else v for k, v in row.items()})
    write(rows)


def write(rows):
    OUT.mkdir(parents=True, exist_ok=True)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(OUT / "md_speed.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, keys)
        writer.writeheader()
        writer.writerows(rows)
    machine = f"{platform.processor() or platform.machine()}, {platform.python_version()}"
    lines = [f"# MD speed (single thread; {machine})", "",
             "| N | potential | pairs/particle | force eval µs/particle | RK4 step µs/particle "
             "| cell list µs/particle | cKDTree µs/particle |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        nl = (f"{r['us_per_particle_cell_list']:.3f} | {r['us_per_particle_ckdtree']:.3f}"
              if "us_per_particle_cell_list" in r else "– | –")
        lines.append(f"| {r['n_particles']} | {r['potential']} | {r['pairs_per_particle']:.1f} | "
                     f"{r['us_per_particle_force_eval']:.3f} | "
                     f"{r['us_per_particle_rk4_step']:.3f} | {nl} |")
    ratios = [f"{b['us_per_particle_force_eval'] / a['us_per_particle_force_eval']:.2f}"
              for a, b in zip(rows[1::3], rows[2::3], strict=True)]
    lines += ["", "Curvature cost, force eval (rho_grad_curv / rho_grad) at each N: "
              + ", ".join(ratios)]
    (OUT / "md_speed.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="only up to ~3000 particles")
    main(parser.parse_args().quick)
