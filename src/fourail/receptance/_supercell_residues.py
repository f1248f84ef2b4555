"""Super-cell moving-load blocks by Floquet-pole residues (``docs/theory.md`` Section 11).

The block ``E[k, m](d) = (1/2 pi) int f_km(u) du`` over the real axis (the
integrand of `_supercell_floquet`) closes upwards for ``d >= 0`` and
downwards for ``d < 0``. At a simple zero ``u_p`` of ``det M~`` with ``M~ r =
0`` and ``l^T M~ = 0`` (the gauged matrix: bounded phases),

.. math::
    \\operatorname{Res}_{u_p} f_{km} = -\\frac{1}{S_L}\\,
    \\frac{H_k (\\phi_k^* \\cdot N r)\\,(l \\cdot \\phi_m) H_m}{l^T \\tilde M' r}\\, e^{i \\beta_k d},
    \\qquad \\phi_{k,p} = e^{i k b_S x_p},

rank one in ``(k, m)``: the poles of a half plane give every offset's block as
one matrix product of ``(U, poles)`` by ``(poles, U)``. ``E = i h sum Res``
over the zeros of half plane ``h`` with ``Re u`` within `extra_zones` zones
(width ``b_S``) beyond the index range; ``M~'`` by the four-point circle
rule.

Where the law is not analytic in the half plane (hysteretic damping: a jump at
``omega = 0``, ``u_0 = sigma b_S``; causal damping below the axis) the
construction of the periodic track (`_residues`) carries over: the real
interval ``[u_a, u_b]`` around ``u_0`` by the super-cell quadrature
(`_supercell_quadrature.integrate_panels`), each side closed by the residues of its
branch and a leg (`_contour.legs`) at ``u_a`` or ``u_b``, placed away from the
poles (`_contour.leg_position`), on which ``f`` is summed in full:
``diag(H) - (1/S_L) R^T diag(N) M~^{-1} Y``. With real time responses at
``sigma = 0, 1/2`` the zeros right of ``sigma b_S`` (and branch -1's) are the
images ``2 sigma b_S - conj(u)`` of those left of it, which alone are searched
and counted, and the images' closure is the reflection ``E_R[k, m](d) =
e^{2 i sigma b_S d} conj(E_L[-k - 2 sigma, -m - 2 sigma](d))`` of the left
side's (`_reflection`, `_mirrored_closure`). Units: ``u`` [rad/m],
receptances [m/N].
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..arrays import sorted_unique
from ..components.supercell import SupercellTrack
from ._contour import free_poles, leg_position, legs
from ._kernel import BlockSpec, pole_window
from ._pole_search import unique_index
from ._residue_sums import free_rail_columns
from ._residues import viscous_circle
from ._supercell_floquet import CellBranch, CellProblem
from ._supercell_poles import CIRCLE_NODES, CellPoles, cell_poles, guarded
from ._supercell_quadrature import Cell, integrate_panels, interval_panels

__all__ = ["cell_residues", "residue_block"]

_CIRCLE = np.exp(0.5j * np.pi * np.arange(4))
_TWO_PI = 2.0 * math.pi
#: Zeros searched this far [rad/m] past each branch's range (the leg's neighbourhood).
_MARGIN = 12.0


def cell_residues(pr: CellProblem, br: CellBranch, up: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(Nr, l, den)`` at the zeros `up`: ``diag(N) r`` and ``l`` ``(n, P)`` of the gauged ``M~`` and ``l^T M~' r``
    ``(n,)`` (the same as ``M``'s: ``l^T M r = 0 = M r`` removes the gauge's derivative)."""
    up = np.asarray(up, dtype=complex)
    n = up.size
    h = 1e-4 * pr.bs
    pts = np.concatenate([up, (up[:, None] + h * _CIRCLE[None, :]).ravel()])
    side = np.where(pts.imag >= 0, 1.0, -1.0)
    side[n:] = np.repeat(side[:n], 4)
    M, _, N, _, _ = pr.matrix(br, pts, side)
    dM = np.mean(M[n:].reshape(n, 4, *M.shape[1:]) / (h * _CIRCLE)[None, :, None, None], axis=1)
    U, _, Vh = np.linalg.svd(M[:n])
    r = np.conj(Vh[:, -1, :])  # M~ r = 0
    l = np.conj(U[:, :, -1])  # l^T M~ = 0
    den = np.einsum("np,npq,nq->n", l, dM, r)
    return N[:n] * r, l, den


def _pole_part(pr: CellProblem, br: CellBranch, up: np.ndarray, h: int, index: np.ndarray,
               offsets: np.ndarray) -> np.ndarray:
    """``i h sum Res f`` over the zeros `up` of half plane `h`, ``(len(offsets), U, U)`` (index phases excluded)."""
    out = np.zeros((offsets.size, index.size, index.size), dtype=complex)
    if not up.size:
        return out
    Nr, l, den = cell_residues(pr, br, up)
    H = free_rail_columns(pr, br.rail, up, index)
    phi = np.exp(1j * np.multiply.outer(pr.x, index * pr.bs))  # (P, U)
    a = H * (Nr @ np.conj(phi))  # H_k phi_k^* . N r
    b = H * (l @ phi)  # (l . phi_m) H_m
    coef = (1j * h) * (-1.0 / pr.period) / den
    for t, d in enumerate(offsets):
        out[t] = (a * (coef * np.exp(1j * up * d))[:, None]).T @ b
    return out


def _leg_part(pr: CellProblem, br: CellBranch, u: np.ndarray, w: np.ndarray, h: int, index: np.ndarray,
              offsets: np.ndarray) -> np.ndarray:
    """``sum_n w_n f(u_n)`` over leg nodes `u` in half plane `h` (index phases excluded)."""
    out = np.zeros((offsets.size, index.size, index.size), dtype=complex)
    M, _, N, _, _ = pr.matrix(br, u, np.full(u.size, float(h)))
    T = N[:, :, None] * np.linalg.inv(M)  # diag(N) M~^-1
    H = free_rail_columns(pr, br.rail, u, index)
    phi = np.exp(1j * np.multiply.outer(pr.x, index * pr.bs))
    R = np.conj(phi)[None] * H[:, None, :]  # (n, P, U)
    Y = phi[None] * H[:, None, :]
    n, P, U = R.shape
    Rf = R.reshape(n * P, U)
    for t, d in enumerate(offsets):
        wd = w * np.exp(1j * u * d)
        Cf = np.matmul(T * (-wd / pr.period)[:, None, None], Y).reshape(n * P, U)
        out[t] = Rf.T @ Cf
        out[t][np.arange(U), np.arange(U)] += wd @ H
    return out


def _reflection(index: np.ndarray, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(ext, rev, at)``: `index` with its reflections ``k' = -k - 2 sigma`` (``sigma = 0, 1/2``), the position of
    each one's reflection in it, and those of `index`."""
    k2 = int(round(2.0 * sigma))
    ext = sorted_unique(np.concatenate([index, -index - k2]))
    return ext, np.searchsorted(ext, -ext - k2), np.searchsorted(ext, index)


def _with_reflection(part: np.ndarray, rev: np.ndarray, shift: float, d: np.ndarray) -> np.ndarray:
    """`part` ``(len(d), ext, ext)`` and its image ``e^{i shift d} conj(part[k', m'])`` (`_reflection`'s `rev`)."""
    return part + np.exp(1j * shift * d)[:, None, None] * np.conj(part[:, rev][:, :, rev])


def _mirrored_closure(pr: CellProblem, br: CellBranch, poles: CellPoles, cluster, h: int, index: np.ndarray,
                      d: np.ndarray, lo: float) -> np.ndarray:
    """The residues and circles of half plane `h` at ``sigma = 0, 1/2`` with real time responses, from the zeros
    and clusters searched left of ``sigma b_S`` (`poles`, from `lo`): the sum over those strictly left of the line,
    its image ``e^{i 2 sigma b_S d} conj(E[k', m'])`` (`_reflection`), and the zeros on the line once (their own
    images); the viscous rail's `cluster` (on the line) left out, its circle summed by the caller."""
    line, shift = pr.sigma * pr.bs, 2.0 * pr.sigma * pr.bs
    tol = 1e-9 * pr.bs
    z = poles.zeros
    left = np.concatenate([z[z.real < line - tol], shift - np.conj(z[z.real > line + tol])])
    left = left[unique_index(left, 1e-9 * (1.0 + np.max(np.abs(left), initial=0.0)))]
    on = z[np.abs(z.real - line) <= tol]
    if cluster is not None:
        left, on = (v[np.abs(v - cluster[0]) >= cluster[1]] for v in (left, on))
    left = left[left.real >= lo]
    ext, rev, at = _reflection(index, pr.sigma)
    cu, cw = poles.circle(h)
    c0 = np.repeat(poles.centres[poles.centres.imag * h > 0], CIRCLE_NODES)
    part = _pole_part(pr, br, left, h, ext, d) + _leg_part(pr, br, cu[c0.real < line - tol],
                                                          cw[c0.real < line - tol], h, ext, d)
    part = _with_reflection(part, rev, shift, d)
    part += _pole_part(pr, br, on, h, ext, d)
    on_c = np.abs(c0.real - line) <= tol
    part += _leg_part(pr, br, cu[on_c], cw[on_c], h, ext, d)
    return part[:, at][:, :, at]


def _image(poles: CellPoles, shift: float) -> CellPoles:
    """The zeros and clusters at ``shift - conj(u)`` (sorted)."""
    z = shift - np.conj(poles.zeros)
    order = np.argsort(z.real)
    return dataclasses.replace(poles, zeros=z[order], centres=shift - np.conj(poles.centres))


def residue_block(track: SupercellTrack, speed: float, sigma: float, rows, cols=None, offsets=(0.0,), *,
                  extra_zones: int | None = None, rtol: float = 1e-8, guard: bool = True):
    """Block ``(len(offsets), len(rows), len(cols))`` [m/N] of a super-cell track by residues, or None where the
    guard finds a zone incomplete or a term is not finite."""
    spec = BlockSpec.build(track.track, speed, sigma, rows, cols, offsets)
    pr = CellProblem(track, speed, spec.sigma)
    kind = track.damping.kind
    bs, c = pr.bs, pr.c
    zones = 24 * track.cell.bays if extra_zones is None else int(extra_zones)
    index, offs = spec.index, spec.offsets
    # the periodic method's range for S identical bays: half a bay's zone (S/2 of the super-cell's) past the zones
    pad = zones + 0.5 * track.cell.bays
    u_lo = -(int(index.max()) + pad) * bs
    u_hi = -(int(index.min()) - pad) * bs
    U = index.size
    out = np.zeros((offs.size, U, U), dtype=complex)
    needed = [h for h in (1, -1) if np.any((offs >= 0) if h == 1 else (offs < 0))]
    legged = kind == "hysteretic" or (kind == "causal" and -1 in needed)
    br_p = CellBranch(track, 1 if kind == "hysteretic" else 0)
    br_m = br_p.with_sign(-1)
    if legged:
        u0 = spec.sigma * bs
        a_min = min(max(0.25 * bs, 80.0 / c), 0.5 * bs)
        a_max = max(a_min, 0.75 * bs)
        lean = 1.0 if kind == "causal" else 0.0
        deepest = 4.0 * float(np.max(np.abs(pr.omega_to_u(br_p.rail.arm_poles()).imag), initial=0.0))
        t_max = 2.0 ** math.ceil(math.log2(max(64.0, (np.max(np.abs(index)) + 1) * bs, deepest)))
        near_k = index[np.abs(index * bs + u0) < a_max + 2.5]
    # real time responses at sigma = 0, 1/2: the zeros (and branch -1's of branch +1's) are the images
    # u -> 2 sigma b_S - conj(u) of those left of sigma b_S, which are the only ones searched and counted
    shift = 2.0 * spec.sigma * bs
    mirror = track.damping.real_time and spec.sigma in (0.0, 0.5)
    lo_m = min(u_lo, shift - u_hi) if mirror else u_lo
    real_u, closed = None, np.zeros(offs.size, bool)  # the offsets whose closure has legs (and the real interval)
    for h in needed:
        sel = np.flatnonzero((offs >= 0) if h == 1 else (offs < 0))
        d = offs[sel]
        if not legged or (kind == "causal" and h == 1):
            cluster = viscous_circle(track.track, pr.sigma * pr.Ws, pr.c) if h == -1 else None
            if cluster is not None:  # its zeros are summed by its circle, not one by one
                out[sel] += _leg_part(pr, br_p, cluster[2], cluster[3], h, index, d)
            if mirror:
                poles = cell_poles(pr, br_p, (lo_m, spec.sigma * bs + 0.01 * bs), h, guard)
                if not poles.complete:
                    return None
                out[sel] += _mirrored_closure(pr, br_p, poles, cluster, h, index, d, lo_m)
                continue
            poles = cell_poles(pr, br_p, (u_lo, u_hi), h, guard)
            if not poles.complete:
                return None
            zeros = poles.zeros
            if cluster is not None:
                zeros = zeros[np.abs(zeros - cluster[0]) >= cluster[1]]
            out[sel] += _pole_part(pr, br_p, zeros, h, index, d)
            out[sel] += _leg_part(pr, br_p, *poles.circle(h), h, index, d)
            continue
        pl = cell_poles(pr, br_p, (lo_m, u0 - a_min + _MARGIN), h, False)
        pm = _image(pl, shift) if mirror else cell_poles(pr, br_m, (u0 + a_min - _MARGIN, u_hi), h, False)
        left, right = pl.zeros, pm.zeros
        if real_u is None:  # the legs of both half planes at the same abscissae (one real interval)
            near_l = cell_poles(pr, br_p, (u0 - a_max - _MARGIN, u0 - a_min + _MARGIN), -h, False).zeros
            ua = leg_position(np.concatenate([left, near_l, free_poles(pr, br_p.rail, near_k)]),
                              u0 - a_max, u0 - a_min, "hi")
            if mirror:
                ub = shift - ua
            else:
                near_r = cell_poles(pr, br_m, (u0 + a_min - _MARGIN, u0 + a_max + _MARGIN), -h, False).zeros
                ub = leg_position(np.concatenate([right, near_r, free_poles(pr, br_m.rail, near_k)]),
                                  u0 + a_min, u0 + a_max, "lo")
            real_u = (ua, ub)
        ua, ub = real_u
        closed[sel] = True
        if guard:  # each side's residue range only (the arms' poles of causal damping lie on Re u = u0)
            pl = guarded(pr, br_p, pl, lo_m, ua, [h])
            pm = _image(pl, shift) if mirror else guarded(pr, br_m, pm, ub, u_hi, [h])
            if not (pl.complete and pm.complete):
                return None
            left = np.concatenate([pl.zeros, left[left.real >= ua]])
            right = np.concatenate([pm.zeros, right[right.real < ub]])
        reach = float(np.max(np.abs(d))) if d.size else 0.0

        def side(sgn, br, found, u_leg, poles, idx):
            """One side's closure: its residues, circles and leg, ``(len(d), len(idx), len(idx))``."""
            up = found[sgn * (u_leg - found.real) - lean * np.abs(found.imag) > 0.0]
            part = _pole_part(pr, br, up, h, idx, d)
            cu, cw = poles.circle(h)
            c0 = np.repeat(poles.centres[poles.centres.imag * h > 0], CIRCLE_NODES)  # each circle wholly or not
            inside = sgn * (u_leg - c0.real) - lean * np.abs(c0.imag) > 0.0
            part += _leg_part(pr, br, cu[inside], cw[inside], h, idx, d)
            nodes, wts = legs(pr, u_leg, h, t_max, poles=found, reach=reach, lean=-sgn * lean)
            part += _leg_part(pr, br, nodes, (-sgn) * wts / _TWO_PI, h, idx, d)
            return part

        if mirror:  # the right side is the left's image: E_R[k, m](d) = e^{i 2 sigma b_S d} conj(E_L[k', m'](d))
            ext, rev, at = _reflection(index, spec.sigma)
            part = _with_reflection(side(1, br_p, left, ua, pl, ext), rev, shift, d)
            out[sel] += part[:, at][:, :, at]
        else:
            out[sel] += side(1, br_p, left, ua, pl, index) + side(-1, br_m, right, ub, pm, index)
    for t, d in enumerate(offs):
        out[t] *= np.exp(1j * index * bs * d)[:, None]
    if real_u is not None:
        cell = Cell.of(track)
        lo, hi, seg = interval_panels(*real_u, spec.sigma, bs)
        window = pole_window(track.track, (np.max(np.abs(index)) + 3) * bs * c, beta0=bs)
        part_spec = dataclasses.replace(spec, offsets=offs[closed])
        # the interval is symmetric about sigma b_S (u_b = 2 sigma b_S - u_a): the mirrored rows as conjugates
        _, part = integrate_panels(cell, c, part_spec, lo, hi, seg, window, rtol, 20_000, mirror=mirror)
        out[closed] += part
    if not np.isfinite(out).all():  # an overflowed term: evaluated by the quadrature, as a failed guard
        return None
    return out[:, spec.ri][:, :, spec.ci]
