"""Where the force time goes: flops and bytes per pair against what one core can do.

Run:  python benchmarks/roofline.py   (about a minute, single thread, on an idle machine)
Writes results/benchmarks/roofline.csv and roofline.md and prints the table.

The ceilings are measured on this core by numba loops, single thread:
* scalar: 8 independent chains x ← x·a + b (two flops an iteration each; numba does not fuse
  them into FMAs) — the arithmetic the force loops are made of, one value at a time;
* vector: the same as an elementwise loop over an array that fits L1, which LLVM vectorises;
* bandwidth: the triad a = b + s c (24 bytes an element, write-allocate not counted) on
  arrays that fit L1, L2 and none of the caches a core has to itself (384 MB).

The work per pair is counted from `spamcore/core/potentials.py` for Φ_ρ with Lucy's
kernel (`PASSES`): flops (a square root, division or floor counts one) and the bytes the
loops load and store.  The selection runs over every pair of the list (cutoff h + skin),
the three other passes over the pairs in range; the table gives both per pair in range.
"""

import csv
import sys
import time
from pathlib import Path

import numba
import numpy as np
from numba import njit

from spamcore.core import dynamics, kernels, neighbours, potentials, system
from spamcore.core.potentials import Coefficients
from spamcore.studies.timing import best_time

H, SKIN = 3.0, 0.3
CELLS = [(4, 3), (16, 12), (128, 117)]  # 48, 768 and 59 904 particles (as forces.py)
OUT = Path("results/benchmarks")
# pass: (per pair of the list or in range, flops, bytes loaded and stored by the loop);
# i, its position and its sums are read once per run of pairs of one i (about 12 pairs in
# range here), which is not counted per pair
PASSES = {
    # two minimum images (−, ×, +, floor, ×, −) and |x|²; j and the next i (the end of the
    # run, 4 bytes each: `pair_list`'s indices are uint32) and r_j in, the separation and j
    # (4 bytes in the scratch) out
    "select": ("listed", 15, 8 + 16 + 16 + 4),
    # (vectorised) |x|², √, q and 1 − q, Lucy's w and w′ (9), 1/r, e; x in, the three rows
    # of Φ_ρ (e, w′) and w (into the window's own row, in L1) out
    "geometry": ("in range", 18, 16 + 32),
    # ρ_i (in a register) and ρ_j; j, w and e_x (the test for r = 0) in, m_j, ρ_j read and
    # written
    "sums": ("in range", 4, 4 + 16 + 8 + 16),
    # the test e_x − e_x ≠ 0, c = a_ρ(δρ_i m_j + δρ_j m_i) w′, c e, F_i (in registers) and
    # F_j; j, w′, e, m_j and δρ_j in, F_j read and written
    "forces": ("in range", 12, 4 + 24 + 16 + 32),
}
# what must come from beyond L2 per pair once the pair list and scratch no longer fit it:
# for every listed pair the pair list (i, j); for every pair in range the three rows and j
# the sums pass leaves in the scratch (a window of pairs is selected, computed and summed
# while in L1), which the force pass reads back
STREAMED = {"listed": 8, "in range": 24 + 4 + 24 + 4}
L2 = Path("/sys/devices/system/cpu/cpu0/cache/index2/size")


@njit(cache=True)
def _scalar_chains(n, a, b):
    x0, x1, x2, x3, x4, x5, x6, x7 = 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7
    for _ in range(n):
        x0 = x0 * a + b
        x1 = x1 * a + b
        x2 = x2 * a + b
        x3 = x3 * a + b
        x4 = x4 * a + b
        x5 = x5 * a + b
        x6 = x6 * a + b
        x7 = x7 * a + b
    return x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7


@njit(cache=True)
def _vector_sweeps(y, sweeps, a, b):
    for _ in range(sweeps):
        for k in range(y.size):
            y[k] = y[k] * a + b


@njit(cache=True)
def _triad(a, b, c, s, sweeps):
    for _ in range(sweeps):
        for k in range(a.size):
            a[k] = b[k] + s * c[k]


def scalar_gflops():
    """Scalar multiply-add rate of one core, GFLOP/s (16 flops an iteration)."""
    n = 20_000_000
    return 16 * n / best_time(lambda: _scalar_chains(n, 0.999999, 1e-7), 2.0, 5) / 1e9


def vector_gflops():
    """The same multiply-add, vectorised over 2048 values in L1, GFLOP/s."""
    y, sweeps = np.ones(2048), 4000
    return 2 * y.size * sweeps / best_time(lambda: _vector_sweeps(y, sweeps, 0.999999, 1e-7),
                                           2.0, 5) / 1e9


def bandwidth(nbytes):
    """Triad bandwidth, GB/s, with three arrays of nbytes together."""
    n = max(nbytes // 24, 64)
    a, b, c = np.zeros(n), np.ones(n), np.ones(n)
    sweeps = max(1, 200_000_000 // n)
    return 24 * n * sweeps / best_time(lambda: _triad(a, b, c, 0.5, sweeps), 2.0, 5) / 1e9


def l2_bytes():
    """The size of a core's L2 cache (sysfs; 2 MB when it cannot be read)."""
    try:
        return int(L2.read_text().strip().rstrip("K")) * 1024
    except (OSError, ValueError):
        return 2 * 1024 * 1024


def scene(cells):
    """(seconds per Φ_ρ force evaluation, particles, pairs listed, pairs in range) of the fig4
    honeycomb of `cells` with Lucy's kernel, as benchmarks/forces.py."""
    start = system.perturbed_lattice("hexagonal", cells, 0.02, 1)
    rho0 = dynamics.stress_free_rho0(start, "lucy", H)
    pos, box, masses = start.positions, start.box, start.masses
    ii, jj = neighbours.pair_list(pos, box, H + SKIN)
    in_range = int(np.sum(np.hypot(*neighbours.minimum_image(pos[ii] - pos[jj], box).T) < H))
    force, work = np.empty_like(pos), potentials.pair_workspace(ii.size, len(pos))
    args = (pos, box, masses, ii, jj, kernels.kernel("lucy").id, H,
            Coefficients(1.0).array(), rho0, force, work)
    return best_time(lambda: potentials.forces(*args)), len(pos), ii.size, in_range


def rows(ceilings):
    out = []
    for cells in CELLS:
        seconds, n, listed, in_range = scene(cells)
        per = {"listed": listed / in_range, "in range": 1.0}
        flops = sum(per[kind] * f for kind, f, _ in PASSES.values())
        loaded = sum(per[kind] * b for kind, _, b in PASSES.values())
        streamed = sum(per[kind] * b for kind, b in STREAMED.items())
        ns = 1e9 * seconds / in_range
        out.append({
            "n_particles": n, "pairs_listed": listed, "pairs_in_range": in_range,
            "ns_per_pair": ns, "flops_per_pair": flops, "bytes_per_pair": loaded,
            "streamed_bytes_per_pair": streamed, "gflops": flops / ns,
            "scalar_fraction": flops / ns / ceilings["scalar_gflops"],
            "vector_fraction": flops / ns / ceilings["vector_gflops"],
            "l1_gbytes": loaded / ns, "l1_fraction": loaded / ns / ceilings["l1_gbytes"],
            "streamed_gbytes": streamed / ns,
            "memory_fraction": streamed / ns / ceilings["memory_gbytes"],
            # the pair list (two uint32) and the scratch (GEO float and INDEX uint32 rows per
            # listed pair)
            "beyond_l2": listed * (8 + 8 * potentials.GEO + 4 * potentials.INDEX) > l2_bytes(),
        })
        print(out[-1])
    return out


def markdown(ceilings, table):
    lines = [f"Ceilings of one core: scalar {ceilings['scalar_gflops']:.2f} GFLOP/s, "
             f"vector {ceilings['vector_gflops']:.1f} GFLOP/s; triad "
             f"{ceilings['l1_gbytes']:.0f} GB/s in L1, {ceilings['l2_gbytes']:.0f} in L2, "
             f"{ceilings['memory_gbytes']:.1f} beyond the caches.", "",
             "| N | ns / pair | flops / pair | GFLOP/s | of scalar | of vector | "
             "bytes / pair (L1) | of L1 | bytes / pair beyond L2 | of that triad |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in table:
        lines.append(
            f"| {r['n_particles']} | {r['ns_per_pair']:.2f} | {r['flops_per_pair']:.0f} | "
            f"{r['gflops']:.2f} | {r['scalar_fraction']:.0%} | {r['vector_fraction']:.0%} | "
            f"{r['bytes_per_pair']:.0f} | {r['l1_fraction']:.0%} | "
            + (f"{r['streamed_bytes_per_pair']:.0f} | {r['memory_fraction']:.0%} |"
               if r["beyond_l2"] else "– (in L2) | – |"))
    return "\n".join(lines) + "\n"


def main():
    numba.set_num_threads(1)
    t = time.perf_counter()
    ceilings = {"scalar_gflops": scalar_gflops(), "vector_gflops": vector_gflops(),
                "l1_gbytes": bandwidth(24 * 1024), "l2_gbytes": bandwidth(1024 * 1024),
                "memory_gbytes": bandwidth(384 * 1024 * 1024)}
    print(ceilings)
    table = rows(ceilings)
    OUT.mkdir(parents=True, exist_ok=True)
    with open(OUT / "roofline.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(table[0]))
        writer.writeheader()
        writer.writerows(table)
    text = markdown(ceilings, table)
    (OUT / "roofline.md").write_text(text)
    print(text, f"({time.perf_counter() - t:.0f} s)", file=sys.stderr)


if __name__ == "__main__":
    main()
