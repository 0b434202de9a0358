"""Where the study's time goes: the last run's jobs against time, from Snakemake's benchmarks.

Every job writes a Snakemake benchmark, logs/benchmarks/<rule>.tsv or
logs/benchmarks/<rule>/<job>.tsv, when it ends: its wall time `s`, `cpu_time`, `max_rss`, ….
A job's end is the file's modification time and its start that minus `s`.  The last run is
the latest job and every job before it back to the first gap of more than `gap` seconds in
which no job ran (a Snakemake run keeps a job running until it ends).  Each job is drawn on
a core: the lowest-numbered core free at its start, or the lowest run of t free cores for a
job the workflow gave t threads (`read_benchmarks`' `threads`).  The file's CPU time cannot
tell those: Snakemake samples a job every 0.5 s for its first 15 s and then every 30 s, so a
job of two threads and 40 s shows the CPU time of 15 s on each.
"""

import csv
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from spamcore import io

GAP = 60.0  # s without a running job that separate two runs
ATTRIBUTES = {
    "rule": ("the job's rule", "1"),
    "start": ("the job's start, from the run's first start", "s"),
    "duration": ("the job's wall time", "s"),
    "cpu_time": ("the job's CPU time (every thread) as Snakemake sampled it: every 0.5 s for "
                 "15 s, then every 30 s, so up to 30 s short", "s"),
    "max_rss": ("the job's largest resident memory", "MB"),
    "core": ("the first core the job ran on", "1"),
    "threads": ("threads the workflow gave the job (its rule's threads, at most --cores)", "1"),
}


@dataclass(frozen=True)
class Job:
    """One job of a run: its benchmark's name (the path below logs/benchmarks without .tsv),
    rule, end time (epoch s), wall and CPU time (s), memory (MB) and threads."""

    name: str
    rule: str
    end: float
    duration: float
    cpu_time: float
    max_rss: float
    threads: int = 1

    @property
    def start(self):
        return self.end - self.duration


def read_benchmark(path, root, threads=None):
    """The Job of one benchmark file below `root`; threads: {name: threads} of the jobs given
    more than one (the others ran on one)."""
    path = Path(path)
    name = path.relative_to(root).with_suffix("").as_posix()
    rule = name.split("/")[0]
    with open(path, newline="") as f:
        row = list(csv.DictReader(f, delimiter="\t"))[-1]  # a repeated benchmark: its last

    def number(key):
        value = row.get(key, "NA")
        return 0.0 if value in ("NA", "", "-") else float(value)

    return Job(name=name, rule=rule, end=os.path.getmtime(path), duration=number("s"),
               cpu_time=number("cpu_time"), max_rss=number("max_rss"),
               threads=int((threads or {}).get(name, 1)))


def read_benchmarks(root, threads=None):
    """Every Job of the benchmark files below `root`, by end time (threads: as
    `read_benchmark`)."""
    root = Path(root)
    return sorted((read_benchmark(p, root, threads) for p in root.rglob("*.tsv")),
                  key=lambda j: j.end)


def last_run(jobs, gap=GAP):
    """The jobs of the last run: back from the latest end to the first idle gap > `gap` s."""
    chosen, earliest = [], np.inf
    for job in sorted(jobs, key=lambda j: j.end, reverse=True):
        if chosen and job.end < earliest - gap:
            break
        chosen.append(job)
        earliest = min(earliest, job.start)
    return sorted(chosen, key=lambda j: (j.start, j.name))


def assign_cores(jobs, cores):
    """First core of each job (in start order): the lowest run of `threads` cores free at
    its start; more cores than `cores` only where the files say more jobs overlapped."""
    free_at = [-np.inf] * cores
    first = []
    for job in jobs:
        need = min(job.threads, cores)
        free = [c for c in range(len(free_at)) if free_at[c] <= job.start + 1e-6]
        runs = [c for c in free if all(c + k in free for k in range(need))]
        core = runs[0] if runs else len(free_at)
        free_at.extend([-np.inf] * (core + need - len(free_at)))
        for k in range(need):
            free_at[core + k] = job.end
        first.append(core)
    return first


def timeline(jobs, cores):
    """Dataset over `job` of one run's jobs (see ATTRIBUTES), times from its first start."""
    t0 = min(j.start for j in jobs)
    ds = xr.Dataset(
        {"rule": ("job", [j.rule for j in jobs]),
         "start": ("job", [j.start - t0 for j in jobs]),
         "duration": ("job", [j.duration for j in jobs]),
         "cpu_time": ("job", [j.cpu_time for j in jobs]),
         "max_rss": ("job", [j.max_rss for j in jobs]),
         "core": ("job", np.asarray(assign_cores(jobs, cores), dtype=np.int64)),
         "threads": ("job", np.asarray([j.threads for j in jobs], dtype=np.int64))},
        coords={"job": [j.name for j in jobs]})
    io.describe(ds, ATTRIBUTES)
    ds.attrs.update(cores=int(cores), wall_time=float(max(j.end for j in jobs) - t0),
                    job_time=float(sum(j.duration for j in jobs)), idle_gap=GAP)
    return ds


def rule_totals(ds):
    """Rows (rule, jobs, seconds, cpu_seconds, longest_job_seconds, share) per rule, the
    slowest first; share: the rule's fraction of all jobs' wall time."""
    total = float(ds.duration.sum())
    rows = []
    for rule in sorted(set(ds.rule.values.tolist())):
        of_rule = ds.duration.where(ds.rule == rule, drop=True)
        cpu = ds.cpu_time.where(ds.rule == rule, drop=True)
        rows.append({"rule": rule, "jobs": int(of_rule.size),
                     "seconds": round(float(of_rule.sum()), 2),
                     "cpu_seconds": round(float(cpu.sum()), 2),
                     "longest_job_seconds": round(float(of_rule.max()), 2),
                     "share": round(float(of_rule.sum()) / total, 4) if total else 0.0})
    return sorted(rows, key=lambda r: -r["seconds"])


def write_rule_totals(rows, path):
    """results/benchmarks/study.csv: `rule_totals` as CSV, written atomically."""
    columns = ("rule", "jobs", "seconds", "cpu_seconds", "longest_job_seconds", "share")
    lines = [",".join(columns)] + [",".join(str(r[c]) for c in columns) for r in rows]
    io.atomic_write_text(path, "\n".join(lines) + "\n")
