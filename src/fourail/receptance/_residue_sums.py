"""Sums of the residue method: pole and leg terms of each half plane as one matrix product.

A *piece* is ``(u, weights, branch, h, kind)``: nodes ``u`` [rad/m] in half
plane ``h`` (``+1`` upper, ``-1`` lower), ``kind`` ``"pole"`` (weights ``i h
Res w``) or ``"leg"`` (leg quadrature weights over ``2 pi``). Per half plane
all nodes form one matrix ``Y[p, k] = H(u_p + k beta0, omega(u_p))``
[m^2/N], so the block of every offset ``d`` is ``(Y_r^T diag(coef exp(i u
d))) Y_c`` times the index phases ``exp(i k beta0 d)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import math

import numpy as np

from ._beam import receptance
from ._contour import real_contribution, real_contribution_contracted, real_contribution_row_contracted
from ._floquet import Branch, Problem, dispersion_slope
from ._kernel import BlockSpec

__all__ = ["residues", "free_rail_columns", "NodeRequest", "node_values", "column_jobs", "HalfPlane", "half_planes",
           "RowMirror", "row_mirror", "block_sum", "contracted_sum", "row_contracted_nodes", "progression_runs"]


def residues(pr: Problem, br: Branch, up: np.ndarray, steps: bool = False):
    """``Res_{u_p} w`` [rad/m] at the Floquet poles `up`, ``w = -(N/L)(C1 - C)(C2 - C)/P``; with `steps` also the
    Newton step ``|P/P'|`` at each pole relative to ``1 + |u|`` (how well it is located, from the same
    evaluation; inf where not finite)."""
    return _residues_from(pr.dP_du(br, up, parts=True), up, pr.L, steps)


def _residues_from(slope: tuple, up: np.ndarray, L: float, steps: bool):
    """`residues` from the dispersion function's ``(P, P', (C1 - C)(C2 - C), N)`` at the poles."""
    P, dP, dd, N = slope
    # dd and dP both grow like cos(u L)^2: far from the real axis (|Im u| L ~ 350, poles next to a
    # sleeper-resonance pole of kappa at creeping speeds) their product with N overflows, their ratio does not
    res = -(N / L) * (dd / dP)
    if not steps:
        return res
    with np.errstate(all="ignore"):
        step = np.abs(P / dP) / (1.0 + np.abs(up))
    return res, np.where(np.isfinite(step), step, np.inf)


def free_rail_columns(pr: Problem, br: Branch, u: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``H(u + k beta0, omega(u))`` for every node (rows) and index ``k`` (columns)."""
    om = pr.omega(u)
    bp = br.beam(om[:, None])
    with np.errstate(all="ignore"):
        return receptance(bp, u[:, None] + index[None, :] * pr.b0)


def _w(pr: Problem, br: Branch, u: np.ndarray) -> np.ndarray:
    """``w = -kappa/(1 + kappa S)`` at complex `u` (the leg nodes)."""
    return _w_at(br, pr.omega(u), u, pr.L)


def _w_at(br: Branch, om: np.ndarray, u: np.ndarray, L: float) -> np.ndarray:
    """`_w` at the frequencies `om` of the nodes `u` (a branch of per-node arrays: several problems at once)."""
    with np.errstate(all="ignore"):
        C = np.cos(u * L)
        A1, A2, C1, C2 = br.lattice(om)
        S = A1 / (C1 - C) + A2 / (C2 - C)
    N, Ds = br.support(om)
    kappa = N / (Ds * L)
    # far from the real axis cos uL overflows and S vanishes exponentially
    S = np.where(np.abs(np.imag(u)) * L > 600.0, 0.0, S)
    return -kappa / (1.0 + kappa * S)


class NodeRequest:
    """What a block asks of `_residues._run_steps` (a generator stage), answered in order by `node_values`: per
    job ``("residues", problem, branch, poles)`` the residues and Newton steps (`residues`), or ``("columns",
    problem, branch, nodes, index, leg)`` the free-rail columns (`free_rail_columns`) and, for leg nodes, ``w``
    (None for poles)."""

    def __init__(self, jobs: list) -> None:
        self.jobs = jobs


def node_values(jobs: list) -> list:
    """The answers to `NodeRequest` jobs: the jobs of several problems that can share one evaluation (`Stacked`:
    one sleeper spacing, rail theory and damping law; the columns of one index) in one per kind, element by
    element the arithmetic of each alone; the others one by one."""
    from ._pole_search import Stacked

    out: list = [None] * len(jobs)
    sets: dict = {}
    for i, job in enumerate(jobs):
        pr, br = job[1], job[2]
        key = (job[0], pr.L, br.timoshenko, br.kind, job[4].tobytes() if job[0] == "columns" else None)
        sets.setdefault(key, []).append(i)
    for members in sets.values():
        pairs = [(jobs[i][1], jobs[i][2]) for i in members]
        if len({(id(pr.track), pr.c) for pr, _ in pairs}) < 2 or not Stacked.compatible(pairs):
            for i in members:
                out[i] = _node_value(jobs[i])
            continue
        stacked = Stacked([pr for pr, _ in pairs], [br for _, br in pairs])
        u = [jobs[i][3] for i in members]
        sizes = [v.size for v in u]
        g = np.repeat(np.arange(len(members)), sizes)
        cuts = np.cumsum(sizes)[:-1]  # each job's nodes, contiguous
        u = np.concatenate(u)
        om = stacked.sigma[g] * stacked.W0[g] - u * stacked.c[g]  # Problem.omega, node by node
        if jobs[members[0]][0] == "residues":
            with np.errstate(all="ignore"):
                slope = dispersion_slope(stacked.branch(np.repeat(g, 5)), om, u, stacked.L, stacked.c[g], parts=True)
            values = _residues_from(slope, u, stacked.L, True)
            parts = list(zip(np.split(values[0], cuts), np.split(values[1], cuts)))
        else:
            index = jobs[members[0]][4]
            br = stacked.branch(g)
            bp = br.beam(om)
            bp.omega, bp.EI, bp.GA = om[:, None], bp.EI[:, None], bp.GA[:, None]
            bp.rhoA, bp.rhoI = np.asarray(bp.rhoA)[:, None], np.asarray(bp.rhoI)[:, None]
            with np.errstate(all="ignore"):
                Y = receptance(bp, u[:, None] + index[None, :] * pairs[0][0].b0)
            leg = np.repeat([jobs[i][5] for i in members], [jobs[i][3].size for i in members])
            w = np.zeros(u.size, dtype=complex)
            if leg.any():
                w[leg] = _w_at(stacked.branch(g[leg]), om[leg], u[leg], stacked.L)
            parts = [(y, v if jobs[i][5] else None)
                     for i, y, v in zip(members, np.split(Y, cuts), np.split(w, cuts))]
        for i, part in zip(members, parts):
            out[i] = part
    return out


def _node_value(job: tuple):
    """One `NodeRequest` job alone."""
    if job[0] == "residues":
        return residues(job[1], job[2], job[3], steps=True)
    _, pr, br, u, index, leg = job
    return free_rail_columns(pr, br, u, index), (_w(pr, br, u) if leg else None)


@dataclass(frozen=True, eq=False)
class HalfPlane:
    """The nodes of one half plane: ``u``, columns ``Y``, pole/leg weights and free-term weights."""

    u: np.ndarray
    Y: np.ndarray
    wpole: np.ndarray
    wfree: np.ndarray
    has_free: bool
    #: `_progression_product`'s ramps ``exp(i u r h)`` per step ``h`` (the same for every run of a pass-by)
    ramps: dict = field(default_factory=dict, compare=False, repr=False)


def column_jobs(pr: Problem, spec: BlockSpec, pieces: list, needed: list) -> list:
    """The `NodeRequest` jobs of `half_planes`: one per piece of a needed half plane with nodes."""
    return [("columns", pr, p[2], p[0], spec.index, p[4] == "leg") for p in pieces if p[3] in needed and p[0].size]


def half_planes(pr: Problem, spec: BlockSpec, pieces: list, needed: list, u_lo: float, u_hi: float,
                values: list | None = None):
    """`HalfPlane` (or None) per needed half plane, and the outermost zones' pole-term bounds (truncation estimate);
    `values`: the answers to `column_jobs` (else computed here)."""
    b0 = pr.b0
    halves = {}
    tail_terms = []
    if values is None:
        values = [_node_value(job) for job in column_jobs(pr, spec, pieces, needed)]
    found = iter(values)
    answer = {id(p): next(found) for p in pieces if p[3] in needed and p[0].size}
    for h in needed:
        sel = [p for p in pieces if p[3] == h and p[0].size]
        if not sel:
            halves[h] = None
            continue
        u = np.concatenate([p[0] for p in sel])
        Y = np.concatenate([answer[id(p)][0] for p in sel])
        # pole terms: wts; leg terms: wts * w (and the free-rail term wts on the diagonal)
        wpole = np.concatenate([p[1] * answer[id(p)][1] if p[4] == "leg" else p[1] for p in sel])
        wfree = np.concatenate([p[1] if p[4] == "leg" else np.zeros(p[0].size, complex) for p in sel])
        halves[h] = HalfPlane(u, Y, wpole, wfree, bool(np.any(wfree != 0)))
        pole = np.concatenate([np.full(p[0].size, p[4] == "pole") for p in sel])
        outer = pole & ((u.real < u_lo + b0) | (u.real >= u_hi - b0))
        if np.any(outer):
            Yo = np.abs(Y[outer])
            tail_terms.append(float(np.sum(np.abs(wpole[outer]) * Yo[:, spec.ri].max(axis=1)
                                           * Yo[:, spec.ci].max(axis=1))))
    return halves, tail_terms


@dataclass(frozen=True, eq=False)
class RowMirror:
    """Rows assembled (`calc`) and, if `active`, how the others follow by conjugation."""

    active: bool
    calc: np.ndarray
    shift_k: int


def row_mirror(spec: BlockSpec) -> RowMirror:
    """Rows to assemble: for ``sigma`` = 0 or 1/2 with real responses row ``-k - 2 sigma`` is the conjugate of ``k``."""
    rows, cols, sigma = spec.rows, spec.cols, spec.sigma
    shift_k = int(round(2.0 * sigma))
    real_time = spec.track.damping.real_time and sigma in (0.0, 0.5)
    active = bool(real_time and np.all(np.isin(-rows - shift_k, rows)) and np.all(np.isin(-cols - shift_k, cols)))
    calc = rows >= -rows - shift_k if active else np.ones(rows.size, bool)
    return RowMirror(active, calc, shift_k)


def _assemble(spec: BlockSpec, half: HalfPlane | None, real, mirror: RowMirror, ds: np.ndarray) -> np.ndarray:
    """Rows `mirror.calc` of the blocks of offsets `ds` (all closed in the half plane of `half`)."""
    b0, index, cols, ci = spec.track.beta0, spec.index, spec.cols, spec.ci
    rc, ric = spec.rows[mirror.calc], spec.ri[mirror.calc]
    E = np.zeros((ds.size, rc.size, cols.size), dtype=complex)
    rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])  # (D, n_index)
    if half is not None:
        u, Y = half.u, half.Y
        nu = np.exp(1j * ds[:, None] * u[None, :])  # exp(i u d), (D, P)
        left = (half.wpole[None, :] * nu)[:, None, :] * Y[:, ric].T[None]  # (D, R, P)
        E += (left.reshape(-1, u.size) @ Y[:, ci]).reshape(E.shape)
        E *= rho[:, ric][:, :, None]
        if half.has_free:
            free = ((half.wfree[None, :] * nu) @ Y) * rho  # (D, n_index)
            ii, jj = np.nonzero(rc[:, None] == cols[None, :])
            E[:, ii, jj] += free[:, ci[jj]]
    if real is not None:
        E += real_contribution(real, index, rc, cols, ric, ci, b0, ds)
    return E


def block_sum(spec: BlockSpec, half: HalfPlane | None, real, mirror: RowMirror, ds: np.ndarray) -> np.ndarray:
    """The full ``(len(ds), rows, cols)`` block [m/N] at the offsets `ds`, closed in the half plane of `half`."""
    part = _assemble(spec, half, real, mirror, ds)
    if not mirror.active:
        return part
    rows, cols, calc, shift_k = spec.rows, spec.cols, mirror.calc, mirror.shift_k
    rc = rows[calc]
    out = np.empty((ds.size, rows.size, cols.size), dtype=complex)
    out[:, calc] = part
    pos_r = np.searchsorted(rc, -rows[~calc] - shift_k) if np.all(np.diff(rc) > 0) else \
        np.array([int(np.nonzero(rc == v)[0][0]) for v in -rows[~calc] - shift_k])
    order = np.argsort(cols)
    pos_c = order[np.searchsorted(cols, -cols - shift_k, sorter=order)]
    out[:, ~calc] = np.conj(part[:, pos_r][:, :, pos_c])
    return out


def contracted_sum(spec: BlockSpec, half: HalfPlane | None, real, ds: np.ndarray,
                   node: np.ndarray | None = None) -> np.ndarray:
    """``sum_j E[d][i, j] spec.weights[j, :]`` at the offsets `ds`, closed in one half plane, block never formed
    (`node`: with row weights, their `row_contracted_nodes`)."""
    if spec.row_weights is not None:
        return _row_contracted_sum(spec, half, real, ds, node)
    b0, index, rows, cols, ri, ci, wts = (spec.track.beta0, spec.index, spec.rows, spec.cols, spec.ri, spec.ci,
                                         spec.weights)
    out = np.zeros((ds.size, rows.size, wts.shape[1]), dtype=complex)
    rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])
    if half is not None:
        u, Y = half.u, half.Y
        nu_t = np.exp(1j * u[:, None] * ds[None, :])  # (P, D)
        yw = Y[:, ci] @ wts  # (P, q)
        wy = (half.wpole[:, None] * nu_t)[:, :, None] * yw[:, None, :]  # (P, D, q), contiguous
        P = u.size
        # one matrix product (R, P) @ (P, D q)
        out += (Y[:, ri].T @ wy.reshape(P, -1)).reshape(ri.size, ds.size, -1).transpose(1, 0, 2)
        out *= rho[:, ri][:, :, None]
        if half.has_free:
            free = ((half.wfree[:, None] * nu_t).T @ Y) * rho
            ii, jj = np.nonzero(rows[:, None] == cols[None, :])
            out[:, ii, :] += free[:, ci[jj]][:, :, None] * wts[jj][None]
    if real is not None:
        out += real_contribution_contracted(real, index, rows, cols, ri, ci, b0, ds, wts)
    return out


def row_contracted_nodes(spec: BlockSpec, half: HalfPlane) -> np.ndarray:
    """The node weights ``(nodes, X q)`` of `_row_contracted_sum` (independent of the offsets: made once per
    selection of points and loads)."""
    rows, cols, ri, ci, wts, rw = spec.rows, spec.cols, spec.ri, spec.ci, spec.weights, spec.row_weights
    Y = half.Y
    Z = Y[:, ri] @ rw  # (P, X)
    yw = Y[:, ci] @ wts  # (P, q)
    node = half.wpole[:, None, None] * Z[:, :, None] * yw[:, None, :]  # (P, X, q)
    if half.has_free:  # the diagonal rows k_i = m_j: free term y_m exp(i (u + k beta0) d)
        ii, jj = np.nonzero(rows[:, None] == cols[None, :])
        pair = (rw[ii][:, :, None] * wts[jj][:, None, :]).reshape(ii.size, -1)  # (i, X q): one product
        node = node + half.wfree[:, None, None] * (Y[:, ci[jj]] @ pair).reshape(node.shape)
    return node.reshape(half.u.size, -1)


def _row_contracted_sum(spec: BlockSpec, half: HalfPlane | None, real, ds: np.ndarray,
                        node: np.ndarray | None = None) -> np.ndarray:
    """`contracted_sum` with the rows contracted too: they meet the nodes before the offsets (``nodes x X x q``;
    `node`: `row_contracted_nodes`, if already made)."""
    b0, index, rows, cols, ri, ci, wts, rw = (spec.track.beta0, spec.index, spec.rows, spec.cols, spec.ri,
                                             spec.ci, spec.weights, spec.row_weights)
    nx, nq = rw.shape[1], wts.shape[1]
    out = np.zeros((ds.size, nx, nq), dtype=complex)
    if half is not None:
        if node is None:
            node = row_contracted_nodes(spec, half)
        out += _decayed_product(half.u, node, ds, half.ramps).reshape(ds.size, nx, nq)
    if real is not None:
        out += real_contribution_row_contracted(real, index, rows, cols, ri, ci, b0, ds, wts, rw)
    return out


_NEGLIGIBLE = 1e-17  # terms below this fraction of the largest node weight are left out of a block of offsets
_BLOCK = 512  # offsets per block of `_decayed_product`


def _node_sizes(node: np.ndarray) -> tuple[np.ndarray, float]:
    """``ln`` of each node's largest weight, and the ``ln`` of `_NEGLIGIBLE` times the largest of all."""
    size = np.log(np.max(np.abs(node), axis=1) + 1e-300)
    return size, float(size.max()) + float(np.log(_NEGLIGIBLE))


def _decayed_product(u: np.ndarray, node: np.ndarray, ds: np.ndarray, ramps: dict | None = None) -> np.ndarray:
    """``exp(i ds u^T) @ node`` without the nodes decayed below `_NEGLIGIBLE` over each block of offsets (one run of
    equally spaced offsets, a pass-by's record: `_progression_product`, its ramps kept in `ramps`)."""
    if ds.size <= _BLOCK:
        return np.exp(1j * np.multiply.outer(ds, u)) @ node
    ramped = _progression_product(u, node, ds, ramps)
    if ramped is not None:
        return ramped
    size, floor = _node_sizes(node)
    order = np.argsort(np.abs(ds), kind="stable")
    out = np.empty((ds.size, node.shape[1]), dtype=complex)
    for start in range(0, ds.size, _BLOCK):
        idx = order[start:start + _BLOCK]
        d = ds[idx]
        keep = size + np.maximum(-u.imag * d.min(), -u.imag * d.max()) >= floor
        out[idx] = np.exp(1j * np.multiply.outer(d, u[keep])) @ node[keep]
    return out


def _progression_product(u: np.ndarray, node: np.ndarray, ds: np.ndarray,
                         ramps: dict | None = None) -> np.ndarray | None:
    """`_decayed_product` of offsets that are one run ``d_0 + i h`` (either order; else None), in one matrix product.

    Sorted from the load outwards, ``d_0 + (b B + r) h`` gives ``exp(i u d) = A[b] R[r]`` with ``A[b] = exp(i u
    (d_0 + b B h))`` and ``R[r] = exp(i u r h)`` (both of modulus <= 1 for the nodes of the side's half plane):
    ``(B, P) @ (P, blocks x columns)``. ``R`` depends on the step alone (kept in `ramps` for the other runs of
    the same step); ``A[b]`` is ``A[b0] exp(i u B h)^(b - b0)`` over a group of blocks, a running product. Groups
    of blocks leave out the nodes decayed below `_NEGLIGIBLE` of the largest at their first offset (the far part
    of a record keeps only the slowly decaying waves).
    """
    D = ds.size
    h = (ds[-1] - ds[0]) / (D - 1)
    if h == 0.0 or not np.all(np.abs(np.diff(ds) - h) <= 1e-9 * abs(h)):
        return None
    flip = abs(ds[-1]) < abs(ds[0])  # start at the offset nearest the load
    d0, h = (ds[-1], -h) if flip else (ds[0], h)
    B = int(min(max(16, math.isqrt(D)), D))  # P (D/B + B) exponentials: fewest near sqrt(D)
    nb = -(-D // B)
    cols = node.shape[1]
    starts = d0 + h * B * np.arange(nb)  # first offset of each block, from the load outwards
    reach, u, node, R, step = _by_reach(u, node, h, B, ramps)
    out = np.empty((nb, B, cols), dtype=complex)
    group = max(1, nb // 8)  # blocks sharing one set of kept nodes
    for b0 in range(0, nb, group):
        b1 = min(nb, b0 + group)
        k = int(np.count_nonzero(reach >= abs(starts[b0])))  # at the block's start: its largest
        if not k:
            out[b0:b1] = 0.0
            continue
        A = np.empty((b1 - b0, k), dtype=complex)  # (blocks, P_kept)
        A[0] = np.exp(1j * u[:k] * starts[b0])
        A[1:] = step[:k]
        np.cumprod(A, axis=0, out=A)
        M = (A.T[:, :, None] * node[:k, None, :]).reshape(k, (b1 - b0) * cols)
        out[b0:b1] = (R[:, :k] @ M).reshape(B, b1 - b0, cols).transpose(1, 0, 2)
    out = out.reshape(nb * B, cols)[:D]
    return out[::-1] if flip else out


def _by_reach(u: np.ndarray, node: np.ndarray, h: float, B: int, ramps: dict | None) -> tuple:
    """The nodes in order of their reach, with the ramps ``R = exp(i u r h)`` (``B`` rows, kept in `ramps` per
    step) and the block step ``exp(i u B h)`` (modulus <= 1) in that order: ``(reach, u, node, R, step)``.

    Node p is kept at a block starting at ``|d| = t`` while ``size_p - max(gamma_p, 0) t >= floor`` (``gamma_p``
    its decay rate outwards): up to its reach; in order of reach the nodes kept are a leading run."""
    R = None if ramps is None else ramps.get(h)
    if R is None or R.shape[0] < B:
        R = np.exp(1j * np.multiply.outer(h * np.arange(B), u))  # (B, P)
        if ramps is not None:
            ramps[h] = R
    size, floor = _node_sizes(node)
    gamma = np.maximum(u.imag * math.copysign(1.0, h), 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        reach = np.where(size < floor, -np.inf, np.where(gamma > 0.0, (size - floor) / gamma, np.inf))
    order = np.argsort(-reach, kind="stable")
    u = u[order]
    return reach[order], u, node[order], R[:B][:, order], np.exp(1j * u * (B * h))


def progression_runs(u: np.ndarray, node: np.ndarray, starts: np.ndarray, lengths: np.ndarray, h: float,
                     ramps: dict | None = None) -> list[np.ndarray]:
    """`_progression_product` of several runs of one step at once: run ``j`` is the offsets ``starts[j] + i h``
    (``i = 0 .. lengths[j] - 1``, from the load outwards: ``Im u h >= 0``) with its own column ``node[:, j]``.

    All runs' blocks of ``B ~ sqrt(mean length)`` offsets are columns of the same products ``R (A ⊙ c)ᵀ``
    (one matrix product per group of blocks at like distances from the load, instead of several per run:
    short runs, e.g. the samples between two wheels, made small products). Returns the ``lengths[j]`` sums of
    each run.
    """
    starts = np.asarray(starts, dtype=float)
    lengths = np.asarray(lengths, dtype=int)
    J = starts.size
    B = int(min(max(16, math.isqrt(max(1, int(lengths.mean())))), lengths.max()))
    nbs = -(-lengths // B)
    reach, u, node, R, step = _by_reach(u, node, h, B, ramps)
    # every block's start exp(i u s) by a running product along its run
    A = np.empty((int(nbs.sum()), u.size), dtype=complex)
    first = np.concatenate([[0], np.cumsum(nbs)[:-1]])
    A[first] = np.exp(1j * np.multiply.outer(starts, u))
    rest = np.ones(A.shape[0], dtype=bool)
    rest[first] = False
    A[rest] = step
    for j in range(J):
        np.cumprod(A[first[j]:first[j] + nbs[j]], axis=0, out=A[first[j]:first[j] + nbs[j]])
    run = np.repeat(np.arange(J), nbs)
    dist = np.abs(np.repeat(starts, nbs) + h * B * (np.arange(A.shape[0]) - np.repeat(first, nbs)))
    by = np.argsort(dist, kind="stable")
    out = np.empty((A.shape[0], B), dtype=complex)
    group = max(1, -(-A.shape[0] // 8))
    for g0 in range(0, by.size, group):
        blk = by[g0:g0 + group]
        k = int(np.count_nonzero(reach >= dist[blk[0]]))  # at the nearest block: its largest
        if not k:
            out[blk] = 0.0
            continue
        M = A[blk, :k].T * node[:k, run[blk]]  # (k, blocks)
        out[blk] = (R[:, :k] @ M).T
    return [out[first[j]:first[j] + nbs[j]].reshape(-1)[:lengths[j]] for j in range(J)]
