"""Plumbing of the workflow's scripts: a job's log, and its outputs written with provenance."""

import json
import logging
import sys

import numba

from spamcore import io, provenance


def setup_logging(log_path=None, threads=1):
    """Log INFO and above to the job's log file (or to stderr without one); numba's parallel
    loops use `threads` threads (the job's `threads:`)."""
    numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    kwargs = {"filename": log_path} if log_path else {"stream": sys.stderr}
    logging.basicConfig(level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", **kwargs)
    logging.captureWarnings(True)
    return logging.getLogger("spamcore.workflow")


def save_dataset(ds, path, settings, rule):
    """Write a Dataset atomically, with the provenance of `settings` (what made it); a
    ValueError, and nothing written, for a run reported "ok" with a NaN (`check_finite`)."""
    check_finite(ds, path)
    ds.attrs.update(provenance.provenance(settings, rule))
    io.write_dataset(ds, path)


def check_finite(ds, path):
    """A Dataset whose run says status "ok" holds no NaN, but where a variable's `nan_means`
    attribute says what a NaN stands for (a melting time: not melted)."""
    if ds.attrs.get("status") != "ok":
        return
    for name, var in ds.data_vars.items():
        if var.dtype.kind == "f" and "nan_means" not in var.attrs and var.isnull().any():
            raise ValueError(f"{path}: {name} holds NaN although the run's status is ok; "
                             "not written")


def save_figure(fig, paths, settings, rule):
    """Save a figure to each path (PNG, PDF), with the provenance of `settings`."""
    io.save_figure(fig, paths, provenance.provenance(settings, rule))


def load_data(names, paths):
    """{dataset name: Dataset} of a job's inputs (names and paths in the same order)."""
    return {name: io.load_dataset(path) for name, path in zip(names, paths, strict=True)}


def data_provenance(data, settings):
    """What a figure or a report was made from: the settings, and each dataset's config."""
    return {"settings": settings,
            "data": {name: json.loads(ds.attrs.get("config", "{}")) for name, ds in data.items()}}
