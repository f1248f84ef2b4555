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

from ._gauss_kronrod import AdaptiveResult, adaptive_gauss_kronrod, phase_weights, warn_unconverged
from ._kernel import (
    BlockSpec,
    free_rail_tail,
    indicator,
    lattice_integrand,
    pole_window,
    receptance_scale,
)

__all__ = ["QuadratureInfo", "quadrature_block", "fallback_segments", "FALLBACK_SEGMENTS"]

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
    order = np.argsort(hcol, kind="stable")
    hn, hcol = hn[order], hcol[order]
    starts = np.nonzero(np.r_[True, hcol[1:] != hcol[:-1]])[0] if hn.size else np.zeros(0, int)
    return hn, hcol, starts


def _assemble(spec: BlockSpec, res: AdaptiveResult, smin: int, smax: int) -> np.ndarray:
    """The block of every offset from the accepted nodes, plus the free-rail tails."""
    track, c, sigma, b0 = spec.track, spec.speed, spec.sigma, spec.track.beta0
    rows, cols, ri, ci, index, offsets = spec.rows, spec.cols, spec.ri, spec.ci, spec.index, spec.offsets
    q, wt, (s,) = res.nodes, res.weights, res.tags
    X, A, uh, fh, dh = res.values
    out = np.zeros((offsets.size, rows.size, cols.size), dtype=complex)
    diag_pairs = [(i, j) for j, m in enumerate(cols) for i in np.nonzero(rows == m)[0]]
    hn, hcol, starts = _home_groups(spec, s, uh)
    # the phase exp(i (q + (k - s) beta0) d) factorises into a per-node part
    # exp(i (q - s beta0) d), integrated exactly with the panels' interpolants
    # (`_contour.phase_weights`), and a per-index part exp(i k beta0 d)
    Xr = X[:, ri]
    Aci = A[:, ci]
    if hn.size:
        # home column: w a_k a_h = (w a_h) a_k for k != h, and a_h (1 + w a_h) for k = h
        v0 = A[hn] * fh[hn][:, None]
        v0[np.arange(hn.size), uh[hn]] = dh[hn]
        v0 = v0[:, ri]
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
        for i, j in diag_pairs:
            m = cols[j]
            E[i, j] += free[ci[j]]
            Om = (m + sigma) * spec.Omega0
            E[i, j] += free_rail_tail(track, c, Om, (m - smax - 0.5) * b0, (m - smin + 0.5) * b0, d)
        out[t] = E
    return out


def quadrature_block(spec: BlockSpec, *, rtol: float = 1e-8, extra_segments: int = 24,
                     max_panels: int = 200_000) -> tuple[np.ndarray, QuadratureInfo]:
    """The block of `spec` by adaptive quadrature, and its `QuadratureInfo`."""
    smin, smax = int(spec.index.min()) - extra_segments, int(spec.index.max()) + extra_segments
    res = _integrate(spec, smin, smax, rtol, max_panels)
    warn_unconverged(f"moving-load receptances at {spec.speed:g} m/s, sigma = {spec.sigma:.6g}", res, rtol)
    out = _assemble(spec, res, smin, smax)
    info = QuadratureInfo(panels=res.panels, nodes=int(res.nodes.size), segments=smax - smin + 1,
                          error_estimate=res.error, converged=res.converged)
    return out, info


def fallback_segments(speed: float, extra_segments: int | None) -> int:
    """Extra segments of the quadrature standing in for a block whose poles failed the guard."""
    return FALLBACK_SEGMENTS if extra_segments is None else extra_segments
