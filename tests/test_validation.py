"""Validation plumbing: orders, intervals, failing claims reported as failing, the tables,
the captions and the landing page's outcome."""

import json

import numpy as np
import pytest
import xarray as xr

from spamcore.claims import Claim, intervals, lattice_sums, md, order_mask
from spamcore.report import tables
from spamcore.theory import lattice_sums as sums

FIGURES = {name: getattr(lattice_sums, name)
           for name in ("fig1_density", "fig2_einstein", "fig3_bulk_modulus")}


def test_order_mask_and_intervals():
    x = np.arange(6.0)
    values = {"a": np.array([3, 3, 3, 0, 3, 3]), "b": np.array([1, 1, 1, 1, 1, 4])}
    mask = order_mask(values, ("a", "b"))
    assert mask.tolist() == [True, True, True, False, True, False]
    assert intervals(x, mask) == [[0.0, 2.0], [4.0, 4.0]]
    assert intervals(x, ~mask) == [[3.0, 3.0], [5.0, 5.0]]


def _data():
    return {"lattice_sums": sums.sweep(["lucy", "smooth"], ["square", "triangular", "hexagonal"],
                                       np.linspace(2, 5, 31))}


def test_every_claim_has_the_report_fields():
    data = _data()
    for figure, check in FIGURES.items():
        report = tables.report(figure, check(data), {"spamcore_version": "x"})
        json.dumps(report)  # serialisable
        assert report["claims"]
        for c in report["claims"]:
            assert {"claim", "source", "reference", "expected", "measured", "tolerance",
                    "passed", "status"} <= set(c)
            assert c["status"] in ("pass", "fail")


def test_a_claim_is_built_with_keywords_only():
    with pytest.raises(TypeError):
        Claim("x", "claim", "paper", "expected", 1.0, "tolerance", True)


def test_a_claim_names_its_source_and_one_that_cannot_decide_says_why():
    common = dict(id="x", claim="c", expected="e", measured=1.0, tolerance="t")
    with pytest.raises(ValueError, match="source must be one of"):
        Claim(**common, source="folklore", passed=True)
    with pytest.raises(ValueError, match="names its reference"):
        Claim(**common, source="literature", passed=True)
    with pytest.raises(ValueError, match="says why"):
        Claim(**common, source="ours", passed=None)
    assert Claim(**common, source="paper", passed=True).reference == "Hoover & Hoover (2005)"


def test_a_wrong_order_is_reported_as_failing():
    ds = _data()["lattice_sums"]
    swapped = ds.copy(deep=True)
    swapped["density"] = ds.density.copy(data=ds.density.values[:, ::-1, :])
    by_id = {c.id: c for c in lattice_sums.fig1_density({"lattice_sums": swapped})}
    assert by_id["order_at_h2"].passed is False
    assert by_id["order_at_h2"].status == "fail"


def test_broken_symmetry_fails():
    ds = _data()["lattice_sums"]
    ds["C44"] = ds.C44 + 1e-6
    by_id = {c.id: c for c in lattice_sums.fig3_bulk_modulus({"lattice_sums": ds})}
    assert by_id["C44_vanishes"].passed is False


def test_missing_h_is_not_evaluated_rather_than_passed():
    ds = sums.sweep(["lucy"], ["square", "triangular", "hexagonal"], [3.5, 4.0])
    by_id = {c.id: c for c in lattice_sums.fig1_density({"lattice_sums": ds})}
    assert by_id["order_at_h2"].passed is None
    assert by_id["order_at_h2"].status == "not evaluated"


def test_a_scene_stopped_once_melted_says_so_in_its_claims():
    time = np.linspace(0.0, 2.0, 41)
    ds = xr.Dataset({"energy_error": ("time", 1e-6 * time**2)}, coords={"time": time},
                    attrs={"steps_done": 40, "steps": 400, "integrator": "rk4", "dt": 0.05})
    assert md.steps_run(ds) == "40 of 400 steps, stopped once melted"
    claim = md.energy_claim("s", ds)
    assert "(rk4, dt = 0.05, 40 of 400 steps, stopped once melted)" in claim.claim
    assert claim.passed
    assert md.steps_run(ds.assign_attrs(steps_done=400)) == "400 steps"


def test_markdown_table_counts():
    data = _data()
    reports = [tables.report(f, check(data), {}) for f, check in FIGURES.items()]
    text, counts = tables.markdown_table(reports)
    assert sum(counts.values()) == sum(len(r["claims"]) for r in reports)
    assert text.count("\n| fig") == sum(counts.values())


def test_the_explanation_of_a_disagreement_is_in_the_table():
    claim = Claim(id="x", claim="methods agree", source="ours", expected="same",
                  measured={"LD": "unstable"},
                  tolerance="tol", passed=False, details={"why": "soft shear"})
    text, counts = tables.markdown_table([tables.report("fig7", [claim], {})])
    assert "why: soft shear" in text and counts["fail"] == 1


def test_captions_read_the_report_when_rendered(tmp_path):
    from docutils.core import publish_parts

    path = tmp_path / "fig.json"
    caption = tables.Caption("**Fig.** text", path)
    assert caption.rst() == "**Fig.** text\n\nNo validation entry checks this figure."
    claims = [Claim(id="a", claim="ρ_i *ordered* | sq_", source="paper", expected="x > y",
                    measured={"h=2": 1.5, "why": "`x`"}, tolerance="exact", passed=True),
              Claim(id="b", claim="second", source="ours", expected="3", measured=2.0,
                    tolerance="10 %", passed=False)]
    tables.write_report(path, "fig", claims, {})
    text = caption.rst()
    assert "1 of 2 claims pass" in text
    assert "**pass**" in text and "**fail**" in text and "h=2: 1.5" in text
    html = publish_parts(text, writer="html", settings_overrides={"halt_level": 2})["body"]
    assert "<strong>pass</strong> (paper) — ρ_i *ordered* | sq_: measured h=2: 1.5" in html
    assert repr(caption) == f"Caption({str(path)!r})"  # the same for every run: no trigger


def test_the_outcome_counts_claims_per_figure_and_links_each(tmp_path):
    from docutils.core import publish_parts

    claims = [Claim(id="a", claim="c", source="paper", expected="e", measured=1.0,
                    tolerance="t", passed=True),
              Claim(id="b", claim="c", source="ours", expected="e", measured=1.0,
                    tolerance="t", passed=None, details={"why": "the grid misses h"})]
    tables.write_report(tmp_path / "fig1.json", "fig1", claims, {})
    tables.write_report(tmp_path / "check.json", "check", claims[:1], {})
    outcome = tables.Outcome([("fig1", tmp_path / "fig1.json", "fig1.png"),
                              ("check", tmp_path / "check.json", "check.html"),
                              ("later", tmp_path / "missing.json", "later.png")])
    text = outcome.rst()
    lines = [ln.split() for ln in text.splitlines()]
    assert ["`fig1.png`_", "1", "0", "1"] in lines
    assert ["`check.html`_", "1", "0", "0"] in lines
    assert ["**all**", "**2**", "**0**", "**1**"] in lines
    links = "\n.. _fig1.png: #fig1\n.. _check.html: #check\n"
    html = publish_parts(text + links, writer="html",
                         settings_overrides={"halt_level": 2})["body"]
    assert 'href="#fig1"' in html and "<table" in html
