"""Completeness guard of the residue method: are all the Floquet poles of a closure found?

The residue sum is right only if it holds every zero of ``P`` (`_floquet`) in
its half plane within the kept range of ``Re u``. Seeded Newton iteration
cannot promise that, and the closure difference does not see a miss (the
poles of the two half planes are mirror images, so both closures miss
theirs). The guard counts the zeros by the argument principle, independently
of the seeds:

* zone ``n``: ``Re u`` in ``[(n - 1/2) beta0, (n + 1/2) beta0)``, the edges
  moved away from the poles and off the half-integers (``omega = 0`` there for
  ``sigma = 1/2``: the partial fractions are 0/0); ``Im u`` from 0 to ``h
  Y_n``, ``Y_n`` the largest of ``beta0`` and 1.5 times the largest ``|Im
  u|`` of the zone's poles and of the roots of the quadratic in ``cos uL`` at
  its centre, capped at ``100/L``;
* the zones are counted together along the boundary of their union
  (`count_total`), and one by one (`zone_counts`) only where the total
  differs from the poles found;
* the phase of ``P`` is followed with 10 points per ``beta0`` (at least 9)
  on the real axis; off it, where ``P ~ cos^2(uL) ~ exp(-2 i h u L)``, that of
  ``P exp(2 i h u L)`` with 2 points per ``beta0`` (at least 3) and the
  factor's phase taken off exactly; intervals with a phase step above 1.5 rad
  or ``ln |P|`` changing by more than 1 (a zero close to the side) are
  refined, down to 1/4096 of a side;
* on the real axis the known zeros within ``beta0/2`` are divided out and
  their phase added exactly, with their images ``2 sigma beta0 - u`` below
  the axis where the dispersion relation is even about ``sigma beta0``
  (constant damping, a branch of hysteretic damping; ``sigma`` = 0 or 1/2).
  Zeros below the axis that are not known can fall between two samples as a
  pair (their ``-2 pi`` is then invisible to any phase step), as for
  hysteretic damping at ``K >= 100`` and 60-80 m/s (``|n| ~ 99``, ``Im u ~
  -0.007`` and ``-0.015 beta0``): the zone is counted one too high;
* a zone that disagrees is searched again (`repair`: its seeds, then a 6 x 6
  grid); a zone still counted higher than found is counted again with the
  zeros of the other half plane near the axis deflated (`_recount`); a block
  whose zones still disagree, or whose poles are not located to
  `POLE_STEP_RTOL` (the Newton step ``|P/P'|`` at each pole, from the
  evaluation that gives its residue: `_residue_sums.residues`), is evaluated
  by the quadrature (`fourail.errors.ReceptanceFallbackWarning`).

When it runs is `fourail.SolverSettings.guard` (by default on every block).
It costs 11-13 % of a single-wheel solve with hysteretic damping at 1-80 m/s
(16 % at 0.1 m/s), 18-26 % with constant or viscous damping, 15-27 % with
causal damping (53 % at 80 m/s, where a zone is recounted; `benchmarks/guard.py
--repeat 7`, K = 50).
The rectangles' heights come from the quadratic's roots the pole search's
seeds already computed (`Problem.zone_heights`).
"""

from __future__ import annotations

import numpy as np

from ..arrays import sorted_unique
from ._floquet import Branch, Problem
from ._pole_search import newton, unique

__all__ = ["zone_edges", "count_in_zones", "count_total", "zone_counts", "counted_all", "found_in_zones", "repair",
           "complete_poles", "complete_steps", "winding_many", "WindingRequest"]

_EDGE_SHIFT = 0.0137
_START_POINTS = 7
#: First points per beta0 of a side's length (P turns about twice per zone along the real axis).
_POINTS_PER_ZONE = 8
#: The same for `count_total` and `zone_counts` (only unsafe intervals refined there: a denser start
#: is cheaper than refining; the phase turns by about 4 pi per zone along the tops).
_POINTS_PER_SIDE_ZONE = 8
#: The same on the sides off the real axis, where ``P exp(2 i h u L)`` is followed (`_winding`), and their
#: fewest points.
_POINTS_PER_TILTED_ZONE = 2
_START_POINTS_TILTED = 3
#: Zones counted together in one rectangle.
_GROUP = 1
_MAX_POINTS = 4096
#: Parts an unsafe interval is cut into per refinement pass.
_SPLIT = 4
#: Points a refinement pass may add, and the most parts an interval is cut into in one pass.
_POINTS_PER_PASS = 512
_MAX_SPLIT = 64
_MAX_PHASE_STEP = 1.5
#: Largest change of ``ln |P|`` between neighbouring points (a zero close to the side).
_MAX_LOG_CHANGE = 1.0
#: Newton step at a pole accepted as "located", relative to ``1 + |u|``.
POLE_STEP_RTOL = 1e-10


def zone_edges(pr: Problem, lo: float, hi: float, poles: np.ndarray | None = None) -> np.ndarray:
    """Zone edges within ``[lo, hi]`` [rad/m], inner ones within ``+-0.15 beta0`` of ``(n + 0.5137) beta0``."""
    b0 = pr.b0
    inner = (np.arange(np.ceil(lo / b0 - 0.5) - 1, np.floor(hi / b0 - 0.5) + 2) + 0.5 + _EDGE_SHIFT) * b0
    if poles is not None and poles.size:
        re = np.sort(poles.real)
        cand = inner[:, None] + np.linspace(-0.15, 0.15, 13)[None, :] * b0
        k = np.clip(np.searchsorted(re, cand), 1, re.size - 1) if re.size > 1 else np.zeros(cand.shape, int)
        dist = np.minimum(np.abs(cand - re[k - 1 if re.size > 1 else k]), np.abs(cand - re[k]))
        inner = cand[np.arange(inner.size), np.argmax(dist, axis=1)]
    inner = inner[(inner > lo) & (inner < hi)]
    return np.concatenate([[lo], inner, [hi]])


def _heights(pr: Problem, br: Branch, edges: np.ndarray, found: np.ndarray) -> np.ndarray:
    """Height ``Y_n`` [rad/m] of each zone's rectangle (see the module notes)."""
    L, b0 = pr.L, pr.b0
    centre = 0.5 * (edges[:-1] + edges[1:])
    known = pr.zone_heights.get(float(br.sign)) if np.ndim(br.sign) == 0 else None
    n = np.rint(centre / b0).astype(int)
    if known is not None and all(k in known for k in n.tolist()):  # from the seeds, at the zones' +-1/4 points
        yq = np.array([known[k] for k in n.tolist()])
    else:
        with np.errstate(all="ignore"):
            C = np.stack(br.quadratic_roots(pr.omega(centre) + 0j))
            th = np.abs(np.arccos(C + 0j).imag) / L
        yq = np.nan_to_num(np.max(th, axis=0), nan=0.0, posinf=0.0)
    yf = np.zeros(centre.size)
    if found.size:
        zone = np.searchsorted(edges, found.real, side="right") - 1
        ok = (zone >= 0) & (zone < centre.size)
        np.maximum.at(yf, zone[ok], np.abs(found.imag[ok]))
    return np.minimum(np.maximum.reduce([np.full(centre.size, b0), 1.5 * yq, 1.5 * yf]), 100.0 / L)


def _winding(pr: Problem, br: Branch, a: np.ndarray, b: np.ndarray, n0: np.ndarray,
             near: np.ndarray, tilt: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Phase change of ``P`` along the segments ``a -> b`` and whether each was resolved.

    ``tilt`` (per segment, 0 by default): the phase of ``P exp(i tilt u L)`` is followed and that of the
    factor, ``tilt L Re(b - a)``, taken off exactly. Far from the real axis ``P ~ cos^2(uL) ~ exp(-2 i h u L)``
    (``h = sign Im u``): with ``tilt = 2 h`` the product is nearly constant there and a few points resolve it.
    """
    tilt = np.zeros(a.size) if tilt is None else np.asarray(tilt, dtype=float)
    D, exact = _deflation(pr, a, b, near)
    return _wind(a, b, n0, tilt, D, exact, pr.L, lambda sg, z: pr.P(br, z))


def winding_many(jobs: list) -> list[tuple[np.ndarray, np.ndarray]]:
    """`_winding` of several ``(problem, branch, a, b, n0, near, tilt)`` jobs (the guards of several blocks or
    study points), their segments followed together where the problems allow it (`_pole_search.Stacked`: one
    evaluation of ``P`` per pass for all)."""
    from ._pole_search import Stacked

    if len(jobs) < 2 or not Stacked.compatible(jobs):
        return [_winding(*job) for job in jobs]
    stacked = Stacked([j[0] for j in jobs], [j[1] for j in jobs])
    tilts = [np.zeros(j[2].size) if j[6] is None else np.asarray(j[6], dtype=float) for j in jobs]
    parts = [_deflation(pr, a, b, near) for pr, _, a, b, _, near, _ in jobs]
    width = max((D.shape[1] for D, _ in parts if D is not None), default=0)
    sizes = [j[2].size for j in jobs]
    D = None
    if width:
        D = np.full((sum(sizes), width), np.nan + 0j)
        at = 0
        for (Dj, _), n in zip(parts, sizes):
            if Dj is not None:
                D[at:at + n, :Dj.shape[1]] = Dj
            at += n
    prob = np.repeat(np.arange(len(jobs)), sizes)
    total, resolved = _wind(np.concatenate([j[2] for j in jobs]), np.concatenate([j[3] for j in jobs]),
                            np.concatenate([j[4] for j in jobs]), np.concatenate(tilts), D,
                            np.concatenate([e for _, e in parts]), jobs[0][0].L,
                            lambda sg, z: stacked.P(prob[sg], z))
    cuts = np.cumsum(sizes)[:-1]
    return list(zip(np.split(total, cuts), np.split(resolved, cuts)))


def _wind(a, b, n0, tilt, D, exact, L: float, P) -> tuple[np.ndarray, np.ndarray]:
    """The phase changes of `_winding`: ``P(segment index, z)`` on `n0` points per segment, unsafe intervals
    split until resolved (`D`: the known zeros divided out per segment, NaN-padded; `exact` their phases)."""
    seg = np.repeat(np.arange(a.size), n0)
    start = np.cumsum(n0) - n0
    t = (np.arange(seg.size) - start[seg]) / (n0[seg] - 1.0)
    tilted = tilt != 0
    if D is not None:
        deflated = ~np.isnan(D).all(axis=1)
        D = np.where(np.isnan(D), np.inf, D)  # a padded column divides by (z - inf) -> handled as 1 below
    iL = 1j * L

    def G(sg, tt):
        z = a[sg] + (b - a)[sg] * tt
        with np.errstate(all="ignore"):
            v = P(sg, z)
            on = tilted[sg]
            if on.any():
                v[on] *= np.exp(iL * tilt[sg[on]] * z[on])
            if D is not None:
                on = deflated[sg]
                if on.any():
                    Dz = D[sg[on]]
                    v[on] /= np.prod(np.where(np.isinf(Dz.real), 1.0, z[on, None] - Dz), axis=1)
        return v

    val = G(seg, t)
    same = seg[1:] == seg[:-1]
    # the intervals: segment, ends (t) and values at both ends
    s_, ta, tb, va, vb = seg[1:][same], t[:-1][same], t[1:][same], val[:-1][same], val[1:][same]
    total = exact - tilt * L * (b - a).real
    resolved = np.ones(a.size, bool)
    for _ in range(int(np.log(_MAX_POINTS) / np.log(_SPLIT)) + 8):
        bad = _unsafe(va, vb)
        small = (tb - ta) <= 1.0 / _MAX_POINTS
        done = ~bad | small
        with np.errstate(all="ignore"):
            dph = np.angle(vb[done] / va[done])
        total += np.bincount(s_[done], weights=np.nan_to_num(dph), minlength=a.size)
        resolved[s_[bad & small]] = False
        keep = ~done
        if not keep.any():
            break
        s_, ta, tb, va, vb = s_[keep], ta[keep], tb[keep], va[keep], vb[keep]
        # each unsafe interval in `_SPLIT` parts or more when they are few (a pass costs about 0.1 ms of
        # overhead, a point about 0.1 us: a few intervals near a zero are resolved in one pass, not four)
        n = s_.size
        parts = int(min(max(_SPLIT, _POINTS_PER_PASS // n), _MAX_SPLIT))
        frac = np.arange(1, parts) / parts
        tq = ta[None, :] + (tb - ta)[None, :] * frac[:, None]
        vq = G(np.tile(s_, parts - 1), tq.ravel()).reshape(parts - 1, n)
        s_ = np.tile(s_, parts)
        ta, tb = np.concatenate([ta, tq.ravel()]), np.concatenate([tq.ravel(), tb])
        va, vb = np.concatenate([va, vq.ravel()]), np.concatenate([vq.ravel(), vb])
    else:
        resolved[s_] = False
    return total, resolved


def _deflation(pr: Problem, a: np.ndarray, b: np.ndarray, near: np.ndarray) -> tuple:
    """Known zeros divided out on each real-axis segment (NaN-padded rows) and their exact phase changes."""
    exact = np.zeros(a.size)
    flat = np.nonzero((a.imag == 0) & (b.imag == 0))[0]
    if not near.size or not flat.size:
        return None, exact
    lo = np.minimum(a[flat].real, b[flat].real) - 0.5 * pr.b0
    hi = np.maximum(a[flat].real, b[flat].real) + 0.5 * pr.b0
    order = np.argsort(near.real)
    nr = near[order]
    i0 = np.searchsorted(nr.real, lo)
    i1 = np.searchsorted(nr.real, hi)
    width = int(np.max(i1 - i0, initial=0))
    if width == 0:
        return None, exact
    D = np.full((a.size, width), np.nan + 0j)
    k = i0[:, None] + np.arange(width)[None, :]
    ok = k < i1[:, None]
    rows = np.where(ok, nr[np.clip(k, 0, nr.size - 1)], np.nan + 0j)
    D[flat] = rows
    with np.errstate(all="ignore"):
        ph = np.angle((b[flat][:, None] - rows) / (a[flat][:, None] - rows))
    exact[flat] = np.sum(np.where(ok, ph, 0.0), axis=1)
    return D, exact


def _unsafe(va: np.ndarray, vb: np.ndarray) -> np.ndarray:
    """Intervals with a phase step over `_MAX_PHASE_STEP`, ``ln |P|`` changing by over `_MAX_LOG_CHANGE`, or NaN."""
    with np.errstate(all="ignore"):
        ratio = vb / va
        dph = np.angle(ratio)
        jump = ~(np.abs(np.log(np.abs(ratio))) <= _MAX_LOG_CHANGE)
    return ~(np.abs(dph) <= _MAX_PHASE_STEP) | jump


def _mirrored(pr: Problem, zeros: np.ndarray) -> np.ndarray:
    """Zeros of the other half plane known from `zeros` by symmetry: ``2 sigma beta0 - u`` at ``sigma`` = 0 or 1/2
    when the stiffnesses do not depend on ``omega`` (constant damping, and each branch of hysteretic damping:
    ``P`` then depends on ``u`` through ``cos uL`` and ``omega^2``, even about ``sigma beta0``); none for viscous."""
    if pr.track.damping.kind in ("constant", "hysteretic") and pr.sigma in (0.0, 0.5) and zeros.size:
        return 2.0 * pr.sigma * pr.b0 - zeros
    return np.zeros(0, complex)


def count_total(pr: Problem, br: Branch, edges: np.ndarray, heights: np.ndarray, h: int,
                near: np.ndarray | None = None, kept: dict | None = None) -> int:
    """Zeros of ``P`` in the union of the zones' rectangles (-1 if unresolved); `kept` receives the sides evaluated."""
    sides = _total_sides(pr, edges, heights, h, near)
    return _total_count(sides, *_winding(pr, br, *sides["job"]), kept)


def _total_sides(pr: Problem, edges: np.ndarray, heights: np.ndarray, h: int, near: np.ndarray | None) -> dict:
    """The sides of `count_total`'s contour: ``job`` the `_winding` arguments after the problem and branch."""
    Z = edges.size - 1
    lo, hi = edges[:-1] + 0j, edges[1:] + 0j
    top = 1j * h * heights
    inner = edges[1:-1] + 0j
    # counter-clockwise for h = +1: bottoms, right side, tops (right to left), the steps between tops
    # (inner edge i from the height of zone i to that of zone i - 1), left side
    a = np.concatenate([lo, [hi[-1]], hi + top, inner + 1j * h * heights[1:], [lo[0] + top[0]]])
    b = np.concatenate([hi, [hi[-1] + top[-1]], lo + top, inner + 1j * h * heights[:-1], [lo[0]]])
    nz = np.abs(b - a) > 0
    near = np.zeros(0, complex) if near is None else near[np.abs(near.imag) < 0.5 * pr.b0]
    near = np.concatenate([near, _mirrored(pr, near)])
    tilt = np.where(np.arange(a.size) < Z, 0.0, 2.0 * h)  # the bottoms on the real axis as they are
    density = np.where(np.arange(a.size) < Z, _POINTS_PER_SIDE_ZONE, _POINTS_PER_TILTED_ZONE)
    least = np.where(np.arange(a.size) < Z, _START_POINTS, _START_POINTS_TILTED)
    per = np.maximum(np.ceil(density * np.abs(b - a) / pr.b0).astype(int), least)
    return {"job": (a[nz], b[nz], per[nz], near, tilt[nz]), "nz": nz, "size": a.size, "Z": Z, "near": near,
            "h": h}


def _total_count(sides: dict, phase_nz: np.ndarray, ok_nz: np.ndarray, kept: dict | None) -> int:
    """`count_total` from the phase changes of its sides."""
    phase, ok = np.zeros(sides["size"]), np.ones(sides["size"], bool)
    phase[sides["nz"]], ok[sides["nz"]] = phase_nz, ok_nz
    if kept is not None:
        kept.update(phase=phase, ok=ok, Z=sides["Z"], near=sides["near"])
    turns = sides["h"] * float(np.sum(phase)) / (2.0 * np.pi)
    count = int(np.rint(turns))
    return count if ok.all() and abs(turns - count) <= 0.1 else -1


def zone_counts(pr: Problem, br: Branch, edges: np.ndarray, heights: np.ndarray, h: int, kept: dict) -> np.ndarray:
    """`count_in_zones` from the sides `count_total` kept plus the inner vertical sides (-1 where unresolved)."""
    Z, phase, ok = kept["Z"], kept["phase"], kept["ok"]
    bottom, right_out, tops = phase[:Z], phase[Z], phase[Z + 1:2 * Z + 1]
    steps, left_out = phase[2 * Z + 1:3 * Z], phase[3 * Z]
    okb, okt, oks = ok[:Z], ok[Z + 1:2 * Z + 1], ok[2 * Z + 1:3 * Z]
    m = np.minimum(heights[:-1], heights[1:])
    e = edges[1:-1] + 0j
    V, okv = np.zeros(Z - 1), np.ones(Z - 1, bool)
    if Z > 1:
        per = np.ceil(_POINTS_PER_TILTED_ZONE * m / pr.b0).astype(int)
        V, okv = _winding(pr, br, e, e + 1j * h * m, np.maximum(per, _START_POINTS_TILTED), kept["near"],
                          np.full(e.size, 2.0 * h))
    # at inner edge i: right side of zone i - 1, left side of zone i (up to the lower height, plus the step)
    right = np.concatenate([V + np.where(heights[:-1] > heights[1:], steps, 0.0), [right_out]])
    left = np.concatenate([[left_out], -V + np.where(heights[1:] > heights[:-1], steps, 0.0)])
    turns = h * (bottom + right + tops + left) / (2.0 * np.pi)
    count = np.rint(turns).astype(int)
    good = okb & okt & np.concatenate([okv & oks, [ok[Z]]]) & np.concatenate([[ok[3 * Z]], okv & oks])
    count[~good | (np.abs(turns - count) > 0.1)] = -1
    return count


def count_in_zones(pr: Problem, br: Branch, edges: np.ndarray, heights: np.ndarray, h: int,
                   near: np.ndarray | None = None) -> np.ndarray:
    """Zeros of ``P`` in each rectangle ``[edges[i], edges[i+1]] x [0, h heights[i]]`` (-1 where unresolved)."""
    lo, hi = edges[:-1] + 0j, edges[1:] + 0j
    top = 1j * h * heights
    # counter-clockwise for h = +1: bottom, right, top, left
    a = np.concatenate([lo, hi, hi + top, lo + top])
    b = np.concatenate([hi, hi + top, lo + top, lo])
    per = np.ceil(_POINTS_PER_ZONE * np.abs(b - a) / pr.b0).astype(int)
    near = np.zeros(0, complex) if near is None else near[np.abs(near.imag) < 0.5 * pr.b0]
    phase, ok = _winding(pr, br, a, b, np.maximum(per, _START_POINTS), near)
    Z = lo.size
    turns = h * phase.reshape(4, Z).sum(axis=0) / (2.0 * np.pi)
    count = np.rint(turns).astype(int)
    bad = ~ok.reshape(4, Z).all(axis=0) | (np.abs(turns - count) > 0.1)
    count[bad] = -1
    return count


def found_in_zones(edges: np.ndarray, heights: np.ndarray, poles: np.ndarray, h: int) -> np.ndarray:
    """Poles of half plane `h` inside each zone's rectangle."""
    sel = poles[np.sign(poles.imag) == h]
    zone = np.searchsorted(edges, sel.real, side="right") - 1
    ok = (zone >= 0) & (zone < heights.size)
    ok[ok] &= np.abs(sel.imag[ok]) < heights[zone[ok]]
    return np.bincount(zone[ok], minlength=heights.size)


def repair(pr: Problem, br: Branch, edges: np.ndarray, heights: np.ndarray, zones: np.ndarray, h: int,
           poles: np.ndarray, counted: np.ndarray | None = None) -> np.ndarray:
    """`poles` with the zeros found in `zones`: their seeds, then where short of `counted` a grid."""
    poles = unique(poles, 1e-7 * pr.b0)
    if counted is not None:
        ns = sorted_unique(np.rint(0.5 * (edges[zones] + edges[zones + 1]) / pr.b0).astype(int))
        with np.errstate(all="ignore"):
            u = pr.seeds(br, ns, h)
            roots, _ = newton(pr, br, u, np.full(u.size, pr.sigma), np.full(u.size, float(br.sign)),
                              np.zeros(u.size))
        poles = _merge(pr, edges, h, poles, roots)
        zones = zones[found_in_zones(edges, heights, poles, h)[zones] < counted[zones]]
        if not zones.size:
            return poles
    g = (np.arange(6) + 0.5) / 6.0
    seeds = []
    for i in zones:
        width = edges[i + 1] - edges[i]
        nre = 6 * max(1, int(np.ceil(width / pr.b0 - 1e-9)))
        re = edges[i] + width * (np.arange(nre) + 0.5) / nre
        im = h * heights[i] * g
        seeds.append((re[:, None] + 1j * im[None, :]).ravel())
    u = np.concatenate(seeds)
    with np.errstate(all="ignore"):
        roots, _ = newton(pr, br, u, np.full(u.size, pr.sigma), np.full(u.size, float(br.sign)),
                          np.zeros(u.size), iters=40)
    return _merge(pr, edges, h, poles, roots)


def _recount(pr: Problem, br: Branch, edges: np.ndarray, heights: np.ndarray, zones: np.ndarray, h: int,
             poles: np.ndarray) -> np.ndarray:
    """Counts of `zones` again with the zeros of the other half plane near the real axis divided out.

    Two zeros of ``P`` just across the axis (``|Im u|`` well below the sample spacing, e.g. 0.007 and 0.015
    ``beta0`` for hysteretic damping at 60 m/s, ``|n| ~ 99``) turn the phase along the bottom side by ``-2 pi``
    between two samples, invisible to any phase step: the zone is counted one too high. They are found from
    the zone's own seeds in that half plane and deflated, as the known zeros are.
    """
    ns = sorted_unique(np.rint(0.5 * (edges[zones] + edges[zones + 1]) / pr.b0).astype(int))
    with np.errstate(all="ignore"):
        u = pr.seeds(br, ns, -h)
        roots, _ = newton(pr, br, u, np.full(u.size, pr.sigma), np.full(u.size, float(br.sign)), np.zeros(u.size))
    roots = roots[np.isfinite(roots) & (np.sign(roots.imag) == -h) & (np.abs(roots.imag) < 0.5 * pr.b0)]
    with np.errstate(all="ignore"):
        P, dP = pr.dP_du(br, roots)
        located = np.abs(P / dP) <= POLE_STEP_RTOL * (1.0 + np.abs(roots))
    near = unique(np.concatenate([poles, roots[located]]), 1e-7 * pr.b0)
    near = np.concatenate([near, _mirrored(pr, near)])
    near = unique(near, 1e-7 * pr.b0)
    return np.array([count_in_zones(pr, br, edges[i:i + 2], heights[i:i + 1], h, near)[0] for i in zones])


def _merge(pr: Problem, edges: np.ndarray, h: int, poles: np.ndarray, roots: np.ndarray) -> np.ndarray:
    """`poles` and the `roots` of half plane `h` within the edges, duplicates merged."""
    roots = roots[(np.sign(roots.imag) == h) & (roots.real >= edges[0]) & (roots.real < edges[-1])]
    return unique(np.concatenate([poles, roots]), 1e-7 * pr.b0)


def counted_all(pr: Problem, br: Branch, lo: float, hi: float, poles: np.ndarray, h: int) -> bool:
    """Whether `poles` are all the zeros of half plane `h` in the zones of ``[lo, hi)`` (one count, no repair)."""
    if not hi > lo:
        return True
    edges = zone_edges(pr, lo, hi, poles)
    sel = poles[np.sign(poles.imag) == h]
    heights = _heights(pr, br, edges, sel)
    return count_total(pr, br, edges, heights, h, poles) == int(found_in_zones(edges, heights, sel, h).sum())


class WindingRequest:
    """What a guard asks of `_residues._run_steps` (a generator stage): the `winding_many` jobs of its first
    counts, answered with their ``(phase, resolved)``."""

    def __init__(self, jobs: list) -> None:
        self.jobs = jobs


def complete_poles(pr: Problem, br: Branch, lo: float, hi: float, poles: np.ndarray,
                   needed: list, guard: bool) -> tuple[np.ndarray, bool, int]:
    """Check and repair the poles of ``[lo, hi)`` for the half planes `needed`: ``(poles, complete, added)``."""
    steps = complete_steps(pr, br, lo, hi, poles, needed, guard)
    try:
        request = steps.send(None)
        steps.send([_winding(*job) for job in request.jobs])
    except StopIteration as stop:
        return stop.value
    raise RuntimeError("the guard asked for a second stage")  # pragma: no cover


def complete_steps(pr: Problem, br: Branch, lo: float, hi: float, poles: np.ndarray, needed: list, guard: bool):
    """`complete_poles` as a generator: yields one `WindingRequest` (the first count of every needed half plane,
    evaluated with other blocks' and points'), returns ``(poles, complete, added)``."""
    if not hi > lo or not guard:
        return poles, True, 0
    n0 = poles.size
    zones = zone_edges(pr, lo, hi, poles)
    # rectangles of `_GROUP` zones, as high as their highest zone
    cut = sorted_unique(np.r_[np.arange(0, zones.size - 1, _GROUP), zones.size - 1])
    edges = zones[cut]
    plans = []
    for h in needed:
        zh = _heights(pr, br, zones, poles[np.sign(poles.imag) == h])
        heights = np.maximum.reduceat(zh, cut[:-1])
        plans.append((h, heights, _total_sides(pr, edges, heights, h, poles)))
    answers = yield WindingRequest([(pr, br, *sides["job"]) for _, _, sides in plans])
    complete = True
    first = poles
    for (h, heights, sides), answer in zip(plans, answers):
        kept: dict = {}
        if poles is not first:  # an earlier half plane was repaired: this one counted again as it would alone
            heights = np.maximum.reduceat(_heights(pr, br, zones, poles[np.sign(poles.imag) == h]), cut[:-1])
            sides = _total_sides(pr, edges, heights, h, poles)
            answer = _winding(pr, br, *sides["job"])
        if _total_count(sides, *answer, kept) == int(found_in_zones(edges, heights, poles, h).sum()):
            continue  # none missing: the zones need not be counted one by one
        counted = zone_counts(pr, br, edges, heights, h, kept)
        bad = np.nonzero(counted != found_in_zones(edges, heights, poles, h))[0]
        if bad.size:
            poles = repair(pr, br, edges, heights, bad, h, poles, counted)
            found = found_in_zones(edges, heights, poles, h)
            over = bad[counted[bad] > found[bad]]
            if over.size:  # perhaps a pair of unknown zeros just across the real axis
                counted[over] = _recount(pr, br, edges, heights, over, h, poles)
            complete &= bool(np.all(counted[bad] == found[bad]))
    # how well each pole is located (`POLE_STEP_RTOL`) is checked where the residues are evaluated, from the same
    # evaluation of P and P' (`_residue_sums.residues`)
    return np.sort_complex(poles), complete, poles.size - n0
