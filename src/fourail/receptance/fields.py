"""Response fields of moving harmonic loads with given amplitudes: quasi-receptance blocks contracted over the loads.

The residue method contracts the load columns before the offsets enter, so
many offsets (a fixed point seen from passing wheels) cost ``offsets x rows x
poles x q`` rather than ``offsets x rows x poles x cols``. Conventions of
`fourail.receptance.moving`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..errors import ReceptanceFallbackWarning, issue
from ..settings import SolverSettings
from ..errors import InputError
from ._quadrature import QuadratureFields, fallback_segments
from ._contour import OVERSAMPLE, STENCIL, interpolate_grid, real_band, real_grid
from ._residue_sums import progression_runs
from ._residues import evaluate_blocks
from .moving import block_method, block_spec

__all__ = ["quasi_receptance_fields", "prepare_fields", "PreparedFields", "RealGrid", "pole_runs"]


def quasi_receptance_fields(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike,
    offsets: ArrayLike,
    weights: ArrayLike,
    settings: SolverSettings | None = None,
    *,
    row_weights: ArrayLike | None = None,
) -> list[np.ndarray]:
    """Blocks contracted with load amplitudes: ``F[d][i, q] = sum_j E[d][i, j] weights[s, j, q]``.

    Parameters
    ----------
    track, speed, rows, cols, offsets, settings : As `fourail.receptance.moving.quasi_receptance_block`.
    sigmas : array_like of float
        Fractional frequencies, each ``0 <= sigma < 1``.
    weights : array_like
        Complex ``(len(sigmas), len(cols), q)``: the load amplitudes [N] of
        the columns ``Omega = (m_j + sigma) Omega0`` for each of ``q`` sets.
    row_weights : array_like, optional
        Complex ``(len(sigmas), len(rows), X)``: the rows contracted too, with
        their index phases removed, ``G[d][x, q] = sum_i row_weights[s, i, x]
        exp(-i k_i beta0 d) F[d][i, q]`` (the field at ``X`` fixed points).

    Returns
    -------
    list of numpy.ndarray
        Complex ``(len(offsets), len(rows), q)`` [m] per ``sigma``
        (``(len(offsets), X, q)`` with `row_weights`).
    """
    return prepare_fields(track, speed, sigmas, rows, cols, offsets, weights, settings,
                          row_weights=row_weights).at(offsets)


class PreparedFields:
    """The fields of `quasi_receptance_fields` with the poles found once, evaluated at offsets in chunks.

    Parameters
    ----------
    blocks : list
        A `fourail.receptance._residues.PreparedBlock` per ``sigma``, None where the guard failed.
    fallback : callable
        ``fallback(indices, offsets)``: the fields of those ``sigma`` by the wavenumber quadrature.
    """

    def __init__(self, blocks: list, fallback) -> None:
        self._blocks, self._fallback = blocks, fallback

    def at(self, offsets: ArrayLike, points: ArrayLike | None = None, loads: ArrayLike | None = None,
           blocks: list[int] | None = None) -> list[np.ndarray]:
        """Per ``sigma``, the fields ``(len(offsets), X or len(rows), q)`` at `offsets` [m] (of the prepared signs).

        Parameters
        ----------
        offsets : array_like (offsets ``d`` [m] from the loads)
        points, loads : array_like of int, optional
            Only these columns of the row weights (``X``) and of the weights (``q``).
        blocks : list of int, optional
            Only these blocks (the others None).

        Returns
        -------
        list of numpy.ndarray
        """
        d = np.atleast_1d(np.asarray(offsets, dtype=float))
        cache: dict = {}  # the real-axis stencils, shared by the blocks
        deferred: list = []
        out = []
        wanted = range(len(self._blocks)) if blocks is None else set(blocks)
        for i, b in enumerate(self._blocks):
            grids: list = []
            out.append(None if b is None or i not in wanted else b.sum(d, points, loads, cache, grids))
            deferred.extend((len(out) - 1, g) for g in grids)
        _add_grids(out, deferred, d, points, loads, cache)
        failed = [i for i, F in enumerate(out) if F is None and i in wanted]
        if failed:
            for i, F in zip(failed, self._fallback(failed, d)):
                F = F if points is None else F[:, points]
                out[i] = F if loads is None else F[:, :, loads]
        return out


    def pole_terms(self, block: int, h: int) -> tuple | None:
        """The pole and leg terms of one block and half plane, with row weights.

        Parameters
        ----------
        block : int (index of the block ``sigma``)
        h : int (+1: the offsets >= 0, upper half plane; -1: below)

        Returns
        -------
        tuple or None
            ``(u, node, ramps)``: the field's share ``sum_p node[p, x, q] exp(i u_p d)`` [m] (`pole_runs`);
            None where the block has none there or comes from the quadrature (in full from `at`).
        """
        b = self._blocks[block]
        return None if b is None else b.pole_terms(h)

    @property
    def failed(self) -> list[int]:
        """The blocks evaluated by the wavenumber quadrature (in full from `at`: no `pole_terms`, no `real_sum`)."""
        return [i for i, b in enumerate(self._blocks) if b is None]

    def real_sum(self, shifts: ArrayLike, lo: float, hi: float) -> "RealGrid | None":
        """The real-axis parts of the residue blocks with row weights, summed on one coarse grid.

        Term ``n``, ``int g(u) exp(i (u - s beta0 - shifts[n]) d) du``, is band-limited to ``B_n = max |u - s
        beta0 - shifts[n]|`` (the interval lies about ``sigma_n beta0``: with ``shifts[n] = sigma_n beta0`` its
        band is centred), and so is the sum to the largest: the grid's spacing ``pi / (OVERSAMPLE max B_n)``
        interpolates it as finely as each block's own grid (`PreparedBlock`) does its term.

        Parameters
        ----------
        shifts : array_like of float (per block, the wavenumber [rad/m] of its phase ``exp(-i shifts[n] d)``)
        lo, hi : float (the offsets [m] covered)

        Returns
        -------
        RealGrid or None
            None if no block has a real-axis part.
        """
        shifts = np.asarray(shifts, dtype=float)
        reals = [(n, b) for n, b in enumerate(self._blocks) if b is not None and b.real is not None]
        if not reals or not hi >= lo:
            return None
        b0 = reals[0][1].spec.track.beta0
        step = math.pi / (OVERSAMPLE * max(real_band(b.real, b0, shifts[n]) for n, b in reals))
        total = None
        for n, b in reals:
            spec = b.spec
            g0, h, values = real_grid(b.real, spec.index, spec.rows, spec.cols, spec.ri, spec.ci, b0, lo, hi,
                                      spec.weights, spec.row_weights, step=step)
            values = values * np.exp(-1j * shifts[n] * (g0 + h * np.arange(values.shape[0])))[:, None, None]
            total = values if total is None else total + values
        return RealGrid(g0, h, total)


@dataclasses.dataclass(frozen=True)
class RealGrid:
    """A band-limited field on a uniform grid of offsets, interpolated by `STENCIL`-point Lagrange polynomials
    (`PreparedFields.real_sum`).

    Parameters
    ----------
    first, step : float (the grid's offsets ``first + i step`` [m])
    values : numpy.ndarray (complex ``(G, X, q)`` [m], the field at them)
    """

    first: float
    step: float
    values: np.ndarray

    def at(self, offsets: ArrayLike, points: ArrayLike | None = None, loads: ArrayLike | None = None) -> np.ndarray:
        """The field at offsets inside the grid.

        Parameters
        ----------
        offsets : array_like (offsets [m])
        points, loads : array_like of int, optional (only these columns ``X`` and ``q``)

        Returns
        -------
        numpy.ndarray
            Complex ``(len(offsets), X, q)`` [m].
        """
        return interpolate_grid((self.first, self.step, self.values), np.asarray(offsets, dtype=float), points, loads)


def pole_runs(u: np.ndarray, weights: np.ndarray, starts: ArrayLike, lengths: ArrayLike, step: float,
              ramps: dict | None = None) -> list[np.ndarray]:
    """``sum_p weights[p, j] exp(i u_p d)`` over runs of offsets ``d = starts[j] + i step`` (``i = 0 ..
    lengths[j] - 1``, from the load outwards on one side) in shared matrix products, the terms decayed below
    1e-17 of the largest left out.

    Parameters
    ----------
    u : numpy.ndarray (the nodes [rad/m] of one half plane, ``Im u step >= 0``)
    weights : numpy.ndarray (complex ``(nodes, runs)``: each run's column)
    starts, lengths : array_like (each run's first offset [m], nearest the load, and its number of offsets)
    step : float (the offsets' step [m], away from the load)
    ramps : dict, optional (the half plane's cache, from `PreparedFields.pole_terms`)

    Returns
    -------
    list of numpy.ndarray
        Complex, ``lengths[j]`` values per run.
    """
    return progression_runs(u, weights, np.asarray(starts, dtype=float), np.asarray(lengths, dtype=int),
                            float(step), ramps)


def _add_grids(out: list, deferred: list, d: np.ndarray, points, loads, cache: dict) -> None:
    """Add the blocks' real-axis parts from their coarse grids (`deferred`: ``(block, grid)``), the grids of one
    first offset, spacing and size interpolated together: one gather of every block's values per stencil (the
    columns of a block alone are one or two: a gather of such short rows costs more than its arithmetic)."""
    groups: dict = {}
    for i, (g0, h, values) in deferred:
        groups.setdefault((g0, h, values.shape[0]), []).append((i, values))
    for (g0, h, _), members in groups.items():
        vals = [v if points is None else v[:, points] for _, v in members]
        vals = [v if loads is None else v[:, :, loads] for v in vals]
        stacked = np.stack(vals, axis=-1)  # (G, X, q, blocks)
        part = interpolate_grid((g0, h, stacked.reshape(*stacked.shape[:2], -1)), d, cache=cache)
        part = part.reshape(d.size, *stacked.shape[1:])
        for k, (i, _) in enumerate(members):
            out[i] += part[..., k]


def prepare_fields(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike,
    offsets: ArrayLike,
    weights: ArrayLike,
    settings: SolverSettings | None = None,
    *,
    row_weights: ArrayLike | None = None,
) -> PreparedFields:
    """`quasi_receptance_fields` prepared once for many offsets: the poles and residues of every block are found
    here, the sums at the offsets made by `PreparedFields.at` (a pass-by's hundreds of thousands, in chunks).

    Parameters
    ----------
    track, speed, sigmas, rows, cols, weights, settings, row_weights : As `quasi_receptance_fields`.
    offsets : array_like
        The offsets [m] to come, or any of the same signs (the half planes closed).

    Returns
    -------
    PreparedFields
    """
    sigmas = np.atleast_1d(np.asarray(sigmas, dtype=float))
    cols = np.atleast_1d(np.asarray(cols, dtype=int))
    w = np.asarray(weights, dtype=complex)
    if w.ndim != 3 or w.shape[:2] != (sigmas.size, cols.size):
        raise InputError(f"weights must have shape (len(sigmas), len(cols), q) = ({sigmas.size}, {cols.size}, q), "
                         f"got {w.shape}")
    s = SolverSettings() if settings is None else settings
    method, rtol, extra_segments = s.method, s.rtol, s.extra_segments
    method = block_method(track, method)
    rk = np.atleast_1d(np.asarray(rows, dtype=int))
    rw = None if row_weights is None else np.asarray(row_weights, dtype=complex)
    if rw is not None and (rw.ndim != 3 or rw.shape[:2] != (sigmas.size, rk.size)):
        raise InputError(f"row_weights must have shape (len(sigmas), len(rows), X) = ({sigmas.size}, {rk.size}, X), "
                         f"got {rw.shape}")
    if method == "quadrature":
        return PreparedFields([None] * sigmas.size, _quadrature_fields(track, speed, sigmas, rk, cols, w, rw, rtol,
                                                                       extra_segments))
    d = np.atleast_1d(np.asarray(offsets, dtype=float))
    signs = sorted_unique(np.where(d >= 0, 0.0, -1.0)) if d.size else np.zeros(1)
    specs = [dataclasses.replace(block_spec(track, speed, sg, rows, cols, signs), weights=w[i],
                                 row_weights=None if rw is None else rw[i])
             for i, sg in enumerate(sigmas)]
    guard = s.guard_on(specs[0].speed) if specs else False
    blocks = [block for block, _ in evaluate_blocks(specs, extra_segments, min(rtol, 1e-10), False, guard,
                                                    prepared=True)]
    bands = [real_band(b.real, track.beta0) for b in blocks if b is not None and b.real is not None]
    step = math.pi / (OVERSAMPLE * max(bands)) if bands else None  # one grid for every block: shared stencils
    for b in blocks:
        if b is not None and d.size:
            b.span = (float(d.min()), float(d.max()))  # the real-axis part's coarse grid covers them all
            b.step = step
    failed = [i for i, b in enumerate(blocks) if b is None]
    if failed:  # poles that failed the completeness guard: the wavenumber quadrature, as for the blocks
        issue(f"moving-load fields at {speed:g} m/s, sigma = {', '.join(f'{sigmas[i]:.6g}' for i in failed)}: the "
              "Floquet poles found do not pass the completeness guard; computed by the wavenumber quadrature "
              "instead (slower, same quantity)", ReceptanceFallbackWarning, stacklevel=3)

    return PreparedFields(blocks, _quadrature_fields(track, speed, sigmas, rk, cols, w, rw, 1e-10,
                                                     fallback_segments(speed, extra_segments)))


def _quadrature_fields(track: Track, speed: float, sigmas: np.ndarray, rk: np.ndarray, cols: np.ndarray,
                       w: np.ndarray, rw: np.ndarray | None, rtol: float, extra_segments: int | None):
    """``fields(indices, offsets)``: the fields of `quasi_receptance_fields` of those ``sigma`` by the quadrature,
    each block integrated on its first call and contracted at its nodes (blocks never formed)."""
    segments = 24 if extra_segments is None else extra_segments
    made: dict = {}

    def fields(sel, offsets) -> list[np.ndarray]:
        for i in sel:
            if i not in made:
                made[i] = QuadratureFields(block_spec(track, speed, sigmas[i], rk, cols, 0.0), rtol, segments)
        return [made[i].at(offsets, w[i], None if rw is None else rw[i]) for i in sel]
    return fields
