"""Provenance attributes recorded on every output: code version, git state, config."""

import json
import subprocess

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


def provenance(config, rule=None, cwd=None):
    """Attributes: spamcore_version, git_commit, git_dirty, config (JSON), snakemake_rule."""
    commit, dirty = git_state(cwd)
    attrs = {
        "spamcore_version": __version__,
        "git_commit": commit,
        "git_dirty": dirty,
        "config": json.dumps(config, sort_keys=True),
    }
    if rule is not None:
        attrs["snakemake_rule"] = rule
    return attrs
