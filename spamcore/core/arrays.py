"""Whole-array copies and sums for numba code, written as loops.

In numba a slice assignment or an in-place array expression (`a[:] = b`, `a += b`) compiles
its broadcasting and shape checks and their error messages, which took seconds per caller;
these loops compile in milliseconds.  Both take C-contiguous arrays of one shape (any
number of dimensions) and visit their elements in memory order.
"""

from numba import njit


@njit(cache=True)
def copy_into(target, source):
    """target[...] = source, element by element."""
    t, s = target.reshape(target.size), source.reshape(source.size)
    for k in range(t.size):
        t[k] = s[k]


@njit(cache=True)
def add_into(total, part):
    """total += part, element by element."""
    t, p = total.reshape(total.size), part.reshape(part.size)
    for k in range(t.size):
        t[k] += p[k]
