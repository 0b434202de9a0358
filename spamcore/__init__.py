"""spamcore: the physics of the SPAM phase-stability study (no Snakemake in here)."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("spamcore")
except PackageNotFoundError:  # running from a source tree that was not installed
    __version__ = "0+unknown"
