"""The environment is reproducible: exact versions in the lock files, the conda environment
of the rules pinned to the same, and the Snakefile asking for a Snakemake version."""

import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def _pins(path):
    return dict(re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)", path.read_text(), re.M))


def test_the_lock_files_pin_every_package_exactly():
    lock, bench = _pins(ROOT / "requirements.lock"), _pins(ROOT / "requirements-bench.lock")
    assert {"numpy", "numba", "snakemake", "xarray", "pytest"} <= set(lock)
    assert all(bench[name] == version for name, version in lock.items())  # the same, and more
    assert "lammps" in bench and "lammps" not in lock
    for path in ("requirements.lock", "requirements-bench.lock"):
        lines = [ln for ln in (ROOT / path).read_text().splitlines()
                 if ln.strip() and not ln.lstrip().startswith("#")]
        assert all("==" in ln for ln in lines), path
        assert "pip-compile" in (ROOT / path).read_text()  # the command that regenerates it


def test_the_conda_environment_has_the_locks_versions():
    env = yaml.safe_load((ROOT / "workflow/envs/spamcore.yaml").read_text())
    pip = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    pinned = dict(p.split("==") for p in pip if "==" in p)
    assert pinned == _pins(ROOT / "requirements.lock")


def test_the_snakefile_asks_for_a_snakemake_version():
    text = (ROOT / "Snakefile").read_text()
    wanted = re.search(r'min_version\("([\d.]+)"\)', text).group(1)
    locked = _pins(ROOT / "requirements.lock")["snakemake"]
    assert tuple(map(int, locked.split(".")[:2])) >= tuple(map(int, wanted.split(".")[:2]))


def _commands():
    """The README's bash blocks, each as its list of lines."""
    readme = (ROOT / "README.md").read_text()
    return [block.splitlines() for block in re.findall(r"```bash\n(.+?)\n```", readme, re.S)]


def test_ci_runs_the_readmes_test_command_and_every_command_installs_from_the_lock():
    commands = _commands()
    figures = next(c for c in commands if c[-1].endswith("snakemake --cores 2"))
    full = next(c for c in commands if c[-1].endswith(".venv/bin/pytest"))
    core = next(c for c in commands if c[-1].endswith('pytest -m "not workflow"'))
    ci = [line for line in (ROOT / ".ci/run").read_text().splitlines()
          if line and not line.startswith("#")]
    assert ci == ["set -euo pipefail", 'cd "$(dirname "$0")/.."', *full]
    lock = "pip install -r requirements.lock && .venv/bin/pip install --no-deps -e ."
    for command in (figures, full, core):
        assert any(lock in line for line in command)
    assert not any("apt-get" in line or "sudo" in line for line in core)  # no root needed
