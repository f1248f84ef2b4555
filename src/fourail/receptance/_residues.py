"""Moving-load quasi-receptance blocks by Floquet-pole residues (``docs/theory.md`` Section 7).

With ``Omega = (m + sigma) Omega0`` and ``u = q - s beta0`` the segment
integrals of Section 3.1 join into one over the real ``u`` line,
``E[k, m] = (1/2 pi) int F_km du``, ``F_km = w x_k y_m + delta_km y_m
e^{i(u + k beta0) d}``, ``x_k = H(u + k beta0, omega) e^{i(u + k beta0) d}``,
``y_m = H(u + m beta0, omega)``, ``omega(u) = sigma Omega0 - u c``. The
free-rail poles cancel and those of ``kappa`` are not poles of ``w``, so the
only poles are the zeros of ``1 + kappa S`` (`_floquet`, `_pole_search`), each
a rank-one term ``Res_p(w) x_k y_m``.

* Closure: for ``d >= 0`` upwards, ``E = i sum_{Im u_p > 0} Res``; for
  ``d < 0`` downwards, with ``-i``. At ``d = 0`` the two use disjoint poles
  and their difference is an error estimate
  (`ResidueInfo.closure_difference`), except with viscous damping, whose
  far cluster of poles at ``Im u ~ -omega_ref/(eta_R c)`` is not searched
  (the upper closure does not need it; below, ``exp(-|Im u| |d|)`` damps it).
* Causal damping (generalised Maxwell arms, `fourail.components.Damping`):
  the moduli and springs are analytic in the lower half plane of ``omega``,
  the upper one of ``u``, so ``d >= 0`` closes upwards as for constant
  damping (`_floquet.Branch` evaluates the arms at complex ``omega``). Their
  poles ``omega = i omega_j`` lie below on ``Re u = sigma beta0``, with the
  rail's clusters and the track's relaxation zeros: ``d < 0`` (or the closure
  difference) takes the hysteretic construction below with one branch, its
  legs leaning away from that line at 45 degrees (``docs/theory.md``
  Section 8).
* Hysteretic damping: ``F_+`` for ``u < sigma beta0`` (``omega > 0``),
  ``F_-`` beyond. A real-axis interval ``[u_a, u_b]`` around the jump (ends
  at ``|omega| >= 80`` rad/s, away from the poles) is integrated directly,
  and each side is closed on its own by a vertical leg at ``u_a`` or ``u_b``
  (`_contour`), whose nodes enter the same matrix product as the residues.
* Symmetry: for ``sigma`` = 0 or 1/2 the zeros are mirror images under ``u ->
  2 sigma beta0 - conj(u)`` (hysteretic branches, viscous; same half plane)
  or ``u -> 2 sigma beta0 - u`` (constant; other half plane, used when both
  are needed), so only half of them are searched.
* Truncation: poles with ``Re u`` within ``E`` zones of the index range; the
  remainder falls like ``E^-3`` (paper track, K = 50, 40 m/s: 2.7e-10 of
  max|r| with ``E = 20``). Each block bounds it by ``E`` times its
  outermost-zone terms (3 to 30 times the actual remainder) and is evaluated
  again with twice the zones while the bound exceeds `TRUNCATION_RTOL`.
* A block whose poles fail the completeness guard (`_completeness`), or that
  is not finite, comes back as None for the caller to evaluate by the
  quadrature.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..components.track import Track
from ._completeness import POLE_STEP_RTOL, WindingRequest, complete_steps, winding_many
from ._contour import free_poles, interpolate_grid, leg_position, legs, real_grid, real_parts
from ._floquet import Branch, Problem
from ._kernel import BlockSpec
from ._pole_search import count_zeros, find_pole_sets, floquet_poles, unique
from ._residue_sums import (NodeRequest, block_sum, column_jobs, contracted_sum, half_planes, node_values,
                           row_contracted_nodes, row_mirror)

__all__ = ["evaluate_blocks", "PreparedBlock", "ResidueInfo", "floquet_poles", "count_zeros", "TRUNCATION_RTOL"]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class ResidueInfo:
    """How a block was evaluated by the residue method.

    Attributes
    ----------
    poles : int
        Floquet poles used (both half planes, all branches).
    leg_nodes, real_nodes : int
        Quadrature nodes on the vertical legs and on the real axis around
        ``omega = 0`` (hysteretic damping only).
    closure_difference : float
        ``max |E_upper - E_lower|`` at ``d = 0`` relative to ``max |E|`` (NaN
        if not computed).
    truncation_estimate : float
        Estimated remainder of the neglected zones relative to ``max |E|``.
    extra_zones : int
        Zones kept beyond the index range on either side.
    fallback : bool
        The poles failed the completeness guard and the block was computed by
        the quadrature.
    """

    poles: int
    leg_nodes: int
    real_nodes: int
    closure_difference: float
    truncation_estimate: float = math.nan
    extra_zones: int = 0
    fallback: bool = False


#: With the default zones, a block whose estimated remainder (`ResidueInfo.truncation_estimate`, relative to
#: max|E|; 3 to 30 times the actual one) exceeds this is evaluated again with twice the zones.
TRUNCATION_RTOL = 1e-8
_MAX_EXTRA_ZONES = 640


def evaluate_blocks(specs: list[BlockSpec], extra_segments: int | None, rtol: float,
                    return_info: bool, guard: bool | list[bool] = False, prepared: bool = False) -> list[tuple]:
    """``(block, info)`` per spec, ``(None, None)`` where the guard failed (`guard`: one for all, or per spec).

    The specs may be of several tracks and speeds (a batch of study points): their pole searches share one
    Newton iteration where the problems allow it (`fourail.receptance._pole_search.Stacked`), each block
    otherwise as on its own.

    `prepared`: ``(PreparedBlock, None)`` instead, whose `PreparedBlock.sum` gives the contracted block at any
    offsets of the signs of ``spec.offsets`` (poles, residues and the real-axis part found once).
    """
    guards = list(guard) if isinstance(guard, (list, tuple)) else [guard] * len(specs)

    def run(sel: list[int], zones: list) -> list:
        return _run_steps([_block_steps(specs[j], z, rtol, return_info, guards[j], prepared)
                           for j, z in zip(sel, zones)])

    out = run(list(range(len(specs))), [extra_segments] * len(specs))
    if extra_segments is None:
        todo = [i for i, (_, est, zones) in enumerate(out) if est > TRUNCATION_RTOL and zones < _MAX_EXTRA_ZONES]
        while todo:
            again = run(todo, [min(2 * out[i][2], _MAX_EXTRA_ZONES) for i in todo])
            for i, res in zip(todo, again):
                out[i] = res
            todo = [i for i in todo if out[i][1] > TRUNCATION_RTOL and out[i][2] < _MAX_EXTRA_ZONES]
    return [res[0] for res in out]


def _run_steps(gens: list) -> list:
    """Drive `_block_steps` generators, each stage of all of them at once: the pole searches (a list of
    requests), the guards' first counts (`WindingRequest`), the residues and free-rail columns (`NodeRequest`),
    then the real-axis quadratures (hysteretic and causal), one loop for all problems."""
    out: list = [None] * len(gens)
    pending: dict = {}

    def advance(i: int, value) -> None:
        try:
            pending[i] = gens[i].send(value)
        except StopIteration as stop:
            out[i] = stop.value
            pending.pop(i, None)

    def answer(members: list, asked: list, solve) -> None:  # all members' jobs in one call, each its share
        answers, pos = solve([job for jobs in asked for job in jobs]), 0
        for i, jobs in zip(members, asked):
            advance(i, answers[pos:pos + len(jobs)])
            pos += len(jobs)

    for i in range(len(gens)):
        advance(i, None)
    while pending:
        poles = [i for i, r in pending.items() if isinstance(r, list)]
        windings = [i for i, r in pending.items() if isinstance(r, WindingRequest)]
        nodes = [i for i, r in pending.items() if isinstance(r, NodeRequest)]
        if poles:  # then a guard's counts, or the (sigma, u_a, u_b) of a real part
            answer(poles, [pending[i] for i in poles], find_pole_sets)
            continue
        if windings:
            answer(windings, [pending[i].jobs for i in windings], winding_many)
            continue
        if nodes:
            answer(nodes, [pending[i].jobs for i in nodes], node_values)
            continue
        groups: dict = {}  # one real-axis quadrature per problem (track, speed, index, tolerance), all in one loop
        for i, (head, _) in pending.items():
            track, speed, index, rtol = head
            groups.setdefault((id(track), speed, index.tobytes(), rtol), []).append(i)
        members = list(groups.values())
        parts = real_parts([(*pending[m[0]][0], [pending[i][1] for i in m]) for m in members])
        for m, part in zip(members, parts):
            for i, piece in zip(m, part):
                advance(i, piece)  # then its free-rail columns (`NodeRequest`)
    return out


def _located(up: np.ndarray, step: np.ndarray, needed: list) -> bool:
    """Whether the poles of the `needed` half planes are located to `POLE_STEP_RTOL` (the guard's last check)."""
    return bool(np.all(step[np.isin(np.sign(up.imag), needed)] <= POLE_STEP_RTOL))


def _pole_pieces(found: np.ndarray, res: np.ndarray, br: Branch, needed: list) -> list:
    """Pole pieces (weights ``i h Res``) of `found` per needed half plane ``h``."""
    pieces = []
    for h in needed:
        sel = np.sign(found.imag) == h
        pieces.append((found[sel], 1j * h * res[sel], br, h, "pole"))
    return pieces


def _analytic_steps(pr: Problem, spec: BlockSpec, u_lo: float, u_hi: float, needed: list, half: int,
                    guard: bool):
    """Constant and viscous damping: the poles of ``[u_lo, u_hi)``, half of them mirrored if possible."""
    b0, sigma, kind = pr.b0, pr.sigma, pr.track.damping.kind
    br = Branch(pr.track, 0)
    shift = 2.0 * sigma * b0
    mirror = None
    if sigma in (0.0, 0.5):
        if kind == "constant" and not half:
            mirror = lambda v: shift - v  # noqa: E731
        elif kind in ("viscous", "causal"):
            mirror = lambda v: shift - np.conj(v)  # noqa: E731
    # the range searched and checked; with a mirror only the part up to sigma beta0 (the rest is its image)
    lo, hi = (u_lo, u_hi) if mirror is None else (min(u_lo, shift - u_hi), sigma * b0 + 0.01 * b0)
    (up,) = yield [(pr, br, (lo, hi), half)]
    up, complete, _ = yield from complete_steps(pr, br, lo, hi, np.sort_complex(up), needed, guard)
    if mirror is not None:
        up = unique(np.concatenate([up, mirror(up)]), 1e-7 * b0)
        up = np.sort_complex(up)
    up = up[(up.real >= u_lo) & (up.real < u_hi)]
    circle = _viscous_cluster(pr, br, needed)
    if circle is not None:  # its poles are summed by the circle, not one by one
        up = up[np.abs(up - circle[0]) >= circle[1]]
    ((res, step),) = yield NodeRequest([("residues", pr, br, up)])
    complete &= not guard or _located(up, step, needed)
    pieces = _pole_pieces(up, res, br, needed)
    if circle is not None:
        pieces.append(circle[2])
    return pieces, up.size, complete


#: Nodes of the trapezoidal rule on the circle around the viscous rail's accumulation point.
CLUSTER_NODES = 96


def _viscous_cluster(pr: Problem, br: Branch, needed: list):
    """``(centre, radius, piece)`` of `viscous_circle` for a block, or None (not viscous, or no lower closure)."""
    if -1 not in needed:
        return None
    circle = viscous_circle(pr.track, pr.sigma * pr.W0, pr.c)
    if circle is None:
        return None
    centre, radius, nodes, weights = circle
    return centre, radius, (nodes, weights, br, -1, "leg")


def viscous_circle(track: Track, W: float, c: float):
    """``(centre, radius, nodes, weights)`` of the circle around the accumulation point of the viscous rail's
    poles, or None (``W = sigma Omega0`` [rad/s], `c` the speed [m/s]; the super-cell's block uses it too).

    With viscous damping the rail's moduli ``E (1 + i eta omega/omega_ref)`` and
    ``G (...)`` vanish at ``omega* = i omega_ref/eta``, i.e. at ``u* = (sigma
    Omega0 - omega*)/c`` in the lower half plane: there every lattice term
    loses its stiffness and the zeros of ``1 + kappa S`` accumulate (at
    distances ~ ``(n beta0)^-4`` for zone ``n``). The pole search does not
    reach them, but they carry ``exp(-|Im u*| |d|)``: the field within
    ``1/|Im u*|`` of the load (mm at ordinary speeds) needs them. Their sum is
    the integral over a circle of radius ``|Im u*|/2`` around ``u*``
    (trapezoidal rule, the integrand analytic on it), clockwise as the
    lower closure: ``sum weights f = -(1/2 pi) oint f du``.
    """
    eta = track.rail.loss_factor
    if track.damping.kind != "viscous" or eta <= 0.0:
        return None
    centre = (W - 1j * track.damping.reference_omega / eta) / c
    radius = 0.5 * abs(centre.imag)
    theta = 2.0 * math.pi * np.arange(CLUSTER_NODES) / CLUSTER_NODES
    ring = np.exp(1j * theta)
    nodes = centre + radius * ring
    weights = -1j * radius * ring / CLUSTER_NODES  # (1/2 pi) du, clockwise
    return centre, radius, nodes, weights


def _hysteretic_search(pr: Problem, br_p: Branch, br_m: Branch, u0: float, a_min: float, a_max: float,
                       u_lo: float, u_hi: float, half: int):
    """Pole search of both hysteretic branches, a little past each range, and the other half plane's near the legs."""
    win_l = ((u0 - a_max - 12.0, u0 - a_min + 12.0), -half)
    win_r = ((u0 + a_min - 12.0, u0 + a_max + 12.0), -half)
    near_l = near_r = np.zeros(0, complex)
    m = 12.0
    shift = 2.0 * pr.sigma * pr.b0
    if pr.sigma in (0.0, 0.5):
        rng = (min(u_lo, shift - u_hi), u0 - a_min + m)
        if half:
            left, near_l = yield [(pr, br_p, rng, half), (pr, br_p, *win_l, False)]
            near_r = shift - np.conj(near_l)
        else:
            (left,) = yield [(pr, br_p, rng, 0)]
        right = shift - np.conj(left)
    elif half:
        left, near_l, right, near_r = yield [
            (pr, br_p, (u_lo, u0 - a_min + m), half), (pr, br_p, *win_l, False),
            (pr, br_m, (u0 + a_min - m, u_hi), half), (pr, br_m, *win_r, False)]
    else:
        left, right = yield [(pr, br_p, (u_lo, u0 - a_min + m), 0), (pr, br_m, (u0 + a_min - m, u_hi), 0)]
    return left, near_l, right, near_r


def _hysteretic_steps(pr: Problem, spec: BlockSpec, u_lo: float, u_hi: float, needed: list, half: int,
                      guard: bool):
    """Hysteretic damping (causal below the axis: one branch): residues of both branches, legs and the real-axis
    interval (a generator)."""
    b0, c, index = pr.b0, pr.c, spec.index
    u0 = pr.sigma * b0
    a_min = min(max(0.25 * b0, 80.0 / c), 0.5 * b0)
    a_max = max(a_min, 0.75 * b0)
    br_p = Branch(pr.track, 1)
    br_m = br_p.with_sign(-1)  # causal damping: the same branch
    left, near_l, right, near_r = yield from _hysteretic_search(pr, br_p, br_m, u0, a_min, a_max, u_lo, u_hi, half)
    near_k = index[np.abs(index * b0 + u0) < a_max + 2.5]
    # causal damping: the arms' poles and the track's relaxation modes lie on Re u = u0 below the axis; the legs
    # lean away from that line at 45 degrees (a pole beside a vertical leg at the depth ~ omega_j/c would need
    # its panels graded from a fraction of a_min) and reach past the deepest arm
    lean = 1.0 if pr.track.damping.kind == "causal" else 0.0
    deepest = 4.0 * float(np.max(np.abs(pr.omega_to_u(br_p.arm_poles()).imag), initial=0.0))
    t_max = 2.0 ** math.ceil(math.log2(max(64.0, (np.max(np.abs(index)) + 1) * b0, deepest)))
    ua = leg_position(np.concatenate([left, near_l, free_poles(pr, br_p, near_k)]), u0 - a_max, u0 - a_min, "hi")
    ub = leg_position(np.concatenate([right, near_r, free_poles(pr, br_m, near_k)]), u0 + a_min, u0 + a_max, "lo")
    checked, complete = yield from _checked_branches(pr, br_p, br_m, left, right, (u_lo, ua), (ub, u_hi), needed,
                                                     guard)
    pieces, n_poles = [], 0
    sides = []
    for sign, br, found, up, u_leg in ((1, br_p, left, checked[0], ua), (-1, br_m, right, checked[1], ub)):
        # the poles on the far side of a leaning leg (between it and the vertical) are not in its closure
        sides.append((sign, br, found, up[sign * (u_leg - up.real) - lean * np.abs(up.imag) > 0.0] if lean else up,
                      u_leg))
    located = yield NodeRequest([("residues", pr, br, up) for _, br, _, up, _ in sides])
    for (sign, br, found, up, u_leg), (res, step) in zip(sides, located):
        complete &= not guard or _located(up, step, needed)
        n_poles += up.size
        for h in needed:
            sel = np.sign(up.imag) == h
            pieces.append((up[sel], 1j * h * res[sel], br, h, "pole"))
            side = spec.offsets[(spec.offsets >= 0) if h == 1 else (spec.offsets < 0)]
            reach = float(np.max(np.abs(side))) if side.size else 0.0
            nodes, wts = legs(pr, u_leg, h, t_max, poles=found[np.sign(found.imag) == h], reach=reach,
                              lean=-sign * lean)
            fac = -1.0 if sign == 1 else 1.0
            pieces.append((nodes, fac * wts / _TWO_PI, br, h, "leg"))
    return pieces, n_poles, complete, (pr.sigma, ua, ub)


def _checked_branches(pr: Problem, br_p: Branch, br_m: Branch, left: np.ndarray, right: np.ndarray,
                      rng_l: tuple, rng_r: tuple, needed: list, guard: bool) -> tuple:
    """The poles of both residue ranges after the completeness guard (one check if mirrored), and whether it passed
    (a generator: the guards' `WindingRequest` stages)."""
    shift = 2.0 * pr.sigma * pr.b0
    if pr.sigma in (0.0, 0.5):
        lo, hi = min(rng_l[0], shift - rng_r[1]), max(rng_l[1], shift - rng_r[0])
        cands = unique(np.concatenate([left, shift - np.conj(right)]), 1e-7 * pr.b0)
        up = np.sort_complex(cands[(cands.real >= lo) & (cands.real < hi)])
        up, ok, _ = yield from complete_steps(pr, br_p, lo, hi, up, needed, guard)
        image = shift - np.conj(up)
        return ((up[(up.real >= rng_l[0]) & (up.real < rng_l[1])],
                 np.sort_complex(image[(image.real >= rng_r[0]) & (image.real < rng_r[1])])), ok)
    out, complete = [], True
    for sign, br, found, rng in ((1, br_p, left, rng_l), (-1, br_m, right, rng_r)):
        up = np.sort_complex(found[(found.real >= rng[0]) & (found.real < rng[1])])
        up, ok, _ = yield from complete_steps(pr, br, rng[0], rng[1], up, needed, guard)
        out.append(up[(up.real >= rng[0]) & (up.real < rng[1])])
        complete &= ok
    return tuple(out), complete


@dataclass
class PreparedBlock:
    """A contracted block's poles, residues and real-axis part, summed at offsets on demand.

    With row weights (fields at fixed points) the real-axis part, band-limited in the offset, is computed once
    on a coarse grid over ``span`` for every column and interpolated (`_contour.real_grid`).
    """

    spec: BlockSpec
    halves: dict
    real: object
    span: tuple = (0.0, 0.0)
    step: float | None = None
    _grid: object = None
    _nodes: dict = dataclasses.field(default_factory=dict)  # row-contracted node weights per (points, loads, h)

    def sum(self, offsets: np.ndarray, points=None, loads=None, cache: dict | None = None,
            deferred: list | None = None) -> np.ndarray:
        """``(len(offsets), X, q)`` (or ``(len(offsets), len(rows), q)``) at `offsets` [m]; `points` and `loads`
        (indices) keep only those columns of the row weights and of the weights; `cache` shares the real-axis
        grid's stencils with the other blocks at the same offsets; `deferred`: the real-axis part from the coarse
        grid is not added but its grid appended (`PreparedFields.at` interpolates the blocks' grids at once)."""
        offsets = np.asarray(offsets, dtype=float)
        spec = self.spec
        if points is not None or loads is not None:
            spec = dataclasses.replace(
                spec, weights=spec.weights if loads is None else spec.weights[:, loads],
                row_weights=spec.row_weights if points is None or spec.row_weights is None
                else spec.row_weights[:, points])
        width = spec.weights.shape[1]
        height = spec.rows.size if spec.row_weights is None else spec.row_weights.shape[1]
        gridded = self._gridded(offsets)
        out = np.zeros((offsets.size, height, width), dtype=complex)
        for h in (1, -1):
            sel = np.nonzero((offsets >= 0) if h == 1 else (offsets < 0))[0]
            if sel.size and h not in self.halves:
                raise ValueError(f"offsets {'>= 0' if h == 1 else '< 0'} were not prepared")
            if sel.size:
                half = self.halves[h]
                node = None
                if half is not None and spec.row_weights is not None:
                    node = self._row_nodes(spec, points, loads, h)
                out[sel] = contracted_sum(spec, half, None if gridded else self.real, offsets[sel], node)
        if gridded and offsets.size:
            if deferred is not None:
                deferred.append(self._grid)
            else:
                out += interpolate_grid(self._grid, offsets, points, loads, cache)
        return out

    def _row_nodes(self, spec: BlockSpec, points, loads, h: int) -> np.ndarray:
        """`row_contracted_nodes` of half plane `h` for the selection `points`, `loads` (made once)."""
        key = (None if points is None else tuple(np.asarray(points).tolist()),
               None if loads is None else tuple(np.asarray(loads).tolist()), h)
        if key not in self._nodes:
            self._nodes[key] = row_contracted_nodes(spec, self.halves[h])
        return self._nodes[key]

    def pole_terms(self, h: int) -> tuple | None:
        """The pole and leg terms of half plane `h` (+1 offsets >= 0, -1 below) with row weights: ``(u, node,
        ramps)``, the field ``G[d][x, q] = sum_p node[p, x, q] exp(i u_p d)`` plus the real-axis part (``u``
        [rad/m], ``node`` [m] ``(nodes, X, q)``, ``ramps`` the half plane's cache for `progression_sum`); None
        without terms there."""
        half = self.halves.get(h)
        if half is None or self.spec.row_weights is None:
            return None
        node = self._row_nodes(self.spec, None, None, h)
        return half.u, node.reshape(half.u.size, self.spec.row_weights.shape[1], -1), half.ramps

    def _gridded(self, offsets: np.ndarray) -> bool:
        """Whether the real-axis part comes from the coarse grid (made here on first use)."""
        spec = self.spec
        if self.real is None or spec.row_weights is None or offsets.size == 0:
            return False
        lo, hi = self.span
        if offsets.min() < lo or offsets.max() > hi:
            return False
        if self._grid is None:
            grid = real_grid(self.real, spec.index, spec.rows, spec.cols, spec.ri, spec.ci, spec.track.beta0,
                             lo, hi, spec.weights, spec.row_weights, step=self.step)
            self._grid = grid
        return True


def _estimate_below(spec: BlockSpec, half, real, mirror, d0: np.ndarray, tail: float) -> float:
    """``tail / max|E(d0)|``, or where one diagonal entry of ``E(d0)`` (a lower bound of the block's scale: the
    order nearest ``omega = 0``) already puts it at most `TRUNCATION_RTOL`, that bound: the same decision of
    `evaluate_blocks` without the whole block (a prepared block keeps no estimate)."""
    if tail == 0.0:
        return 0.0
    diag = spec.rows[np.isin(spec.rows, spec.cols)]
    if diag.size:
        k = diag[np.argmin(np.abs(diag + spec.sigma))]
        i, j = int(np.flatnonzero(spec.rows == k)[0]), int(np.flatnonzero(spec.cols == k)[0])
        one = dataclasses.replace(spec, rows=spec.rows[[i]], cols=spec.cols[[j]], ri=spec.ri[[i]],
                                  ci=spec.ci[[j]], weights=None, row_weights=None)
        entry = float(np.abs(block_sum(one, half, real, row_mirror(one), d0)[0, 0, 0]))
        if entry > 0.0 and tail / entry <= TRUNCATION_RTOL:
            return tail / entry
    return tail / max(float(np.max(np.abs(block_sum(spec, half, real, mirror, d0)))), 1e-300)


def _block_steps(spec: BlockSpec, extra_segments: int | None, rtol: float, return_info: bool, guard: bool,
                 prepared: bool = False):
    """One block as a generator: yields pole requests, receives poles, returns ``((block, info), estimate, zones)``."""
    pr = Problem(spec.track, spec.speed, spec.sigma)
    b0 = pr.b0
    zones = max(20, math.ceil(500.0 / spec.speed)) if extra_segments is None else int(extra_segments)
    u_lo = -(int(spec.index.max()) + zones + 0.5) * b0
    u_hi = -(int(spec.index.min()) - zones - 0.5) * b0
    # half planes needed: d >= 0 closes upwards, d < 0 downwards (both for the
    # closure difference); a single one halves the pole search
    needed = sorted({1 if d >= 0 else -1 for d in spec.offsets} | ({1, -1} if return_info else set()),
                    reverse=True)
    half = needed[0] if len(needed) == 1 else 0
    legged = pr.hysteretic or (pr.track.damping.kind == "causal" and -1 in needed)
    if not legged:
        pieces, n_poles, complete = yield from _analytic_steps(pr, spec, u_lo, u_hi, needed, half, guard)
        real = None
    else:
        pieces, n_poles, complete, job = yield from _hysteretic_steps(pr, spec, u_lo, u_hi, needed, half, guard)
        real = yield ((spec.track, spec.speed, spec.index, rtol), job)
    if not complete:
        return (None, None), 0.0, zones  # evaluated by the quadrature (`evaluate_blocks`)
    columns = yield NodeRequest(column_jobs(pr, spec, pieces, needed))
    halves, tail_terms = half_planes(pr, spec, pieces, needed, u_lo, u_hi, columns)
    mirror = row_mirror(spec)
    if prepared:  # contracted (`spec.weights` given): the sums are made later, at any offsets
        block = PreparedBlock(spec, {h: halves[h] for h in needed}, real)
        d0 = np.array([0.0 if needed[0] == 1 else -1e-9])
        return (block, None), _estimate_below(spec, halves[needed[0]], real, mirror, d0,
                                              zones * max(tail_terms, default=0.0)), zones
    offsets = spec.offsets
    width = spec.cols.size if spec.weights is None else spec.weights.shape[1]
    height = spec.rows.size if spec.row_weights is None else spec.row_weights.shape[1]
    out = np.zeros((offsets.size, height, width), dtype=complex)
    for h in (1, -1):
        sel = np.nonzero((offsets >= 0) if h == 1 else (offsets < 0))[0]
        if sel.size and spec.weights is None:
            out[sel] = block_sum(spec, halves[h], real, mirror, offsets[sel].astype(float))
        elif sel.size:
            out[sel] = contracted_sum(spec, halves[h], real, offsets[sel].astype(float))
    if not np.isfinite(out).all():  # an overflowed pole term: evaluated by the quadrature, as a failed guard
        return (None, None), 0.0, zones
    if spec.weights is None:
        scale = float(np.max(np.abs(out)))
    else:  # contracted: the block's own scale, from its entries at the offset nearest the load
        d0 = np.array([0.0 if needed[0] == 1 else -1e-9])
        scale = float(np.max(np.abs(block_sum(spec, halves[needed[0]], real, mirror, d0))))
    truncation = zones * max(tail_terms, default=0.0) / max(scale, 1e-300)
    info = None
    if return_info:
        closure = math.nan
        if -1 in halves and 1 in halves:
            Eu, El = (block_sum(spec, halves[h], real, mirror, np.zeros(1))[0] for h in (1, -1))
            closure = float(np.max(np.abs(Eu - El)) / np.max(np.abs(Eu)))
        info = ResidueInfo(poles=n_poles, leg_nodes=sum(p[0].size for p in pieces if p[4] == "leg"),
                           real_nodes=0 if real is None else int(real[0].size),
                           closure_difference=closure,
                           truncation_estimate=truncation, extra_zones=zones)
    return (out, info), truncation, zones
