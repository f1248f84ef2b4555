"""Small array helpers shared by the solver and the receptances."""

from __future__ import annotations

import math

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
    order, distinct, starts = sorted_groups(values)
    if not return_inverse:
        return distinct
    steps = np.zeros(order.size, dtype=int)
    steps[starts[1:]] = 1
    inv = np.empty(order.size, dtype=int)
    inv[order] = np.cumsum(steps)
    return distinct, inv


def sorted_groups(keys: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The runs of equal `keys` once sorted, for sums per key by ``np.add.reduceat`` (``np.add.at`` goes element
    by element).

    Parameters
    ----------
    keys : array_like (flattened)

    Returns
    -------
    order, distinct, starts : numpy.ndarray
        The stable sorting order, the distinct keys in rising order, and where each one's run starts in
        ``keys[order]``: ``np.add.reduceat(values[order], starts)`` sums the values of each distinct key.
    """
    flat = np.asarray(keys).ravel()
    order = np.argsort(flat, kind="stable")
    srt = flat[order]
    starts = np.flatnonzero(np.concatenate([[True], srt[1:] != srt[:-1]])) if srt.size else np.zeros(0, int)
    return order, srt[starts], starts


def run_phases(d0: float, h: float, n: int, v: ArrayLike) -> np.ndarray:
    """``exp(i (d0 + g h) v)`` for ``g = 0 .. n-1`` and real `v`, as products ``S[b] R[r]`` of exact exponentials.

    With ``g = b B + r`` (``B ~ sqrt(n)``), ``S[b] = exp(i (d0 + b B h) v)`` and ``R[r] = exp(i r h v)``: two
    roundings, and ``n/B + B`` complex exponentials per value of `v` instead of ``n`` (an exponential costs some
    20 products).

    Parameters
    ----------
    d0, h : float
        First point and step of the run.
    n : int
        Points of the run (at least 1).
    v : array_like
        Real values (any shape).

    Returns
    -------
    numpy.ndarray
        Complex ``(n, *v.shape)``.
    """
    v = np.asarray(v, dtype=float)
    B = max(1, math.isqrt(n))
    nb = -(-n // B)
    R = np.exp(1j * h * np.multiply.outer(np.arange(B), v))
    S = np.exp(1j * np.multiply.outer(d0 + h * B * np.arange(nb), v))
    return (S[:, None] * R[None]).reshape(nb * B, *v.shape)[:n]
