"""O(N) neighbour search in a rectangular periodic box: cell lists in numba.

`pair_list` returns every pair i < j whose minimum-image distance is below the cutoff,
each pair once; it is one numba function, called alike from Python and from numba code.
`grid_pair_list` searches the cells of a shorter length than its cutoff: the pairs within
that length come in `pair_list`'s order for that length, which a relaxation's evaluations
reuse while no particle changes cell (`potentials.listed_energy_and_gradient`).
`minimum_image` is a NumPy ufunc that numba code calls on numbers too.  The physics needs
the minimum image to be the only image within the range h of the weight function, i.e. box
lengths of at least 2h (`check_box`); a Verlet skin may take the list's cutoff beyond h.
"""

import numpy as np
from numba import njit, vectorize


def check_box(box, cutoff):
    """Raise a clear error when a box length is shorter than 2 × cutoff (images would alias)."""
    for axis, length in zip("xy", box, strict=True):
        if length < 2.0 * cutoff:
            raise ValueError(
                f"box length L{axis} = {length:.6g} is shorter than 2h = {2.0 * cutoff:.6g}; "
                "use more cells or a shorter range h"
            )


@vectorize(cache=True)
def minimum_image(d, length):
    """d − L round(d/L): the periodic image of a separation closest to zero (elementwise:
    separation vectors (…, 2) against a box (2,) broadcast).  Written with 1/L, which a
    numba loop over pairs computes once when L is a local: a division per pair would cost a
    visible part of the force evaluation.  Compiled (or loaded from the cache) at its first
    call, for the argument types of that call: importing the module, as the workflow does to
    build its DAG, starts no compiler (a signature given here would compile at every
    import)."""
    return d - length * np.floor(d * (1.0 / length) + 0.5)


@njit(cache=True)
def _cell_offsets(ncell):
    """Distinct neighbouring-cell offsets along one axis (−1, 0, 1 folded for < 3 cells)."""
    if ncell >= 3:
        return np.array([-1, 0, 1])
    if ncell == 2:
        return np.array([0, 1])
    return np.array([0])


@njit(inline="always")
def _neighbour_cell(cx, cy, ox, oy, ncx, ncy):
    """Index of the cell at offset (ox, oy) from cell (cx, cy), periodic."""
    return (cx + ox) % ncx + ncx * ((cy + oy) % ncy)


@njit(cache=True)
def grid(box, cell_size):
    """(ncx, ncy): the most cells along each axis that are no shorter than cell_size."""
    return max(1, int(box[0] // cell_size)), max(1, int(box[1] // cell_size))


@njit(cache=True)
def cell_indices(pos, box, ncx, ncy):
    """The cell cx + ncx cy of each particle on the ncx × ncy grid (periodic)."""
    n = pos.shape[0]
    cell = np.empty(n, dtype=np.int64)
    for k in range(n):
        cx = int(np.floor(pos[k, 0] / box[0] * ncx)) % ncx
        cy = int(np.floor(pos[k, 1] / box[1] * ncy)) % ncy
        cell[k] = cx + ncx * cy
    return cell


@njit(cache=True)
def _bin(pos, box, ncx, ncy):
    """Counting sort of particles into ncx × ncy cells: (start, order) CSR arrays."""
    n = pos.shape[0]
    cell = cell_indices(pos, box, ncx, ncy)
    start = np.zeros(ncx * ncy + 1, dtype=np.int64)
    for k in range(n):
        start[cell[k] + 1] += 1
    for c in range(ncx * ncy):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for k in range(n):
        order[fill[cell[k]]] = k
        fill[cell[k]] += 1
    return cell, start, order


@njit(cache=True)
def _most_candidates(cells):
    """The most particles any cell and its neighbours hold: a bound on one particle's pairs."""
    ncx, ncy, _, start, _ = cells
    offx = _cell_offsets(ncx)
    offy = _cell_offsets(ncy)
    most = 0
    for cy in range(ncy):
        for cx in range(ncx):
            candidates = 0
            for ox in offx:
                for oy in offy:
                    c = _neighbour_cell(cx, cy, ox, oy, ncx, ncy)
                    candidates += start[c + 1] - start[c]
            most = max(most, candidates)
    return most


@njit(cache=True)
def _fill_pairs(pos, box, cutoff, cells, xs, ys, room, ii, jj, first, count):
    """Write the pairs i < j within the cutoff of the particles i = first, first + 1, …
    into ii, jj from entry `count` on; return (count, i): the entries then written and the
    first particle whose pairs might not fit in `room` more entries (`_most_candidates`;
    N when all did), whose search has not begun.  cells = (ncx, ncy, cell, start, order) of
    `_bin`; xs, ys: the coordinates in cell order, so that a cell's particles are read from
    consecutive memory."""
    ncx, ncy, cell, start, order = cells
    offx = _cell_offsets(ncx)
    offy = _cell_offsets(ncy)
    rc2 = cutoff * cutoff
    lx, ly = box[0], box[1]
    for i in range(first, pos.shape[0]):
        if count + room > ii.size:
            return count, i
        cx = cell[i] % ncx
        cy = cell[i] // ncx
        xi, yi = pos[i, 0], pos[i, 1]
        for ox in offx:
            for oy in offy:
                c = _neighbour_cell(cx, cy, ox, oy, ncx, ncy)
                # unsigned s: indexing needs no test for negative indices
                begin, end = np.uint64(start[c]), np.uint64(start[c + 1])
                while begin < end and order[begin] <= i:  # a cell's j ascend: skip j ≤ i
                    begin += np.uint64(1)
                for s in range(begin, end):
                    j = order[s]
                    dx = minimum_image(xi - xs[s], lx)
                    dy = minimum_image(yi - ys[s], ly)
                    if dx * dx + dy * dy < rc2:
                        ii[count] = i
                        jj[count] = j
                        count += 1
    return count, pos.shape[0]


@njit(cache=True)
def _grown(pairs, count):
    """A twice as long array holding the first `count` entries of `pairs`."""
    out = np.empty(2 * pairs.size, dtype=pairs.dtype)
    for k in range(count):  # a loop: the slice copy's shape check is slow to compile
        out[k] = pairs[k]
    return out


@njit(cache=True)
def pair_list(positions, box, cutoff):
    """Index arrays (i, j), i < j, of all pairs with minimum-image distance r_ij < cutoff;
    positions (N, 2) and box (2,) float64 arrays.  The indices are unsigned 32-bit: half
    the bytes of int64 to write here and to read in every force evaluation.

    Cost O(N), one pass: particles are binned into cells no shorter than the cutoff and
    only neighbouring cells are searched.  The arrays are first sized for 1.5 × the pairs
    of a uniform density, N² π rc² / (2 L_x L_y); where that is short (a patch or a slab in
    empty space holds more pairs than its mean density predicts), they are doubled and the
    search goes on from the particle it had reached, rather than starting again.
    """
    ii, jj, _ = grid_pair_list(positions, box, cutoff, cutoff)
    return ii, jj


@njit(cache=True)
def grid_pair_list(positions, box, cell_size, cutoff):
    """`pair_list`'s search on the cells of `grid(box, cell_size)` (cell_size ≤ cutoff):
    (ii, jj, cell), the pairs i < j of neighbouring cells with r_ij < cutoff and the cell of
    each particle (`cell_indices`).  Among the pairs, in the same order, are those of
    `pair_list(positions, box, cell_size)` (two particles of cells that are not neighbours
    are at least a cell apart), and so remain while each particle stays in its cell and
    moves less than (cutoff − cell_size)/2."""
    n = positions.shape[0]
    ncx, ncy = grid(box, cell_size)
    cell, start, order = _bin(positions, box, ncx, ncy)
    cells = (ncx, ncy, cell, start, order)
    room = _most_candidates(cells)
    xs = positions[order, 0].copy()
    ys = positions[order, 1].copy()
    size = int(0.75 * np.pi * cutoff * cutoff * n * n / (box[0] * box[1])) + 64
    ii = np.empty(size, dtype=np.uint32)
    jj = np.empty(size, dtype=np.uint32)
    count, done = _fill_pairs(positions, box, cutoff, cells, xs, ys, room, ii, jj, np.int64(0),
                              np.int64(0))  # int64, not the literal 0: compiled once, not twice
    while done < n:
        ii, jj = _grown(ii, count), _grown(jj, count)
        count, done = _fill_pairs(positions, box, cutoff, cells, xs, ys, room, ii, jj, done,
                                  count)
    return ii[:count].copy(), jj[:count].copy(), cell


def brute_force_pair_list(positions, box, cutoff):
    """Reference O(N²) NumPy version of `pair_list` (for tests and benchmarks)."""
    pos = np.asarray(positions, dtype=np.float64)
    d = minimum_image(pos[:, None, :] - pos[None, :, :], np.asarray(box, dtype=np.float64))
    i, j = np.nonzero(np.triu(np.einsum("ijk,ijk->ij", d, d) < cutoff**2, k=1))
    return i, j
