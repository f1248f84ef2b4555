"""The small array helpers of `fourail.arrays` against the numpy calls they stand for."""

from __future__ import annotations

import numpy as np

from fourail.arrays import run_phases, sorted_groups, sorted_unique


def test_run_phases_equal_the_exponentials():
    """`fourail.arrays.run_phases`: ``exp(i (d0 + g h) v)`` from block starts and ramps, for runs shorter and
    longer than a block, any shape of ``v``, to the exponentials' own rounding (``|arg|`` up to ~300 here)."""
    rng = np.random.default_rng(2)
    v = rng.uniform(-40.0, 40.0, (3, 4))
    for d0, h, n in ((0.0, 0.01, 1), (-1.3, 0.0021, 7), (2.0, -0.003, 1000), (0.5, 0.01, 1025)):
        got = run_phases(d0, h, n, v)
        ref = np.exp(1j * np.multiply.outer(d0 + h * np.arange(n), v))
        assert got.shape == (n, 3, 4)
        assert np.max(np.abs(got - ref)) <= 1e-13


def test_sorted_unique_equals_numpy_unique():
    """Sorted distinct values and the inverse map, as ``numpy.unique`` (whose first call imports ``numpy.ma``)."""
    rng = np.random.default_rng(4)
    for x in (np.zeros(0), rng.integers(0, 7, 50).astype(float), rng.normal(size=(4, 5))):
        u, inv = np.unique(x, return_inverse=True)
        got, back = sorted_unique(x, return_inverse=True)
        np.testing.assert_array_equal(got, u)
        np.testing.assert_array_equal(got[back], x.ravel())
        np.testing.assert_array_equal(sorted_unique(x), u)


def test_sorted_groups_sum_as_add_at():
    keys = np.array([5, 2, 5, 9, 2, 2, 7])
    values = np.arange(keys.size * 3, dtype=float).reshape(keys.size, 3)
    order, distinct, starts = sorted_groups(keys)
    ref = np.zeros((10, 3))
    np.add.at(ref, keys, values)
    assert distinct.tolist() == [2, 5, 7, 9]
    assert np.array_equal(np.add.reduceat(values[order], starts, axis=0), ref[distinct])
    assert [a.size for a in sorted_groups(np.zeros(0, int))] == [0, 0, 0]
