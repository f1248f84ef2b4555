"""Contour pieces of the residue method: vertical legs and the real-axis part around ``omega = 0``.

With hysteretic damping the integrand jumps at ``omega = 0``. A short
real-axis interval around the jump is integrated directly (`real_parts`: the
regularised integrand of `_kernel`, the loop of `_gauss_kronrod`), and each
side is closed by a vertical leg (`legs`) placed away from the poles
(`leg_position`, `free_poles`). A leg's integrand decays like ``t^-2`` beyond
``|u0 + k beta0|``: Gauss-Legendre on panels doubling from 0.5 to ``t_max``
(the power of 2 at or above the largest ``|k| beta0``) plus a mapped tail is
exact to rounding (paper track, K = 50: 2e-14 of max|r| against ``t_max =
2^14``, 4e-9 at 128; 7 nodes per panel leave 1e-9). Poles closer to the leg
than their height get panel edges around them (strongly damped supports put
zeros next to the leg well off the axis). Units: ``u`` in rad/m, receptances
in m/N.
"""

from __future__ import annotations

import math

import numpy as np

from ..arrays import sorted_groups, sorted_unique
from ._floquet import Branch, Problem
from ._gauss_kronrod import adaptive_gauss_kronrod, phase_weights, warn_unconverged
from ._kernel import indicator, lattice_integrand, pole_window, receptance_scale

__all__ = ["legs", "free_poles", "leg_position", "real_parts", "real_contribution", "real_contribution_contracted",
           "real_contribution_row_contracted", "real_band", "real_grid", "interpolate_grid"]

_TWO_PI = 2.0 * math.pi


_GL_CACHE: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    if n not in _GL_CACHE:
        _GL_CACHE[n] = np.polynomial.legendre.leggauss(n)
    return _GL_CACHE[n]


#: Offset [m] beyond which the legs get panels graded towards ``t = 0`` (``exp(-t |d|)`` decays within ``1/|d|``).
LEG_GRADING_OFFSET = 4.0


def legs(pr: Problem, u0: float, direction: int, t_max: float, nodes: int = 8,
         poles: np.ndarray | None = None, reach: float = 0.0, lean: float = 0.0):
    """Nodes ``u0 + (lean + i h) t`` and weights (with ``(lean + i h) dt``) of a leg, panels refined near `poles`.

    Offsets up to `reach` [m] weight the leg by ``exp(-t |d|)``: beyond
    `LEG_GRADING_OFFSET` the first panel ``[0, 0.5]`` is graded by halving
    down to ``1/(8 reach)``. `lean` (0: vertical) tilts the leg away from
    ``Re u = u0`` as it goes down (causal damping: the arms' singularities on
    that line stay at a distance of the order of their depth).
    """
    x, wg = _gauss_legendre(nodes)
    edges = [np.concatenate([[0.0], 0.5 * 2.0 ** np.arange(0, int(math.log2(t_max / 0.5)) + 1)])]
    if reach > LEG_GRADING_OFFSET:
        edges.append(0.5 * 2.0 ** -np.arange(1, math.ceil(math.log2(4.0 * reach)) + 1))
    step = lean + 1j * direction
    if poles is not None and poles.size:
        # each pole's position along the leg and its distance from it
        rel = (poles - u0) * np.conj(step) / abs(step)
        tp, d = rel.real / abs(step), np.abs(rel.imag)
        close = (d < tp) & (tp < t_max)
        for t0, d0 in zip(tp[close], np.maximum(d[close], 1e-6)):
            steps = d0 * 2.0 ** np.arange(-2, max(0, math.ceil(math.log2(t0 / d0))) + 2)
            edges.append(np.concatenate([t0 - steps, t0 + steps]))
    edges = np.concatenate(edges)
    edges = sorted_unique(edges[(edges >= 0.0) & (edges <= t_max)])
    a, b = edges[:-1, None], edges[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * x).ravel()
    wt = (0.5 * (b - a) * wg).ravel()
    tau = 0.5 * (x + 1.0)
    t = np.concatenate([t, edges[-1] / (1.0 - tau)])
    wt = np.concatenate([wt, 0.5 * wg * edges[-1] / (1.0 - tau) ** 2])
    return u0 + step * t, step * wt


def _pmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Product of polynomials with ascending coefficients on the last axis (broadcast)."""
    a, b = np.asarray(a), np.asarray(b)
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (a.shape[-1] + b.shape[-1] - 1,)
    out = np.zeros(shape, dtype=complex)
    for i in range(a.shape[-1]):
        out[..., i:i + b.shape[-1]] += a[..., i:i + 1] * b
    return out


def _padd(*ps: np.ndarray) -> np.ndarray:
    """Sum of polynomials (ascending coefficients on the last axis, broadcast)."""
    n = max(np.shape(p)[-1] for p in ps)
    return sum(np.concatenate([np.asarray(p, complex),
                               np.zeros(np.shape(p)[:-1] + (n - np.shape(p)[-1],))], axis=-1) for p in ps)


def free_poles(pr: Problem, br: Branch, ks: np.ndarray) -> np.ndarray:
    """Poles in ``u`` of ``H(u + k beta0, omega(u))`` for the indices `ks` (companion-matrix roots)."""
    ks = np.asarray(ks, dtype=float)
    if ks.size == 0:
        return np.zeros(0, complex)
    W = np.array([pr.sigma * pr.W0, -pr.c], dtype=complex)
    W2 = _pmul(W, W)
    # the rail's moduli as polynomials in u: constant on a hysteretic or
    # constant-damping branch, linear in omega (so in u) for viscous damping
    at0 = br.moduli(np.asarray(W[0]))
    if br.kind == "viscous":
        at1 = br.moduli(np.asarray(W[0] + W[1]))
        EI, GA = (np.array([a, b - a]) for a, b in zip(at0, at1))
    else:
        EI, GA = (np.array([a], dtype=complex) for a in at0)
    kb = ks[:, None] * pr.b0
    B = np.concatenate([kb, np.ones_like(kb)], axis=1)  # u + k beta0, one row per index
    B2 = _pmul(B, B)
    EIB2 = _pmul(EI, B2)
    if br.timoshenko:
        num = _padd(_pmul(_pmul(GA, B2), _padd(EIB2, -br.rhoI * W2)),
                    -br.rhoA * _pmul(W2, _padd(EIB2, GA, -br.rhoI * W2)))
    else:
        num = _padd(_pmul(EIB2, B2), -br.rhoA * W2)
    # trim leading (highest-power) coefficients that vanish for every index
    scale = np.max(np.abs(num), axis=1, keepdims=True)
    while num.shape[1] > 1 and np.all(np.abs(num[:, -1]) <= 1e-14 * scale[:, 0]):
        num = num[:, :-1]
    d = num.shape[1] - 1
    if d < 1:
        return np.zeros(0, complex)
    comp = np.zeros((ks.size, d, d), dtype=complex)
    comp[:, np.arange(1, d), np.arange(d - 1)] = 1.0
    comp[:, :, -1] = -num[:, :d] / num[:, d:]
    return np.linalg.eigvals(comp).ravel()


def leg_position(poles: np.ndarray, lo: float, hi: float, jump_side: str,
                  clearance: float = 1.5, candidates: int = 17) -> float:
    """Leg abscissa in ``[lo, hi]`` nearest the jump with clearance ``hypot(Re p - x, Im p / 4) >= clearance``."""
    xs = np.linspace(lo, hi, candidates)
    if jump_side == "hi":
        xs = xs[::-1]
    near = poles[(poles.real > lo - 10.0) & (poles.real < hi + 10.0)]
    if near.size == 0:
        return float(xs[0])
    d = np.min(np.hypot(near.real[None, :] - xs[:, None], 0.25 * near.imag[None, :]), axis=1)
    # the nearest to the jump (shortest real-axis interval) that is clear enough
    ok = np.nonzero(d >= min(clearance, 0.9 * np.max(d)))[0]
    return float(xs[ok[0]])


def _real_panels(b0: float, jobs):
    """Initial panels ``(lo, hi, segment, job)`` of the real-axis intervals of `jobs`."""
    lo_l, hi_l, sg_l, bl_l = [], [], [], []
    for b, (sigma, u_a, u_b) in enumerate(jobs):
        cuts = [u_a, u_b, sigma * b0]
        cuts += [(n + 0.5) * b0 for n in range(math.floor(u_a / b0) - 1, math.ceil(u_b / b0) + 1)]
        cuts = np.array(sorted({v for v in cuts if u_a <= v <= u_b}))
        for a, bb in zip(cuts[:-1], cuts[1:]):
            s = -int(round(0.5 * (a + bb) / b0))  # the segment holding u in (a, bb)
            e = np.linspace(a, bb, 5) + s * b0
            lo_l.append(e[:-1])
            hi_l.append(e[1:])
            sg_l.append(np.full(e.size - 1, s))
            bl_l.append(np.full(e.size - 1, b))
    return np.concatenate(lo_l), np.concatenate(hi_l), np.concatenate(sg_l), np.concatenate(bl_l)


#: Panel limit of the real-axis quadrature (a safety valve; a few hundred are typical).
REAL_AXIS_MAX_PANELS = 20_000


def real_parts(problems: list) -> list:
    """Real-axis quadratures of several problems ``(track, speed, index, rtol, jobs)``, the jobs ``(sigma, u_a,
    u_b)``: per problem, per job ``(q, s, dq/2pi, X, A, (uh, fh, dh))``.

    Problems of one rail, sleeper spacing, damping law and index (a batch of study points: speeds, supports,
    tolerances) share one adaptive loop, each its own quadrature in it (`adaptive_gauss_kronrod` groups): the
    nodes, weights and acceptance of each as alone.
    """
    out: list = [None] * len(problems)
    sets: dict = {}
    for i, (track, _, index, _, _) in enumerate(problems):
        key = (track.rail, track.sleeper_spacing, track.damping, index.tobytes())
        sets.setdefault(key, []).append(i)
    for members in sets.values():
        for i, parts in zip(members, _real_parts_together([problems[i] for i in members])):
            out[i] = parts
    return out


def _real_parts_together(problems: list) -> list:
    """`real_parts` of problems that share the rail, spacing, damping law and index: one loop, a group each."""
    track0, _, index, _, _ = problems[0]
    b0 = track0.beta0
    span = max(abs(int(index.min())), abs(int(index.max()))) + 3
    sigmas, speeds, windows, atols, owner, panels = [], [], [], [], [], []
    tracks: list = []  # the distinct tracks (supports) and each problem's
    which = []
    for g, (track, speed, _, rtol, jobs) in enumerate(problems):
        lo, hi, seg, blk = _real_panels(b0, jobs)
        panels.append((lo, hi, seg, blk + len(sigmas)))
        sigmas.extend(j[0] for j in jobs)
        speeds.extend([speed] * len(jobs))
        owner.extend([g] * len(jobs))
        windows.append(pole_window(track, span * (b0 * speed)))
        atols.append(rtol * receptance_scale(track))
        if not any(track == t for t in tracks):
            tracks.append(track)
        which.append(next(k for k, t in enumerate(tracks) if track == t))
    sigmas, speeds, owner = np.array(sigmas, dtype=float), np.array(speeds, dtype=float), np.array(owner)
    windows, which = np.array(windows), np.array(which)
    lo, hi, seg, blk = (np.concatenate([p[k] for p in panels]) for k in range(4))
    single = len(problems) == 1

    def evaluate(q, tags):
        s, bn = tags
        g = owner[bn]
        supports = None if len(tracks) == 1 else (tracks, which[g])
        values = lattice_integrand(track0, speeds[bn] if not single else problems[0][1], index, sigmas[bn], s, q,
                                   supports=supports)
        return values, indicator(*values, s, index, int(windows[0]) if single else windows[g])

    res = adaptive_gauss_kronrod(lo, hi, (seg, blk), evaluate, lambda half: 0.25 * (2 * half / b0),
                                 norm=_TWO_PI, max_panels=REAL_AXIS_MAX_PANELS, groups=owner[blk],
                                 group_scale=np.array(atols))
    for g, (_, speed, _, rtol, _) in enumerate(problems):
        warn_unconverged(f"the real-axis part of the residue receptances at {speed:g} m/s", res, rtol,
                         "solver.method = \"quadrature\" evaluates the blocks without it", group=g)
    (s, bn), (X, A, uh, fh, dh) = res.tags, res.values
    out = [[] for _ in problems]
    for b in range(sigmas.size):
        m = bn == b
        out[owner[b]].append((res.nodes[m], s[m], res.weights[m], X[m], A[m], (uh[m], fh[m], dh[m])))
    return out


def real_contribution(real, index, rows, cols, ri, ci, b0, ds):
    """Real-axis part ``(len(ds), len(rows), len(cols))`` [m/N] of one `real_parts` entry at the offsets `ds` [m]."""
    q, s, wt, X, A, (uh, fh, dh) = real
    D = ds.size
    wn = phase_weights(q - s * b0, wt, ds)  # (D, Q): weights times exp(i u d)
    rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])  # (D, n_index)
    left = wn[:, None, :] * X[:, ri].T[None]  # (D, R, Q)
    E = (left.reshape(-1, q.size) @ A[:, ci]).reshape(D, rows.size, cols.size)
    free = wn @ A  # (D, n_index)
    # home column (global index s of the node): w a_h a_k and a_h (1 + w a_h)
    hn = np.nonzero(uh >= 0)[0]
    order = np.argsort(cols)
    pos = order[np.clip(np.searchsorted(cols, s[hn], sorter=order), 0, cols.size - 1)]
    jh = np.where(cols[pos] == s[hn], pos, -1)
    hn, jh = hn[jh >= 0], jh[jh >= 0]
    if hn.size:
        V = A[hn][:, ri][None] * fh[hn][None, :, None] * wn[:, hn][:, :, None]  # (D, H, R)
        same = rows[None, :] == s[hn][:, None]
        V = np.where(same[None], dh[hn][None, :, None] * wn[:, hn][:, :, None], V)
        # each node adds to its home column: the nodes of one column summed (a 0/1 matrix product was a
        # complex GEMM of (D R) x H x C)
        order, home_cols, starts = sorted_groups(jh)
        E[:, :, home_cols] += np.swapaxes(np.add.reduceat(V[:, order], starts, axis=1), 1, 2)
    E *= rho[:, ri][:, :, None]
    ii, jj = np.nonzero(rows[:, None] == cols[None, :])
    E[:, ii, jj] += free[:, ci[jj]] * rho[:, ci[jj]]
    return E


def real_contribution_contracted(real, index, rows, cols, ri, ci, b0, ds, weights):
    """`real_contribution` contracted with `weights` ``(len(cols), q)`` over the columns, block never formed."""
    q, s, wt, X, A, (uh, fh, dh) = real
    wn = phase_weights(q - s * b0, wt, ds)  # (D, Q)
    rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])  # (D, n_index)
    aw = A[:, ci] @ weights  # (Q, q)
    wa = (wn[:, :, None] * aw[None]).transpose(1, 0, 2).reshape(q.size, -1)  # (Q, D q)
    E = (X[:, ri].T @ wa).reshape(ri.size, ds.size, -1).transpose(1, 0, 2)  # (D, R, q)
    free = wn @ A  # (D, n_index)
    hn = np.nonzero(uh >= 0)[0]
    order = np.argsort(cols)
    pos = order[np.clip(np.searchsorted(cols, s[hn], sorter=order), 0, cols.size - 1)]
    jh = np.where(cols[pos] == s[hn], pos, -1)
    hn, jh = hn[jh >= 0], jh[jh >= 0]
    if hn.size:
        V = A[hn][:, ri][None] * fh[hn][None, :, None] * wn[:, hn][:, :, None]  # (D, H, R)
        same = rows[None, :] == s[hn][:, None]
        V = np.where(same[None], dh[hn][None, :, None] * wn[:, hn][:, :, None], V)
        E += np.swapaxes(V, 1, 2) @ weights[jh]
    E *= rho[:, ri][:, :, None]
    ii, jj = np.nonzero(rows[:, None] == cols[None, :])
    E[:, ii, :] += (free[:, ci[jj]] * rho[:, ci[jj]])[:, :, None] * weights[jj][None]
    return E


#: Samples per ``pi / B`` of the coarse offset grid of `real_contribution_row_contracted`, and the points of
#: its Lagrange stencil: a function band-limited to ``B`` is interpolated to ~1e-14 of its largest value.
OVERSAMPLE = 8
STENCIL = 20
_SLICE = 1024  # offsets per step of the grid's evaluation and of the interpolation (memory)


def real_contribution_row_contracted(real, index, rows, cols, ri, ci, b0, ds, weights, row_weights):
    """`real_contribution_contracted` with the rows contracted by `row_weights` too, index phases removed.

    With the index phases removed the contribution is ``int g(u) exp(i (u - s beta0) d) du`` over a finite
    interval of ``v = u - s beta0``: an entire function of the offset ``d`` band-limited to ``B = max |v|``
    (the Filon rule integrates each panel's interpolant exactly, so this holds for the rule too). Many offsets
    closer than ``pi / B`` (a pass-by record: thousands per metre) are therefore evaluated on a grid of
    spacing ``pi / (OVERSAMPLE B)`` and interpolated by `STENCIL`-point Lagrange polynomials, each used in its
    central interval (`real_grid`, `interpolate_grid`).
    """
    args = (real, index, rows, cols, ri, ci, b0)
    if real[0].size == 0 or ds.size < 4 * STENCIL:
        return _real_row_contracted(*args, ds, weights, row_weights)
    grid = real_grid(*args, float(ds.min()), float(ds.max()), weights, row_weights, most=ds.size // 2)
    if grid is None:
        return _real_row_contracted(*args, ds, weights, row_weights)
    return interpolate_grid(grid, ds)


def real_band(real, b0: float, shift: float = 0.0) -> float:
    """Band limit ``B = max |u - s beta0 - shift|`` [rad/m] of the real-axis part (panel ends included), times
    ``exp(-i shift d)`` if `shift` [rad/m] is given."""
    q, s = real[0], real[1]
    P = q.size // 15
    qq = q.reshape(P, -1)
    half = np.max(np.abs(qq[:, -1] - qq[:, 0])) / 1.98  # the panels' half-widths, outermost nodes inside
    return float(np.max(np.abs(q - s * b0 - shift))) + half


def real_grid(real, index, rows, cols, ri, ci, b0, lo, hi, weights, row_weights, most: int | None = None,
              step: float | None = None):
    """``(first offset, spacing, values (G, X, q))`` of the row-contracted real-axis part on its coarse grid
    over ``[lo, hi]`` [m] (None if more than `most` points would be needed); `step`: a spacing [m] below
    ``pi / (OVERSAMPLE B)`` shared by several blocks."""
    h = math.pi / (OVERSAMPLE * real_band(real, b0)) if step is None else step
    n = int(math.ceil((hi - lo) / h)) + STENCIL + 1
    if most is not None and n >= most:
        return None
    first = STENCIL // 2 - 1  # stencil nodes -first .. STENCIL - 1 - first around the interval of each offset
    grid = lo + h * (np.arange(n) - first)
    values = np.concatenate([_real_row_contracted(real, index, rows, cols, ri, ci, b0, grid[i:i + _SLICE], weights,
                                                  row_weights) for i in range(0, n, _SLICE)])
    return grid[0], h, values


def interpolate_grid(grid, ds: np.ndarray, points=None, loads=None, cache: dict | None = None) -> np.ndarray:
    """`real_grid` values at offsets `ds` [m] inside its range (columns `points`, `loads` if given); `cache`
    keeps the stencils for other grids of the same first offset, spacing and size."""
    g0, h, values = grid
    if points is not None:
        values = values[:, points]
    if loads is not None:
        values = values[:, :, loads]
    n = values.shape[0]
    first = STENCIL // 2 - 1
    nodes = np.arange(-first, STENCIL - first)
    flat = values.reshape(n, -1)
    out = np.empty((ds.size, flat.shape[1]), dtype=complex)
    key = (g0, h, n)
    stencils = None if cache is None else cache.get(key)
    if stencils is None:
        stencils = []
        for i in range(0, ds.size, _SLICE):
            pos = (ds[i:i + _SLICE] - g0) / h
            i0 = np.clip(np.floor(pos).astype(int), first, n - STENCIL + first)
            stencils.append((i0[:, None] + nodes[None, :], _lagrange(pos - i0, nodes)[:, None, :]))
        if cache is not None:
            cache[key] = stencils
    one = flat.shape[1] == 1  # one column (a record of one point and wheel): a dot product per offset, 4x
    for i, (take, lag) in zip(range(0, ds.size, _SLICE), stencils):  # faster than the batched (1 x S) products
        if one:
            out[i:i + _SLICE, 0] = np.einsum("sj,sj->s", lag[:, 0], flat[take, 0])
        else:  # (slice, STENCIL, X q) at a time
            out[i:i + _SLICE] = np.matmul(lag, flat[take])[:, 0]
    return out.reshape(ds.size, *values.shape[1:])


def _lagrange(t: np.ndarray, nodes: np.ndarray) -> np.ndarray:
    """Lagrange basis values ``(len(t), len(nodes))`` at `t` on integer `nodes` (prefix/suffix products)."""
    T = t[:, None] - nodes[None, :]
    ones = np.ones((t.size, 1))
    left = np.cumprod(np.concatenate([ones, T[:, :-1]], axis=1), axis=1)
    right = np.cumprod(np.concatenate([ones, T[:, :0:-1]], axis=1), axis=1)[:, ::-1]
    denom = np.array([np.prod([j - k for k in nodes if k != j]) for j in nodes], dtype=float)
    return left * right / denom[None, :]


def _real_row_contracted(real, index, rows, cols, ri, ci, b0, ds, weights, row_weights):
    """`real_contribution_row_contracted` evaluated at every offset."""
    q, s, wt, X, A, (uh, fh, dh) = real
    wn = phase_weights(q - s * b0, wt, ds)  # (D, Q)
    node = (X[:, ri] @ row_weights)[:, :, None] * (A[:, ci] @ weights)[:, None, :]  # (Q, X, q)
    ii, jj = np.nonzero(rows[:, None] == cols[None, :])
    pair = (row_weights[ii][:, :, None] * weights[jj][:, None, :]).reshape(ii.size, -1)  # (i, X q)
    node = node + (A[:, ci[jj]] @ pair).reshape(node.shape)
    out = (wn @ node.reshape(q.size, -1)).reshape(ds.size, row_weights.shape[1], weights.shape[1])
    hn = np.nonzero(uh >= 0)[0]
    order = np.argsort(cols)
    pos = order[np.clip(np.searchsorted(cols, s[hn], sorter=order), 0, cols.size - 1)]
    jh = np.where(cols[pos] == s[hn], pos, -1)
    hn, jh = hn[jh >= 0], jh[jh >= 0]
    if hn.size:
        same = rows[None, :] == s[hn][:, None]
        coef = np.where(same, dh[hn][:, None], A[hn][:, ri] * fh[hn][:, None])  # (H, R)
        pair = ((coef @ row_weights)[:, :, None] * weights[jh][:, None, :]).reshape(hn.size, -1)  # (H, X q)
        out += (wn[:, hn] @ pair).reshape(out.shape)
    return out
