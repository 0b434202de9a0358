"""The paper's claims, the literature's and our own checks, tested against the studies'
data: one module per figure group.  A claim function takes the figure's Datasets (and the
config's settings it needs) and returns a list of `Claim`; tolerances are fixed in the
modules, from the wording of the claim's source, and never tuned to make a claim pass.

A `Claim` records the statement in words, its source — `paper` (Hoover & Hoover 2005),
`literature` (another work, named in `reference`, with its statement as its authors make
it) or `ours` (a check of this study's) — what was expected, what was measured, the
tolerance and the outcome: passed True / False, or None when the data cannot decide it
(`status` "not evaluated"), in which case `details["why"]` says why (the h grid misses the
paper's h, an energy error too large, a run too short for the effect).
"""

from dataclasses import dataclass, field

import numpy as np

PASS, FAIL, NOT_EVALUATED = "pass", "fail", "not evaluated"
PAPER, LITERATURE, OURS = "paper", "literature", "ours"
SOURCES = {PAPER: "Wm. G. Hoover and C. G. Hoover (2005), the paper this study reproduces",
           LITERATURE: "a work the claim names, as its authors state it",
           OURS: "a check of this study's"}
PAPER_REFERENCE = "Hoover & Hoover (2005)"
DEHNEN_ALY = "Dehnen & Aly (2012), MNRAS 425, 1068"
WENDLAND = "Wendland (1995), Adv. Comput. Math. 4, 389"
SWEGLE = "Swegle, Hicks & Attaway (1995), J. Comput. Phys. 116, 123"


@dataclass(frozen=True, kw_only=True)
class Claim:
    """One checked statement, with its source (`SOURCES`) and, for the literature's, the
    work it cites; a claim that cannot decide (passed None) says why in details["why"]."""

    id: str
    claim: str
    source: str
    expected: str
    measured: object
    tolerance: str
    passed: bool | None
    reference: str = ""
    details: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.source not in SOURCES:
            raise ValueError(f"claim {self.id}: source must be one of {list(SOURCES)}, "
                             f"got {self.source!r}")
        if self.source == LITERATURE and not self.reference:
            raise ValueError(f"claim {self.id}: a literature claim names its reference")
        if self.source == PAPER and not self.reference:
            object.__setattr__(self, "reference", PAPER_REFERENCE)
        if self.passed is None and not self.details.get("why"):
            raise ValueError(f"claim {self.id}: a claim that cannot decide says why")

    @property
    def status(self):
        """pass / fail / not evaluated."""
        return NOT_EVALUATED if self.passed is None else (PASS if self.passed else FAIL)


def not_evaluated(*, id, claim, source, expected, tolerance, why, reference=""):
    """A claim the data cannot decide (e.g. the h grid does not reach the paper's h)."""
    return Claim(id=id, claim=claim, source=source, expected=expected, measured=why,
                 tolerance=tolerance, passed=None, reference=reference,
                 details={"why": why})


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


def ranges(x, mask):
    """'2–2.5, 4' of the x values where mask holds (runs of consecutive grid points), or
    'none': an interval list in words, for the explanations of claims."""
    runs = intervals(x, mask)
    return ", ".join(f"{a:g}" if a == b else f"{a:g}–{b:g}" for a, b in runs) or "none"


def listed(words):
    """'a, b and c': names in a sentence."""
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]
