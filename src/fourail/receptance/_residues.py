"""Moving-load quasi-receptance blocks by Floquet-pole residues.

Same quantity as `fourail.receptance.moving.receptance_block`, evaluated by
contour integration instead of adaptive quadrature.

Derivation
----------
With ``Omega = (m + sigma) Omega0`` and ``u = q - s beta0`` (``q`` in the
Brillouin zone, ``s`` the segment), the segment integrals of
``docs/theory.md`` Section 3.1 join into one integral over the whole real
``u`` line (units: ``u`` in rad/m, receptances in m/N):

.. math::
    E[k, m] = \\frac{1}{2\\pi}\\int_{-\\infty}^{\\infty} F_{km}(u)\\,du,\\qquad
    F_{km} = w\\,x_k\\,y_m + \\delta_{km}\\,y_m e^{i(u + k\\beta_0)d},

    x_k = H(u + k\\beta_0, \\omega)\\,e^{i(u + k\\beta_0) d},\\quad
    y_m = H(u + m\\beta_0, \\omega),\\quad
    w = -\\frac{\\kappa}{1 + \\kappa S(u, \\omega)},\\quad
    \\omega(u) = \\sigma\\Omega_0 - u c,

with ``H`` the free-rail receptance, ``S`` its lattice sum and ``kappa =
k_s(omega)/L`` (downward displacement per downward load, time factor
``exp(+i omega t)``, as in `moving`).

*Analytic structure.* For ``constant`` and ``viscous`` damping every factor
is meromorphic in ``u``. At a pole of ``H(u + k beta0)`` the lattice sum has
the same pole, so ``w x_k`` stays finite: the off-diagonal ``w x_k y_m`` is
analytic there, and on the diagonal the pole of ``w x_k y_k`` cancels that of
the free term. The poles of ``kappa`` (sleeper resonance) are not poles of
``w`` (``w -> -1/S``). The only poles of ``F`` are therefore the *Floquet
poles*, the zeros of ``1 + kappa S``. Writing the lattice sum in partial
fractions, ``S = A_1/(C_1 - C) + A_2/(C_2 - C)`` with ``C = cos uL``,
``C_i = cos b_i L``, ``A_i = c_i (L/2b_i) sin b_i L`` (``b_i^2`` the roots of
the free-rail dispersion relation in ``beta^2``), and ``kappa = N/(L D_s)``
(``N = k_P(k_B - m_S omega^2)``, ``D_s = k_P + k_B - m_S omega^2``),

.. math::
    P(u) = D_s (C_1 - C)(C_2 - C) + \\frac{N}{L}\\,[A_1 (C_2 - C) + A_2 (C_1 - C)]

is entire in ``u`` (symmetric in the two partial fractions, no poles at the
sleeper resonance) and its zeros are the Floquet poles; ``w = -(N/L)(C_1 -
C)(C_2 - C)/P``. Each simple zero ``u_p`` gives the rank-one residue
``Res_p(w) x_k(u_p) y_m(u_p)``.

*Closure.* ``F`` decays like ``u^-2`` in every direction of the half plane
where ``exp(i u d)`` does not grow, so for ``d >= 0`` the line is closed in
the upper half plane and ``E = i sum_{Im u_p > 0} Res_p``; for ``d < 0`` in
the lower half plane, ``E = -i sum_{Im u_p < 0} Res_p``. At ``d = 0`` both
closures are valid and use disjoint pole sets; their difference is an error
estimate (`ResidueInfo.closure_difference`). Exception: with ``viscous``
damping the rail's loss grows like ``omega`` and puts a further cluster of
poles at ``Im u ~ -omega_ref/(eta_R c)`` (about -1.6e4 rad/m at 40 m/s),
which the search does not reach. The upper closure does not need them, the
lower one (``d < 0``) sees them damped by ``exp(-|Im u| |d|)`` (negligible
for ``|d|`` above a few millimetres); only the closure difference at
``d = 0`` is then not an error estimate.

*Hysteretic damping.* The loss factors carry ``sgn omega``, so ``F`` is one
analytic function ``F_+`` for ``u < sigma beta0`` (``omega > 0``) and another,
``F_-``, for ``u > sigma beta0``. A short interval ``[u_a, u_b]`` around
the jump (``u_b - u_a`` between ``beta0/2`` and ``1.5 beta0``, its ends at
``|omega| >= 80`` rad/s and placed as far as possible from the poles) is
integrated directly on the real axis with the regularised integrand of
`_kernel` (adaptive Gauss-Kronrod; it keeps the near-singular home term of
``sigma -> 0`` finite). Beyond it each side is closed on its own side with a
vertical leg at ``u_a`` (for ``F_+``) or ``u_b`` (for ``F_-``), with the
signs ``h = +1`` (upper) or ``-1`` (lower):

.. math::
    \\int_{-\\infty}^{u_a} F_+ = 2\\pi i h \\sum_{\\mathrm{Re}\\,u_p<u_a} \\mathrm{Res}
      - \\int_{u_a}^{u_a + ih\\infty} F_+,\\qquad
    \\int_{u_b}^{\\infty} F_- = 2\\pi i h \\sum_{\\mathrm{Re}\\,u_p>u_b} \\mathrm{Res}
      + \\int_{u_b}^{u_b + ih\\infty} F_-.

The legs are integrated by Gauss-Legendre on panels ``[2^j, 2^{j+1}]/2`` in
``t = Im u`` plus a mapped tail (`_contour.legs`); their nodes enter the same matrix
product as the residues.

*Symmetry.* For ``sigma = 0`` or ``1/2`` the map ``u -> 2 sigma beta0 -
conj(u)`` sends ``omega`` to ``-conj(omega)`` and ``cos uL`` to its
conjugate, so the poles of ``F_-`` are the mirror images of those of ``F_+``
(hysteretic); with constant damping ``P(2 sigma beta0 - u) = P(u)``. Only
half of the poles are searched in these cases.

*Truncation.* Poles are kept with ``Re u_p`` inside the range of the
segments integrated by `receptance_block` with the same ``extra_segments``
(``u`` from ``-(k_max + E + 1/2) beta0`` to ``-(k_min - E - 1/2) beta0``).
Every neglected residue is of order ``|n|^-4`` (``x_k y_m`` both decay like
``(u + k beta0)^-2``), so the remainder falls like ``E^-3``. Measured on the
paper's track (``K = 50``, against ``E = 80``): ``E = 8, 12, 16, 20, 30``
leave 3.8e-9, 1.1e-9, 4.3e-10, 2.7e-10, 6.4e-11 of max|r| at 40 m/s and
1.0e-8, 2.7e-9, 9.9e-10, 4.5e-10, 1.1e-10 at 20 m/s; small blocks, whose
edge rows are low frequencies, need a few more (``k = -3..3``: 3.3e-9 with
``E = 16``, 8e-10 with 20). Slow loads need more zones; the default ``E =
max(20, ceil(500 m/s / c))`` keeps the remainder below 1e-9 of max|r|
(10 m/s: 1.1e-10 with ``E = 40``; 5 m/s: 1.3e-11 with ``E = 80``). Other
tracks (soft or heavily damped ballast, light sleepers) can leave more: each
block therefore estimates its remainder as ``E`` times a bound of the terms of
the outermost zone (measured 3 to 30 times the actual remainder) and is
evaluated again with twice the zones while the estimate exceeds 1e-8.

*Finding the poles* (`fourail.receptance._floquet`, `_pole_search`): Newton's method on
``P`` from seeds on the stationary dispersion relation and around the
sleeper-resonance poles of ``kappa``, the seeds of every block of a sweep
and of both hysteretic branches in one iteration. The residue is
``-(N/L)(C_1 - C)(C_2 - C)/P'(u_p)`` with ``P'`` evaluated from the analytic
``dP/dC`` and a trapezoidal circle rule for ``dP/domega``. The legs and the
real-axis part are in `fourail.receptance._contour`.

*Evaluation.* Per half plane, all poles and leg nodes form one matrix of
receptance columns, so the block of every offset is one matrix product
(offsets enter as phases). For ``sigma`` = 0 or 1/2 with hysteretic or
viscous damping, ``r_mu(-Omega; d) = conj r_{-mu}(Omega; d)`` makes row
``-k - 2 sigma`` the conjugate of row ``k``: only half the rows are assembled.
Only the half planes the offsets need are searched (``d >= 0``: upper).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._completeness import complete_poles
from ._contour import free_poles, leg_position, legs, real_parts
from ._floquet import Branch, Problem
from ._kernel import BlockSpec
from ._pole_search import count_zeros, find_pole_sets, floquet_poles, unique
from ._residue_sums import block_sum, contracted_sum, half_planes, residues, row_mirror

__all__ = ["evaluate_blocks", "ResidueInfo", "floquet_poles", "count_zeros", "TRUNCATION_RTOL"]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class ResidueInfo:
    """How a block was evaluated by the residue method.

    Attributes
    ----------
    poles : int
        Floquet poles used (both half planes, all branches).
    leg_nodes : int
        Quadrature nodes on the vertical legs (hysteretic damping only).
    real_nodes : int
        Real-axis quadrature nodes around ``omega = 0`` (hysteretic only).
    closure_difference : float
        ``max |E_upper - E_lower|`` at ``d = 0`` relative to ``max |E|``
        (both closures; NaN if not computed).
    truncation_estimate : float
        Estimated remainder of the neglected zones relative to ``max |E|``:
        ``extra_zones`` times the bound of the outermost zone's terms.
    extra_zones : int
        Zones kept beyond the index range on either side.
    fallback : bool
        The poles failed the completeness guard (`_completeness`) and the
        block was computed by the quadrature.
    """

    poles: int
    leg_nodes: int
    real_nodes: int
    closure_difference: float
    truncation_estimate: float = math.nan
    extra_zones: int = 0
    fallback: bool = False


#: Truncation tolerance (relative to max|E|) of the default number of extra zones:
#: blocks whose estimated remainder (`ResidueInfo.truncation_estimate`, an upper
#: bound, measured 3 to 30 times the actual remainder) exceeds it are evaluated
#: again with twice the zones.
TRUNCATION_RTOL = 1e-8
_MAX_EXTRA_ZONES = 640


def evaluate_blocks(specs: list[BlockSpec], extra_segments: int | None, rtol: float,
                    return_info: bool, guard: bool = False) -> list[tuple[np.ndarray, ResidueInfo | None]]:
    """``(block, info)`` of every spec (same track and speed), zones adapted by default.

    Parameters
    ----------
    specs : list of BlockSpec
        The block requests (their ``sigma`` may differ).
    extra_segments : int or None
        Zones kept beyond the index range. None: each block starts from
        ``max(20, ceil(500 m/s / c))``, and those whose truncation estimate
        exceeds `TRUNCATION_RTOL` are evaluated again with twice as many (up
        to 640).
    rtol : float
        Tolerance (relative to `receptance_scale`) of the real-axis part.
    return_info : bool
        Also compute a `ResidueInfo` per block (both closures at ``d = 0``).
    guard : bool
        Check the poles with the completeness guard (`_completeness`).

    Returns
    -------
    list of (numpy.ndarray, ResidueInfo or None)
        Complex ``(len(offsets), len(rows), len(cols))`` [m/N] per spec;
        ``(None, None)`` for a block whose poles fail the completeness guard
        (the caller evaluates it otherwise).
    """
    def run(sel: list[int], zones: list) -> list:
        return _run_steps([_block_steps(specs[j], z, rtol, return_info, guard) for j, z in zip(sel, zones)])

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
    """Drive `_block_steps` generators through their two joint stages.

    Each generator first yields its pole requests (all searched by one
    Newton iteration from the seeds), then, with hysteretic damping, its
    real-axis interval around ``omega = 0`` (all integrated by one adaptive
    quadrature), and finally returns its block.
    """
    reqs = [g.send(None) for g in gens]
    sets = find_pole_sets([r for rs in reqs for r in rs])
    out: list = [None] * len(gens)
    jobs, pos = {}, 0
    for i, (g, rs) in enumerate(zip(gens, reqs)):
        try:
            jobs[i] = g.send(sets[pos:pos + len(rs)])  # (sigma, u_a, u_b) of the real-axis part
        except StopIteration as stop:
            out[i] = stop.value
        pos += len(rs)
    if jobs:
        g0 = next(iter(jobs))
        parts = real_parts(*jobs[g0][0], [jobs[i][1] for i in jobs])
        for i, part in zip(jobs, parts):
            try:
                gens[i].send(part)
            except StopIteration as stop:
                out[i] = stop.value
            else:  # pragma: no cover - two stages only
                raise RuntimeError("residue block asked for a third stage")
    return out


def _pole_pieces(found: np.ndarray, res: np.ndarray, br: Branch, needed: list) -> list:
    """Pole pieces (weights ``i h Res``) of `found` per needed half plane ``h``."""
    pieces = []
    for h in needed:
        sel = np.sign(found.imag) == h
        pieces.append((found[sel], 1j * h * res[sel], br, h, "pole"))
    return pieces


def _analytic_steps(pr: Problem, spec: BlockSpec, u_lo: float, u_hi: float, needed: list, half: int,
                    guard: bool):
    """Constant and viscous damping: one analytic integrand, the poles of ``[u_lo, u_hi)`` (a generator).

    For sigma = 0 or 1/2 the zeros are symmetric about ``u = sigma beta0``, so
    only the half ``u < sigma beta0`` is searched and mirrored:
    constant damping: ``P`` depends on omega only through omega^2, and ``u ->
    2 sigma beta0 - u`` maps omega to -omega and cos uL to itself, so
    ``P(2 sigma beta0 - u) = P(u)`` (the image is in the other half plane, so
    only when both are needed); viscous damping gives real time responses:
    ``u -> 2 sigma beta0 - conj(u)`` maps omega to -conj(omega) and cos uL to
    its conjugate, so ``P`` there is ``conj P(u)`` (same half plane).
    Returns ``(pieces, number of poles)``.
    """
    b0, sigma, kind = pr.b0, pr.sigma, pr.track.damping.kind
    br = Branch(pr.track, 0)
    shift = 2.0 * sigma * b0
    mirror = None
    if sigma in (0.0, 0.5):
        if kind == "constant" and not half:
            mirror = lambda v: shift - v  # noqa: E731
        elif kind == "viscous":
            mirror = lambda v: shift - np.conj(v)  # noqa: E731
    # the range searched and checked; with a mirror only the part up to sigma beta0 (the rest is its image)
    lo, hi = (u_lo, u_hi) if mirror is None else (min(u_lo, shift - u_hi), sigma * b0 + 0.01 * b0)
    (up,) = yield [(pr, br, (lo, hi), half)]
    up, complete, _ = complete_poles(pr, br, lo, hi, np.sort_complex(up), needed, guard)
    if mirror is not None:
        up = unique(np.concatenate([up, mirror(up)]), 1e-7 * b0)
        up = np.sort_complex(up)
    up = up[(up.real >= u_lo) & (up.real < u_hi)]
    return _pole_pieces(up, residues(pr, br, up), br, needed), up.size, complete


def _hysteretic_search(pr: Problem, br_p: Branch, br_m: Branch, u0: float, a_min: float, a_max: float,
                       u_lo: float, u_hi: float, half: int):
    """Pole search of both hysteretic branches (a generator).

    The legs keep clear of the poles of both half planes near the axis (with
    one half plane needed, the other is searched only around the legs); each
    branch is searched a little past the end of its residue sum, so that the
    legs also know the poles just beyond them. For sigma = 0 or 1/2, ``u ->
    2 sigma beta0 - conj(u)`` maps omega to -conj(omega) and cos uL to
    conj(cos uL): the poles of ``F_-`` are the mirror images of those of
    ``F_+`` (same half plane), so only one branch is searched. Returns
    ``(left, near_l, right, near_r)``: the poles of ``F_+`` and ``F_-``
    and those of the other half plane near the legs.
    """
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
    """Hysteretic damping: residues of both branches, vertical legs, real-axis interval (a generator).

    The real-axis interval ``[u_a, u_b]`` around the jump at ``u0 = sigma
    beta0``: the legs start at ``|omega| >= 80`` rad/s (partial fractions
    accurate) and are placed as far as possible from the poles of their
    branch and from the free-rail poles of the columns (nearly on the real
    axis: ``F`` is regular there, its terms are not). Returns ``(pieces,
    number of poles, (sigma, u_a, u_b))``.
    """
    b0, c, index = pr.b0, pr.c, spec.index
    u0 = pr.sigma * b0
    a_min = min(max(0.25 * b0, 80.0 / c), 0.5 * b0)
    a_max = max(a_min, 0.75 * b0)
    br_p, br_m = Branch(pr.track, 1), Branch(pr.track, -1)
    left, near_l, right, near_r = yield from _hysteretic_search(pr, br_p, br_m, u0, a_min, a_max, u_lo, u_hi, half)
    near_k = index[np.abs(index * b0 + u0) < a_max + 2.5]
    t_max = 2.0 ** math.ceil(math.log2(max(64.0, (np.max(np.abs(index)) + 1) * b0)))
    ua = leg_position(np.concatenate([left, near_l, free_poles(pr, br_p, near_k)]), u0 - a_max, u0 - a_min, "hi")
    ub = leg_position(np.concatenate([right, near_r, free_poles(pr, br_m, near_k)]), u0 + a_min, u0 + a_max, "lo")
    checked, complete = _checked_branches(pr, br_p, br_m, left, right, (u_lo, ua), (ub, u_hi), needed, guard)
    pieces, n_poles = [], 0
    for sign, br, found, up, u_leg in ((1, br_p, left, checked[0], ua), (-1, br_m, right, checked[1], ub)):
        res = residues(pr, br, up)
        n_poles += up.size
        for h in needed:
            sel = np.sign(up.imag) == h
            pieces.append((up[sel], 1j * h * res[sel], br, h, "pole"))
            nodes, wts = legs(pr, u_leg, h, t_max, poles=found[np.sign(found.imag) == h])
            fac = -1.0 if sign == 1 else 1.0
            pieces.append((nodes, fac * wts / _TWO_PI, br, h, "leg"))
    return pieces, n_poles, complete, (pr.sigma, ua, ub)


def _checked_branches(pr: Problem, br_p: Branch, br_m: Branch, left: np.ndarray, right: np.ndarray,
                      rng_l: tuple, rng_r: tuple, needed: list, guard: bool) -> tuple:
    """The poles of both residue ranges after the completeness guard, and whether it passed.

    For sigma = 0 or 1/2 the poles of ``F_-`` are the mirror images of those of ``F_+`` (``u -> 2 sigma
    beta0 - conj(u)``, same half plane, exactly): one check of ``F_+`` over both ranges covers both.
    """
    shift = 2.0 * pr.sigma * pr.b0
    if pr.sigma in (0.0, 0.5):
        lo, hi = min(rng_l[0], shift - rng_r[1]), max(rng_l[1], shift - rng_r[0])
        cands = unique(np.concatenate([left, shift - np.conj(right)]), 1e-7 * pr.b0)
        up = np.sort_complex(cands[(cands.real >= lo) & (cands.real < hi)])
        up, ok, _ = complete_poles(pr, br_p, lo, hi, up, needed, guard)
        image = shift - np.conj(up)
        return ((up[(up.real >= rng_l[0]) & (up.real < rng_l[1])],
                 np.sort_complex(image[(image.real >= rng_r[0]) & (image.real < rng_r[1])])), ok)
    out, complete = [], True
    for sign, br, found, rng in ((1, br_p, left, rng_l), (-1, br_m, right, rng_r)):
        up = np.sort_complex(found[(found.real >= rng[0]) & (found.real < rng[1])])
        up, ok, _ = complete_poles(pr, br, rng[0], rng[1], up, needed, guard)
        out.append(up[(up.real >= rng[0]) & (up.real < rng[1])])
        complete &= ok
    return tuple(out), complete


def _block_steps(spec: BlockSpec, extra_segments: int | None, rtol: float, return_info: bool, guard: bool):
    """One block as a generator: yields its pole requests, receives the poles, returns the block.

    Returns ``((block, info), truncation estimate, extra zones)``.
    """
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
    if not pr.hysteretic:
        pieces, n_poles, complete = yield from _analytic_steps(pr, spec, u_lo, u_hi, needed, half, guard)
        real = None
    else:
        pieces, n_poles, complete, job = yield from _hysteretic_steps(pr, spec, u_lo, u_hi, needed, half, guard)
        real = yield ((spec.track, spec.speed, spec.index, rtol), job)
    if not complete:
        return (None, None), 0.0, zones  # evaluated by the quadrature (`evaluate_blocks`)
    halves, tail_terms = half_planes(pr, spec, pieces, needed, u_lo, u_hi)
    mirror = row_mirror(spec)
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
        Eu, El = (block_sum(spec, halves[h], real, mirror, np.zeros(1))[0] for h in (1, -1))
        info = ResidueInfo(poles=n_poles, leg_nodes=sum(p[0].size for p in pieces if p[4] == "leg"),
                           real_nodes=0 if real is None else int(real[0].size),
                           closure_difference=float(np.max(np.abs(Eu - El)) / np.max(np.abs(Eu))),
                           truncation_estimate=truncation, extra_zones=zones)
    return (out, info), truncation, zones
