"""Reference moving-load method: adaptive wavenumber quadrature of a receptance block.

Any support. The segments of the index range and ``extra_segments`` beyond it
on either side are refined together (`_gauss_kronrod`), panels split at
``omega_s = 0``; the free-rail term beyond them is `_kernel.free_rail_tail`
(``docs/theory.md`` Section 3.1). Independent of the residue method, against
which it is tested.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..arrays import sorted_groups
from ._gauss_kronrod import AdaptiveResult, adaptive_gauss_kronrod, phase_weights, warn_unconverged
from ._kernel import (
    BlockSpec,
    free_rail_tail,
    indicator,
    lattice_integrand,
    pole_window,
    receptance_scale,
)

__all__ = ["QuadratureInfo", "quadrature_block", "QuadratureFields", "fallback_segments", "FALLBACK_SEGMENTS"]

#: Extra segments of the quadrature that replaces a block failing the completeness guard (the coupled remainder
#: depends on the frequency, not the speed: 3.5e-10 of max|r| at 1800 Hz, ``docs/theory.md`` Section 3.1).
FALLBACK_SEGMENTS = 200


@dataclass(frozen=True)
class QuadratureInfo:
    """How a receptance block was integrated.

    Attributes
    ----------
    panels : int
        Accepted Gauss-Kronrod panels over all segments.
    nodes : int
        Integrand evaluations used in the final sums.
    segments : int
        Brillouin-zone segments integrated.
    error_estimate : float
        Sum of the panel error estimates [m/N] (about the absolute error of the
        largest entries).
    converged : bool
        False if the refinement stopped at the panel limit.
    """

    panels: int
    nodes: int
    segments: int
    error_estimate: float
    converged: bool


def _initial_panels(spec: BlockSpec, segments: np.ndarray, per_zone: int, split_zero: bool):
    """Panels ``(lo, hi, segment)``: `per_zone` per segment, split at ``omega_s = 0`` if asked."""
    b0 = spec.track.beta0
    lo_list, hi_list, seg_list = [], [], []
    edges = np.linspace(-0.5 * b0, 0.5 * b0, per_zone + 1)
    for s in segments:
        e = edges
        if split_zero:
            qz = (s + spec.sigma) * b0  # omega_s(qz) = 0
            if -0.5 * b0 < qz < 0.5 * b0 and not np.any(np.isclose(e, qz, rtol=0, atol=1e-12 * b0)):
                e = np.sort(np.append(e, qz))
        lo_list.append(e[:-1])
        hi_list.append(e[1:])
        seg_list.append(np.full(e.size - 1, s))
    return np.concatenate(lo_list), np.concatenate(hi_list), np.concatenate(seg_list)


def _integrated(spec: BlockSpec, rtol: float, extra_segments: int,
                max_panels: int) -> tuple[AdaptiveResult, int, int]:
    """`_integrate` over the block's segments and `extra_segments` each side, warned if unconverged: ``(result,
    smin, smax)``."""
    smin, smax = int(spec.index.min()) - extra_segments, int(spec.index.max()) + extra_segments
    res = _integrate(spec, smin, smax, rtol, max_panels)
    warn_unconverged(f"moving-load receptances at {spec.speed:g} m/s, sigma = {spec.sigma:.6g}", res, rtol)
    return res, smin, smax


def _integrate(spec: BlockSpec, smin: int, smax: int, rtol: float, max_panels: int) -> AdaptiveResult:
    """Adaptive quadrature over segments ``smin..smax``; values ``(X, A, uh, fh, dh)`` per node."""
    track, c, b0 = spec.track, spec.speed, spec.track.beta0
    segments = np.arange(smin, smax + 1)
    split = track.damping.kind == "hysteretic" or spec.sigma == 0.0
    lo, hi, seg = _initial_panels(spec, segments, 4, split)
    window = pole_window(track, (max(abs(smin), abs(smax)) + 1.5) * spec.Omega0)
    atol = rtol * receptance_scale(track)

    def evaluate(q, tags):
        (s,) = tags
        values = lattice_integrand(track, c, spec.index, spec.sigma, s, q)
        return values, indicator(*values, s, spec.index, window)

    return adaptive_gauss_kronrod(lo, hi, (seg,), evaluate, lambda half: 0.25 * atol * (2 * half / b0),
                                  norm=2 * math.pi, max_panels=max_panels)


def _home_groups(spec: BlockSpec, s: np.ndarray, uh: np.ndarray):
    """Nodes whose home column is a requested column, grouped by it: ``(nodes, columns, group starts)``."""
    cols = spec.cols
    col_of = {int(m): j for j, m in enumerate(cols)}
    hn = np.nonzero(uh >= 0)[0]
    hcol = np.array([col_of.get(int(v), -1) for v in s[hn]], dtype=int) if hn.size else np.zeros(0, int)
    hn, hcol = hn[hcol >= 0], hcol[hcol >= 0]
    order, _, starts = sorted_groups(hcol)
    return hn[order], hcol[order], starts


def _home_values(spec: BlockSpec, A: np.ndarray, uh: np.ndarray, fh: np.ndarray, dh: np.ndarray,
                 hn: np.ndarray) -> np.ndarray:
    """The home column's terms of nodes `hn` on the rows: ``w a_k a_h = (w a_h) a_k`` for ``k != h`` and ``a_h (1 +
    w a_h)`` for ``k = h``, ``(len(hn), len(rows))``."""
    v0 = A[hn] * fh[hn][:, None]
    v0[np.arange(hn.size), uh[hn]] = dh[hn]
    return v0[:, spec.ri]


def _tails(spec: BlockSpec, smin: int, smax: int, cols: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """The free-rail tails beyond segments ``smin..smax`` of the columns `cols` at `offsets`, ``(len(cols), D)``."""
    track, b0 = spec.track, spec.track.beta0
    return np.array([free_rail_tail(track, spec.speed, (m + spec.sigma) * spec.Omega0, (m - smax - 0.5) * b0,
                                    (m - smin + 0.5) * b0, offsets) for m in cols]).reshape(cols.size, offsets.size)


def _assemble(spec: BlockSpec, res: AdaptiveResult, smin: int, smax: int) -> np.ndarray:
    """The block of every offset from the accepted nodes, plus the free-rail tails."""
    b0 = spec.track.beta0
    rows, cols, ri, ci, index, offsets = spec.rows, spec.cols, spec.ri, spec.ci, spec.index, spec.offsets
    q, wt, (s,) = res.nodes, res.weights, res.tags
    X, A, uh, fh, dh = res.values
    out = np.zeros((offsets.size, rows.size, cols.size), dtype=complex)
    ii, jj = np.nonzero(rows[:, None] == cols[None, :])  # the diagonal pairs (row i and column j of one index)
    hn, hcol, starts = _home_groups(spec, s, uh)
    # the phase exp(i (q + (k - s) beta0) d) factorises into a per-node part
    # exp(i (q - s beta0) d), integrated exactly with the panels' interpolants
    # (`_contour.phase_weights`), and a per-index part exp(i k beta0 d)
    Xr = X[:, ri]
    Aci = A[:, ci]
    if hn.size:
        v0 = _home_values(spec, A, uh, fh, dh, hn)
    tails = _tails(spec, smin, smax, cols[jj], offsets)
    u = q - s * b0
    for t, d in enumerate(offsets):
        wn = phase_weights(u, wt, np.array([d]))[0]
        rho = np.exp(1j * index * b0 * d)
        E = (Xr.T * wn[None, :]) @ Aci
        free = rho * (wn @ A)
        if hn.size:
            sums = np.add.reduceat(v0 * wn[hn, None], starts, axis=0)
            E[:, hcol[starts]] += sums.T
        E *= rho[ri][:, None]
        E[ii, jj] += free[ci[jj]]
        E[ii, jj] += tails[:, t]
        out[t] = E
    return out


def quadrature_block(spec: BlockSpec, *, rtol: float = 1e-8, extra_segments: int = 24,
                     max_panels: int = 200_000) -> tuple[np.ndarray, QuadratureInfo]:
    """The block of `spec` by adaptive quadrature, and its `QuadratureInfo`."""
    res, smin, smax = _integrated(spec, rtol, extra_segments, max_panels)
    out = _assemble(spec, res, smin, smax)
    info = QuadratureInfo(panels=res.panels, nodes=int(res.nodes.size), segments=smax - smin + 1,
                          error_estimate=res.error, converged=res.converged)
    return out, info


#: Offsets per step of `QuadratureFields.at` (its phase weights are offsets x nodes)
_FIELD_OFFSETS = 256


class QuadratureFields:
    """`quadrature_block` of one block integrated once and contracted with weights at any offsets, the block
    never formed (the quadrature's nodes do not depend on the offsets).

    Parameters
    ----------
    spec : BlockSpec (its offsets are not used)
    rtol, extra_segments, max_panels : As `quadrature_block`.
    """

    def __init__(self, spec: BlockSpec, rtol: float = 1e-8, extra_segments: int = 24,
                 max_panels: int = 200_000) -> None:
        self.spec = spec
        self.res, self.smin, self.smax = _integrated(spec, rtol, extra_segments, max_panels)
        X, A, uh, fh, dh = self.res.values
        self.home, self.home_col, _ = _home_groups(spec, self.res.tags[0], uh)
        self.v0 = _home_values(spec, A, uh, fh, dh, self.home) if self.home.size else None

    def at(self, offsets: np.ndarray, weights: np.ndarray, row_weights: np.ndarray | None = None) -> np.ndarray:
        """The block's fields at `offsets` [m].

        Parameters
        ----------
        offsets : numpy.ndarray (offsets ``d`` [m])
        weights : numpy.ndarray (complex ``(len(cols), q)``)
        row_weights : numpy.ndarray, optional
            Complex ``(len(rows), X)``: the rows are summed ``sum_i row_weights[i, x] exp(-i rows[i] beta0 d)``,
            so that the index phases of the rows cancel.

        Returns
        -------
        numpy.ndarray
            ``sum_j E[d, i, j] weights[j, :]`` ``(len(offsets), len(rows), q)`` [m], or with `row_weights` the
            rows contracted too, ``(len(offsets), X, q)``.
        """
        spec, res, smin, smax = self.spec, self.res, self.smin, self.smax
        b0 = spec.track.beta0
        rows, cols, ri, ci = spec.rows, spec.cols, spec.ri, spec.ci
        offsets = np.atleast_1d(np.asarray(offsets, dtype=float))
        w = np.asarray(weights, dtype=complex)
        q, wt, (s,) = res.nodes, res.weights, res.tags
        X, A = res.values[:2]
        hn, hcol, v0 = self.home, self.home_col, self.v0
        ii, jj = np.nonzero(rows[:, None] == cols[None, :])  # the diagonal pairs (row i and column j of one index)
        Aw = A[:, ci] @ w  # (P, q)
        u = q - s * b0
        tails = _tails(spec, smin, smax, cols[jj], offsets)
        nq = w.shape[1]
        if row_weights is not None:
            rw = np.asarray(row_weights, dtype=complex)
            nx = rw.shape[1]
            node = (X[:, ri] @ rw)[:, :, None] * Aw[:, None, :]  # (P, X, q)
            if hn.size:
                node[hn] += (v0 @ rw)[:, :, None] * w[hcol][:, None, :]
            if ii.size:
                pair = (rw[ii][:, :, None] * w[jj][:, None, :]).reshape(ii.size, -1)
                node += (A[:, ci[jj]] @ pair).reshape(node.shape)
            node = node.reshape(q.size, -1)
            out = np.empty((offsets.size, nx, nq), dtype=complex)
            for lo in range(0, offsets.size, _FIELD_OFFSETS):
                d = offsets[lo:lo + _FIELD_OFFSETS]
                out[lo:lo + d.size] = (phase_weights(u, wt, d) @ node).reshape(d.size, nx, nq)
            if ii.size:
                ph = np.exp(-1j * np.multiply.outer(rows[ii] * b0, offsets))  # (pairs, D)
                out += np.einsum("nd,nx,nq->dxq", tails * ph, rw[ii], w[jj])
            return out
        out = np.empty((offsets.size, rows.size, nq), dtype=complex)
        Xr = X[:, ri]
        for lo in range(0, offsets.size, _FIELD_OFFSETS):
            d = offsets[lo:lo + _FIELD_OFFSETS]
            wn = phase_weights(u, wt, d)  # (D, P)
            part = np.stack([(wn * Aw[:, k]) @ Xr for k in range(nq)], axis=2)  # (D, R, q)
            if hn.size:
                part += np.stack([(wn[:, hn] * w[hcol, k]) @ v0 for k in range(nq)], axis=2)
            if ii.size:
                part[:, ii, :] += (wn @ A[:, ci[jj]])[:, :, None] * w[jj][None]
            rho = np.exp(1j * np.multiply.outer(d, rows * b0))  # (D, R)
            out[lo:lo + d.size] = part * rho[:, :, None]
        if ii.size:
            out[:, ii, :] += tails.T[:, :, None] * w[jj][None]
        return out


def fallback_segments(speed: float, extra_segments: int | None) -> int:
    """Extra segments of the quadrature standing in for a block whose poles failed the guard."""
    return FALLBACK_SEGMENTS if extra_segments is None else extra_segments
