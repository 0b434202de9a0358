"""Cell-list neighbour search against brute force."""

import numpy as np
import pytest

from spamcore.core import neighbours


def _as_set(ii, jj):
    return set(zip(ii.tolist(), jj.tolist(), strict=True))


@pytest.mark.parametrize("box,cutoff", [((10.0, 7.0), 1.5), ((6.0, 6.0), 2.99),
                                        ((6.0, 13.0), 3.0), ((20.0, 4.0), 1.1)])
def test_against_brute_force(box, cutoff):
    rng = np.random.default_rng(1)
    n = 300
    pos = rng.uniform(0, 1, (n, 2)) * box
    # particles pressed against the box edges, where images matter
    pos[:20, 0] = rng.choice([0.0, 1e-12, box[0] - 1e-12], 20)
    pos[20:40, 1] = rng.choice([0.0, box[1] * (1 - 1e-15)], 20)
    fast = _as_set(*neighbours.pair_list(pos, np.array(box), cutoff))
    slow = _as_set(*neighbours.brute_force_pair_list(pos, box, cutoff))
    assert fast == slow
    assert all(i < j for i, j in fast)


def test_positions_outside_the_box_are_wrapped():
    rng = np.random.default_rng(2)
    box = np.array([8.0, 9.0])
    pos = rng.uniform(0, 1, (200, 2)) * box
    shifted = pos + box * rng.integers(-3, 4, (200, 2))
    assert _as_set(*neighbours.pair_list(shifted, box, 2.0)) == _as_set(
        *neighbours.pair_list(pos, box, 2.0))


def test_box_shorter_than_2h_is_refused():
    with pytest.raises(ValueError, match="Lx = 5.9 is shorter than 2h = 6"):
        neighbours.check_box((5.9, 10.0), 3.0)
    neighbours.check_box((6.0, 6.0), 3.0)


def test_cutoff_beyond_half_the_box_lists_each_pair_once():
    """A skin may take the cutoff past L/2: still one entry per pair, the minimum image."""
    rng = np.random.default_rng(3)
    box = np.array([6.1, 7.9])
    pos = rng.uniform(0, 1, (60, 2)) * box
    fast = _as_set(*neighbours.pair_list(pos, box, 3.4))
    assert fast == _as_set(*neighbours.brute_force_pair_list(pos, box, 3.4))


def test_minimum_image():
    assert neighbours.minimum_image(4.9, 10.0) == pytest.approx(4.9)
    assert neighbours.minimum_image(5.1, 10.0) == pytest.approx(-4.9)
    assert neighbours.minimum_image(-9.5, 10.0) == pytest.approx(0.5)


def test_minimum_image_of_arrays_broadcasts_over_the_box():
    d = np.array([[[4.9, 5.1], [-9.5, 0.2]]])
    np.testing.assert_allclose(neighbours.minimum_image(d, np.array([10.0, 4.0])),
                               [[[4.9, 1.1], [0.5, 0.2]]], atol=1e-12)


def test_a_clump_far_denser_than_the_box_average_is_listed_in_full():
    """The pair arrays are sized for a uniform density; a clump needs them grown, five
    times, each time in the middle of the search, which goes on where it stopped: every
    pair once, each particle's in one run, the runs in the order of i."""
    rng = np.random.default_rng(3)
    pos = np.vstack([rng.uniform(0.0, 40.0, (20, 2)), 20.0 + rng.uniform(0.0, 0.5, (80, 2))])
    box = np.array([40.0, 40.0])
    i, j = neighbours.pair_list(pos, box, 3.0)
    assert i.size >= 3160  # the clump alone: 80 · 79 / 2, beyond the first size (196)
    assert len(_as_set(i, j)) == i.size
    assert _as_set(i, j) == _as_set(*neighbours.brute_force_pair_list(pos, box, 3.0))
    assert np.all(np.diff(i) >= 0)


def test_a_patch_in_empty_space_lists_its_pairs_as_a_box_it_fills_does():
    """A patch in a box four times its area holds about four times the pairs its mean
    density predicts: the arrays grow, and the pairs come in the order that the same patch
    gives in a box it fills, where they do not grow (the same cells, each particle's
    partners found in the same order)."""
    rng = np.random.default_rng(4)
    patch = rng.uniform(0.0, 12.0, (150, 2))
    filled = neighbours.pair_list(patch, np.array([12.0, 12.0]), 3.0)
    # the same cells of side 3 (the first 4 × 4 of 8 × 8), and no image closer than 12
    sparse = neighbours.pair_list(patch, np.array([24.0, 24.0]), 3.0)
    inside = [np.hypot(*neighbours.minimum_image(patch[i] - patch[j], 12.0)) ==
              np.hypot(*(patch[i] - patch[j])) for i, j in zip(*filled, strict=True)]
    keep = np.array(inside)
    np.testing.assert_array_equal(sparse[0], filled[0][keep])
    np.testing.assert_array_equal(sparse[1], filled[1][keep])
