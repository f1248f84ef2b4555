"""The zeros of a super-cell's ``F`` (`_supercell_floquet`) in a range of ``Re u``, and the guard that they are all.

`cell_poles`: Newton's method from the seeds of `CellProblem.seeds`; the seeds of a
zone with fewer than two zeros in a half plane (one per right- or left-decaying
wave) again with the zeros found divided out (two complex waves in a stop band
draw each other's seeds); the clusters at resonances shared by several elements
(`_clusters`); then the guard, per half plane.

Each zone ``[e_i, e_{i+1})`` of width ``b_S`` (edges at ``(n - 1/2 + 0.0137)
b_S``, moved off the zeros found) and the rectangle from the real axis to
``h Y`` (``Y`` 1.5 times the largest ``|Im u|`` of the zeros found and of the
elements' resonances in the zone and its neighbours, at least ``2 b_S``: a zone's
height from its own zeros, as tall rectangles beside the causal law's arms, at
``Re u = sigma b_S``, meet their singularities) holds as many zeros of ``F``
(`_supercell_floquet`, normalised for the half plane ``h``) as the winding
number of ``F / prod (u - z_j)`` along its sides, the product over the zeros
found within two zones of it (which leaves its phase smooth where every zero
is found): the winding is zero where the zone is complete. The zones are
counted four at a time (the rectangle of the four, as tall as the tallest),
one by one only in a group that disagrees. The phase is followed from seven
points per side and per zone width, intervals with a phase step above 1.2
rad or ``ln |.|`` changing by more than 3 halved, down to ``2^-16`` of a side.
A zone that lacks one or two zeros is searched again first from the estimates of
their moments ``sum z^j`` (``(1/2 pi i) oint u^j d log g`` on the phase's samples)
and the chain's Floquet wavenumbers a quarter zone to either side of its centre,
then (as a zone that disagrees otherwise) from a 6 x 10 grid of seeds (heights
geometric from ``5e-3 b_S`` to ``Y``), with every zero found divided out
(`_supercell_floquet.newton`), three searches at most.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ._pole_search import unique_index
from ._supercell_floquet import CellBranch, CellProblem, newton

__all__ = ["CellPoles", "cell_poles", "guarded", "zone_edges", "zone_heights", "zone_excess", "complete"]

_EDGE_SHIFT = 0.0137
_SIDE_POINTS = 7
_MAX_ROUNDS = 16
_NEAR_ZONES = 2
_GROUP = 4
_PHASE_STEP = 1.2
_LOG_JUMP = 3.0


def zone_edges(pr: CellProblem, lo: float, hi: float, roots: np.ndarray) -> np.ndarray:
    """Zone edges [rad/m] from `lo` to `hi` (the zones' grid ``(n - 1/2 + 0.0137) b_S`` between), each inner one at
    least ``1e-3 b_S`` from the real part of a zero."""
    bs = pr.bs
    n = np.arange(np.ceil(lo / bs - _EDGE_SHIFT + 0.5), np.floor(hi / bs - _EDGE_SHIFT + 0.5) + 1)
    inner = (n - 0.5 + _EDGE_SHIFT) * bs
    inner = inner[(inner > lo + 0.05 * bs) & (inner < hi - 0.05 * bs)]
    re = np.sort(roots.real)
    for _ in range(4):
        if not re.size or not inner.size:
            break
        k = np.clip(np.searchsorted(re, inner), 1, max(re.size - 1, 1))
        close = np.minimum(np.abs(re[np.minimum(k, re.size - 1)] - inner), np.abs(re[k - 1] - inner)) < 1e-3 * bs
        if not close.any():
            break
        inner = np.where(close, inner + 0.021 * bs, inner)
    return np.concatenate([[lo], inner, [hi]])


def _near_roots(edges: np.ndarray, roots: np.ndarray, bs: float) -> np.ndarray:
    """``(zones, R)`` the zeros within `_NEAR_ZONES` zones of each zone, padded with NaN."""
    re = roots.real
    order = np.argsort(re)
    r = roots[order]
    lo = np.searchsorted(r.real, edges[:-1] - _NEAR_ZONES * bs)
    hi = np.searchsorted(r.real, edges[1:] + _NEAR_ZONES * bs)
    width = int(np.max(hi - lo, initial=0))
    out = np.full((edges.size - 1, max(width, 1)), np.nan + 0j)
    for z, (a, b) in enumerate(zip(lo, hi)):
        out[z, :b - a] = r[a:b]
    return out


def zone_heights(pr: CellProblem, edges: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Per zone the rectangle's height [rad/m]: ``2 b_S`` or 1.5 times the largest ``|Im u|`` of `points` (zeros
    found, resonances) in it or its neighbours."""
    k = np.searchsorted(edges, points.real, side="right") - 1
    tall = np.zeros(edges.size + 1)
    inside = (k >= 0) & (k < edges.size - 1)
    np.maximum.at(tall, k[inside] + 1, 1.5 * np.abs(points.imag[inside]))
    tall = np.maximum(np.maximum(tall[:-2], tall[1:-1]), tall[2:])
    return np.maximum(tall, 2.0 * pr.bs)


def zone_excess(pr: CellProblem, br: CellBranch, edges: np.ndarray, Y, h: int,
                roots: np.ndarray, moments: bool = False):
    """Per zone: the zeros of ``F`` in its rectangle (half plane `h`, height `Y`, one or per zone) less those of
    `roots` there; with `moments` also ``sum z`` and ``sum z^2`` over those zeros ``z`` (``(1/2 pi i) oint u^j
    d log g``, ``g`` the function whose phase is followed, by the midpoint rule on its samples: estimates, to
    seed a search)."""
    nz = edges.size - 1
    near = _near_roots(edges, roots, pr.bs)
    a, b = edges[:-1], edges[1:]
    top = 1j * h * np.broadcast_to(np.asarray(Y, dtype=float), a.shape)
    # the four sides of each zone, counter-clockwise for h = 1 (clockwise for h = -1: the sign of the count)
    starts = np.stack([a + 0j, b + 0j, b + top, a + top], axis=1)  # (nz, 4)
    ends = np.stack([b + 0j, b + top, a + top, a + 0j], axis=1)
    # _SIDE_POINTS per zone width on the horizontal sides (a coarser start aliases the phase of a wide one)
    across = max(_SIDE_POINTS, math.ceil(_SIDE_POINTS * float(np.max(b - a)) / pr.bs))
    t_h, t_v = np.linspace(0.0, 1.0, across), np.linspace(0.0, 1.0, _SIDE_POINTS)
    per = [t_h, t_v, t_h, t_v]
    counts = np.array([v.size for v in per])
    zone = np.repeat(np.arange(nz), counts.sum())
    side = np.tile(np.repeat(np.arange(4), counts), nz)
    t = np.tile(np.concatenate(per), nz)

    def values(zs, sd, tt):
        u = starts[zs, sd] + (ends[zs, sd] - starts[zs, sd]) * tt
        with np.errstate(all="ignore"):
            f = pr.F(br, u, np.full(u.size, float(h)))
            den = np.prod(np.where(np.isnan(near[zs]), 1.0, u[:, None] - near[zs]), axis=1)
        return f / den

    g = values(zone, side, t)
    for _ in range(_MAX_ROUNDS):
        order = np.lexsort((t, side, zone))
        zone, side, t, g = zone[order], side[order], t[order], g[order]
        same = (zone[1:] == zone[:-1]) & (side[1:] == side[:-1])
        with np.errstate(all="ignore"):
            step = np.angle(g[1:] / g[:-1])
            jump = np.abs(np.log(np.abs(g[1:]) / np.abs(g[:-1])))
        bad = same & ((np.abs(step) > _PHASE_STEP) | ~(jump <= _LOG_JUMP)) & (t[1:] - t[:-1] > 2.0 ** -16)
        if not bad.any():
            break
        k = np.flatnonzero(bad)
        tm = 0.5 * (t[k] + t[k + 1])
        zone, side, t = np.concatenate([zone, zone[k]]), np.concatenate([side, side[k]]), np.concatenate([t, tm])
        g = np.concatenate([g, values(zone[-k.size:], side[-k.size:], tm)])
    order = np.lexsort((t, side, zone))
    zone, side, t, g = zone[order], side[order], t[order], g[order]
    same = (zone[1:] == zone[:-1]) & (side[1:] == side[:-1])
    with np.errstate(all="ignore"):
        step = np.where(same, np.angle(g[1:] / g[:-1]), 0.0)
    wind = np.bincount(zone[:-1], weights=np.nan_to_num(step, nan=np.inf), minlength=nz) / (2.0 * np.pi)
    excess = h * wind  # counter-clockwise around the rectangle in either half plane; the zeros found divided out
    with np.errstate(invalid="ignore"):
        excess = np.where(np.isfinite(excess), np.round(excess), np.inf)
    if not moments:
        return excess
    u = starts[zone, side] + (ends[zone, side] - starts[zone, side]) * t
    um = 0.5 * (u[1:] + u[:-1])
    with np.errstate(all="ignore"):
        dlog = np.where(same, np.log(np.abs(g[1:]) / np.abs(g[:-1])) + 1j * step, 0.0)
        s1, s2 = ((h / (2j * np.pi)) * np.bincount(zone[:-1], weights=(um ** j * dlog).real, minlength=nz)
                  + (h / (2.0 * np.pi)) * np.bincount(zone[:-1], weights=(um ** j * dlog).imag, minlength=nz)
                  for j in (1, 2))
    return excess, s1, s2


def _one_by_one(pr: CellProblem, br: CellBranch, edges: np.ndarray, Y: np.ndarray, h: int, known: np.ndarray,
                runs: list) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`zone_excess` with moments of the zones of each run ``(a, b)`` (zones ``a .. b - 1``, one call per run), zero
    and NaN moments for the others."""
    excess = np.zeros(edges.size - 1)
    s1, s2 = np.full(excess.size, np.nan + 0j), np.full(excess.size, np.nan + 0j)
    for a, b in runs:
        excess[a:b], s1[a:b], s2[a:b] = zone_excess(pr, br, edges[a:b + 1], Y[a:b], h, known, moments=True)
    return excess, s1, s2


def _counted(pr: CellProblem, br: CellBranch, edges: np.ndarray, Y: np.ndarray, h: int,
             known: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`zone_excess` with moments of every zone, counted `_GROUP` at a time (fewer sides to follow), one by one only
    in a group that disagrees (inf where a group's count and its zones' disagree: all of them searched; the
    moments NaN where not counted one by one)."""
    cut = np.r_[np.arange(0, edges.size - 1, _GROUP), edges.size - 1]
    tops = np.maximum.reduceat(Y, cut[:-1])
    group_excess = zone_excess(pr, br, edges[cut], tops, h, known)
    runs = [(cut[g], cut[g + 1]) for g in np.flatnonzero(group_excess != 0)]
    excess, s1, s2 = _one_by_one(pr, br, edges, Y, h, known, runs)
    for a, b in runs:
        if not np.any(excess[a:b] != 0):
            excess[a:b] = np.inf
    return excess, s1, s2


def _moment_seeds(excess: np.ndarray, s1: np.ndarray, s2: np.ndarray, h: int, bs: float) -> np.ndarray:
    """Seeds at the zeros a zone lacks, from their moments (one or two: ``z^2 - s1 z + (s1^2 - s2)/2``), each with
    four more at ``0.1 b_S`` around it, in half plane `h`."""
    est = []
    for e, a, b in zip(excess, s1, s2):
        if e == 1 and np.isfinite(a):
            est.append([a])
        elif e == 2 and np.isfinite(a) and np.isfinite(b):
            est.append(np.roots([1.0, -a, 0.5 * (a * a - b)]))
    if not est:
        return np.zeros(0, complex)
    z = np.concatenate(est)
    z = z.real + 1j * h * np.maximum(h * z.imag, 0.01 * bs)
    ring = 0.1 * bs * np.exp(0.5j * np.pi * np.arange(5))
    ring[0] = 0.0
    return (z[:, None] + ring[None, :]).ravel()


def complete(pr: CellProblem, br: CellBranch, lo: float, hi: float, roots: np.ndarray, h: int,
             tall: np.ndarray | None = None, fixed: np.ndarray | None = None) -> tuple[np.ndarray, bool]:
    """The zeros of half plane `h` with ``Re u`` in ``[lo, hi)`` after the guard, and whether every zone agrees
    (`tall`: points whose zone's rectangle reaches above them, e.g. the elements' resonances; `fixed`: zeros known
    otherwise, e.g. a cluster's centre once per zero it holds, divided out but not returned)."""
    bs = pr.bs
    fixed = np.zeros(0, complex) if fixed is None else fixed[fixed.imag * h > 0]
    tall = np.zeros(0, complex) if tall is None else tall[tall.imag * h > 0]
    mine = roots[roots.imag * h > 0]
    edges = Y = bad = None
    new = np.zeros(0, complex)
    for attempt in range(4):
        known = np.concatenate([mine, fixed])
        last_edges, last_Y, last_bad = edges, Y, bad
        edges = zone_edges(pr, lo, hi, known)
        Y = zone_heights(pr, edges, np.concatenate([known, tall]))
        if last_edges is not None and np.array_equal(edges, last_edges):
            # after a repair on the same edges only the zones it can have changed are counted again: those that
            # disagreed, those whose height grew and those holding a zero it found (the others' counts stand:
            # a zero outside a rectangle adds no winding to it)
            k = np.searchsorted(edges, new.real, side="right") - 1
            again = np.zeros(edges.size - 1, bool)
            again[last_bad] = True
            again |= Y != last_Y
            again[k[(k >= 0) & (k < edges.size - 1)]] = True
            idx = np.flatnonzero(again)
            runs = [(r[0], r[-1] + 1) for r in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1) if r.size]
            excess, s1, s2 = _one_by_one(pr, br, edges, Y, h, known, runs)
        else:
            excess, s1, s2 = _counted(pr, br, edges, Y, h, known)
        bad = np.flatnonzero(excess != 0)
        if not bad.size:
            break
        if attempt == 3:
            return mine[(mine.real >= lo) & (mine.real < hi)], False
        # first from the missing zeros' moments (where one or two are missing) and the chain's Floquet wavenumbers
        # a quarter zone to either side of the zone's centre; then from a grid over the zone
        if attempt == 0:
            centre = 0.5 * (edges[bad] + edges[bad + 1])
            quarters = np.concatenate([centre - 0.25 * bs, centre + 0.25 * bs])
            with np.errstate(all="ignore"):
                seeds = np.concatenate([_moment_seeds(excess[bad], s1[bad], s2[bad], h, bs),
                                        pr.chain_seeds(br, quarters, h)])
            seeds = seeds[np.isfinite(seeds)]
        else:
            seeds = np.zeros(0, complex)
        grid = bad if attempt else bad[~np.isin(excess[bad], (1, 2)) | ~np.isfinite(s1[bad])]
        g = (np.arange(6) + 0.5) / 6
        y = np.geomspace(5e-3 * bs, 1.0, 10)[None, None, :] * Y[grid][:, None, None]  # crowding towards the axis
        seeds = np.concatenate([seeds, (edges[grid][:, None, None] + (edges[grid + 1] - edges[grid])[:, None, None]
                                        * g[None, :, None] + 1j * h * y).ravel()])
        with np.errstate(all="ignore"):
            new = newton(pr, br, seeds, known=known)
        new = new[new.imag * h > 0]
        if fixed.size:  # a cluster's zeros are summed by its circle
            new = new[np.min(np.abs(new[:, None] - fixed[None, :]), axis=1) > 1e-3 * bs]
        mine = np.concatenate([mine, new])
        mine = mine[unique_index(mine, 1e-7 * bs)]
    return mine[(mine.real >= lo) & (mine.real < hi)], True


@dataclass(frozen=True)
class CellPoles:
    """The zeros of ``F`` in a range, and the resonance clusters summed by circles instead.

    Attributes
    ----------
    zeros : numpy.ndarray
        Simple zeros [rad/m], sorted by real part.
    centres, counts, radii : numpy.ndarray
        Per cluster: the elements' common resonance ``u`` [rad/m], the zeros its circle holds (its winding
        number) and the circle's radius [rad/m].
    complete : bool
        Whether the guard found every zone complete.
    """

    zeros: np.ndarray
    centres: np.ndarray
    counts: np.ndarray
    radii: np.ndarray
    complete: bool

    def circle(self, h: int, nodes: int = 32) -> tuple[np.ndarray, np.ndarray]:
        """Nodes and weights ``h i rho e^{i theta}/n`` of the trapezoidal rule on the circles of half plane `h`:
        ``sum w f = h (1/2 pi) oint f du`` (counter-clockwise), the share of a closure in half plane `h`."""
        sel = self.centres.imag * h > 0
        ring = np.exp(2j * np.pi * np.arange(nodes) / nodes)
        u = (self.centres[sel, None] + self.radii[sel, None] * ring[None, :]).ravel()
        w = (h * 1j * self.radii[sel, None] * ring[None, :] / nodes).ravel()
        return u, w

    def within(self, lo: float, hi: float) -> "CellPoles":
        """The zeros and clusters with ``lo <= Re u < hi``."""
        z, c = self.zeros, self.centres
        keep = (c.real >= lo) & (c.real < hi)
        return CellPoles(z[(z.real >= lo) & (z.real < hi)], c[keep], self.counts[keep], self.radii[keep],
                         self.complete)


#: Nodes of the circle around a resonance cluster.
CIRCLE_NODES = 32


def _clusters(pr: CellProblem, br: CellBranch, roots: np.ndarray, u_range: tuple[float, float], half: int):
    """``(roots, centres, counts, radii, ok)``: the resonances shared by several elements (identical sleepers)
    and the zeros near them. Their ``m`` zeros lie closer together than the coupling through the rail splits them
    (``exp(-|Im u| L)``): a near-multiple zero whose residues are large and cancel. Each is summed by a circle of
    radius 0.3 times the distance to the nearest other zero (at most ``b_S/2`` and half its height); its winding
    number, from the circle's nodes, is the count the guard divides out."""
    bs = pr.bs
    res = pr.omega_to_u(br.resonances())
    res = res[(res.real > u_range[0] - 1.5 * bs) & (res.real < u_range[1] + 1.5 * bs) & (np.abs(res.imag) > 0)]
    if half:
        res = res[res.imag * half > 0]
    centres, counts, radii, ok = [], [], [], True
    for c in res[unique_index(res, 1e-9 * bs)]:
        if int(np.sum(np.abs(res - c) < 1e-9 * bs)) < 2:
            continue
        dist = np.abs(roots - c)
        others = dist[dist > 1e-3 * bs]
        rho = min(0.3 * float(np.min(others, initial=np.inf)), 0.5 * bs, 0.5 * abs(c.imag))
        ring = np.exp(2j * np.pi * np.arange(CIRCLE_NODES + 1) / CIRCLE_NODES)
        with np.errstate(all="ignore"):
            f = pr.F(br, c + rho * ring, np.full(ring.size, np.sign(c.imag)))
            step = np.angle(f[1:] / f[:-1])
        if not np.all(np.abs(step) < 1.0):
            ok = False
            continue
        wind = int(round(float(np.sum(step)) / (2.0 * np.pi)))
        if wind <= 0:
            continue
        roots = roots[np.abs(roots - c) >= rho]
        centres.append(c)
        counts.append(wind)
        radii.append(rho)
    return roots, np.array(centres, complex), np.array(counts, int), np.array(radii, float), ok


def cell_poles(pr: CellProblem, br: CellBranch, u_range: tuple[float, float], half: int = 0,
               guard: bool = True) -> CellPoles:
    """The zeros of ``F`` with ``Re u`` in `u_range` [rad/m] in half plane `half` (0: both) and the clusters
    (`CellPoles`); `guard`: count them over `u_range` (else `CellPoles.complete` is True; `guarded` counts them
    over a range of one's own)."""
    bs = pr.bs
    zones = np.arange(math.floor(u_range[0] / bs) - 1, math.ceil(u_range[1] / bs) + 2)
    halves = [half] if half else [1, -1]
    with np.errstate(all="ignore"):
        seeds = pr.seeds(br, zones, half)
        roots = newton(pr, br, seeds)
        again = []
        for h in halves:
            zr = np.round(roots[roots.imag * h > 0].real / bs)
            zs = np.round(seeds.real / bs)
            counts = np.array([np.sum(zr == z) for z in zones])
            again.append(seeds[np.isin(zs, zones[counts < 2]) & (seeds.imag * h > 0)])
        again = np.concatenate(again)
        if again.size:
            roots = np.concatenate([roots, newton(pr, br, again, known=roots)])
            roots = roots[unique_index(roots, 1e-7 * bs)]
    roots = roots[(np.abs(roots.imag) > 1e-12) & ((roots.imag * half > 0) if half else True)]
    roots, centres, counts, radii, ok = _clusters(pr, br, roots, u_range, half)
    poles = CellPoles(roots[np.argsort(roots.real)], centres, counts, radii, bool(ok))
    if guard:
        poles = guarded(pr, br, poles, u_range[0], u_range[1], halves)
    return poles.within(*u_range)


def guarded(pr: CellProblem, br: CellBranch, poles: CellPoles, lo: float, hi: float, halves) -> CellPoles:
    """`poles` after the guard over ``[lo, hi)`` in the half planes `halves` (missing zeros added)."""
    tall = pr.omega_to_u(br.resonances())
    fixed = np.repeat(poles.centres, poles.counts)
    parts, ok = [poles.zeros[(poles.zeros.real < lo) | (poles.zeros.real >= hi)]], poles.complete
    for h in halves:
        found, good = complete(pr, br, lo, hi, poles.zeros, h, tall, fixed)
        parts.append(found)
        ok &= good
    z = np.concatenate(parts)
    return dataclasses.replace(poles, zeros=z[np.argsort(z.real)], complete=bool(ok))
