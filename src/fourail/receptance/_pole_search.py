"""Finding the Floquet poles: Newton's method on the entire dispersion function of `_floquet`.

*Finding them.* For a fixed frequency ``P = 0`` is a quadratic in ``C``; its
two roots at two frequencies per zone give seeds ``u = +-arccos(C)/L + n
beta0`` (only the sign in the wanted half plane when one closure is
needed), and extra seeds are placed around the poles of ``kappa``
(``D_s(omega) = 0``, the sleeper resonance), where ``1 + kappa S`` has zeros
that the stationary dispersion relation alone misses (rings, and the roots
of the quadratic at complex frequencies, for heavily damped supports), and
at the moving-load poles of the equivalent continuously supported rail near
``omega = 0`` (high speeds, soft supports). Every seed is refined
by a quasi-Newton iteration on ``P`` and duplicates are merged; the seeds of
several blocks (values of ``sigma``) and of both hysteretic branches are
iterated together (`find_pole_sets`). `count_zeros` counts the zeros of
``P`` in a rectangle by the argument principle, so that a missed pole can be
detected (tests).
"""

from __future__ import annotations

import math

import numpy as np

from ..components.track import Track
from ._floquet import Branch, Problem

__all__ = ["floquet_poles", "count_zeros", "find_pole_sets", "newton", "unique"]

_TWO_PI = 2.0 * math.pi

#: Newton seeds still moving after the last step but by less than this
#: (relative to ``1 + |u|``) are taken as roots located to the rounding noise of ``P``.
NOISE_LIMITED_STEP = 1e-8


def newton(pr: Problem, br: Branch, u, sigma, sign, group, iters: int = 12):
    """Refine seeds to zeros of ``P``, each seed with its own ``sigma``, branch sign and group.

    All seeds share the track and speed of `pr` and the damping kind of `br`;
    ``sigma`` (fractional frequency, ``omega = sigma Omega0 - u c``) and
    ``sign`` (hysteretic branch) are per seed, so the poles of several blocks
    and both branches are found by one set of array operations per step.
    Duplicates are merged within each ``group``. Returns ``(roots, groups)``.

    Seeds still moving after `iters` steps are dropped: on the paper's
    track every root inside the range is reached within 12 steps by some
    seed, and the later arrivals are duplicates or lie outside the range
    (measured: the same 400 pole sets with 12 and with 30 steps for all
    damping kinds, both beam theories, 10-150 m/s, five values of sigma and
    both half planes; the tests repeat part of this and the
    argument-principle count checks that nothing is missed).

    ``dP/du = -L sin(uL) dP/dC - c dP/domega``: ``dP/dC`` is exact at every
    step, ``dP/domega`` (a forward difference) is refreshed on the first
    three steps and every third step after (a quasi-Newton iteration).

    Parameters
    ----------
    pr : Problem
    br : Branch
    u : array_like
        Complex seeds [rad/m].
    sigma, sign, group : array_like
        Per seed: fractional frequency, hysteretic branch sign, group number.
    iters : int
        Newton steps.
    """
    u = np.asarray(u, dtype=complex)
    # state, one column per seed: u, dP/domega, sigma, branch sign, group, |last step|
    st = np.empty((6, u.size), dtype=complex)
    st[0], st[2], st[3], st[4], st[5] = u, sigma, sign, group, np.inf
    b0, L, c, W0 = pr.b0, pr.L, pr.c, pr.W0
    iL, cap = 1j * L, 0.25 * b0
    converged = []
    branches: dict = {}  # one branch per sign, made once (a branch of per-point signs costs ~0.3 ms)
    for it in range(iters):
        n = st.shape[1]
        if n == 0:
            break
        u = st[0]
        sg, sn = st[2].real, st[3].real
        om = sg * W0 - u * c
        e = np.exp(iL * u)
        ei = 1.0 / e
        C, Sn = 0.5 * (e + ei), -0.5j * (e - ei)
        if it < 3 or it % 3 == 0:
            # P at omega and omega + h in one evaluation (forward difference in omega)
            h = 1e-7 * (1.0 + np.abs(om))
            PP, dd = _branch(br, np.concatenate([sn, sn]), branches).dispersion(np.concatenate([om, om + h]),
                                                                                np.concatenate([C, C]))
            P, dPdC = PP[:n], dd[:n]
            st[1] = (PP[n:] - P) / h
        else:
            P, dPdC = _branch(br, sn, branches).dispersion(om, C)
        step = P / (dPdC * (-L * Sn) - c * st[1])
        a = np.abs(step)
        finite = np.isfinite(a)
        if not finite.all():
            st, step, a = st[:, finite], step[finite], a[finite]
        big = a > cap
        if big.any():
            step = np.where(big, step * (cap / np.where(big, a, 1.0)), step)
        st[0] -= step
        st[5] = a
        done = a < 1e-12 * (1.0 + np.abs(st[0]))
        converged.append(st[:, done][[0, 4]])
        st = st[:, ~done]
        if it in (1, 4, 9):
            st = st[:, unique_index(st[0], 1e-6 * b0, st[4].real.astype(int))]
    if st.shape[1]:
        # roots whose position is limited by the rounding noise of P (near
        # omega = 0 at creeping speeds the partial fractions cancel to ~1e-9
        # of their terms): the last step is tiny but never below 1e-12
        # (only those that are not a root found to full accuracy already)
        cand = st[:, st[5].real < NOISE_LIMITED_STEP * (1.0 + np.abs(st[0]))][[0, 4]]
        if cand.shape[1]:
            full = np.concatenate(converged, axis=1)
            if full.shape[1]:
                near = (np.abs(cand[0][:, None] - full[0][None, :]) < 1e-6 * b0) & (cand[1][:, None] == full[1][None, :])
                cand = cand[:, ~near.any(axis=1)]
            converged.append(cand)
    res = np.concatenate(converged, axis=1)
    roots, groups = res[0], res[1].real.astype(int)
    keep = unique_index(roots, 1e-7 * b0, groups)
    return roots[keep], groups[keep]


def _branch(br: Branch, signs: np.ndarray, cache: dict) -> Branch:
    """`br` on the branch(es) `signs`: a cached single-sign branch when all agree."""
    if br.kind != "hysteretic":
        return br
    first = signs[0] if signs.size else 1.0
    if signs.size and np.all(signs == first):
        key = float(first)
        if key not in cache:
            cache[key] = br.with_sign(key)
        return cache[key]
    for key in (1.0, -1.0):
        if key not in cache:
            cache[key] = br.with_sign(key)
    # both branches: the per-point moduli picked from the two single-sign ones
    plus, minus = cache[1.0], cache[-1.0]
    out = Branch.__new__(Branch)
    out.__dict__.update(plus.__dict__)
    out.sign = signs
    pos = signs > 0
    out._fixed = tuple(np.where(pos, a, b) for a, b in zip(plus._fixed, minus._fixed))
    return out


def unique(u: np.ndarray, tol: float) -> np.ndarray:
    """`u` with points closer than `tol` to an earlier one removed (sorted by real part).

    Parameters
    ----------
    u : numpy.ndarray
        Complex points.
    tol : float
        Merging distance (unit of `u`).
    """
    return u[unique_index(u, tol)]


def unique_index(u: np.ndarray, tol: float, group: np.ndarray | None = None) -> np.ndarray:
    """Indices into `u` of the points kept by `unique` (merging only within a `group`)."""
    order = np.argsort(u.real) if group is None else np.lexsort((u.real, group))
    if u.size < 2:
        return order
    u = u[order]
    g = None if group is None else group[order]
    keep = np.ones(u.size, bool)
    # compare with the next few neighbours in the (group, real part) order
    for shift in range(1, 9):
        if shift >= u.size:
            break
        near = np.abs(u[shift:] - u[:-shift]) < tol
        close_re = np.abs(u[shift:].real - u[:-shift].real) < tol
        if g is not None:
            same = g[shift:] == g[:-shift]
            near &= same
            close_re &= same
        keep[shift:][near & keep[:-shift]] = False
        if not np.any(close_re):
            break
    return order[keep]


def floquet_poles(track: Track, speed: float, sigma: float, u_range: tuple[float, float],
                  sign: int = 0, half: int = 0) -> np.ndarray:
    """Zeros of ``1 + kappa S`` (Floquet poles) with ``Re u`` in `u_range` [rad/m].

    Parameters
    ----------
    track : Track
    speed : float
        Load speed [m/s].
    sigma : float
        Fractional frequency, ``omega(u) = sigma Omega0 - u c``.
    u_range : (float, float)
        Range of ``Re u`` [rad/m].
    sign : int
        ``+1``/``-1``: the hysteretic loss sign continued analytically; ``0``
        for constant and viscous damping.
    half : int
        ``+1`` or ``-1``: search only the upper or lower half plane (what one
        closure needs); ``0``: both.

    Returns
    -------
    numpy.ndarray
        Complex poles, sorted by real part.
    """
    pr = Problem(track, speed, sigma)
    br = Branch(track, sign)
    return find_pole_sets([(pr, br, u_range, half)])[0]


def find_pole_sets(requests) -> list[np.ndarray]:
    """Poles for several ``(problem, branch, u_range, half)`` requests by one Newton iteration.

    The requests share the track and speed (their ``sigma`` and hysteretic
    branch may differ); the seeds of all are refined together, which costs one
    set of array operations per step instead of one per request.

    Parameters
    ----------
    requests : list of tuple
        ``(Problem, Branch, (u_min, u_max), half[, guarded])``: range of ``Re u`` [rad/m]
        and half plane (``+1``, ``-1`` or ``0`` for both).

    Returns
    -------
    list of numpy.ndarray
        The poles of each request, sorted by real part.
    """
    if not requests:
        return []
    pr0, br0 = requests[0][0], requests[0][1]
    b0 = pr0.b0
    seeds, sig, sgn, grp = [], [], [], []
    for g, (pr, br, rng, hh, *_) in enumerate(requests):
        if not rng[1] > rng[0]:
            # an empty range (e.g. the far branch of a block whose index range
            # lies wholly on one side of omega = 0, above ~27 c/L): no poles
            seeds.append(np.zeros(0, complex))
        else:
            zones = np.arange(math.floor(rng[0] / b0) - 1, math.ceil(rng[1] / b0) + 2)
            with np.errstate(all="ignore"):
                seeds.append(pr.seeds(br, zones, hh))
        n = seeds[-1].size
        sig.append(np.full(n, pr.sigma))
        sgn.append(np.full(n, float(br.sign)))
        grp.append(np.full(n, g))
    with np.errstate(all="ignore"):
        roots, groups = newton(pr0, br0, np.concatenate(seeds), np.concatenate(sig),
                                np.concatenate(sgn), np.concatenate(grp))
    out = []
    for g, (pr, br, rng, hh, *_) in enumerate(requests):
        sel = (groups == g) & (np.abs(roots.imag) > 1e-12) & (roots.real >= rng[0]) & (roots.real < rng[1])
        if hh:
            sel &= roots.imag * hh > 0
        r = roots[sel]
        out.append(r[np.argsort(r.real)])
    return out


def count_zeros(track: Track, speed: float, sigma: float, u_lo: float, u_hi: float,
                y_lo: float, y_hi: float, sign: int = 0, points: int = 4000) -> int:
    """Number of zeros of the entire dispersion function in a rectangle (argument principle).

    The phase of ``P`` is followed along the boundary with points added
    where it changes by more than 0.3 rad between neighbours.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed [m/s].
    sigma : float
        Fractional frequency, ``omega(u) = sigma Omega0 - u c``.
    u_lo, u_hi : float
        Range of ``Re u`` [rad/m].
    y_lo, y_hi : float
        Range of ``Im u`` [rad/m].
    sign : int
        Hysteretic branch (``+1``/``-1``), ``0`` for the analytic kinds.
    points : int
        Initial points per side.

    Returns
    -------
    int
        Zeros inside the rectangle.
    """
    pr = Problem(track, speed, sigma)
    br = Branch(track, sign)
    corners = [complex(u_lo, y_lo), complex(u_hi, y_lo), complex(u_hi, y_hi), complex(u_lo, y_hi)]
    total = 0.0
    for a, b in zip(corners, corners[1:] + corners[:1]):
        t = np.linspace(0.0, 1.0, points)
        for _ in range(30):
            z = a + (b - a) * t
            with np.errstate(all="ignore"):
                ph = np.angle(pr.P(br, z))
            dph = np.angle(np.exp(1j * np.diff(ph)))
            bad = np.abs(dph) > 0.3
            if not np.any(bad):
                break
            t = np.sort(np.concatenate([t, 0.5 * (t[:-1][bad] + t[1:][bad])]))
        total += float(np.sum(dph))
    return int(round(total / _TWO_PI))
