"""Atomic output: write to a temporary file beside the target, then rename over it.

An interrupted job therefore never leaves a half-written dataset, report or figure.
"""

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import xarray as xr


@contextmanager
def atomic_path(path):
    """Yield a temporary path in the target's folder; rename it to `path` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path, text):
    """Write `text` to `path` atomically."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(text)


def describe(ds, attributes):
    """Set `long_name` and `units` of each variable or coordinate: {name: (long_name, units)}."""
    for name, (long_name, units) in attributes.items():
        ds[name].attrs.update(long_name=long_name, units=units)


def write_dataset(ds, path):
    """Write an xarray Dataset to netCDF atomically."""
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp)


def figure_metadata(fmt, provenance):
    """Provenance as matplotlib savefig metadata: PNG text chunks, or the PDF Subject field."""
    text = json.dumps(provenance, sort_keys=True)
    if fmt == "png":
        return {"Software": f"spamcore {provenance.get('spamcore_version', '')}",
                "Description": text}
    if fmt == "pdf":
        return {"Subject": text, "CreationDate": None}
    return {}


def save_figure(fig, paths, provenance=None):
    """Save a figure to each path (format from the suffix) with provenance, atomically."""
    for path in paths:
        fmt = Path(path).suffix.lstrip(".")
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, metadata=figure_metadata(fmt, provenance or {}))


def load_dataset(path):
    """A netCDF Dataset read fully into memory (the file is closed again), without the file's
    encoding: kept, a string variable's fixed width ('m4': 2 characters) would cut longer
    labels joined to it by xr.concat when the result is written."""
    with xr.open_dataset(path) as ds:
        return ds.load().drop_encoding()
