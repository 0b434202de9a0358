"""Validation reports: each claim of the paper, what was expected, what was measured.

A report is a JSON document {"figure", "claims": [...], "provenance"}; each claim has
`id`, `claim` (in words), `expected`, `measured`, `tolerance`, `status` ("pass", "fail" or
"not evaluated" when the data cannot decide it, e.g. the h grid misses the paper's h) and
`passed` (true, false or null).
"""

import json
from dataclasses import asdict, dataclass, field

import numpy as np

from spamcore.io import atomic_write_text

PASS, FAIL, NOT_EVALUATED = "pass", "fail", "not evaluated"


@dataclass
class Claim:
    """One checked statement of the paper."""

    id: str
    claim: str
    expected: str
    measured: object
    tolerance: str
    passed: bool | None
    details: dict = field(default_factory=dict)

    @property
    def status(self):
        """pass / fail / not evaluated."""
        return NOT_EVALUATED if self.passed is None else (PASS if self.passed else FAIL)

    def to_dict(self):
        d = asdict(self)
        d["passed"] = None if self.passed is None else bool(self.passed)
        d["status"] = self.status
        return _jsonable(d)


def not_evaluated(id, claim, expected, tolerance, why):
    """A claim the data cannot decide (e.g. the h grid does not reach the paper's h)."""
    return Claim(id, claim, expected, why, tolerance, None)


def _jsonable(value):
    """Nested dicts/lists with NumPy scalars and arrays turned into plain Python."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def order_mask(values, order):
    """Boolean array: values[order[0]] > values[order[1]] > … holds elementwise."""
    mask = np.ones_like(np.asarray(values[order[0]]), dtype=bool)
    for hi, lo in zip(order[:-1], order[1:], strict=True):
        mask &= np.asarray(values[hi]) > np.asarray(values[lo])
    return mask


def intervals(x, mask):
    """Maximal runs of consecutive grid points where mask holds, as [[x_start, x_end], …]."""
    runs, start = [], None
    for k, m in enumerate(mask):
        if m and start is None:
            start = k
        if not m and start is not None:
            runs.append([float(x[start]), float(x[k - 1])])
            start = None
    if start is not None:
        runs.append([float(x[start]), float(x[len(mask) - 1])])
    return runs


def report(figure, claims, provenance):
    """The JSON-ready report of one figure."""
    return {
        "figure": figure,
        "claims": [c.to_dict() for c in claims],
        "provenance": _jsonable(provenance),
    }


def write_report(path, figure, claims, provenance):
    """Write a figure's report as JSON (atomically)."""
    atomic_write_text(path, json.dumps(report(figure, claims, provenance), indent=2) + "\n")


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


def _measured(claim):
    """The measured value, with the explanation of a disagreement where the claim has one."""
    why = claim.get("details", {}).get("why")
    return _cell(claim["measured"]) + (f" — why: {why}" if why else "")


def rows(reports):
    """Table rows (figure, id, claim, expected, measured, tolerance, status) of reports."""
    return [
        (r["figure"], c["id"], c["claim"], c["expected"], _measured(c), c["tolerance"],
         c["status"])
        for r in reports
        for c in r["claims"]
    ]


HEADER = ("figure", "id", "claim", "expected", "measured", "tolerance", "status")


def markdown_table(reports):
    """All claims of all reports as one Markdown table, with a pass/fail count."""
    table = rows(reports)
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(str(v).replace("|", "\\|") for v in row) + " |" for row in table]
    counts = {s: sum(row[-1] == s for row in table) for s in (PASS, FAIL, NOT_EVALUATED)}
    summary = ", ".join(f"{n} {s}" for s, n in counts.items())
    return "\n".join(lines) + f"\n\n{summary}\n", counts


def html_table(reports, title):
    """The claims of reports as a standalone HTML page (for the Snakemake report)."""
    from html import escape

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


def _rst(text, limit=400):
    """One line of plain text, shortened to `limit` characters, safe inside reStructuredText."""
    text = " ".join(str(text).split())
    if len(text) > limit:
        text = text[:limit - 1] + "…"
    for char in "\\*`_|[]":
        text = text.replace(char, "\\" + char)
    return text


class CaptionEntries:
    """The validation entries of a figure, for its caption in the Snakemake report.

    The report JSON is read when the caption is rendered (`snakemake --report`, after the
    run), not when the job runs; as a rule parameter the object is no rerun trigger.
    """

    def __init__(self, *paths):
        self.paths = [str(p) for p in paths]

    def __repr__(self):
        return f"CaptionEntries({', '.join(map(repr, self.paths))})"

    def claims(self):
        """The claims of every report JSON that exists."""
        out = []
        for path in self.paths:
            try:
                with open(path) as f:
                    out += json.load(f)["claims"]
            except FileNotFoundError:
                continue
        return out

    def rst(self):
        """The entries as a reStructuredText list: status, claim, measured, expected."""
        claims = self.claims()
        if not claims:
            return "No validation entry checks this figure."
        passed = sum(c["status"] == PASS for c in claims)
        lines = [f"**Validation**: {passed} of {len(claims)} claims pass "
                 f"({_rst(', '.join(self.paths))}).", ""]
        lines += [f"- **{c['status']}** — {_rst(c['claim'], 200)}: measured "
                  f"{_rst(_measured(c))}; expected {_rst(c['expected'], 200)} "
                  f"({_rst(c['tolerance'], 100)})" for c in claims]
        return "\n".join(lines) + "\n"
