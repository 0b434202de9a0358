"""The study through Snakemake's SLURM executor on a real one-node SLURM cluster on localhost
(profiles/slurm/local_cluster.sh: Debian's slurm-wlm and munge, installed by .ci/run), with
the outputs compared to the local run's."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT, TINY_CONFIG, assert_same_datasets, copy_workflow, write_config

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


def test_the_tiny_study_on_slurm_equals_the_local_run(cluster, tiny_run, tmp_path):
    work = copy_workflow(tmp_path)
    write_config(work, TINY_CONFIG)
    result = subprocess.run([sys.executable, "-m", "snakemake", "--profile", "profiles/slurm"],
                            cwd=work, capture_output=True, text=True, timeout=1500)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    submitted = (result.stdout + result.stderr).count("has been submitted with SLURM jobid")
    assert submitted >= 50, submitted  # every job of the tiny study went through SLURM
    assert assert_same_datasets(tiny_run, work) > 30
    figures = sorted(p.name for p in (tiny_run / "results/figures").iterdir())
    assert sorted(p.name for p in (work / "results/figures").iterdir()) == figures
