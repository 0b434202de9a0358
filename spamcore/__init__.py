"""spamcore: the physics of the SPAM phase-stability study (no Snakemake in here).

Layers, lowest first; a module imports only from its own layer and the ones below it:

* `spamcore.io`, `spamcore.provenance`, `spamcore.sources`, `spamcore.jobs`,
  `spamcore.numba_cache` — output, provenance, the package's sources, job logs, where the
  compiled code is kept;
* `spamcore.core` — the particle core: weight functions, lattices, neighbour search,
  potentials, integrators, runs and their diagnostics;
* `spamcore.theory` — lattice sums, lattice dynamics and elastic theory, without simulation;
* `spamcore.config` — the study's settings as typed objects, and every check of them;
* `spamcore.studies` — the studies behind the figures (MD scenes, stability map, …);
* `spamcore.claims` — the paper's claims (and ours) checked against the studies' data;
* `spamcore.report` — the figure registry, the plots and the validation tables.

Numba's cache (`cache=True`) is invalidated when the file of a cached function changes, but
not when a function it calls from another module does: editing `core/kernels.py` would leave
`core/potentials.py`'s compiled forces running the old weight function.  So the cache lives
in a folder named by a hash of every source file of the package that uses numba
(`$SPAMCORE_NUMBA_CACHE`, default `~/.cache/spamcore/numba`, then the hash): an edit of any
of them compiles afresh, and no compiled code outlives the source it came from.  Inside that
folder a module's code is filed by its place in the package (`spamcore.numba_cache`), so every
copy of the same sources, a checkout elsewhere or a workflow copied to a scratch folder,
shares one compiled copy.
"""

import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from spamcore import numba_cache
from spamcore.sources import source_hash

try:
    __version__ = version("spamcore")
except PackageNotFoundError:  # running from a source tree that was not installed
    __version__ = "0+unknown"


def _numba_cache_dir():
    root = os.environ.get("SPAMCORE_NUMBA_CACHE") or Path(
        os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "spamcore" / "numba"
    return str(Path(root) / source_hash(Path(__file__).parent))


NUMBA_CACHE_DIR = _numba_cache_dir()
numba_cache.configure(NUMBA_CACHE_DIR)
