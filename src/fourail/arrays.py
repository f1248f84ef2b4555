"""Small array helpers shared by the solver and the receptances."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def sorted_unique(values: ArrayLike, return_inverse: bool = False):
    """Sorted distinct values of `values` (flattened), optionally with the inverse map, as ``numpy.unique``.

    ``numpy.unique`` imports ``numpy.ma`` on its first call (15-30 ms on the path of every first solve).

    Parameters
    ----------
    values : array_like
        Values to sort (flattened).
    return_inverse : bool
        Also return the indices into ``unique`` that rebuild the input.

    Returns
    -------
    unique : numpy.ndarray
    inverse : numpy.ndarray of int, only with `return_inverse`
    """
    flat = np.asarray(values).ravel()
    order = np.argsort(flat, kind="stable")
    srt = flat[order]
    new = np.concatenate([[True], srt[1:] != srt[:-1]]) if srt.size else np.zeros(0, bool)
    if not return_inverse:
        return srt[new]
    inv = np.empty(flat.size, dtype=int)
    inv[order] = np.cumsum(new) - 1
    return srt[new], inv
