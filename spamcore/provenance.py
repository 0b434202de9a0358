"""Provenance attributes recorded on every output: code version, git state, settings."""

import dataclasses
import json
import subprocess

import numpy as np

from spamcore import __version__


def _git(*args, cwd=None):
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return out.stdout.strip()


def git_state(cwd=None):
    """(commit, dirty) of the git work tree at cwd; ("unknown", "unknown") outside one."""
    commit = _git("rev-parse", "HEAD", cwd=cwd)
    if commit is None:
        return "unknown", "unknown"
    status = _git("status", "--porcelain", "--untracked-files=no", cwd=cwd)
    return commit, "true" if status else "false"


def plain(value):
    """Settings as JSON-ready values: dataclasses as dicts, tuples as lists, NumPy as Python."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return plain({f.name: getattr(value, f.name) for f in dataclasses.fields(value)})
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def provenance(settings, rule=None, cwd=None):
    """Attributes: spamcore_version, git_commit, git_dirty, config (the settings as JSON),
    snakemake_rule."""
    commit, dirty = git_state(cwd)
    attrs = {
        "spamcore_version": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "config": json.dumps(plain(settings), sort_keys=True),
    }
    if rule is not None:
        attrs["snakemake_rule"] = rule
    return attrs
