"""The worked examples of docs/extending.md, run as the page says: a weight function and a
lattice are one registry entry each, a figure over existing data is one entry, one plot
function and one claims function, and a sweep is config only.  Each test pastes the page's
`<!-- example: name -->` blocks into a copy of the package where the page says, so the page
cannot drift from the code."""

import copy
import json
import re
import shutil
import subprocess
import sys

import pytest
import xarray as xr
import yaml
from conftest import ROOT, TINY_CONFIG, copy_workflow, snakemake, write_config

GUIDE = ROOT / "docs/extending.md"
EXAMPLES = dict(re.findall(r"<!-- example: ([\w-]+) -->\n```\w+\n(.*?)```", GUIDE.read_text(),
                           re.S))


def paste(path, anchor, block, before=True):
    """Put `block` right before (or after) the one line of `path` that holds `anchor`."""
    text = path.read_text()
    lines = text.splitlines(keepends=True)
    [at] = [k for k, line in enumerate(lines) if anchor in line]
    lines.insert(at if before else at + 1, block + ("\n" if before else ""))
    path.write_text("".join(lines))


def append(path, block):
    path.write_text(path.read_text() + "\n\n" + block)


def overlay(config, extra):
    """config updated by extra as Snakemake merges a --configfile (mappings recursively)."""
    out = copy.deepcopy(config)
    for key, value in extra.items():
        out[key] = overlay(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def test_the_guide_has_the_examples_the_tests_run():
    assert set(EXAMPLES) == {"kernel-function", "kernel-entry", "lattice-entry",
                             "lattice-registry", "lattice-config", "figure-plot",
                             "figure-claims", "figure-entry", "sweep-config"}


CHECK_KERNEL = r'''
import copy, sys
import numpy as np
from scipy.integrate import quad
sys.path.insert(1, sys.argv[2] + "/tests")
from conftest import TINY_CONFIG
from spamcore import config
from spamcore.core import kernels
from spamcore.report.plots import lattice_sums as plots
from spamcore.theory import lattice_sums

assert kernels.__file__.startswith(sys.argv[1]), kernels.__file__
assert list(kernels.KERNELS)[-1] == "quartic" and len(kernels.KERNELS) == 7
raw = copy.deepcopy(TINY_CONFIG)
raw["lattice_sums"]["kernels"] = ["lucy", "quartic"]
raw["scenes"]["fig4"]["kernel"] = "quartic"
study = config.study(raw, config.read_yaml(sys.argv[2] + "/config/schema.yaml"))
assert study.scenes["fig4"].kernel == "quartic"
ds = lattice_sums.sweep(study.lattice_sums.kernels, ["square", "hexagonal"], [2.5, 3.0])
assert list(ds.kernel.values) == ["lucy", "quartic"] and bool((ds.density > 0.9).all())
plots.fig1_density({"lattice_sums": ds})
norm = quad(lambda r: 2 * np.pi * r * kernels.weight("quartic", r, 3.0), 0, 3.0)[0]
assert abs(norm - 1) < 1e-12, norm
kappa = lattice_sums.einstein_constant_quadrature("quartic", 3.0)
assert abs(kernels.integrated_einstein_constant("quartic", 3.0) / kappa - 1) < 1e-12
print("ok")
'''


def test_a_new_weight_function_is_one_entry_of_kernels_py(tmp_path):
    """Added to a copy of spamcore/core/kernels.py alone, it is accepted by the config,
    summed over the lattices, drawn in Fig. 1, and its entry's Einstein integral and
    normalisation hold (numba compiles the copy afresh)."""
    package = tmp_path / "spamcore"
    shutil.copytree(ROOT / "spamcore", package, ignore=shutil.ignore_patterns("__pycache__"))
    path = package / "core/kernels.py"
    paste(path, "# a new weight function's numba function goes here",
          EXAMPLES["kernel-function"] + "\n")
    paste(path, "# a new weight function's entry goes here", EXAMPLES["kernel-entry"].rstrip())
    env = {"SPAMCORE_NUMBA_CACHE": str(tmp_path / "numba"), "PATH": "/usr/bin:/bin"}
    result = subprocess.run([sys.executable, "-c", CHECK_KERNEL, str(package), str(ROOT)],
                            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert result.stdout.strip().endswith("ok"), result.stderr[-3000:]


def _with_rectangular(work):
    """The guide's lattice pasted into the copy at work, and its config over the tiny one
    (its two fig8 scenes as long as the tiny study's)."""
    path = work / "spamcore/core/lattices.py"
    paste(path, "LATTICES = {lat.name: lat for lat in (", EXAMPLES["lattice-entry"] + "\n")
    paste(path, "# a new lattice's entry goes here", EXAMPLES["lattice-registry"].rstrip())
    config = overlay(TINY_CONFIG, yaml.safe_load(EXAMPLES["lattice-config"]))
    tiny = TINY_CONFIG["scenes"]["fig8_square"]
    for name in ("fig8_rectangular", "fig8_rectangular_nocurv"):
        config["scenes"][name].update(steps=tiny["steps"], stride=tiny["stride"])
    write_config(work, config)


@pytest.mark.workflow
def test_a_new_lattice_is_one_entry_through_the_tiny_study(tmp_path):
    """The guide's rectangular lattice, one entry of a copy of lattices.py, runs through
    every lattice figure, lattice dynamics and the stability map of the tiny study; where
    the curvature residual A ≠ 0 the theory computes nothing and says so."""
    work = copy_workflow(tmp_path)
    _with_rectangular(work)
    snakemake(work)
    for name in ("lattice_sums", "lattice_dynamics", "elastic", "stability_map",
                 "pressure_stability", "surface_tension", "kernel_transforms"):
        with xr.open_dataset(work / f"results/data/{name}.nc") as ds:
            assert "rectangular" in ds.lattice.values, name
    with xr.open_dataset(work / "results/data/lattice_dynamics.nc") as ld:
        exact = ld.hessian_exact.sel(lattice="rectangular")
        assert bool(exact.sel(potential="rho_grad").all())
        assert not bool(exact.sel(potential="rho_curv").any())
        assert int(ld.zero_modes.sel(lattice="rectangular", potential="rho", h=3.0,
                                     cell="few_k")) >= 45  # Φ_ρ alone: at least N
    report = json.loads((work / "results/reports/fig6_phonons.json").read_text())
    claim = next(c for c in report["claims"] if c["id"] == "curvature_stabilises_rectangular")
    assert claim["status"] == "not evaluated" and "JᵀJ" in claim["measured"]
    fig8 = json.loads((work / "results/reports/fig8_curvature_md.json").read_text())
    assert "curvature_md_rectangular" in {c["id"] for c in fig8["claims"]}
    fig7 = json.loads((work / "results/reports/fig7_stability_map.json").read_text())
    assert any(c["id"].startswith("agree_rectangular_rho_grad") for c in fig7["claims"])
    for figure in ("fig1_density", "fig6_phonons", "fig7_stability_map", "fig8_curvature_md",
                   "fig12_lattice_sum_convergence", "fig13_surface_tension",
                   "fig15_kernel_transforms", "fig16_pressure_stability"):
        assert (work / f"results/figures/{figure}.png").stat().st_size > 10_000, figure


def _dry_run_rules(work, *args):
    """{rule: jobs} of a dry run."""
    out = snakemake(work, "--dry-run", *args).stdout
    return {m[0]: int(m[1]) for m in re.findall(r"^(\w+)\s+(\d+)$", out, re.M)
            if m[0] != "total"}


@pytest.mark.workflow
def test_a_new_figure_is_one_entry_one_plot_and_one_claims_function(finished):
    """The guide's figure over the lattice sums: only its own jobs, Figs 1–3 (their modules
    changed), the summary and the timeline run; it has its figure, report and summary row."""
    paste(finished / "spamcore/report/figures.py", "# new figures go here",
          EXAMPLES["figure-entry"].rstrip())
    append(finished / "spamcore/report/plots/lattice_sums.py", EXAMPLES["figure-plot"])
    append(finished / "spamcore/claims/lattice_sums.py", EXAMPLES["figure-claims"])
    # plots: Figs 1–3, the new one and the timeline (redrawn after every run that does work)
    assert _dry_run_rules(finished) == {"plot": 5, "validate": 4, "validation_summary": 1,
                                        "study_timeline": 1, "all": 1}
    snakemake(finished)
    for ext in ("png", "pdf"):
        assert (finished / f"results/figures/fig1b_density_at_h3.{ext}").stat().st_size > 5000
    report = json.loads((finished / "results/reports/fig1b_density_at_h3.json").read_text())
    assert [c["id"] for c in report["claims"]] == ["density_within_5_percent_at_h3"]
    assert "fig1b_density_at_h3" in (finished / "results/reports/validation.md").read_text()
    assert "fig1b_density_at_h3" in (finished / "results/reports/findings.md").read_text()


@pytest.mark.workflow
def test_a_sweep_is_config_only_and_reruns_what_depends_on_it(finished):
    (finished / "sweep.yaml").write_text(EXAMPLES["sweep-config"])
    rules = _dry_run_rules(finished, "--configfile", "sweep.yaml")
    assert rules == {"lattice_sums": 1, "lattice_sum_convergence": 1, "plot": 5,  # Figs 1–3,
                     "validate": 3, "validation_summary": 1, "study_timeline": 1,  # 12, 18
                     "all": 1}
    snakemake(finished, "--configfile", "sweep.yaml")
    with xr.open_dataset(finished / "results/data/lattice_sums.nc") as ds:
        assert ds.sizes["h"] == 651 and float(ds.h.max()) == 8.0
