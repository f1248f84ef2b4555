"""Checks of a solution, filled into the result by the solver: convergence in ``K`` and existence (paper Eq. 32)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..results.interaction import ILL_CONDITIONED, Existence
from ..errors import InputError

__all__ = ["default_reduced_harmonics", "truncation_summary", "regularity_summary", "ILL_CONDITIONED"]


def default_reduced_harmonics(harmonics: int, reduced: int | None = None) -> int:
    """Truncation ``K_r`` of the convergence check, ``1 <= K_r < K``: ``floor(0.8 K)`` (at least 1) unless given.

    Parameters
    ----------
    harmonics : int
        The truncation ``K`` of the solution (``K = 1`` has no ``K_r``: `InputError`).
    reduced : int, optional (the reduced truncation asked for)

    Returns
    -------
    int
    """
    Kr = int(reduced if reduced is not None else max(1, math.floor(0.8 * harmonics)))
    if not (1 <= Kr < harmonics):
        raise InputError(f"reduced harmonics must be in 1..{harmonics - 1}, got {Kr}")
    return Kr


def truncation_summary(full: np.ndarray, reduced: np.ndarray, dynamic: np.ndarray, Kr: int,
                       driven: np.ndarray | None = None) -> dict[str, Any]:
    """Relative RMS change of the dynamic force between truncations ``K`` and ``K_r``.

    Parameters
    ----------
    full, reduced : numpy.ndarray
        Complex force coefficients [N] of truncation ``K`` (``P[n, l, k + K]``) and ``K_r``.
    dynamic : numpy.ndarray
        Boolean ``(N, 2K+1)``: the components of non-zero frequency.
    Kr : int (``K_r``)
    driven : numpy.ndarray, optional
        Boolean ``(N, 2K+1)``: the orders where the roughness has a component (default none).

    Returns
    -------
    dict
        ``reduced_harmonics``, ``relative_change`` (per wheel, relative to the RMS dynamic force of ``K``)
        and ``max_relative_change``.

    Notes
    -----
    The change counts the common orders ``|k| <= K_r`` and, beyond them, the whole coefficient on the orders
    the roughness does not drive: these parametric lines stand for the force that ``K`` itself leaves out.
    Driven orders beyond ``K_r`` are not counted: they would measure the reduced roughness, not the truncation.
    """
    K = (full.shape[-1] - 1) // 2
    cut = slice(K - Kr, K + Kr + 1)
    keep = dynamic.copy()  # the orders beyond K_r that the roughness drives are not counted (Notes)
    if driven is not None:
        keep[:, :K - Kr] &= ~driven[:, :K - Kr]
        keep[:, K + Kr + 1:] &= ~driven[:, K + Kr + 1:]
    changes = []
    for l in range(full.shape[1]):
        f = full[:, l, :]
        ref = math.sqrt(float(np.sum(np.abs(f[dynamic]) ** 2)))
        diff = f.copy()
        diff[:, cut] -= reduced[:, l, :]
        d = math.sqrt(float(np.sum(np.abs(diff[keep]) ** 2)))
        changes.append(d / ref if ref > 0 else 0.0)
    return {"reduced_harmonics": Kr, "relative_change": changes, "max_relative_change": max(changes)}


def regularity_summary(sigma: np.ndarray, matrices: Sequence[np.ndarray]) -> Existence:
    """Smallest singular value and condition number of the Eq. (32) matrices, rows scaled by their diagonal.

    Parameters
    ----------
    sigma : numpy.ndarray (fractional frequencies ``n/N`` of the matrices)
    matrices : sequence of numpy.ndarray
        The block matrices (for ``sigma = 0`` the reduced matrix of Eq. 27, ``k != 0``).

    Returns
    -------
    Existence
    """
    smin, cond = [], []
    for A in matrices:
        d = np.abs(np.diag(A))
        sv = np.linalg.svd(A / d[:, None], compute_uv=False)
        smin.append(float(sv[-1]))
        cond.append(float(sv[0] / sv[-1]))
    return Existence(tuple(np.asarray(sigma, dtype=float).tolist()), tuple(smin), tuple(cond))
