"""The architecture, checked on the source: layers import only downwards, no module uses
another's private names, spamcore imports sit at the top of a module (so that the workflow's
code inputs, read from the imports, are complete), scripts never import scripts, and
signatures stay short."""

import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "spamcore"
LAYERS = ["base", "core", "theory", "config", "studies", "claims", "report"]  # lowest first
MAX_POSITIONAL = 6


def _layer(module):
    """The layer of a dotted spamcore module name."""
    parts = module.split(".")
    if len(parts) == 1 or parts[1] in ("io", "provenance", "sources", "jobs", "numba_cache"):
        return "base"
    return parts[1]


def _module(path):
    relative = path.relative_to(ROOT).with_suffix("")
    parts = relative.parts[:-1] if relative.name == "__init__" else relative.parts
    return ".".join(parts)


MODULES = {_module(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _imports(tree, module):
    """(dotted name imported, names taken from it, node) of every spamcore import."""
    package = module if MODULES[module].name == "__init__.py" else module.rsplit(".", 1)[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join([*package.split(".")[:len(package.split(".")) - node.level + 1],
                                 *([base] if base else [])])
            if base.split(".")[0] == "spamcore":
                yield base, [a.name for a in node.names], node
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "spamcore":
                    yield alias.name, [], node


def test_every_module_is_in_a_layer():
    assert {_layer(m) for m in MODULES} == set(LAYERS)


@pytest.mark.parametrize("module", list(MODULES))
def test_a_module_imports_only_its_own_layer_and_lower_ones(module):
    tree = ast.parse(MODULES[module].read_text())
    own = LAYERS.index(_layer(module))
    for base, names, node in _imports(tree, module):
        for target in [base, *(f"{base}.{n}" for n in names if f"{base}.{n}" in MODULES)]:
            assert LAYERS.index(_layer(target)) <= own, (module, target, node.lineno)


@pytest.mark.parametrize("module", list(MODULES))
def test_no_private_names_of_other_modules_and_imports_at_the_top(module):
    tree = ast.parse(MODULES[module].read_text())
    top = {id(n) for n in tree.body}
    imported_modules = set()
    for _, names, node in _imports(tree, module):
        assert id(node) in top, (module, node.lineno, "import inside a function")
        assert not [n for n in names if n.startswith("_") and not n.startswith("__")], (
            module, node.lineno)
        imported_modules |= {a.asname or a.name.split(".")[-1] for a in node.names}
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in imported_modules and node.attr.startswith("_")
                and not node.attr.startswith("__")):
            pytest.fail(f"{module}:{node.lineno} uses {node.value.id}.{node.attr}")


def test_package_inits_import_nothing_of_their_own():
    """Importing one module must not load its siblings (their edits would rerun it)."""
    for module, path in MODULES.items():
        if path.name == "__init__.py" and module != "spamcore":
            assert not list(_imports(ast.parse(path.read_text()), module)), module


def test_scripts_never_import_scripts():
    scripts = sorted((ROOT / "workflow/scripts").glob("*.py"))
    names = {p.stem for p in scripts}
    for path in scripts:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                assert not {a.name.split(".")[0] for a in node.names} & names, path.name
            if isinstance(node, ast.ImportFrom):
                assert (node.module or "").split(".")[0] not in names and not node.level, \
                    path.name


def test_the_workflow_starts_without_scipys_numerics_or_matplotlib():
    """Every Snakemake start (a run, a dry run) imports the spamcore modules of the rule
    files; scipy.integrate alone would add ~0.6 s to each, and none of them needs it."""
    statements = [line for path in sorted((ROOT / "workflow/rules").glob("*.smk"))
                  for line in path.read_text().splitlines()
                  if line.startswith(("from spamcore", "import spamcore"))]
    assert statements
    heavy = ("scipy.integrate", "scipy.optimize", "scipy.special", "scipy.linalg", "matplotlib")
    code = "\n".join([*statements, "import sys",
                      f"print([m for m in {heavy} if m in sys.modules])"])
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True, cwd=ROOT)
    assert result.stdout.split() == ["[]"], result.stdout


def _numba_kernel(node):
    return any("njit" in ast.unparse(d) or "vectorize" in ast.unparse(d)
               for d in node.decorator_list)


def test_no_function_takes_more_than_six_positional_parameters_outside_numba_kernels():
    files = [*PACKAGE.rglob("*.py"), *(ROOT / "workflow/scripts").glob("*.py"),
             *(ROOT / "benchmarks").glob("*.py")]
    long = []
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and not _numba_kernel(
                    node):
                positional = [a.arg for a in node.args.posonlyargs + node.args.args
                              if a.arg not in ("self", "cls")]
                if len(positional) > MAX_POSITIONAL:
                    long.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}")
    assert not long, long


def test_the_numba_cache_is_keyed_by_every_module_that_uses_numba(tmp_path):
    """Editing one of them changes the key; editing a module without numba does not."""
    from spamcore.sources import source_hash

    package = tmp_path / "spamcore"
    shutil.copytree(PACKAGE, package, ignore=shutil.ignore_patterns("__pycache__"))
    key = source_hash(package)
    (package / "report/style.py").write_text((package / "report/style.py").read_text() + "#")
    assert source_hash(package) == key
    for module in ("core/kernels.py", "core/potentials.py", "theory/lattice_sums.py"):
        (package / module).write_text((package / module).read_text() + "\n# edited\n")
        assert source_hash(package) != key, module
        key = source_hash(package)


CACHE_PROBE = """
import numpy as np
import spamcore
from spamcore.core import neighbours
assert spamcore.__file__.startswith({folder!r}), spamcore.__file__
neighbours.pair_list(np.arange(20.0).reshape(10, 2) % 7.0, np.array([7.0, 7.0]), 2.0)
stats = neighbours.pair_list.stats
print(stats.cache_path, sum(stats.cache_hits.values()), sum(stats.cache_misses.values()))
"""


def test_copies_of_the_same_sources_share_their_compiled_code(tmp_path):
    """A function compiled from one copy of the package is loaded, not compiled, by another
    copy elsewhere (the workflow copied to a scratch folder, a second checkout)."""
    env = {**os.environ, "SPAMCORE_NUMBA_CACHE": str(tmp_path / "cache")}
    seen = []
    for copy in ("first", "second"):
        folder = tmp_path / copy
        shutil.copytree(PACKAGE, folder / "spamcore", ignore=shutil.ignore_patterns("__pycache__"))
        done = subprocess.run([sys.executable, "-c", CACHE_PROBE.format(folder=str(folder))],
                              cwd=folder, env=env, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr[-2000:]
        seen.append(done.stdout.split())
    (path, *first), (path_again, *second) = seen
    assert path == path_again and Path(path).name == "spamcore_core"
    assert Path(path).parent.parent == tmp_path / "cache"
    assert (first, second) == (["0", "1"], ["1", "0"])  # compiled once, then loaded
