"""Where numba keeps the package's compiled code: one folder per source hash, shared by every
copy of the same sources.

Numba names a module's cache folder after the absolute path of the module's folder, so two
checkouts (or a workflow copied to a scratch folder) of the same sources compile everything
twice.  `SourceTreeLocator` names it after the folder's place inside the package
(`spamcore_core`, `spamcore_theory`) instead; the folder above it is already named by a hash
of the sources (`spamcore.NUMBA_CACHE_DIR`), and numba's own index still checks each file's
contents (a sha256) before it loads anything.  `configure` selects it through numba's
`NUMBA_CACHE_LOCATOR_CLASSES` setting; files outside the package keep numba's naming.
"""

import os
from pathlib import Path

import numba
from numba.core.caching import UserProvidedCacheLocator

from spamcore.sources import PACKAGE


def configure(cache_dir):
    """Compiled code under cache_dir, filed by `SourceTreeLocator`: numba's NUMBA_CACHE_DIR and
    NUMBA_CACHE_LOCATOR_CLASSES, set in its config and in the environment (which numba reads
    again before a compile if it changed, and which child processes inherit)."""
    settings = {"CACHE_DIR": str(cache_dir),
                "CACHE_LOCATOR_CLASSES": f"{__name__}.{SourceTreeLocator.__name__}"}
    for name, value in settings.items():
        os.environ[f"NUMBA_{name}"] = value
        setattr(numba.config, name, value)


def package_subfolder(py_file):
    """"spamcore_core" for spamcore/core/x.py, "spamcore" for spamcore/x.py, wherever the
    package lies; None for a file outside a spamcore package."""
    folder = Path(py_file).absolute().parent
    for root in (folder, *folder.parents):
        if root.name == PACKAGE and (root / "__init__.py").is_file():
            return "_".join((PACKAGE, *folder.relative_to(root).parts))
    return None


class SourceTreeLocator(UserProvidedCacheLocator):
    """Numba's locator for `NUMBA_CACHE_DIR`, with a package folder's cache named by its
    place inside the package rather than by its absolute path."""

    @classmethod
    def get_suitable_cache_subpath(cls, py_file):
        return package_subfolder(py_file) or super().get_suitable_cache_subpath(py_file)
