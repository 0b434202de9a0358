"""The study through Snakemake's SLURM executor on a real one-node SLURM cluster on localhost
(profiles/slurm/local_cluster.sh: Debian's slurm-wlm and munge, installed by .ci/run), with
the outputs compared to the local run's.

SLURM adds about 4 s to each job (a Snakemake start inside the job, the status checks), so
the test runs a slice of the tiny study on it, not all of its 89 jobs (that took 9 minutes):
two figures and their validation tables, 15 jobs of six rules, among them the MD rules with
the profile's larger resources and a chain four jobs deep (scene, replicas, melting table,
validation).  Every job of the whole study is still planned through the profile."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, TINY_CONFIG, assert_same_datasets, copy_workflow, snakemake, write_config

pytestmark = pytest.mark.workflow
CLUSTER = ROOT / "profiles/slurm/local_cluster.sh"
SLURM_CONF = Path("/etc/slurm/slurm.conf")


@pytest.fixture(scope="module")
def cluster():
    if not (shutil.which("slurmctld") and shutil.which("munged")):
        pytest.skip("SLURM is not installed (.ci/run installs slurm-wlm and munge)")
    if os.geteuid() != 0:
        pytest.skip("starting the local SLURM cluster needs root")
    subprocess.run([CLUSTER, "start"], check=True, timeout=120)
    yield
    subprocess.run([CLUSTER, "stop"], check=False, timeout=60)
    # a slurm.conf without its controller makes every later snakemake start wait ~9 s
    assert not SLURM_CONF.exists()


TARGETS = ("results/figures/fig1_density.png", "results/reports/fig1_density.json",
           "results/figures/fig4_trajectories.png", "results/reports/fig4_trajectories.json")


def _slurm(work, *args):
    return subprocess.run([sys.executable, "-m", "snakemake", "--profile", "profiles/slurm",
                           *args], cwd=work, capture_output=True, text=True, timeout=900)


def test_part_of_the_tiny_study_on_slurm_equals_the_local_run(cluster, tiny_run, tmp_path):
    work = copy_workflow(tmp_path)
    write_config(work, TINY_CONFIG)
    planned = _slurm(work, "--dry-run")
    assert planned.returncode == 0, planned.stdout[-3000:] + planned.stderr[-3000:]
    assert _job_count(planned.stdout) == _job_count(snakemake(work, "--dry-run").stdout) > 60
    result = _slurm(work, *TARGETS)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    submitted = (result.stdout + result.stderr).count("has been submitted with SLURM jobid")
    assert submitted == 15, submitted  # every job of the slice went through SLURM
    assert assert_same_datasets(work, tiny_run) == 11
    for target in TARGETS:
        assert (work / target).stat().st_size > 0, target
        if target.endswith(".json"):
            assert _claims(work / target) == _claims(tiny_run / target), target


def _job_count(dry_run):
    """The number of jobs a dry run plans (its job stats' total)."""
    return int(re.search(r"^total\s+(\d+)$", dry_run, re.M).group(1))


def _claims(report):
    return json.loads(report.read_text())["claims"]
