"""fig18: the last run's jobs against time, on their cores, and each rule's total."""

import matplotlib.pyplot as plt
import numpy as np

from spamcore.report import style
from spamcore.studies import timeline

SHOWN_RULES = 11  # the slowest rules get their own colour; the rest share grey


def _rule_colours(totals):
    """{rule: colour}: tab colours for the slowest rules, grey for the others."""
    palette = plt.cm.tab20(np.linspace(0.0, 1.0, 20))[::2]
    slow = [rule for rule, _ in totals[:SHOWN_RULES - 1]]
    return {rule: (palette[k % len(palette)] if rule in slow else (0.7, 0.7, 0.7, 1.0))
            for k, (rule, _) in enumerate(totals)}


def fig18_study_timeline(data):
    """Bars (start, duration) per job on its core, coloured by rule; beside them, each rule's
    total wall time (horizontal bars, the slowest at the top)."""
    ds = data["study_timeline"]
    rules = ds.rule.values.astype(str)
    totals = [(row["rule"], row["seconds"]) for row in timeline.rule_totals(ds)]
    colours = _rule_colours(totals)
    fig, (ax, bars) = style.subplots(1, 2, 3.4, width_ratios=(2.2, 1.0))
    for start, duration, core, threads, rule in zip(ds.start.values, ds.duration.values,
                                                    ds.core.values, ds.threads.values, rules,
                                                    strict=True):
        ax.broken_barh([(start, duration)], (core - 0.4, threads - 0.2),
                       facecolors=colours[rule], edgecolor="k", linewidth=0.2)
    cores = int(max(ds.attrs["cores"], ds.core.max() + 1))
    ax.set_yticks(range(cores), [f"core {c + 1}" for c in range(cores)])
    ax.set_ylim(cores - 0.5, -0.5)
    ax.set_xlim(0.0, ds.attrs["wall_time"])
    ax.set_xlabel("wall-clock time since the run's first job  [s]")
    ax.set_title(f"{ds.sizes['job']} jobs, {ds.attrs['wall_time'] / 60:.1f} min wall, "
                 f"{ds.attrs['job_time'] / 60:.1f} job-min", fontsize=8)
    names = [r for r, _ in totals]
    bars.barh(range(len(names)), [t for _, t in totals],
              color=[colours[r] for r in names])
    bars.set_yticks(range(len(names)), names, fontsize=6.5)
    bars.set_ylim(len(names) - 0.5, -0.5)
    bars.set_xscale("log")
    bars.set_xlabel("rule's total  [s]")
    return fig
