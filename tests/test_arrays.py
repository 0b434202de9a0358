"""The whole-array loops of numba code equal NumPy's copy and sum, for any shape."""

import numpy as np
import pytest

from spamcore.core import arrays


@pytest.mark.parametrize("shape", [(7,), (5, 2), (3, 4, 2)])
def test_copy_into_and_add_into_equal_numpy(shape):
    rng = np.random.default_rng(3)
    source, total = rng.normal(size=shape), rng.normal(size=shape)
    target = np.zeros(shape)
    arrays.copy_into(target, source)
    np.testing.assert_array_equal(target, source)
    expected = total + source
    arrays.add_into(total, source)
    np.testing.assert_array_equal(total, expected)


def test_rows_of_a_contiguous_block_are_written_in_place():
    block, row = np.zeros((3, 4, 2)), np.arange(8.0).reshape(4, 2)
    arrays.copy_into(block[1], row)
    arrays.add_into(block[2], row)
    np.testing.assert_array_equal(block, np.stack([np.zeros((4, 2)), row, row]))
