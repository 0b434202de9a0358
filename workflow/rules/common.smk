# Shared by the files of workflow/rules: the config as typed objects (spamcore.config), the
# figure registry (spamcore.report.figures), code inputs taken from the scripts' imports, paths.

import os
import re
import sys
from pathlib import Path
from types import SimpleNamespace

from spamcore import config as study_config
from spamcore import sources
from spamcore.report.figures import check_needs, figures, left_out
from spamcore.report.tables import Caption, Outcome
from spamcore.studies import estimates, stability

ROOT = Path(workflow.basedir)
CONFIG_FILE = "config/config.yaml"
SCHEMA = ROOT / "config/schema.yaml"


def refused(read):
    """read(); a ConfigError stops the run before any job starts, with its one line."""
    try:
        return read()
    except study_config.ConfigError as err:
        sys.exit(str(err))


# The study is built from the files as spamcore.config reads them (YAML 1.2, every file alike),
# not from Snakemake's `config`, which reads them as YAML 1.1 (0301 an octal 193): the config
# file, each --configfile overlay and the --config values, laid over it in that order.  Read
# before the `configfile:` directive, so that a bad config file is refused here, in one line,
# rather than by Snakemake's own reading.  Snakemake itself refuses an overlay that is no YAML
# mapping (with its own message, before this file runs).
RAW_CONFIG = refused(
    lambda: study_config.layered(
        None if workflow.config_settings.replace_workflow_config else CONFIG_FILE,
        workflow.config_settings.configfiles,
        workflow.config_settings.config,
    )
)


configfile: CONFIG_FILE


STUDY = refused(lambda: study_config.study(RAW_CONFIG, study_config.read_yaml(SCHEMA)))
refused(lambda: check_needs(STUDY))
# every job's time and memory, estimated before anything of the config's size is made
for line in refused(lambda: estimates.check(STUDY)):
    print(line, file=sys.stderr)
FIGURES = figures(STUDY)
PLOTTED = [name for name, f in FIGURES.items() if f.plot]
VALIDATED = [name for name, f in FIGURES.items() if f.claims]
MAP_POINTS = {p.name: p for p in stability.md_points(STUDY.stability_map)}
REPLICAS = STUDY.melting.replicas
for line in left_out(STUDY):
    print(f"not made: {line}", file=sys.stderr)


def code(script, *modules):
    """The code inputs of a script's jobs: the script and every spamcore source file it imports,
    directly or through other modules (with `modules`, which a generic script imports by
    name), relative to the working directory, so that a moved or re-cloned checkout with its
    results/ and .snakemake/ keeps its jobs."""
    path = ROOT / "workflow/scripts" / script
    files = [path, *sources.imported_files(path, ROOT / "spamcore", modules)]
    return [os.path.relpath(f) for f in files]


def alternatives(names):
    """Regex matching exactly one of names (for wildcard_constraints)."""
    return "|".join(re.escape(n) for n in names) or "(?!)"


def dataset_paths(names):
    return [f"results/data/{name}.nc" for name in names]


def report_json(name):
    return f"results/reports/{name}.json"


def log_path(name):
    return f"logs/{name}.log"


BENCHMARKS = "logs/benchmarks"


def benchmark_path(rule_name, job=None):
    """logs/benchmarks/<rule>.tsv, or <rule>/<job>.tsv for a rule of many jobs (the first
    component names the rule: fig18 reads it)."""
    if job is None:
        return f"{BENCHMARKS}/{rule_name}.tsv"
    return f"{BENCHMARKS}/{rule_name}/{job}.tsv"


def job_benchmark(job):
    """logs/benchmarks/<job>.tsv of a job named <rule>/<job> (SCENE_JOB, REPLICA_JOB)."""
    return benchmark_path(*job.split("/", 1))


def figure_caption(w):
    """Param of a plot job: its caption in the report, with its validation entries (read
    when the report is built; not a rerun trigger)."""
    figure = FIGURES[w.figure]
    return Caption(figure.caption, *([report_json(w.figure)] if figure.claims else []))


def outcome():
    """Param of the summary job: the report's landing page, claims per figure."""
    return Outcome(
        [
            (name, report_json(name), f"{name}.png" if f.plot else f"{name}.html")
            for name, f in FIGURES.items()
            if f.claims
        ]
    )


def replica_scene(w):
    """The config.Scene of a replica job."""
    return STUDY.replica(w.scene, (int(w.nx), int(w.ny)), int(w.seed))


def scene_threads(w):
    """Threads of an MD scene's job (more than one for a scene big enough to use them)."""
    return estimates.scene_threads(STUDY.scenes[w.scene])


def replica_threads(w):
    return estimates.scene_threads(replica_scene(w))


# a scene's and a replica's job, as their benchmarks name them
SCENE_JOB = "md_scene/{scene}"
REPLICA_JOB = "md_replica/{scene}/{nx}x{ny}_seed{seed}"


def job_threads():
    """{job: threads} of the jobs that get more than one thread (their rules' `threads:`
    functions, at most --cores, as Snakemake gives them), named as their benchmarks: fig18
    draws each on that many cores."""
    jobs = [(SCENE_JOB, scene_threads, {"scene": name}) for name in STUDY.scenes]
    for scene, cells, seed in replica_paths()[1]:
        nx, ny = cells.split("x")
        wildcards = {"scene": scene, "nx": nx, "ny": ny, "seed": seed}
        jobs.append((REPLICA_JOB, replica_threads, wildcards))
    threads = {}
    for job, threads_of, wildcards in jobs:
        given = min(threads_of(SimpleNamespace(**wildcards)), workflow.cores)
        if given > 1:
            threads[job.format(**wildcards)] = given
    return threads


def replica_paths():
    """Replica datasets of the melting-time table, and their (scene, cells, seed)."""
    keys = [
        (scene, f"{nx}x{ny}", seed)
        for scene in REPLICAS.scenes
        for nx, ny in REPLICAS.cells
        for seed in REPLICAS.seeds
    ]
    paths = [f"results/data/md/replicas/{s}/{c}_seed{n}.nc" for s, c, n in keys]
    return paths, keys


def timeline_inputs():
    """Every output of `all_outputs` but the figures drawn from the timeline itself."""
    own = [name for name in PLOTTED if "study_timeline" in FIGURES[name].data]
    return [
        path
        for path in all_outputs()
        if not any(path.startswith(f"results/figures/{name}.") for name in own)
    ]


def all_outputs():
    """Every figure and report of the registry, the summary and the melting-time table."""
    return (
        expand("results/figures/{figure}.{ext}", figure=PLOTTED, ext=["png", "pdf"])
        + [report_json(name) for name in VALIDATED]
        + ["results/reports/validation.md", "results/reports/findings.md"]
        + (["results/reports/melting_times.md"] if REPLICAS.scenes else [])
    )
