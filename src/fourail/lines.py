"""The lines of a periodic series: the orders ``k + n/N`` of block ``n`` and the single-sided amplitude of a line.

A quantity periodic over ``N`` bays is ``sum_n sum_k X[n, k] exp(i (k + n/N) beta0 x)``; a real one pairs each
line with its conjugate, so its single-sided amplitude at ``f > 0`` is ``2|X|`` (the mean ``|X|``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["line_orders", "single_sided"]


def line_orders(N: int, K: int) -> np.ndarray:
    """``nu[n, k + K] = k + n/N``, shape ``(N, 2K+1)``: the line's frequency in units of ``c/L``.

    Parameters
    ----------
    N, K : int
        Period in bays (number of blocks) and truncation (orders ``-K..K``).

    Returns
    -------
    numpy.ndarray
    """
    return np.arange(-K, K + 1)[None, :] + np.arange(N)[:, None] / N


def single_sided(X: np.ndarray, nu: np.ndarray | None = None) -> np.ndarray:
    """Single-sided amplitudes ``2|X|`` of lines; ``|X|`` where ``nu = 0`` (the mean).

    Parameters
    ----------
    X : numpy.ndarray
        Complex line coefficients (two-sided).
    nu : numpy.ndarray, optional
        The lines' orders ``k + n/N`` (broadcast against `X`); without it every line counts twice.

    Returns
    -------
    numpy.ndarray
    """
    amp = 2.0 * np.abs(X)
    if nu is None:
        return amp
    return np.where(np.asarray(nu) == 0, 0.5 * amp, amp)
