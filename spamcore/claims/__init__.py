"""The paper's claims (and our own checks) tested against the studies' data: one module per
figure group.  A claim function takes the figure's Datasets (and the config's settings it
needs) and returns a list of `Claim`; tolerances are fixed in the modules, from the paper's
wording, and never tuned to make a claim pass.

A `Claim` records the statement in words, what was expected, what was measured, the
tolerance and the outcome: passed True / False, or None when the data cannot decide it
(`status` "not evaluated", e.g. the h grid misses the paper's h).
"""

from dataclasses import dataclass, field

import numpy as np

PASS, FAIL, NOT_EVALUATED = "pass", "fail", "not evaluated"


@dataclass(frozen=True, kw_only=True)
class Claim:
    """One checked statement."""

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


def not_evaluated(*, id, claim, expected, tolerance, why):
    """A claim the data cannot decide (e.g. the h grid does not reach the paper's h)."""
    return Claim(id=id, claim=claim, expected=expected, measured=why, tolerance=tolerance,
                 passed=None)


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
