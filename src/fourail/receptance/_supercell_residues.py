"""Super-cell moving-load blocks by Floquet-pole residues (``docs/theory.md`` Section 11).

The block ``E[k, m](d) = (1/2 pi) int f_km(u) du`` over the real axis (the
integrand of `_supercell_floquet`) closes upwards for ``d >= 0`` and
downwards for ``d < 0`` where the damping law is analytic (constant and
viscous damping; causal damping above the axis). At a simple zero ``u_p`` of
``det M`` with ``M r = 0`` and ``l^T M = 0``,

.. math::
    \\operatorname{Res}_{u_p} T = \\frac{\\operatorname{diag}(N)\\, r\\, l^T}{l^T M' r},
    \\qquad
    \\operatorname{Res}_{u_p} f_{km} = -\\frac{1}{S_L}\\,
    \\frac{H_k (g_k^T \\operatorname{diag}(N) r)\\,(l^T \\hat g_m) H_m}{l^T M' r}\\, e^{i \\beta_k d},

rank one in ``(k, m)``: the block of every offset is one matrix product of
``(U, poles)`` by ``(poles, U)``. ``E = i h sum Res`` over the zeros of half
plane ``h``; zones of width ``b_S`` are kept to `extra_zones` beyond the
index range. ``M'`` by the four-point circle rule. Units: ``u`` [rad/m],
receptances [m/N].
"""

from __future__ import annotations

import math

import numpy as np

from ..components.supercell import SupercellTrack
from ._beam import receptance
from ._kernel import BlockSpec
from ._supercell_floquet import CellBranch, CellProblem
from ._supercell_poles import cell_poles

__all__ = ["cell_residues", "residue_block"]

_CIRCLE = np.exp(0.5j * np.pi * np.arange(4))


def cell_residues(pr: CellProblem, br: CellBranch, up: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(Nr, l, den)`` at the zeros `up`: ``diag(N) r`` and ``l`` ``(n, P)`` of the gauged ``M~`` and ``l^T M~' r``
    ``(n,)`` (the same as ``M``'s: ``l^T M r = 0 = M r`` removes the gauge's derivative)."""
    up = np.asarray(up, dtype=complex)
    n = up.size
    h = 1e-4 * pr.bs
    pts = np.concatenate([up, (up[:, None] + h * _CIRCLE[None, :]).ravel()])
    M, _, N, _, _ = pr.matrix(br, pts)
    M0 = M[:n]
    dM = np.mean(M[n:].reshape(n, 4, *M.shape[1:]) / (h * _CIRCLE)[None, :, None, None], axis=1)
    U, s, Vh = np.linalg.svd(M0)
    r = np.conj(Vh[:, -1, :])  # M r = 0
    l = np.conj(U[:, :, -1])  # l^T M = 0
    den = np.einsum("np,npq,nq->n", l, dM, r)
    return N[:n] * r, l, den


def residue_block(track: SupercellTrack, speed: float, sigma: float, rows, cols=None, offsets=(0.0,), *,
                  extra_zones: int | None = None) -> np.ndarray:
    """Block ``(len(offsets), len(rows), len(cols))`` [m/N] of a super-cell track by residues (analytic laws:
    constant and viscous damping, causal for ``d >= 0``)."""
    spec = BlockSpec.build(track.track, speed, sigma, rows, cols, offsets)
    pr = CellProblem(track, speed, spec.sigma)
    kind = track.damping.kind
    if kind == "hysteretic" or (kind == "causal" and np.any(spec.offsets < 0)):
        raise ValueError("residue_block: the closure needs a law analytic in the half plane")
    br = CellBranch(track, 0)
    bs, Lam = pr.bs, pr.period
    zones = 24 * track.cell.bays if extra_zones is None else int(extra_zones)
    index = spec.index
    u_lo = -(int(index.max()) + zones + 0.5) * bs
    u_hi = -(int(index.min()) - zones - 0.5) * bs
    U = index.size
    out = np.zeros((spec.offsets.size, U, U), dtype=complex)
    for h in (1, -1):
        sel = np.flatnonzero((spec.offsets >= 0) if h == 1 else (spec.offsets < 0))
        if not sel.size:
            continue
        up, complete = cell_poles(pr, br, (u_lo, u_hi), h)
        if not complete:
            raise RuntimeError('incomplete')
        Nr, l, den = cell_residues(pr, br, up)
        beta = up[:, None] + index[None, :] * bs  # (n, U)
        om = pr.omega(up)
        bp = br.rail.beam(om[:, None])
        with np.errstate(all="ignore"):
            H = receptance(bp, beta)
        # gauged null vectors: the phases e^{i beta_k x_p} less their e^{i u x_p}
        ph = np.exp(1j * np.multiply.outer(pr.x, index * bs))  # (P, U)
        a = H * (Nr @ np.conj(ph))  # H_k g_k^T diag(N) r
        b = H * (l @ ph)  # (l^T g^_m) H_m
        coef = (1j * h) * (-1.0 / Lam) / den
        for t in sel:
            d = spec.offsets[t]
            w = coef * np.exp(1j * up * d)
            out[t] = (a * w[:, None]).T @ b
            out[t] *= np.exp(1j * index * bs * d)[:, None]
    return out[:, spec.ri][:, :, spec.ci]
