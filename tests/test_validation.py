"""Validation plumbing: orders, intervals, and failing claims reported as failing."""

import json

import numpy as np

from spamcore import lattice_sums, paper_claims, validation


def test_order_mask_and_intervals():
    x = np.arange(6.0)
    values = {"a": np.array([3, 3, 3, 0, 3, 3]), "b": np.array([1, 1, 1, 1, 1, 4])}
    mask = validation.order_mask(values, ("a", "b"))
    assert mask.tolist() == [True, True, True, False, True, False]
    assert validation.intervals(x, mask) == [[0.0, 2.0], [4.0, 4.0]]
    assert validation.intervals(x, ~mask) == [[3.0, 3.0], [5.0, 5.0]]


def _dataset():
    return lattice_sums.sweep(["lucy", "smooth"], ["square", "triangular", "hexagonal"],
                              np.linspace(2, 5, 31))


def test_every_claim_has_the_report_fields():
    ds = _dataset()
    for figure, check in paper_claims.FIGURES.items():
        report = validation.report(figure, check(ds), {"spamcore_version": "x"})
        json.dumps(report)  # serialisable
        assert report["claims"]
        for c in report["claims"]:
            assert {"claim", "expected", "measured", "tolerance", "passed", "status"} <= set(c)
            assert c["status"] in ("pass", "fail")


def test_a_wrong_order_is_reported_as_failing():
    ds = _dataset()
    swapped = ds.copy(deep=True)
    swapped["density"] = ds.density.copy(data=ds.density.values[:, ::-1, :])
    by_id = {c.id: c for c in paper_claims.fig1_density(swapped)}
    assert by_id["order_at_h2"].passed is False
    assert by_id["order_at_h2"].status == "fail"


def test_broken_symmetry_fails():
    ds = _dataset()
    ds["C44"] = ds.C44 + 1e-6
    by_id = {c.id: c for c in paper_claims.fig3_bulk_modulus(ds)}
    assert by_id["C44_vanishes"].passed is False


def test_missing_h_is_not_evaluated_rather_than_passed():
    ds = lattice_sums.sweep(["lucy"], ["square", "triangular", "hexagonal"], [3.5, 4.0])
    by_id = {c.id: c for c in paper_claims.fig1_density(ds)}
    assert by_id["order_at_h2"].passed is None
    assert by_id["order_at_h2"].status == "not evaluated"


def test_markdown_table_counts():
    ds = _dataset()
    reports = [validation.report(f, check(ds), {}) for f, check in paper_claims.FIGURES.items()]
    text, counts = validation.markdown_table(reports)
    assert sum(counts.values()) == sum(len(r["claims"]) for r in reports)
    assert text.count("\n| fig") == sum(counts.values())


def test_the_explanation_of_a_disagreement_is_in_the_table():
    claim = validation.Claim("x", "methods agree", "same", {"LD": "unstable"}, "tol", False,
                             {"why": "soft shear"})
    text, counts = validation.markdown_table([validation.report("fig7", [claim], {})])
    assert "why: soft shear" in text and counts["fail"] == 1


def test_caption_entries_read_the_report_when_rendered(tmp_path):
    from docutils.core import publish_parts

    path = tmp_path / "fig.json"
    entries = validation.CaptionEntries(path)
    assert entries.rst() == "No validation entry checks this figure."
    claims = [validation.Claim("a", "ρ_i *ordered* | sq_", "x > y", {"h=2": 1.5, "why": "`x`"},
                               "exact", True),
              validation.Claim("b", "second", "3", 2.0, "10 %", False)]
    validation.write_report(path, "fig", claims, {})
    text = entries.rst()
    assert "1 of 2 claims pass" in text
    assert "**pass**" in text and "**fail**" in text and "h=2: 1.5" in text
    html = publish_parts(text, writer="html", settings_overrides={"halt_level": 2})["body"]
    assert "<strong>pass</strong> — ρ_i *ordered* | sq_: measured h=2: 1.5" in html
    assert repr(entries) == f"CaptionEntries({str(path)!r})"
