"""Pole continuation: the Floquet poles of one problem as starting points for a neighbouring one.

The poles of ``P`` (`_floquet`) move continuously with the speed, the
support parameters and ``sigma``. A `PoleSet` keeps, for every block
evaluated (key: ``sigma`` rounded to 12 digits), the poles each of its pole
requests returned (range of ``Re u``, half plane, hysteretic branch) and
those of the point before. A later evaluation given the set
(`continue_pole_sets`) starts Newton's method from the predicted poles
(linear extrapolation from the last two points, ``u + (u - u_prev)``, where
a pole has a predecessor, i.e. equal steps assumed: a poor prediction costs
only Newton steps or a repair; the pole itself otherwise), each start kept
in its half plane. Seeds of the seeded search are kept where zeros are
dense and move fast (around the sleeper resonance and near ``omega = 0``),
in the zones whose poles moved more than `_FAST_STEP` ``beta0`` at the last
step, and in the zones the carried set did not cover.

The continuation never trusts itself: every block evaluated from a carried
set is checked by the completeness guard (`_completeness.complete_poles`,
argument-principle count per zone, whatever ``FOURAIL_RECEPTANCE_GUARD``
says), a zone that disagrees is repaired, and a block that still disagrees
is evaluated again with the full seeded search (and, failing that, by the
quadrature). Requests that the guard does not check (the poles of the other
half plane near the legs, used only to place them) are searched from their
seeds as in the seeded search, in the same Newton iteration.
Units: ``u`` in rad/m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._pole_search import newton, unique_index
from ._policy import policy

__all__ = ["PoleSet", "Carried", "continue_pole_sets", "block_key", "record", "continuation_active"]

#: Largest step of the predictor relative to ``beta0``: a pole that moved more
#: between the last two points is started from where it was.
_MAX_PREDICTED_STEP = 0.2
_CONTINUATION_MODES = ("auto", "always", "never")
#: Poles that moved more than this (relative to ``beta0``) at the last step: their zones are seeded too.
_FAST_STEP = 0.03


def continuation_active() -> bool:
    """Whether chains (`sweep_speeds`, `fourail study`) carry the Floquet poles from one point to the next.

    ``FOURAIL_POLE_CONTINUATION=always`` turns it on, ``never`` or ``auto``
    (the default) leave it off: a continued block is always checked by the
    completeness guard, and the guard and the continued Newton iteration
    together cost more than the seeded search they replace (1.1-1.5 times
    the isolated solve in the 31-point chains of `benchmarks/continuation.py`,
    1.2 times at 0.5-5 m/s where the guard runs anyway; docs/performance.md). ``auto`` is kept for a future cheaper
    check. `fourail.solver.InteractionSolver` ``poles`` and
    `sweep_speeds` ``continuation=True`` use it whatever this says.

    Returns
    -------
    bool

    Raises
    ------
    InputError
        If ``FOURAIL_POLE_CONTINUATION`` is not one of auto, always, never.
    """
    return policy("FOURAIL_POLE_CONTINUATION", _CONTINUATION_MODES) == "always"


def block_key(sigma: float) -> float:
    """Key of a block in a `PoleSet` (``sigma`` rounded to 12 digits)."""
    return round(float(sigma), 12)


@dataclass(frozen=True, eq=False)
class Carried:
    """The poles one pole request returned, and their predecessors.

    Attributes
    ----------
    lo, hi : float
        Range of ``Re u`` searched [rad/m].
    half : int
        Half plane searched (``+1``, ``-1``, ``0`` both).
    sign : float
        Hysteretic branch sign (0 for the analytic kinds).
    poles : numpy.ndarray
        Complex poles [rad/m].
    previous : numpy.ndarray
        The same poles at the point before (NaN where unknown).
    """

    lo: float
    hi: float
    half: int
    sign: float
    poles: np.ndarray
    previous: np.ndarray

    def predicted(self) -> np.ndarray:
        """Starting points: ``u + (u - u_prev)`` where the step is known and small, else ``u``."""
        step = self.poles - self.previous
        ok = np.isfinite(step)
        return np.where(ok, self.poles + np.where(ok, step, 0.0), self.poles)


@dataclass(eq=False)
class PoleSet:
    """Floquet poles of evaluated residue blocks, to start the search of a neighbouring problem.

    Filled by `fourail.receptance.moving.residue_blocks` (``found=``) and
    kept by `fourail.solver.InteractionSolver` (its ``poles``); given to
    a later evaluation (``poles=``), it replaces the seeded pole search by a
    continuation that is checked zone by zone (see the module notes).

    Attributes
    ----------
    blocks : dict
        ``sigma`` (rounded) -> tuple of `Carried`, one per pole request.
    stats : dict
        Counters of the evaluations that used this set as their start:
        ``continued`` blocks, ``repaired`` zones' poles added by the guard,
        ``reseeded`` blocks searched again from the seeds.
    """

    blocks: dict = field(default_factory=dict)
    stats: dict = field(default_factory=lambda: {"continued": 0, "repaired": 0, "reseeded": 0})

    def __repr__(self) -> str:
        n = sum(c.poles.size for entry in self.blocks.values() for c in entry)
        return f"PoleSet({len(self.blocks)} block(s), {n} poles)"

    def nearest(self, sigma: float) -> tuple | None:
        """The carried requests of the block nearest in ``sigma`` (None if the set is empty).

        Parameters
        ----------
        sigma : float
            Fractional frequency of the block wanted.

        Returns
        -------
        tuple of Carried or None
        """
        if not self.blocks:
            return None
        key = block_key(sigma)
        if key in self.blocks:
            return self.blocks[key]
        best = min(self.blocks, key=lambda k: min(abs(k - key), 1.0 - abs(k - key)))
        return self.blocks[best]


def _request_parts(req) -> tuple:
    pr, br, rng, hh = req[:4]
    guarded = req[4] if len(req) > 4 else True
    return pr, br, rng, hh, guarded


def continue_pole_sets(requests: list, carried: list) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """`find_pole_sets` started from carried poles where a request has a matching `Carried`.

    Parameters
    ----------
    requests : list of tuple
        ``(Problem, Branch, (u_min, u_max), half[, guarded])`` as for
        `find_pole_sets` (same track and speed); ``guarded`` False marks a
        request whose poles the completeness guard does not check (always
        seeded).
    carried : list of Carried or None
        Per request: the poles of the neighbouring problem (None: seeded).

    Returns
    -------
    poles : list of numpy.ndarray
        The poles of each request, sorted by real part.
    origins : list of numpy.ndarray
        For each pole the carried pole its Newton iteration started from
        (NaN for the poles found from seeds): the predecessors of the next
        prediction.
    """
    if not requests:
        return [], []
    pr0, br0 = requests[0][0], requests[0][1]
    b0 = pr0.b0
    # one Newton iteration for everything: the carried poles (one group each, so that the start of every
    # root is known), and the seeds of the parts searched as in the seeded search (one group per request)
    starts, origin, sgrp, seeds, qgrp = [], [], [], [], []
    for g, (req, car) in enumerate(zip(requests, carried)):
        pr, br, rng, hh, guarded = _request_parts(req)
        if not rng[1] > rng[0]:
            continue
        parts = []
        if car is None or not guarded or car.half != hh or car.sign != float(br.sign):
            parts.append(rng)  # nothing to start from, or not checked by the guard (the legs' windows)
        else:
            u = car.predicted()
            keep = (u.real >= rng[0] - b0) & (u.real < rng[1] + b0)
            starts.append(u[keep])
            origin.append(car.poles[keep])
            sgrp.append(np.full(int(keep.sum()), g))
            with np.errstate(all="ignore"):
                # where zeros are dense and move fast (sleeper resonance, omega = 0) their seeds too, and in
                # the zones whose poles moved fast at the last step (the prediction may be poor) the zone's
                seeds.append(pr.seeds(br, _zones(rng, b0), hh, stationary=False))
                fast = _fast_zones(car, b0)
                if fast.size:
                    seeds.append(pr.seeds(br, fast, hh))
            qgrp.extend([g] * (len(seeds) - len(qgrp)))
            if rng[0] < car.lo:
                parts.append((rng[0], min(car.lo + 0.5 * b0, rng[1])))
            if rng[1] > car.hi:
                parts.append((max(car.hi - 0.5 * b0, rng[0]), rng[1]))
        for part in parts:
            with np.errstate(all="ignore"):
                seeds.append(pr.seeds(br, _zones(part, b0), hh))
            qgrp.append(g)
    found: list[list[np.ndarray]] = [[] for _ in requests]
    came: list[list[np.ndarray]] = [[] for _ in requests]
    u0 = np.concatenate(starts) if starts else np.zeros(0, complex)
    n0 = u0.size
    useeds = np.concatenate(seeds) if seeds else np.zeros(0, complex)
    owner = np.concatenate([*sgrp, *(np.full(q.size, g) for q, g in zip(seeds, qgrp))]).astype(int)
    if owner.size:
        u = np.concatenate([u0, useeds])
        sig = np.array([requests[g][0].sigma for g in range(len(requests))])[owner]
        sgn = np.array([float(requests[g][1].sign) for g in range(len(requests))])[owner]
        group = np.concatenate([np.arange(n0), n0 + owner[n0:]])
        half = np.concatenate([np.sign(u0.imag), np.zeros(useeds.size)])
        with np.errstate(all="ignore"):
            roots, idx = newton(pr0, br0, u, sig, sgn, group, half=half)
        who = np.where(idx < n0, owner[np.minimum(idx, max(n0 - 1, 0))] if n0 else 0, idx - n0)
        orig = np.where(idx < n0, np.concatenate([*origin, [np.nan]])[np.minimum(idx, n0)], np.nan + 0j)
        for g in np.unique(who):
            found[int(g)].append(roots[who == g])
            came[int(g)].append(orig[who == g])
    out, origins = [], []
    for g, req in enumerate(requests):
        pr, br, rng, hh, _ = _request_parts(req)
        r = np.concatenate(found[g]) if found[g] else np.zeros(0, complex)
        o = np.concatenate(came[g]) if came[g] else np.zeros(0, complex)
        sel = (np.abs(r.imag) > 1e-12) & (r.real >= rng[0]) & (r.real < rng[1])
        if hh:
            sel &= r.imag * hh > 0
        r, o = r[sel], o[sel]
        keep = unique_index(r, 1e-7 * b0)  # two starts on one root: one pole (the guard counts)
        r, o = r[keep], o[keep]
        order = np.argsort(r.real)
        out.append(r[order])
        origins.append(o[order])
    return out, origins


def _zones(rng: tuple, b0: float) -> np.ndarray:
    """The zones ``n`` searched for a range of ``Re u`` (as `find_pole_sets`)."""
    return np.arange(math.floor(rng[0] / b0) - 1, math.ceil(rng[1] / b0) + 2)


def _fast_zones(car: Carried, b0: float) -> np.ndarray:
    """Zones ``n`` (``u`` near ``n beta0``) holding a pole that moved by more than `_FAST_STEP` ``beta0``."""
    step = np.abs(car.poles - car.previous)
    fast = car.poles[np.isfinite(step) & (step > _FAST_STEP * b0)]
    return np.unique(np.rint(fast.real / b0).astype(int))


def record(requests: list, sets: list, extras: list, origins: list | None) -> tuple:
    """The `Carried` entries of one block from its requests, their poles and the guard's additions.

    `extras` holds ``(branch sign, poles)`` added by the repair; each pole goes
    to the requests of its branch whose range and half plane hold it (with no
    predecessor). `origins`: per request the carried pole each
    pole's Newton iteration started from (None: no predecessors).
    """
    entries = []
    for j, (req, poles) in enumerate(zip(requests, sets)):
        pr, br, rng, hh, _ = _request_parts(req)
        add = [p[(p.real >= rng[0]) & (p.real < rng[1]) & ((hh == 0) | (p.imag * hh > 0))]
               for s, p in extras if s == float(br.sign)]
        prev = origins[j] if origins is not None else np.full(poles.size, np.nan + 0j)
        allp = np.concatenate([poles, *add]) if add else poles
        if add:
            prev = np.concatenate([prev, *(np.full(p.size, np.nan + 0j) for p in add)])
            keep = unique_index(allp, 1e-7 * pr.b0)
            allp, prev = allp[keep], prev[keep]
        prev = np.where(np.abs(allp - prev) < _MAX_PREDICTED_STEP * pr.b0, prev, np.nan)
        entries.append(Carried(float(rng[0]), float(rng[1]), int(hh), float(br.sign), allp, prev))
    return tuple(entries)
