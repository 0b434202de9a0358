"""Shared plumbing of the workflow scripts: logging to the rule's log file."""

import logging
import sys


def setup_logging(log_path=None):
    """Log INFO and above to the rule's log file (or to stderr without one)."""
    kwargs = {"filename": log_path} if log_path else {"stream": sys.stderr}
    logging.basicConfig(level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", **kwargs)
    logging.captureWarnings(True)
    return logging.getLogger("spamcore.workflow")
