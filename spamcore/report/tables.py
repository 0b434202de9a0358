"""Validation reports: each claim, what was expected, what was measured, pass or fail.

A report is a JSON document {"figure", "claims": [...], "provenance"}; each claim has `id`,
`claim` (in words), `expected`, `measured`, `tolerance`, `status` ("pass", "fail" or "not
evaluated" when the data cannot decide it) and `passed` (true, false or null).  From the
reports: one Markdown table of every claim (`summary_markdown`), HTML tables for the
browsable report, figure captions that list a figure's entries (`Caption`) and the report's
landing page, the outcome per figure (`Outcome`).
"""

import json
from html import escape

from spamcore.claims import FAIL, LITERATURE, NOT_EVALUATED, OURS, PAPER, PASS, SOURCES
from spamcore.io import atomic_write_text
from spamcore.provenance import plain

HEADER = ("figure", "id", "source", "claim", "expected", "measured", "tolerance", "status")
STATUSES = (PASS, FAIL, NOT_EVALUATED)
PROVENANCE_KEYS = ("spamcore_version", "git_commit", "git_dirty")
# what a status means for each source: a claim of the paper or the literature is held or
# refuted, a check of ours passes or fails; either may be undecided
OUTCOME_WORDS = {PAPER: ("held", "refuted", "not evaluated"),
                 LITERATURE: ("held", "refuted", "not evaluated"),
                 OURS: ("passed", "failed", "undecided")}
SOURCE_WORDS = {PAPER: "the paper's claims", LITERATURE: "the literature's claims",
                OURS: "our checks"}


def claim_record(claim):
    """A Claim as a JSON-ready dict, with its status."""
    record = plain({"id": claim.id, "claim": claim.claim, "source": claim.source,
                    "reference": claim.reference, "expected": claim.expected,
                    "measured": claim.measured, "tolerance": claim.tolerance,
                    "passed": None if claim.passed is None else bool(claim.passed),
                    "details": claim.details})
    record["status"] = claim.status
    return record


def report(figure, claims, provenance):
    """The JSON-ready report of one figure."""
    return {"figure": figure, "claims": [claim_record(c) for c in claims],
            "provenance": plain(provenance)}


def write_report(path, figure, claims, provenance):
    """Write a figure's report as JSON (atomically)."""
    atomic_write_text(path, json.dumps(report(figure, claims, provenance), indent=2) + "\n")


def read_reports(paths):
    """The reports of the JSON files that exist, in order."""
    out = []
    for path in paths:
        try:
            with open(path) as f:
                out.append(json.load(f))
        except FileNotFoundError:
            continue
    return out


def _cell(value):
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, dict):
        return "; ".join(f"{k}: {_cell(v)}" for k, v in value.items())
    if isinstance(value, list):
        if all(isinstance(v, list) and len(v) == 2 for v in value):  # intervals
            return ", ".join(f"{_cell(a)}–{_cell(b)}" for a, b in value) or "none"
        return ", ".join(_cell(v) for v in value)
    return str(value)


def measured_text(claim):
    """The measured value, with the explanation of a disagreement where the claim has one."""
    why = claim.get("details", {}).get("why")
    shown = why and why != claim["measured"]
    return _cell(claim["measured"]) + (f" — why: {why}" if shown else "")


def source_text(claim):
    """'paper', 'literature: Dehnen & Aly (2012), …' or 'ours'."""
    cited = claim["source"] == LITERATURE and claim.get("reference")
    return claim["source"] + (f": {claim['reference']}" if cited else "")


def rows(reports):
    """Table rows (figure, id, source, claim, expected, measured, tolerance, status)."""
    return [(r["figure"], c["id"], source_text(c), c["claim"], c["expected"], measured_text(c),
             c["tolerance"], c["status"]) for r in reports for c in r["claims"]]


def counts(claims):
    """{status: number of claims with it}."""
    return {s: sum(c["status"] == s for c in claims) for s in STATUSES}


def source_counts(claims):
    """'the paper's claims: 20 held, 8 refuted, 0 not evaluated; …': every source's
    claims counted apart, in the words of `OUTCOME_WORDS`."""
    parts = []
    for source in SOURCES:
        n = counts([c for c in claims if c["source"] == source])
        words = ", ".join(f"{n[st]} {w}" for st, w in zip(STATUSES, OUTCOME_WORDS[source],
                                                          strict=True))
        parts.append(f"{SOURCE_WORDS[source]}: {words}")
    return "; ".join(parts)


def markdown_table(reports):
    """All claims of all reports as one Markdown table, with a pass/fail count."""
    table = rows(reports)
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(str(v).replace("|", "\\|") for v in row) + " |" for row in table]
    claims = [c for r in reports for c in r["claims"]]
    n = counts(claims)
    return ("\n".join(lines) + "\n\n" + ", ".join(f"{k} {s}" for s, k in n.items()) + " ("
            + source_counts(claims) + ")\n", n)


def provenance_lines(reports):
    """The provenance of the reports, listed once (distinct values only)."""
    return [f"- {key}: " + ", ".join(sorted({str(r["provenance"].get(key)) for r in reports}))
            for key in PROVENANCE_KEYS]


def summary_markdown(reports):
    """validation.md: every claim of every report in one table, the provenance listed once;
    and the counts of each status."""
    table, n = markdown_table(reports)
    text = "\n".join(
        ["# Validation of the paper's claims", "",
         "Each row is one claim tested against this run's data: of the paper (Hoover & Hoover "
         "2005), of the literature as its authors state it (the work named), or a check of "
         "ours. Per-figure details (with the measured numbers in full) are in the JSON files "
         "beside this one.", "", table, "## Provenance", "",
         *provenance_lines(reports), ""])
    return text, n


def claim_line(claim):
    """One claim in words: its status, statement, what was measured, what was expected and
    the tolerance, and why, where its record says."""
    why = claim.get("details", {}).get("why")
    return (f"**{claim['status']}** ({source_text(claim)}) — {claim['claim']}: measured "
            f"{_cell(claim['measured'])}; expected {claim['expected']} ({claim['tolerance']})"
            + (f". **Why**: {why}" if why else ""))


def glance_table(reports):
    """Markdown rows: per figure, its claims passed, failed and not evaluated; then all."""
    lines = ["| figure | " + " | ".join(STATUSES) + " |", "|---|" + "---:|" * len(STATUSES)]
    for r in reports:
        n = counts(r["claims"])
        lines.append(f"| [{r['figure']}](#{r['figure'].lower()}) | "
                     + " | ".join(str(n[st]) for st in STATUSES) + " |")
    total = counts([c for r in reports for c in r["claims"]])
    lines.append("| **all** | " + " | ".join(f"**{total[st]}**" for st in STATUSES) + " |")
    return lines


def findings_markdown(reports):
    """findings.md: what this run found, per figure — the counts at a glance, then every
    claim with its numbers and, where a claim fails or cannot decide, why."""
    claims = [c for r in reports for c in r["claims"]]
    lines = ["# Findings of this run", "",
             "Generated from this run's validation reports (`results/reports/<figure>.json`), so "
             "every number below is this run's. Each claim names its source: the paper (Hoover "
             "& Hoover 2005), the literature as its authors state it (the work cited), or a "
             "check of ours; a claim the data cannot decide is *not evaluated*, with the "
             "reason.", "", "## At a glance", "", *glance_table(reports), "",
             "By source: " + source_counts(claims) + ".", ""]
    for r in reports:
        lines += [f"## {r['figure']}", "", *(f"- {claim_line(c)}" for c in r["claims"]), ""]
    lines += ["## Provenance", "", *provenance_lines(reports), ""]
    return "\n".join(lines)


def html_table(reports, title):
    """The claims of reports as a standalone HTML page (for the Snakemake report)."""
    head = "".join(f"<th>{escape(h)}</th>" for h in HEADER)
    body = "".join(
        f'<tr class="{row[-1].replace(" ", "-")}">'
        + "".join(f"<td>{escape(str(v))}</td>" for v in row)
        + "</tr>"
        for row in rows(reports)
    )
    style = (
        "body{font-family:sans-serif;font-size:13px}table{border-collapse:collapse}"
        "td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top}"
        ".pass td:last-child{background:#d8f5d0}.fail td:last-child{background:#f8d0d0}"
        ".not-evaluated td:last-child{background:#eee}"
    )
    return (
        f'<!doctype html><html><head><meta charset="utf-8"><title>{escape(title)}</title>'
        f"<style>{style}</style></head><body><h3>{escape(title)}</h3>"
        f"<table><tr>{head}</tr>{body}</table></body></html>\n"
    )


def rst_text(text, limit=400):
    """One line of plain text, shortened to `limit` characters, safe inside reStructuredText."""
    text = " ".join(str(text).split())
    if len(text) > limit:
        text = text[:limit - 1] + "…"
    for char in "\\*`_|[]":
        text = text.replace(char, "\\" + char)
    return text


class Caption:
    """The caption of a figure in the Snakemake report: its text and the validation entries
    of its report JSON files, read when the caption is rendered (`snakemake --report`, after
    the run), not when the job runs; as a rule parameter the object is no rerun trigger."""

    def __init__(self, text, *paths):
        self.text = text
        self.paths = [str(p) for p in paths]

    def __repr__(self):
        return f"Caption({', '.join(map(repr, self.paths))})"

    def claims(self):
        """The claims of every report JSON that exists."""
        return [c for r in read_reports(self.paths) for c in r["claims"]]

    def entries(self):
        """The entries as a reStructuredText list: status, claim, measured, expected."""
        claims = self.claims()
        if not claims:
            return "No validation entry checks this figure."
        lines = [f"**Validation**: {counts(claims)[PASS]} of {len(claims)} claims pass "
                 f"({rst_text(', '.join(self.paths))}).", ""]
        lines += [f"- **{c['status']}** ({rst_text(c['source'])}) — "
                  f"{rst_text(c['claim'], 200)}: measured {rst_text(measured_text(c))}; "
                  f"expected {rst_text(c['expected'], 200)} ({rst_text(c['tolerance'], 100)})"
                  for c in claims]
        return "\n".join(lines) + "\n"

    def rst(self):
        """The caption's text, then its validation entries."""
        return f"{self.text}\n\n{self.entries()}"


class Outcome:
    """The study's outcome for the report's landing page: per figure, how many claims pass,
    fail and are not evaluated, each row linked to the figure (or, for a report without
    one, to its validation table).  Read when the report is rendered.

    reports: [(name, report JSON path, link target)], the targets being file names of the
    report's results (its reStructuredText link targets)."""

    def __init__(self, reports):
        self.reports = [tuple(r) for r in reports]

    def __repr__(self):
        return f"Outcome({len(self.reports)} reports)"

    def rst(self):
        """A reStructuredText table: figure (linked), pass, fail, not evaluated."""
        found = {r["figure"]: r for r in read_reports(path for _, path, _ in self.reports)}
        rows = []
        for name, _, target in self.reports:
            if name in found:
                n = counts(found[name]["claims"])
                rows.append([f"`{target}`_", *(str(n[s]) for s in STATUSES)])
        if not rows:
            return "No validation report has been made yet."
        everything = [c for r in found.values() for c in r["claims"]]
        total = counts(everything)
        rows.append(["**all**", *(f"**{total[s]}**" for s in STATUSES)])
        header = ["figure", *STATUSES]
        widths = [max(len(r[k]) for r in [header, *rows]) for k in range(len(header))]
        rule = "  ".join("=" * w for w in widths)
        lines = [rule, "  ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)), rule]
        lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
        return "\n".join([*lines, rule, "", rst_text(f"By source: {source_counts(everything)}.",
                                                    600)]) + "\n"
