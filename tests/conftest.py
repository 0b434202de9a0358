"""Shared fixtures: a copy of the workflow in a temporary folder, run with a tiny config."""

import copy
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from spamcore import config as study_config

ROOT = Path(__file__).resolve().parents[1]
CORES = 2  # --cores of every workflow run of the tests (`snakemake`)
TINY_SCENE = {
    "lattice": "hexagonal", "cells": [4, 3], "kernel": "lucy", "h": 3.0, "mass": 1.0,
    "coefficients": {"rho": 1.0, "grad": 0.0}, "rho0": None, "integrator": "rk4",
    "dt": 0.05, "steps": 400, "stride": 100, "seed": 1, "displacement_rms": 0.02, "skin": 0.3,
}


def typed_scene(**changes):
    """The tiny scene as a `config.Scene`, with some keys replaced (plain values)."""
    return study_config.build(study_config.Scene, {**TINY_SCENE, **changes})


TINY_CONFIG = {
    "lattice_sums": {
        "kernels": ["lucy", "smooth"],
        "lattices": ["square", "triangular", "hexagonal"],
        "h": {"min": 2.0, "max": 5.0, "count": 31},
        "mass": 1.0,
    },
    "scenes": {
        "fig4": TINY_SCENE,
        "fig5": {**TINY_SCENE, "coefficients": {"rho": 1.0, "grad": 1.0}},
        "fig5_long": {**TINY_SCENE, "coefficients": {"rho": 1.0, "grad": 1.0}, "steps": 800},
        **{f"fig8_{lat}{suffix}": {**TINY_SCENE, "lattice": lat, "cells": cells,
                                   "kernel": "smooth", "steps": 200,
                                   "coefficients": {"rho": 1.0, "grad": 0.0, "curv": curv}}
           for lat, cells in (("square", [7, 7]), ("triangular", [6, 4]), ("hexagonal", [4, 3]))
           for suffix, curv in (("", 1.0), ("_nocurv", 0.0))},
    },
    "lattice_dynamics": {
        "kernel": "lucy",
        "lattices": ["square", "triangular", "hexagonal"],
        "h": {"min": 2.5, "max": 3.5, "count": 3},
        "dispersion_h": 3.0,
        "points_per_segment": 8,
        "coefficients": {"rho": 1.0, "grad": 1.0, "curv": 1.0},
        "cells": {"few_k": {"square": [5, 5], "triangular": [5, 3], "hexagonal": [5, 3]},
                  "all_k": {"square": [6, 6], "triangular": [6, 4], "hexagonal": [6, 4]}},
    },
    "stability_map": {
        "kernels": ["lucy", "smooth"],
        "coefficients": {"rho": 1.0, "grad": 1.0},
        "a_curv": [1.0],
        "h": {"min": 3.0, "max": 3.0, "count": 1},
        "cells": {"few_k": {"square": [7, 7], "triangular": [7, 5], "hexagonal": [5, 3]}},
        "md": {"kernel": "smooth", "h": 3.0, "seeds": [1, 2], "amplitudes": [0.01, 0.04],
               "a_curv": [1.0], "run": {"integrator": "rk4", "dt": 0.05, "steps": 200,
                                        "stride": 20, "skin": 0.3}},
    },
    "energy_conservation": {
        "kernels": ["lucy", "smooth", "m4"], "dts": [0.05, 0.1], "duration": 10.0,
        "jump_duration": 5.0,
        "scene": {**TINY_SCENE, "coefficients": {"rho": 1.0, "grad": 1.0, "curv": 1.0}},
    },
    "timestep_stability": {
        "integrators": ["rk4", "verlet"], "potentials": ["rho", "rho_grad_curv"],
        "kernels": ["smooth"], "coefficients": {"rho": 1.0, "grad": 1.0, "curv": 1.0},
        "steps": 300, "blowup": 100.0, "rtol": 0.02, "linear_rms": 0.0002,
        "scene": TINY_SCENE,
    },
    "accuracy_vs_cost": {
        "scenes": ["fig5"], "integrators": ["rk4", "verlet", "rk2"], "dts": [0.2, 0.1, 0.05],
        "duration": 20.0, "frame_time": 0.4, "horizon": 4.0, "reference_dt": 0.0125,
        "required_energy_error": 1e-4,
    },
    "lattice_sum_convergence": {
        "cost_h": [2.0, 3.0], "cost_lattice": "hexagonal", "cost_cells": [4, 3],
        "coefficients": {"rho": 1.0, "grad": 1.0},
    },
    "free_surfaces": {
        "surface_tension": {"lattices": ["triangular"], "kernels": ["lucy", "smooth"], "h": [3.0],
                            "a_grad": [0.0, 1.0], "thickness": 2.0, "ftol": 1e-8, "starts": 1,
                            "displacement_rms": 0.05},
        "drops": {"lattice": "square", "cells": [8, 8], "kernel": "lucy", "h": 3.0,
                  "a_grad": [0.0, 1.0], "margin": 6.0, "kinetic_energy": 0.01,
                  "friction": 0.01, "dt": 0.05, "steps": 200, "stride": 100, "seed": 1},
        "laplace": {"lattice": "triangular", "kernel": "smooth", "h": 3.0, "a_grad": 1.0,
                    "radii": [6.0, 8.0], "margin": 6.0},
    },
    "liquid_surface": {
        "kernels": ["lucy", "smooth"], "a_grad": [0.0, 0.3], "temperatures": [0.01], "h": 3.0,
        "width": 7, "thickness": 1.0, "gap": 2.0, "tau": 5.0, "dt": 0.1, "equilibration": 20.0,
        "production": 40.0, "sample_time": 2.0, "blocks": 4, "seed": 1, "profile_bin": 1.0,
        "bond": 1.2, "running_fraction": 0.5,
        "convergence": {"kernel": "lucy", "a_grad": 0.3, "temperature": 0.01,
                        "thicknesses": [2.0], "widths": [8]},
        "drops": {"kernel": "lucy", "a_grad": 0.3, "temperature": 0.01, "radii": [6.0, 7.0],
                  "margin": 2.0, "core_depth": 1.0},
    },
    "kernel_transforms": {"kernels": ["lucy", "smooth", "m4", "wendland_c4"], "kh_max": 30.0,
                          "count": 301, "h": 3.0},
    "pressure_stability": {"kernels": ["lucy", "smooth"], "lattices": ["square",
                                                                         "hexagonal"],
                           "potentials": ["rho", "rho_grad"],
                           "coefficients": {"rho": 1.0, "grad": 1.0},
                           "h": {"min": 2.5, "max": 3.0, "count": 3},
                           "rho0_ratio": {"min": 0.9, "max": 1.1, "count": 3},
                           "zone_points": 6},
    "pairing_md": {"kernels": ["smooth", "m4"], "lattice": "square", "cells": [7, 7],
                   "h": 3.0, "rho0_ratio": [0.8, 1.0], "seeds": [1, 2], "zone_points": 6,
                   "run": {"integrator": "rk4", "dt": 0.05, "steps": 2000, "stride": 2000,
                           "displacement_rms": 0.02, "skin": 0.3},
                   "drop_a_grad": 1.0},
    "melting": {
        "threshold": 1.0,
        "report_thresholds": [0.1, 0.5, 1.0],
        "replicas": {"scenes": ["fig4", "fig5", "fig5_long"], "seeds": [1, 2],
                     "cells": [[4, 3]]},
    },
}


def copy_workflow(dest):
    """Copy the Snakefile, rules, scripts, config, profile and core sources to dest."""
    for item in ("Snakefile", "workflow", "config", "profiles", "spamcore"):
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, dest / item)
    return dest


def replaced(raw, keys, value):
    """A copy of the config raw with the value at the path keys set to value."""
    raw = copy.deepcopy(raw)
    node = raw
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return raw


def write_config(workdir, config):
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))


def snakemake_command(*args):
    """The command line of this interpreter's environment's snakemake on CORES cores."""
    return [sys.executable, "-m", "snakemake", "--cores", str(CORES), *args]


def snakemake(workdir, *args, check=True):
    """Run `snakemake_command(*args)` in workdir."""
    result = subprocess.run(snakemake_command(*args), cwd=workdir, capture_output=True,
                            text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {args} failed:\n{result.stdout}\n{result.stderr}")
    return result


@pytest.fixture
def workdir(tmp_path):
    """A fresh copy of the workflow with the tiny config."""
    copy_workflow(tmp_path)
    write_config(tmp_path, TINY_CONFIG)
    return tmp_path


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """The workflow run once on the tiny config (shared by the end-to-end tests)."""
    work = copy_workflow(tmp_path_factory.mktemp("tiny_run"))
    write_config(work, TINY_CONFIG)
    snakemake(work)
    return work


@pytest.fixture
def finished(tiny_run, tmp_path):
    """A copy of the finished tiny run (results, logs and Snakemake's records), to edit."""
    work = tmp_path / "finished"
    shutil.copytree(tiny_run, work, symlinks=True)
    return work


WALL_CLOCK = {"seconds_per_time_unit", "force_cost"}  # measured times, not results
MEASURED = {"study_timeline.nc"}  # datasets of the run's own timing: the jobs, not their times


def assert_same_datasets(reference, other):
    """Every netCDF dataset under reference/results/data equals other's, bitwise (but for
    the wall-clock measurements); returns how many were compared."""
    paths = sorted((reference / "results/data").rglob("*.nc"))
    for path in paths:
        with xr.open_dataset(path) as a, xr.open_dataset(other / path.relative_to(reference)) \
                as b:
            assert set(a.variables) == set(b.variables), path
            for name in a.variables:
                if path.name in MEASURED:
                    assert set(a.rule.values) == set(b.rule.values), path
                elif name in WALL_CLOCK:
                    assert a[name].shape == b[name].shape
                else:
                    np.testing.assert_array_equal(a[name].values, b[name].values,
                                                  err_msg=f"{path.name}: {name}")
    return len(paths)
