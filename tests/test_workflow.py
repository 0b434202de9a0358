"""End to end: the workflow on a tiny config, reruns, and refused configs."""

import copy
import json
import re

import pytest
import xarray as xr
from conftest import TINY_CONFIG, snakemake, write_config

from spamcore import paper_claims

pytestmark = pytest.mark.workflow
FIGURES = list(paper_claims.FIGURES)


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
        assert json.loads(ds.attrs["config"]) == TINY_CONFIG["lattice_sums"]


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


def test_second_run_does_nothing(tiny_run):
    result = snakemake(tiny_run, "--dry-run")
    assert "Nothing to be done" in result.stdout + result.stderr


def test_editing_the_h_grid_reruns_only_what_depends_on_it(workdir):
    snakemake(workdir)
    config = copy.deepcopy(TINY_CONFIG)
    config["lattice_sums"]["h"]["count"] = 16
    write_config(workdir, config)
    jobs = _jobs(snakemake(workdir, "--dry-run").stdout)
    assert jobs == ["lattice_sums", "plot_lattice_sums", "validate_lattice_sums",
                    "validation_summary"]


def test_restyling_a_figure_recomputes_no_data(workdir):
    snakemake(workdir)
    plotting = workdir / "spamcore" / "plotting.py"
    plotting.write_text(plotting.read_text() + "\n# restyled\n")
    assert _jobs(snakemake(workdir, "--dry-run").stdout) == ["plot_lattice_sums"]


BAD_CONFIGS = {
    "unknown lattice": (("lattice_sums", "lattices"), ["square", "kagome"],
                        "lattice_sums.lattices.1"),
    "unknown kernel": (("lattice_sums", "kernels"), ["gauss"], "lattice_sums.kernels.0"),
    "h <= 0": (("lattice_sums", "h", "min"), 0.0, "lattice_sums.h.min"),
    "h not a number": (("lattice_sums", "h", "max"), "five", "lattice_sums.h.max"),
    "empty grid": (("lattice_sums", "h", "count"), 0, "lattice_sums.h.count"),
    "no lattices": (("lattice_sums", "lattices"), [], "lattice_sums.lattices"),
    "reversed grid": (("lattice_sums", "h", "min"), 6.0, "lattice_sums.h"),
    "misspelled key": (("lattice_sums", "hh"), 3, "lattice_sums"),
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
    result = snakemake(workdir, "--dry-run", check=False)
    assert result.returncode != 0
    lines = [ln for ln in (result.stdout + result.stderr).splitlines() if "config error" in ln]
    assert lines, result.stderr
    assert f"'{named}'" in lines[0]
    assert not (workdir / "results").exists()


def test_browsable_report(tiny_run):
    snakemake(tiny_run, "--report", "results/report.html")
    html = (tiny_run / "results/report.html").read_text()
    for figure in FIGURES:
        assert f"{figure}.png" in html and f"{figure}.html" in html
