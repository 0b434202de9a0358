"""End to end: the workflow on a tiny config, reruns, and refused configs."""

import copy
import csv
import json
import os
import re
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from conftest import (
    CORES,
    MEASURED,
    ROOT,
    TINY_CONFIG,
    assert_same_datasets,
    snakemake,
    snakemake_command,
    typed_scene,
    write_config,
)

from spamcore import config
from spamcore.report.figures import LATTICE_SUMS, MD_RUNS, figures
from spamcore.studies import estimates

pytestmark = pytest.mark.workflow
REGISTRY = figures(config.study(TINY_CONFIG, config.read_yaml(ROOT / "config/schema.yaml")))
FIGURES = [n for n, f in REGISTRY.items() if f.subcategory == LATTICE_SUMS]
MD_FIGURES = [n for n, f in REGISTRY.items() if f.subcategory == MD_RUNS and f.claims]


def test_dataset(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/lattice_sums.nc") as ds:
        assert ds.density.dims == ("kernel", "lattice", "h")
        assert list(ds.kernel.values) == ["lucy", "smooth"]
        assert list(ds.lattice.values) == ["square", "triangular", "hexagonal"]
        assert ds.sizes["h"] == 31
        for name in ("density", "kappa_einstein", "kappa_integrated", "C11", "C12", "C44",
                     "bulk_modulus"):
            assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
        assert ds.kappa_integrated.dims == ("kernel", "h")
        assert ds.attrs["spamcore_version"]
        assert "git_commit" in ds.attrs and "git_dirty" in ds.attrs
        assert json.loads(ds.attrs["config"]) == {"sweep": TINY_CONFIG["lattice_sums"]}


def test_figures_and_reports(tiny_run):
    for figure in FIGURES:
        for ext in ("png", "pdf"):
            path = tiny_run / f"results/figures/{figure}.{ext}"
            assert path.stat().st_size > 10_000, path
        report = json.loads((tiny_run / f"results/reports/{figure}.json").read_text())
        assert report["figure"] == figure
        ids = {c["id"] for c in report["claims"]}
        assert len(ids) == len(report["claims"]) >= 2
        for c in report["claims"]:
            assert c["status"] in ("pass", "fail")  # the tiny grid holds h = 2, 2.1 and 3
    summary = (tiny_run / "results/reports/validation.md").read_text()
    for figure in FIGURES:
        assert f"| {figure} |" in summary
    assert "## Provenance" in summary


def test_required_claims_are_checked(tiny_run):
    ids = {f: {c["id"] for c in json.loads(
        (tiny_run / f"results/reports/{f}.json").read_text())["claims"]} for f in FIGURES}
    assert {"order_at_h2", "error_at_h3"} <= ids["fig1_density"]
    assert {"order", "kappa_at_h3", "integral_lucy"} <= ids["fig2_einstein"]
    assert {"C11_equals_C12", "C44_vanishes", "order_at_h2.1"} <= ids["fig3_bulk_modulus"]


def _jobs(dry_run_output):
    return sorted(set(re.findall(r"^(?:local)?rule (\w+):", dry_run_output, re.M)) - {"all"})


def test_findings_say_every_claim_of_the_run_with_its_numbers_and_why(tiny_run):
    """findings.md: per figure the counts (the same as validation.md's), then every claim
    of every report, with the explanation its record carries."""
    findings = (tiny_run / "results/reports/findings.md").read_text()
    summary = (tiny_run / "results/reports/validation.md").read_text()
    counts = re.search(r"(\d+) pass, (\d+) fail, (\d+) not evaluated", summary).groups()
    assert "| **all** | " + " | ".join(f"**{n}**" for n in counts) + " |" in findings
    for name, figure in REGISTRY.items():
        if not figure.claims:
            continue
        report = json.loads((tiny_run / f"results/reports/{name}.json").read_text())
        assert f"## {name}\n" in findings
        for claim in report["claims"]:
            assert f"**{claim['status']}** ({claim['source']}" in findings
            assert claim["claim"] in findings
            why = claim["details"].get("why")
            if why:
                assert why in findings


def test_second_run_does_nothing(tiny_run):
    result = snakemake(tiny_run, "--dry-run")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_editing_the_h_grid_reruns_only_what_depends_on_it(finished):
    config = copy.deepcopy(TINY_CONFIG)
    config["lattice_sums"]["h"]["count"] = 16
    write_config(finished, config)
    jobs = _jobs(snakemake(finished, "--dry-run").stdout)
    assert jobs == ["lattice_sum_convergence", "lattice_sums", "plot", "study_timeline",
                    "validate", "validation_summary"]


def test_editing_one_scene_reruns_that_scene_only(finished):
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig5_long"]["steps"] = 1200
    write_config(finished, config)
    out = snakemake(finished, "--dry-run").stdout
    assert _jobs(out) == ["md_replica", "md_scene", "melting_table", "plot",
                          "study_timeline", "validate", "validation_summary"]
    outputs = re.findall(r"^\s+output: (.*)$", out, re.M)
    md_outputs = [o for o in outputs if o.startswith("results/data/md/")]
    assert sorted(md_outputs) == ["results/data/md/fig5_long.nc",
                                  "results/data/md/replicas/fig5_long/4x3_seed1.nc",
                                  "results/data/md/replicas/fig5_long/4x3_seed2.nc"]


def test_restyling_figures_recomputes_no_data(finished):
    """The shared style redraws every figure; one plot module redraws only its figures."""
    work = finished
    for module, drawn in (("style.py", [n for n, f in REGISTRY.items() if f.plot]),
                          ("plots/lattice_sums.py", FIGURES)):
        path = work / "spamcore/report" / module
        original = path.read_bytes()
        path.write_bytes(original + b"\n# restyled\n")
        out = snakemake(work, "--dry-run").stdout
        path.write_bytes(original)
        assert _jobs(out) == ["plot", "study_timeline"], out  # the timeline: after all
        outputs = re.findall(r"^\s+output: results/figures/(\w+)\.png", out, re.M)
        assert sorted(outputs) == sorted({*drawn, "fig18_study_timeline"})


BAD_CONFIGS = {  # each class of check once through Snakemake; every case: test_config.py
    "unknown kernel": (("lattice_sums", "kernels"), ["gauss"], "lattice_sums.kernels.0"),
    "box shorter than 2h": (("scenes", "fig4", "cells"), [3, 3], "scenes.fig4.cells"),
    "scene name with a path separator": (("scenes", "../evil"), TINY_CONFIG["scenes"]["fig4"],
                                         "scenes"),
    "dt not dividing the frame time": (("accuracy_vs_cost", "dts"), [0.3, 0.1],
                                       "accuracy_vs_cost.dts.0"),
}


@pytest.mark.parametrize("case", list(BAD_CONFIGS))
def test_bad_config_is_refused_naming_the_key(workdir, case):
    keys, value, named = BAD_CONFIGS[case]
    config = copy.deepcopy(TINY_CONFIG)
    node = config
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    write_config(workdir, config)
    line = _refusal(snakemake(workdir, "--dry-run", check=False))
    assert f"'{named}'" in line
    assert not (workdir / "results").exists()


def test_md_datasets(tiny_run):
    for scene, steps in (("fig4", 400), ("fig5", 400), ("fig5_long", 800)):
        with xr.open_dataset(tiny_run / f"results/data/md/{scene}.nc") as ds:
            assert ds.position.dims == ("time", "particle", "dim")
            assert ds.sizes["time"] == steps // 100 + 1 and ds.sizes["particle"] == 48
            assert ds.lattice_site.dims == ("particle", "dim")
            for name in ("kinetic_energy", "potential_energy", "potential_rho",
                         "potential_grad", "energy_error", "rms_displacement",
                         "rms_bond_change", "momentum"):
                assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
                assert ds[name].dims[0] == "time"
            assert ds.attrs["box_x"] > 6 and ds.attrs["box_y"] > 6
            assert ds.attrs["steps"] == steps and ds.attrs["integrator"] == "rk4"
            assert ds.attrs["spamcore_version"] and "git_commit" in ds.attrs
            assert json.loads(ds.attrs["config"])["scene"]["seed"] == 1
            assert abs(float(ds.energy_error[0])) == 0.0
    for ext in ("png", "pdf"):
        assert (tiny_run / f"results/figures/fig4_trajectories.{ext}").stat().st_size > 10_000


def test_md_reports_and_melting_table(tiny_run):
    for figure in MD_FIGURES:
        report = json.loads((tiny_run / f"results/reports/{figure}.json").read_text())
        assert report["claims"] and all(c["status"] in ("pass", "fail")
                                        for c in report["claims"])
    energy = json.loads((tiny_run / "results/reports/energy_conservation.json").read_text())
    assert {"energy_fig4", "energy_fig5", "energy_fig5_long", "energy_fig8_square"} <= {
        c["id"] for c in energy["claims"]}
    with xr.open_dataset(tiny_run / "results/data/melting_times.nc") as table:
        assert dict(table.melting_time.sizes) == {"scene": 3, "cells": 1, "seed": 2,
                                                  "threshold": 3}
    assert "| fig4 | 4x3 | 48 |" in (tiny_run / "results/reports/melting_times.md").read_text()
    assert "| fig4_trajectories |" in (tiny_run / "results/reports/validation.md").read_text()


def _refusal(result):
    assert result.returncode != 0
    lines = [ln for ln in (result.stdout + result.stderr).splitlines() if "config error" in ln]
    assert lines, result.stderr
    return lines[0]


def test_yaml_syntax_error_is_refused_naming_the_line(workdir):
    (workdir / "config/config.yaml").write_text("lattice_sums:\n  kernels: [lucy, smooth\n"
                                                "  mass: 1\n")
    line = _refusal(snakemake(workdir, "--dry-run", check=False))
    assert "'config/config.yaml' line 3, column" in line and "not valid YAML" in line
    assert not (workdir / "results").exists()


def test_an_overlay_with_a_key_given_twice_is_refused_naming_its_file_and_line(workdir):
    overlay = workdir / "overlay.yaml"
    overlay.write_text("scenes:\n  fig4:\n    dt: 0.05\n    dt: 0.1\n")
    line = _refusal(snakemake(workdir, "--dry-run", "--configfile", str(overlay), check=False))
    assert f"'{overlay}' line 4, column 5: not valid YAML (the key 'dt' is given twice)" in line
    assert not (workdir / "results").exists()


def test_an_overlay_that_is_no_mapping_stops_snakemake_before_any_job(workdir):
    """Snakemake reads --configfile files before the workflow runs and refuses these itself,
    with its own message (which names no file)."""
    for text in ("", "- 1\n", "scenes: [1, 2\n"):
        overlay = workdir / "overlay.yaml"
        overlay.write_text(text)
        result = snakemake(workdir, "--dry-run", "--configfile", str(overlay), check=False)
        assert result.returncode != 0 and "Config file" in result.stdout + result.stderr
    assert not (workdir / "results").exists()


def test_a_job_that_would_take_hours_is_warned_of_at_start_up(workdir):
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig5_long"]["steps"] = 400_000_000
    write_config(workdir, config)
    result = snakemake(workdir, "--dry-run")
    warnings = [ln for ln in result.stderr.splitlines() if ln.startswith("warning: job")]
    assert len(warnings) == 2, result.stderr  # the scene and its one replica
    assert all("h on this machine" in ln for ln in warnings)


def test_no_rule_writes_outside_results_and_logs(tiny_run):
    written = {p.relative_to(tiny_run).parts[0] for p in tiny_run.rglob("*") if p.is_file()
               and "__pycache__" not in p.parts}
    assert written <= {"Snakefile", "workflow", "config", "profiles", "spamcore", "results",
                       "logs", ".snakemake"}
    copied = {p.relative_to(tiny_run) for top in ("workflow", "config", "profiles", "spamcore")
              for p in (tiny_run / top).rglob("*") if p.is_file() and "__pycache__" not in p.parts}
    source = {p.relative_to(ROOT) for top in ("workflow", "config", "profiles", "spamcore")
              for p in (ROOT / top).rglob("*") if p.is_file() and "__pycache__" not in p.parts}
    assert copied <= source | {Path("config/config.yaml")}


def test_missing_config_file_is_refused(workdir):
    (workdir / "config/config.yaml").unlink()
    line = _refusal(snakemake(workdir, "--dry-run", check=False))
    assert "'config/config.yaml': no such file" in line


def _snapshot(folder):
    return {p: (p.stat().st_mtime_ns, p.read_bytes()) for p in sorted(folder.rglob("*"))
            if p.is_file()}


def test_refused_run_leaves_earlier_results_untouched(tiny_run):
    before = _snapshot(tiny_run / "results")
    config_file = tiny_run / "config/config.yaml"
    good = config_file.read_text()
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig4"]["dt"] = -0.05
    try:
        write_config(tiny_run, config)
        assert "'scenes.fig4.dt'" in _refusal(snakemake(tiny_run, check=False))
    finally:
        config_file.write_text(good)
    assert _snapshot(tiny_run / "results") == before


def test_a_config_whose_job_would_exhaust_the_memory_never_reaches_its_outputs(tiny_run):
    """Snakemake deletes a job's old outputs before it reruns the job; a lattice sum at
    h = 150 (36 GiB of pair lists, a MemoryError inside the job) is refused at start-up, so
    the good lattice_sums.nc is never deleted."""
    before = _snapshot(tiny_run / "results")
    config_file = tiny_run / "config/config.yaml"
    good = config_file.read_text()
    config = copy.deepcopy(TINY_CONFIG)
    config["lattice_sums"]["h"] = {"min": 2.0, "max": 150.0, "count": 2}
    try:
        write_config(tiny_run, config)
        line = _refusal(snakemake(tiny_run, "results/data/lattice_sums.nc", check=False))
    finally:
        config_file.write_text(good)
    assert line.startswith("config error at 'lattice_sums.h': job lattice_sums would need")
    assert _snapshot(tiny_run / "results") == before


def test_yaml_and_command_line_values_are_read_as_a_user_means_them(workdir):
    result = snakemake(workdir, "--dry-run", "--config", "melting={threshold: 0.5}")
    assert "config error" not in result.stderr
    line = _refusal(snakemake(workdir, "--dry-run", "--config", "melting={threshold: 0301}",
                              check=False))
    assert line.startswith("config error at 'melting.threshold': (from --config) '0301'")
    text = (workdir / "config/config.yaml").read_text()
    assert "    count: 31\n" in text  # lattice_sums.h.count
    (workdir / "config/config.yaml").write_text(text.replace("    count: 31\n",
                                                             "    count: 031\n", 1))
    line = _refusal(snakemake(workdir, "--dry-run", check=False))
    assert "'config/config.yaml' line" in line and "leading zero" in line
    assert not (workdir / "results").exists()


def test_a_scene_that_blows_up_stops_with_its_step_and_writes_nothing(workdir):
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig4"]["dt"] = 20.0  # far beyond RK4's limit 2√2/ω_max ≈ 4.3
    write_config(workdir, config)
    result = snakemake(workdir, "results/data/md/fig4.nc", check=False)
    assert result.returncode != 0
    log = (workdir / "logs/md/fig4.log").read_text()
    message = re.search(r"scene fig4: blow-up at step (\d+): (.+)", log)
    assert message and 1 <= int(message.group(1)) <= 400, log
    assert "energy" in message.group(2) or "non-finite" in message.group(2)
    assert not (workdir / "results/data/md/fig4.nc").exists()
    assert not list((workdir / "results").rglob("*.nc.*"))  # no temporary left behind


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_scene_leaves_no_output_and_is_redone(workdir, sig):
    """Ctrl-C (SIGINT to the process group) or SIGTERM mid-scene: no output, no temporary
    file; the next run redoes exactly that job.  (The scene lasts about a minute; it is
    stopped at its first progress line, a tenth of the way.)"""
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig5_long"].update(steps=600_000, stride=10_000)
    write_config(workdir, config)
    target = "results/data/md/fig5_long.nc"
    # SIGINT as at a terminal: a test runner started in the background inherits it ignored
    run = subprocess.Popen(snakemake_command(target),
                           cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           start_new_session=True,
                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    output = []  # drained while it runs: a full pipe would block Snakemake
    reader = threading.Thread(target=lambda: output.extend(run.stdout), daemon=True)
    reader.start()
    log = workdir / "logs/md/fig5_long.log"
    deadline = time.monotonic() + 120
    while not (log.exists() and "steps (" in log.read_text()):
        assert run.poll() is None and time.monotonic() < deadline, b"".join(output).decode()
        time.sleep(0.2)
    os.killpg(run.pid, sig)
    try:
        run.wait(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(run.pid, signal.SIGKILL)
        pytest.fail("Snakemake still ran 60 s after the signal:\n"
                    + b"".join(output).decode()[-3000:] + log.read_text()[-2000:])
    reader.join(timeout=10)
    assert run.returncode != 0
    assert not (workdir / target).exists()
    assert not [p for p in (workdir / "results").rglob("*") if p.is_file()]
    out = snakemake(workdir, "--dry-run", target).stdout
    assert _jobs(out) == ["md_scene"]
    assert re.findall(r"^\s+output: (.*)$", out, re.M) == [target]


def _statuses(work):
    return {(path.stem, c["id"]): c["status"]
            for path in sorted((work / "results/reports").glob("*.json"))
            for c in json.loads(path.read_text())["claims"]}


def test_a_rerun_elsewhere_gives_bitwise_identical_datasets_and_the_same_claims(tiny_run,
                                                                                  workdir):
    """A second run of the tiny study's datasets and validation: the same data, and every
    claim with the same status (none depends on the wall-clock measurements, which differ).
    Its figures are left out: drawn from the data, they hold none, and cost 40 % of the run;
    so is the timeline of the run's own jobs."""
    data = [str(p.relative_to(tiny_run)) for p in sorted((tiny_run / "results/data").rglob("*.nc"))
            if p.name not in MEASURED]
    snakemake(workdir, "results/reports/validation.md", *data)
    assert not (workdir / "results/figures").exists()
    assert assert_same_datasets(workdir, tiny_run) > 30
    first, second = _statuses(tiny_run), _statuses(workdir)
    assert len(first) > 50 and first == second


PROVENANCE = ("spamcore_version", "git_commit", "git_dirty", "config", "snakemake_rule")


def test_every_output_carries_its_provenance(tiny_run):
    for path in sorted((tiny_run / "results/data").rglob("*.nc")):
        with xr.open_dataset(path) as ds:
            missing = [k for k in PROVENANCE if k not in ds.attrs]
            assert not missing, (path, missing)
            json.loads(ds.attrs["config"])
    from PIL import Image

    for path in sorted((tiny_run / "results/figures").glob("*.png")):
        text = Image.open(path).text.get("Description", "")
        assert all(k in text for k in PROVENANCE), path
    for path in sorted((tiny_run / "results/reports").glob("*.json")):
        report = json.loads(path.read_text())
        assert all(k in report["provenance"] for k in PROVENANCE), path
    summary = (tiny_run / "results/reports/validation.md").read_text()
    assert summary.count("## Provenance") == 1


def test_md_rules_log_progress_every_tenth_of_a_run(tiny_run):
    logs = [tiny_run / "logs/md/fig4.log",
            next((tiny_run / "logs/stability_md").rglob("*.log"))]
    for log in logs:
        lines = [ln for ln in log.read_text().splitlines() if " steps (" in ln]
        assert len(lines) >= 10, log
        assert all(re.search(r"t = \S+, energy error \S+, ETA \d+ s", ln) for ln in lines)


def test_lattice_dynamics_outputs(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/lattice_dynamics.nc") as ld:
        assert ld.zero_modes.dims == ("lattice", "potential", "h", "cell")
        assert list(ld.potential.values) == ["rho", "rho_grad", "rho_curv", "rho_grad_curv"]
        assert ld.frequency.dims == ("lattice", "potential", "k", "branch")
        assert ld.min_nonzero_eigenvalue.attrs["units"]
        assert int(ld.zero_modes.sel(lattice="square", potential="rho_grad", h=3.0,
                                     cell="few_k")) == 2
    with xr.open_dataset(tiny_run / "results/data/elastic.nc") as el:
        for name in ("C11", "C12", "C44"):
            assert el[name].dims == ("lattice", "potential", "h")
            assert el[name].attrs["units"] and el[name].attrs["long_name"]
    assert (tiny_run / "results/figures/fig6_phonons.png").stat().st_size > 10_000
    report = json.loads((tiny_run / "results/reports/fig6_phonons.json").read_text())
    ids = {c["id"] for c in report["claims"]}
    assert {"density_zero_modes", "gradient_no_shear_strength",
            "curvature_vanishes_on_lattices", "curvature_stabilises_hexagonal"} <= ids


def test_stability_map_and_curvature_md(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/stability_map.nc") as smap:
        for name in ("ld_verdict", "elastic_verdict", "md_verdict", "zero_modes"):
            assert smap[name].attrs["long_name"], name
        assert smap.md_verdict.dims == ("lattice", "combination", "cell")
        assert (smap.md_verdict.sel(combination="rho a_c=0") != -2).all()  # MD was run
        verdicts = {int(v) for v in smap.ld_verdict.values.ravel()}
        assert verdicts <= {2, 1, 0, -3}  # stable, floppy, unstable, no theory
    with xr.open_dataset(tiny_run / "results/data/floppy_md.nc") as floppy:
        assert floppy.melting_time.dims == ("point", "amplitude", "seed")
        for name in ("melting_time", "doubling_time", "growth_rate", "md_verdict",
                     "ld_verdict"):
            assert floppy[name].attrs["long_name"], name
        assert list(floppy.amplitude.values) == [0.01, 0.04]
        assert all(str(w) for w in floppy.md_why.values)
    for figure in ("fig7_stability_map", "fig8_curvature_md", "fig9_energy_conservation",
                   "fig19_floppy_modes"):
        assert (tiny_run / f"results/figures/{figure}.png").stat().st_size > 10_000
        report = json.loads((tiny_run / f"results/reports/{figure}.json").read_text())
        assert report["claims"]
    fig8 = json.loads((tiny_run / "results/reports/fig8_curvature_md.json").read_text())
    assert {c["id"] for c in fig8["claims"]} == {"curvature_md_square", "curvature_md_triangular",
                                                 "curvature_md_hexagonal"}


def test_speed_accuracy_outputs(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/accuracy_vs_cost.nc") as acc:
        for name in ("energy_error", "position_error", "seconds_per_time_unit"):
            assert acc[name].dims == ("integrator", "dt", "scene"), name
            assert acc[name].attrs["units"] and acc[name].attrs["long_name"]
        assert list(acc.integrator.values) == ["rk4", "verlet", "rk2"]
        assert bool(acc.stable.sel(integrator="rk4").all())
        rk4 = acc.energy_error.sel(integrator="rk4", scene="fig5")
        assert (rk4.sortby("dt").diff("dt") > 0).all()  # larger dt, larger error
    with xr.open_dataset(tiny_run / "results/data/timestep_stability.nc") as stab:
        for name in ("dt_max", "dt_estimate"):
            assert stab[name].dims == ("integrator", "potential", "kernel"), name
            assert stab[name].attrs["units"] == "t"
        ratio = stab.dt_max_linear / stab.dt_estimate
        assert float(abs(ratio - 1).max()) < 0.05
    with xr.open_dataset(tiny_run / "results/data/lattice_sum_convergence.nc") as conv:
        assert conv.density_error.dims == ("kernel", "lattice", "h")
        assert (conv.force_cost > 0).all()
    for figure in ("fig10_accuracy_vs_cost", "fig11_timestep_stability",
                   "fig12_lattice_sum_convergence"):
        for ext in ("png", "pdf"):
            assert (tiny_run / f"results/figures/{figure}.{ext}").stat().st_size > 10_000
    ids = {f: {c["id"] for c in json.loads(
        (tiny_run / f"results/reports/{f}.json").read_text())["claims"]}
        for f in ("fig10_accuracy_vs_cost", "fig11_timestep_stability")}
    assert {"energy_order_rk4", "energy_order_verlet",
            "cheapest_at_required_accuracy"} <= ids["fig10_accuracy_vs_cost"]
    assert {"stability_limit_rk4_linear", "stability_limit_verlet_scene"} <= ids[
        "fig11_timestep_stability"]


def test_free_surface_outputs(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/surface_tension.nc") as ds:
        assert ds.surface_energy.dims == ("lattice", "kernel", "h", "a_grad")
        assert ds.surface_energy.attrs["units"] and ds.surface_energy.attrs["long_name"]
        assert abs(float(ds.surface_energy.sel(a_grad=0.0).max())) < 1e-6
        assert float(ds.surface_energy.sel(a_grad=1.0).min()) > 1e-4
    with xr.open_dataset(tiny_run / "results/data/drops.nc") as ds:
        assert ds.positions.dims == ("a_grad", "time", "particle", "xy")
        assert ds.isoperimetric.dims == ("a_grad", "time") and ds.sizes["time"] == 3
        assert ds.pressure_jump.dims == ("disc",) and ds.sizes["disc"] == 2
    for figure in ("fig13_surface_tension", "fig14_drops"):
        for ext in ("png", "pdf"):
            assert (tiny_run / f"results/figures/{figure}.{ext}").stat().st_size > 10_000
    ids = {f: {c["id"] for c in json.loads(
        (tiny_run / f"results/reports/{f}.json").read_text())["claims"]}
        for f in ("fig13_surface_tension", "fig14_drops")}
    assert {"surface_tension_with_gradient", "no_surface_tension_without_gradient"} <= ids[
        "fig13_surface_tension"]
    assert {"drop_rounds_with_gradient", "no_string_phase_with_gradient",
            "laplace_law"} <= ids["fig14_drops"]


def test_study_timeline_has_every_job_of_the_run_on_its_core(tiny_run):
    with xr.open_dataset(tiny_run / "results/data/study_timeline.nc") as ds:
        rules = set(ds.rule.values)
        assert {"lattice_sums", "md_scene", "stability_md", "plot", "validate",
                "validation_summary"} <= rules
        assert "study_timeline" not in rules  # it is made after every other job
        assert (ds.threads == 1).all()  # no scene of the tiny config gets two threads
        benchmarks = list((tiny_run / "logs/benchmarks").rglob("*.tsv"))
        assert ds.sizes["job"] == len(benchmarks) - 2  # but its own and fig18's
        for var in ds.data_vars:
            assert ds[var].attrs["units"] and ds[var].attrs["long_name"], var
        for core in np.unique(ds.core):
            on = ds.where(ds.core == core, drop=True).sortby("start")
            ends = (on.start + on.duration).values
            assert (on.start.values[1:] >= ends[:-1] - 1e-3).all()  # one job at a time
        total = float(ds.duration.sum())
    rows = list(csv.DictReader((tiny_run / "results/benchmarks/study.csv").open()))
    assert {r["rule"] for r in rows} == rules
    assert sum(float(r["seconds"]) for r in rows) == pytest.approx(total, abs=0.01 * len(rows))
    seconds = [float(r["seconds"]) for r in rows]
    assert seconds == sorted(seconds, reverse=True)  # the slowest rule first
    for ext in ("png", "pdf"):
        assert (tiny_run / f"results/figures/fig18_study_timeline.{ext}").stat().st_size > 10_000


def test_the_timeline_draws_a_two_thread_job_on_both_cores(finished):
    """A scene big enough for the parallel passes gets two threads under --cores 2, and the
    timeline draws its job with them (`job_threads`, the Snakefile's mapping from the rules'
    own threads); the others keep one.  Only the timeline is redone (mtime triggers): it
    reads the benchmarks of the finished run with the threads of the edited config."""
    config = copy.deepcopy(TINY_CONFIG)
    config["scenes"]["fig5_long"]["cells"] = [45, 40]  # 7200 particles, ~100 000 pairs
    write_config(finished, config)
    scene = typed_scene(**config["scenes"]["fig5_long"])
    given = min(estimates.scene_threads(scene), CORES)
    snakemake(finished, "--rerun-triggers", "mtime", "--forcerun", "study_timeline",
              "--", "results/data/study_timeline.nc")
    with xr.open_dataset(finished / "results/data/study_timeline.nc") as ds:
        threads = dict(zip(ds.job.values.tolist(), ds.threads.values.tolist(), strict=True))
    assert threads.pop("md_scene/fig5_long") == given
    assert set(threads.values()) == {1}


def test_the_scheduler_runs_a_round_per_finished_job_not_a_chain_of_timers(finished):
    """With Snakemake's job rate limiter each finished job starts another chain of
    one-second scheduling rounds (the Snakefile's `onstart` switches it off for local
    runs): a round then comes only at the start and when a job finishes."""
    reports = sorted(str(p.relative_to(finished))
                     for p in (finished / "results/reports").glob("*.json"))[:8]
    out = snakemake(finished, "--verbose", "--forcerun", "validate", "--", *reports)
    rounds = (out.stdout + out.stderr).count("Resources before job selection")
    assert 1 <= rounds <= len(reports) + 1, rounds


def test_browsable_report(tiny_run):
    snakemake(tiny_run, "--report", "results/report.html")
    html = (tiny_run / "results/report.html").read_text()
    for figure in FIGURES:
        assert f"{figure}.png" in html and f"{figure}.html" in html
    assert "BSD-3-Clause license" in html  # the landing page names the license
    # the landing page: claims passed / failed / not evaluated per figure, linked to it
    summary = (tiny_run / "results/reports/validation.md").read_text()
    counts = re.search(r"(\d+) pass, (\d+) fail, (\d+) not evaluated", summary).groups()
    assert "<td><strong>all</strong></td>" + "".join(
        f"\\n<td><strong>{n}</strong></td>" for n in counts) in html
    for name, figure in REGISTRY.items():
        if figure.claims:
            target = f"figures/{name}.png" if figure.plot else f"reports/{name}.html"
            assert f"showResultInfo('results/{target}')" in html, name
    # captions list the validation entries with their numbers, read from the report JSON
    fig1 = json.loads((tiny_run / "results/reports/fig1_density.json").read_text())
    passed = sum(c["status"] == "pass" for c in fig1["claims"])
    assert f"{passed} of {len(fig1['claims'])} claims pass" in html
    assert html.count("claims pass") >= 12
