"""The package's own source files: which of them a script imports, and a hash of them all.

`imported_files(path, package_dir)` follows the `import` statements of a Python file (its
own, those of every spamcore module it reaches, and the `__init__.py` of every package on the
way) and returns the spamcore source files it runs.  The workflow makes these the code inputs
of each rule, so that editing a module reruns exactly the rules whose scripts import it.
`source_hash` keys the numba cache (see `spamcore/__init__.py`); `resolve` imports a
function named "module:function".
"""

import ast
import functools
import hashlib
import importlib
from pathlib import Path

PACKAGE = "spamcore"


def module_file(name, package_dir):
    """The file of the dotted module `name` (`spamcore.x.y`) below package_dir, or None."""
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = Path(package_dir).joinpath(*parts[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _package_of(path, package_dir):
    """Dotted name of the package that holds the file `path` (for relative imports)."""
    relative = Path(path).resolve().relative_to(Path(package_dir).resolve().parent)
    return ".".join(relative.parent.parts)


def imported_names(path, package_dir):
    """Dotted names a file imports (every import statement, relative ones resolved): for
    `from a import b`, both `a` and `a.b` (b may be a module)."""
    names = []
    for module, level, aliases in _import_statements(Path(path).read_text()):
        if module is None:  # import a, b
            names += aliases
            continue
        if level:
            package = _package_of(path, package_dir).split(".")
            module = ".".join([*package[:len(package) - level + 1], *([module] if module else [])])
        names.append(module)
        names += [f"{module}.{alias}" for alias in aliases]
    return names


@functools.cache
def _import_statements(text):
    """(module, level, names) of each import statement of the source `text`: `import a` is
    (None, 0, ("a",)), `from ..a import b` is ("a", 2, ("b",)), `from . import b` is
    ("", 1, ("b",)).  Parsed once per text: the workflow asks for the same modules once per
    rule."""
    statements = []
    for node in _statements(ast.parse(text).body):
        if isinstance(node, ast.Import):
            statements.append((None, 0, tuple(alias.name for alias in node.names)))
        elif isinstance(node, ast.ImportFrom):
            names = tuple(alias.name for alias in node.names)
            statements.append((node.module or "", node.level, names))
    return tuple(statements)


def _statements(body):
    """Every statement of a block, and of the blocks nested in it (functions, classes, if,
    try, with, loops, match): where an import can be, without walking any expression."""
    for node in body:
        yield node
        for block in ("body", "orelse", "finalbody", "handlers", "cases"):
            yield from _statements(getattr(node, block, ()))


def _with_parents(name):
    """`a.b.c` → `a`, `a.b`, `a.b.c`: importing a module runs its packages' __init__."""
    parts = name.split(".")
    return [".".join(parts[:k]) for k in range(1, len(parts) + 1)]


def imported_files(path, package_dir, modules=()):
    """Sorted spamcore source files that the file `path` (and the dotted `modules`) import,
    directly or through other spamcore modules."""
    files, names, todo = set(), set(), [*imported_names(path, package_dir), *modules]
    while todo:
        for name in _with_parents(todo.pop()):
            if name in names:
                continue
            names.add(name)
            found = module_file(name, package_dir)  # one file per name, so each is new
            if found is not None:
                files.add(found)
                todo += imported_names(found, package_dir)
    return sorted(files)


def package_files(package_dir):
    """Every Python source file of the package, sorted."""
    return sorted(Path(package_dir).rglob("*.py"))


def source_hash(package_dir):
    """Short sha256 of the package's source files that use numba (paths and contents): the
    only files where compiled code, and every function it calls, can be defined."""
    digest = hashlib.sha256()
    root = Path(package_dir)
    for path in package_files(root):
        text = path.read_bytes()
        if b"numba" in text:
            digest.update(str(path.relative_to(root)).encode())
            digest.update(text)
    return digest.hexdigest()[:16]


def resolve(target):
    """The function named by "package.module:function"."""
    module, name = target.split(":")
    return getattr(importlib.import_module(module), name)
