"""Shared plumbing of the workflow scripts: logging, loading, writing figures and reports."""

import json
import logging
import sys
import time

import numpy as np
import xarray as xr

from spamcore import io, provenance, validation


def setup_logging(log_path=None):
    """Log INFO and above to the rule's log file (or to stderr without one)."""
    kwargs = {"filename": log_path} if log_path else {"stream": sys.stderr}
    logging.basicConfig(level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", **kwargs)
    logging.captureWarnings(True)
    return logging.getLogger("spamcore.workflow")


def progress_logger(logger, name, scene, label="energy error"):
    """log(steps_done, frames): steps, simulated time, (E − E0)/|E0| (logged as `label`) and
    an ETA."""
    start = time.perf_counter()

    def log(done, frames):
        e0, e = (frames[k][3] + sum(frames[k][4]) for k in (0, -1))  # frame 0: t = 0
        elapsed = time.perf_counter() - start
        eta = elapsed * (scene["steps"] - done) / done
        logger.info("%s: %d/%d steps (%.0f%%), t = %.6g, %s %.3e, ETA %.0f s",
                    name, done, scene["steps"], 100 * done / scene["steps"],
                    done * scene["dt"], label, (e - e0) / abs(e0), eta)

    return log


def h_grid(section):
    """The evenly spaced h grid {min, max, count} of a config section."""
    return np.linspace(section["h"]["min"], section["h"]["max"], section["h"]["count"])


def load(path):
    """A netCDF Dataset read fully into memory (the file is closed again)."""
    with xr.open_dataset(path) as ds:
        return ds.load()


def plot_dataset(draw, data, outputs, rule):
    """draw(Dataset) → Figure, saved to outputs with the data's config and the rule."""
    ds = load(data)
    io.save_figure(draw(ds), outputs, provenance.provenance(json.loads(ds.attrs["config"]), rule))


def write_validation(figure, claims, json_path, html_path, config, rule):
    """A figure's claims as the JSON report and the HTML table of the browsable report."""
    attrs = provenance.provenance(config, rule)
    validation.write_report(json_path, figure, claims, attrs)
    io.atomic_write_text(html_path, validation.html_table(
        [validation.report(figure, claims, attrs)], f"Validation of {figure}"))
    for c in claims:
        logging.getLogger("spamcore.workflow").info("%s/%s: %s", figure, c.id, c.status)
