"""Optional sections are optional: for every section that config/README.md calls optional,
the tiny config without it starts with no traceback, leaves out exactly the figures that need
it, and names them in the start-up log, or, where another section given needs it, is refused
naming both; the tiny config without any of them runs."""

import copy
import re

import pytest
from conftest import ROOT, TINY_CONFIG, copy_workflow, snakemake, write_config

from spamcore import config
from spamcore.report.figures import check_needs, figures, left_out

pytestmark = pytest.mark.workflow
SCHEMA = config.read_yaml(ROOT / "config/schema.yaml")


def optional_sections():
    """The keys config/README.md marks *optional*: its section headings and table rows."""
    text = (ROOT / "config/README.md").read_text()
    headings = re.findall(r"^## `([\w.]+)` — .*\*optional\*", text, re.M)
    rows = re.findall(r"^\| `([\w.]+)` \|[^|\n]*\*optional\*", text, re.M)
    return headings + rows


def without(raw, key):
    """raw without the dotted key."""
    out = copy.deepcopy(raw)
    *parents, last = key.split(".")
    node = out
    for part in parents:
        node = node[part]
    del node[last]
    return out


def test_config_readme_marks_the_optional_sections():
    assert set(optional_sections()) == {
        "energy_conservation", "timestep_stability", "accuracy_vs_cost",
        "lattice_sum_convergence", "free_surfaces", "kernel_transforms", "pressure_stability",
        "pairing_md", "stability_map.md", "pairing_md.drop_a_grad", "liquid_surface"}


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return copy_workflow(tmp_path_factory.mktemp("optional"))


@pytest.mark.parametrize("key", optional_sections())
def test_the_tiny_config_without_an_optional_section_starts_and_says_what_it_leaves_out(
        work, key):
    raw = without(TINY_CONFIG, key)
    write_config(work, raw)
    result = snakemake(work, "--dry-run", check=False)
    assert "Traceback" not in result.stderr + result.stdout
    study = config.study(raw, SCHEMA)
    try:
        check_needs(study)
    except config.ConfigError as err:  # a section given needs this one: both are named
        assert result.returncode != 0 and str(err) in result.stderr
        assert f"needs the {key} section" in str(err)
        return
    assert result.returncode == 0, result.stderr[-2000:]
    notes = left_out(study)
    assert notes, key  # every optional section makes a figure, or a part of one
    for line in notes:
        assert f"not made: {line}" in result.stderr
    full = figures(config.study(TINY_CONFIG, SCHEMA))
    for name in set(full) - set(figures(study)):
        assert f"results/figures/{name}.png" not in result.stdout
        assert any(line.startswith(f"{name}: left out") for line in notes), name


def test_the_tiny_config_without_every_optional_section_runs(tmp_path):
    raw = TINY_CONFIG
    for key in sorted(optional_sections(), key=lambda k: -k.count(".")):  # nested ones first
        raw = without(raw, key)
    work = copy_workflow(tmp_path)
    write_config(work, raw)
    result = snakemake(work)
    assert "Traceback" not in result.stderr
    made = {p.stem for p in (work / "results/figures").glob("*.png")}
    assert made == {name for name, f in figures(config.study(raw, SCHEMA)).items() if f.plot}
    assert (work / "results/reports/findings.md").is_file()
