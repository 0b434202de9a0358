"""Registries of the core: named entries (weight functions, integrators), each numbered by
its place, with one lookup that names the allowed entries when a name is unknown."""

import dataclasses


def numbered(*entries):
    """{entry.name: entry} with each entry's `id` set to its place (its number in numba code)."""
    return {e.name: dataclasses.replace(e, id=k) for k, e in enumerate(entries)}


def lookup(registry, name, what):
    """registry[name]; a one-line error naming the allowed names for an unknown one."""
    try:
        return registry[name]
    except (KeyError, TypeError):
        raise ValueError(f"{what} must be one of {list(registry)}, got {name!r}") from None
