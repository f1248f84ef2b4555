"""The super-cell's wavenumber quadrature: its integrand per node, panels and sum (`supercell_moving`,
``docs/theory.md`` Section 11); shared by the super-cell residue method for its real interval."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..components.supercell import SupercellTrack
from ..arrays import sorted_groups
from ._beam import BeamProperties, dynamic_stiffness, receptance
from ._gauss_kronrod import adaptive_gauss_kronrod, phase_weights, warn_unconverged
from ._kernel import BlockSpec, receptance_scale
from ._phased_lattice import phased_lattice_sum

__all__ = ["Cell", "segment_panels", "interval_panels", "integrate_panels"]

_CHUNK = 1024  # nodes assembled at a time
_ROUND = 30_720  # nodes of the adaptive rule's round evaluated at a time


@dataclasses.dataclass(frozen=True, eq=False)
class Cell:
    """The point elements of a super-cell (`SupercellTrack.element_positions`) and its period."""

    track: SupercellTrack
    x: np.ndarray
    period: float

    @classmethod
    def of(cls, track: SupercellTrack) -> "Cell":
        return cls(track=track, x=track.element_positions, period=track.length)

    @property
    def beta_s(self) -> float:
        return 2 * math.pi / self.period


def _home_values(cell: Cell, speed: float, sigma: float, s: np.ndarray, q: np.ndarray):
    """Per node: ``(omega, T, b, a, den)`` of the module's home split."""
    base = cell.track.track
    Lam, bs = cell.period, cell.beta_s
    om = (s + sigma) * bs * speed - q * speed
    bp = BeamProperties(base, om)
    x = cell.x
    P = x.size
    delta = (x[:, None] - x[None, :]).ravel()  # Delta_pq = x_p - x_q
    G = phased_lattice_sum(bp, q, delta, Lam).reshape(q.size, P, P) / Lam
    kd = cell.track.element_stiffness(om)  # (n, P)
    A = np.eye(P)[None] + G * kd[:, None, :]
    Ainv = np.linalg.inv(A)
    Tp = kd[:, :, None] * Ainv  # Sd A^-1
    gh = np.exp(1j * q[:, None] * x[None, :])  # \hat g_h
    b = np.einsum("npq,nq->np", Tp, gh)
    a = np.einsum("np,npq->nq", 1.0 / gh, Tp)
    gamma = np.einsum("np,np->n", a, gh)
    den = Lam * dynamic_stiffness(bp, q) + gamma
    T = Tp - b[:, :, None] * a[:, None, :] / den[:, None, None]
    return om, T, b, a, den


def _waves(cell: Cell, om: np.ndarray, q: np.ndarray, s: np.ndarray, index: np.ndarray):
    """Free-rail ``H_k`` (home 0) ``(n, U)``, the phases ``e^{i beta_k x_p}`` ``(n, P, U)`` and the home flag."""
    base = cell.track.track
    bp = BeamProperties(base, om)
    bp2 = bp.with_arrays(om[:, None], np.broadcast_to(bp.EI, om.shape)[:, None],
                         np.broadcast_to(bp.GA, om.shape)[:, None])
    beta = q[:, None] + (index[None, :] - s[:, None]) * cell.beta_s
    home = index[None, :] == s[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        H = np.where(home, 0.0, receptance(bp2, beta))
    # e^{i beta_k x_p} = e^{i (q - s b_S) x_p} e^{i k b_S x_p}: a node part times an index part, no exp per entry
    node = np.exp(1j * np.multiply.outer(q - s * cell.beta_s, cell.x))  # (n, P)
    idx = np.exp(1j * np.multiply.outer(cell.x, index * cell.beta_s))  # (P, U)
    return H, node[:, :, None] * idx[None, :, :], home


def _node_block(cell: Cell, vals, q, s, index, rows: np.ndarray | None = None):
    """Per node over the index union: ``(R, Y, hc, hr, H, home)``; ``E = sum_n R_n^T T_n Y_n (-w_n / S_L)`` plus
    the home rows and columns ``hc``, ``hr`` and the free rail ``H`` on the diagonal. `rows` (positions in
    `index`, default all): the rows of ``R`` and ``hc`` computed."""
    om, T, b, a, den = vals
    H, ph, home = _waves(cell, om, q, s, index)
    Y = ph * H[:, None, :]  # \hat g_k H_k
    if rows is None:
        R = np.conjugate(ph, out=ph)  # real beta: 1/ph = conj(ph)
        R *= H[:, None, :]  # g_k H_k
        hrow = home
    else:
        R = np.conjugate(ph[:, :, rows]) * H[:, None, rows]
        hrow = home[:, rows]
    hc = -np.einsum("npk,np->nk", R, b) / den[:, None]
    hr = -np.einsum("nq,nqm->nm", a, Y) / den[:, None]
    hc = np.where(hrow, (cell.period / den)[:, None], hc)
    hr = np.where(home, 0.0, hr)
    return R, Y, hc, hr, H, home


def _indicator(cell: Cell, vals, q, s, window: int, span: tuple[int, int] | None = None) -> np.ndarray:
    """Refinement functions: the diagonal and first super-diagonal of the block within `window` of home; for a
    node whose home lies more than `window` outside the index range `span` (the extra segments), those of the
    `2 window + 1` indices of the range nearest it (what it adds to the block asked for: the entries at its home
    are not asked for, and resolving them refined the far segments most)."""
    rel = np.arange(-window, window + 1)  # indices relative to each node's home
    R, Y, hc, hr, H, home = _node_block(cell, vals, q, np.zeros_like(s), rel)
    prod, off = _near_diagonal(cell, vals, R, Y, H)
    prod[:, window] = hc[:, window]
    off[:, window - 1] = hc[:, window - 1]  # (k = -1, m = 0): the home column
    off[:, window] = hr[:, window + 1]  # (k = 0, m = 1): the home row
    out = np.concatenate([prod, off], axis=1)
    if span is None:
        return out
    lo, hi = span
    for far, edge in ((s < lo - window, np.arange(lo, lo + 2 * window + 1)),
                      (s > hi + window, np.arange(hi - 2 * window, hi + 1))):
        if far.any():
            v = tuple(x[far] for x in vals)
            R, Y, _, _, H, _ = _node_block(cell, v, q[far], s[far], edge)  # no home among them
            out[far] = np.concatenate(_near_diagonal(cell, v, R, Y, H), axis=1)
    return out


def _near_diagonal(cell: Cell, vals, R, Y, H) -> tuple[np.ndarray, np.ndarray]:
    """Per node, the diagonal (free rail included) and first super-diagonal of ``R^T T Y (-1/S_L)`` over the
    indices of `R` and `Y`."""
    C = np.matmul(vals[1] * (-1.0 / cell.period), Y)
    return (np.einsum("npk,npk->nk", R, C) + H, np.einsum("npk,npk->nk", R[:, :, :-1], C[:, :, 1:]))


@dataclasses.dataclass(frozen=True)
class _Groups:
    """Nodes grouped by the row they add to: ``target[rows[i]] += values[i]`` as one sum per row (``np.add.at``
    goes element by element), the grouping made once for every offset."""

    nodes: np.ndarray  # the nodes, sorted by row
    rows: np.ndarray  # the distinct rows
    starts: np.ndarray  # where each row's nodes start in `nodes`

    @classmethod
    def of(cls, nodes: np.ndarray, rows: np.ndarray) -> "_Groups":
        order, distinct, starts = sorted_groups(rows)
        return cls(nodes[order], distinct, starts)

    def add(self, target: np.ndarray, values: np.ndarray, weights: np.ndarray) -> None:
        """``target[row] += sum over the row's nodes of values * weights`` (values per node, ``(n, U)``)."""
        if self.nodes.size:
            v = values[self.nodes] * weights[self.nodes, None]
            target[self.rows] += np.add.reduceat(v, self.starts, axis=0)


def segment_panels(segments: np.ndarray, sigma: float, bs: float, split: bool):
    """Initial panels ``(lo, hi, segment)`` in ``q`` of whole segments: four per segment, split where ``omega_s =
    0`` (`split`: the hysteretic law's jump, or ``sigma = 0``)."""
    lo_l, hi_l, seg_l = [], [], []
    edges = np.linspace(-0.5 * bs, 0.5 * bs, 5)
    for sg in segments:
        e = edges
        qz = (sg + sigma) * bs  # omega_s(qz) = 0
        if split and -0.5 * bs < qz < 0.5 * bs and not np.any(np.isclose(e, qz, rtol=0, atol=1e-12 * bs)):
            e = np.sort(np.append(e, qz))
        lo_l.append(e[:-1])
        hi_l.append(e[1:])
        seg_l.append(np.full(e.size - 1, sg))
    return np.concatenate(lo_l), np.concatenate(hi_l), np.concatenate(seg_l)


def interval_panels(u_a: float, u_b: float, sigma: float, bs: float):
    """Initial panels ``(lo, hi, segment)`` in ``q`` of the interval ``u_a <= u = q - s b_S <= u_b``: cut at the
    segments' edges and at ``omega = 0`` (``u = sigma b_S``), four panels per piece."""
    cuts = [u_a, u_b, sigma * bs] + [(n + 0.5) * bs for n in range(math.floor(u_a / bs) - 1, math.ceil(u_b / bs) + 1)]
    cuts = np.array(sorted({v for v in cuts if u_a <= v <= u_b}))
    lo_l, hi_l, seg_l = [], [], []
    for a, b in zip(cuts[:-1], cuts[1:]):
        sg = -int(round(0.5 * (a + b) / bs))  # the segment holding u in (a, b): q = u + s b_S
        e = np.linspace(a, b, 5) + sg * bs
        lo_l.append(e[:-1])
        hi_l.append(e[1:])
        seg_l.append(np.full(e.size - 1, sg))
    return np.concatenate(lo_l), np.concatenate(hi_l), np.concatenate(seg_l)


def integrate_panels(cell: Cell, c: float, spec: BlockSpec, lo: np.ndarray, hi: np.ndarray, seg: np.ndarray,
                     window: int, rtol: float, max_panels: int, mirror: bool = False):
    """``(res, out)``: the adaptive quadrature over the panels and its block ``(offsets, U, U)`` over the index
    union, without the free rail's tail (`mirror`: rows of ``sigma = 0, 1/2`` as conjugates, for the whole axis)."""
    track = cell.track
    bs, Lam = cell.beta_s, cell.period
    atol = rtol * receptance_scale(track.track)
    span = (int(spec.index.min()), int(spec.index.max()))

    def evaluate(qn, tags):
        (sn,) = tags
        parts = []
        for i in range(0, qn.size, _ROUND):  # bounded temporaries ((n, P, P) and the phased sums per node)
            q_i, s_i = qn[i:i + _ROUND], sn[i:i + _ROUND]
            vals = _home_values(cell, c, spec.sigma, s_i, q_i)
            parts.append((vals, _indicator(cell, vals, q_i, s_i, window, span)))
        if len(parts) == 1:
            return parts[0]
        return (tuple(np.concatenate([p[0][k] for p in parts]) for k in range(len(parts[0][0]))),
                np.concatenate([p[1] for p in parts]))

    res = adaptive_gauss_kronrod(lo, hi, (seg,), evaluate, lambda half: 0.25 * atol * (2 * half / track.track.beta0),
                                 norm=2 * math.pi, max_panels=max_panels)
    warn_unconverged(f"super-cell moving-load receptances at {c:g} m/s, sigma = {spec.sigma:.6g}", res, rtol)
    index, offs = spec.index, spec.offsets
    U = index.size
    out = np.zeros((offs.size, U, U), dtype=complex)
    qn, wt, (sn,) = res.nodes, res.weights, res.tags
    wn_all = phase_weights(qn - sn * bs, wt, offs)  # (D, n)
    # real time responses: for sigma = 0 or 1/2 row -k - 2 sigma is the conjugate of row k (columns mirrored
    # alike), so only the rows k >= -k - 2 sigma are integrated
    shift = int(round(2.0 * spec.sigma))
    partner = np.searchsorted(index, -index - shift)
    mirror = (mirror and track.damping.real_time and spec.sigma in (0.0, 0.5) and np.all(partner < U)
              and np.array_equal(index[np.clip(partner, 0, U - 1)], -index - shift))
    calc = np.flatnonzero(index >= -index - shift) if mirror else np.arange(U)
    where = np.full(U, -1)
    where[calc] = np.arange(calc.size)  # row position in the computed rows
    for lo_i in range(0, qn.size, _CHUNK):
        sl = slice(lo_i, lo_i + _CHUNK)
        vals = tuple(v[sl] for v in res.values)
        R, Y, hc, hr, H, home = _node_block(cell, vals, qn[sl], sn[sl], index, calc if mirror else None)
        n, P, Uc = R.shape
        Rf = R.reshape(n * P, Uc)
        hidx = np.searchsorted(index, sn[sl])
        hn = np.nonzero((hidx < U) & (index[np.clip(hidx, 0, U - 1)] == sn[sl]))[0]  # nodes whose home is in index
        home_cols = _Groups.of(hn, hidx[hn])
        hr_n = hn[where[hidx[hn]] >= 0]  # ... and among the rows computed
        home_rows = _Groups.of(hr_n, where[hidx[hr_n]])
        for t in range(offs.size):
            wn = wn_all[t, sl]
            # the node weights and -1/S_L in the P x P factor T, not in the (n, P, U) arrays
            Cf = np.matmul(vals[1] * (-wn / Lam)[:, None, None], Y).reshape(n * P, U)
            E = Rf.T @ Cf
            E[np.arange(Uc), calc] += (wn @ H)[calc]
            home_cols.add(E.T, hc, wn)
            home_rows.add(E, hr, wn)
            out[t, calc] += E
    if mirror:
        rest = np.flatnonzero(where < 0)
        out[:, rest] = np.conj(out[:, partner[rest]][:, :, partner])
    for t, d in enumerate(offs):
        out[t] *= np.exp(1j * index * bs * d)[:, None]
    return res, out
