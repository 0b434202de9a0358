"""What a cold numba cache costs: the compile seconds of the study's numba entry points.

Run:  python benchmarks/compile.py   (about a minute; one process per entry point)
Writes results/benchmarks/compile.csv (entry, function, depth, seconds) and compile.md and
prints the table.

Each entry point runs in a process of its own on an empty cache folder (a temporary
`$SPAMCORE_NUMBA_CACHE`), as a fresh clone's first job does, with a listener on numba's
compile events: a function's seconds include everything compiled while it compiles (what it
calls, below it in the csv's depth).  A function compiled twice (another signature, say a
literal argument) shows up twice.
"""

import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

OUT = Path("results/benchmarks")


def _md():
    """An MD job's path (`scenes.run`): the stress-free ρ0, a short RK4 run, its dataset."""
    from spamcore.config import Scene
    from spamcore.core.potentials import Coefficients
    from spamcore.studies import scenes

    scene = Scene(lattice="hexagonal", cells=(4, 3), kernel="smooth", h=3.0, mass=1.0,
                  coefficients=Coefficients(1.0, 1.0, 0.1), integrator="rk4", dt=0.05,
                  steps=100, stride=100, seed=1, displacement_rms=0.02, skin=0.3)
    scenes.run("compile", scene, [1.0])


def _relaxation():
    """A slab job's relaxation (`surfaces.relax`: L-BFGS on Φ, then the forces at its end)."""
    from spamcore.core import dynamics, system
    from spamcore.core.potentials import Coefficients
    from spamcore.studies import surfaces

    start = system.perturbed_lattice("hexagonal", (4, 3), 0.05, 1, 1.0)
    potential = dynamics.DensityPotential("lucy", 3.0, Coefficients(1.0, 1.0), 1.0)
    surfaces.relax(start.positions, start.box, start.masses, potential, max_iterations=100)


ENTRIES = {"md": _md, "relaxation": _relaxation}


def compile_events(entry):
    """[(function, depth, seconds)] of everything numba compiles while `entry` runs, in the
    order the compilations start."""
    from numba.core import event

    rows, open_rows = [], []

    class Listener(event.Listener):
        def on_start(self, ev):
            rows.append([ev.data["dispatcher"].py_func.__qualname__, len(open_rows), None])
            open_rows.append((len(rows) - 1, time.perf_counter()))

        def on_end(self, ev):
            k, t = open_rows.pop()
            rows[k][2] = time.perf_counter() - t

    with event.install_listener("numba:compile", Listener()):
        ENTRIES[entry]()
    return rows


def cold(entry):
    """compile_events of `entry` in a fresh process on an empty cache folder."""
    with tempfile.TemporaryDirectory() as cache:
        done = subprocess.run([sys.executable, __file__, "--events", entry],
                              env={**os.environ, "SPAMCORE_NUMBA_CACHE": cache},
                              capture_output=True, text=True, check=True)
    return json.loads(done.stdout.splitlines()[-1])


def markdown(results):
    """The top-level functions of each entry point and their total, in seconds."""
    lines = ["| entry point | seconds | top-level functions (seconds) |", "|---|---:|---|"]
    for entry, rows in results.items():
        top = [(name, t) for name, depth, t in rows if depth == 0]
        listed = ", ".join(f"{name} {t:.1f}" for name, t in sorted(top, key=lambda r: -r[1]))
        lines.append(f"| {entry} | {sum(t for _, t in top):.1f} | {listed} |")
    return "\n".join(lines) + "\n"


def main():
    results = {entry: cold(entry) for entry in ENTRIES}
    OUT.mkdir(parents=True, exist_ok=True)
    with open(OUT / "compile.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["entry", "function", "depth", "seconds"])
        for entry, rows in results.items():
            writer.writerows([entry, name, depth, f"{t:.3f}"] for name, depth, t in rows)
    table = markdown(results)
    (OUT / "compile.md").write_text(table)
    print(table, end="")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--events"]:
        print(json.dumps(compile_events(sys.argv[2])))
    else:
        main()
