"""Floquet poles of the moving-load integrand: the zeros of ``1 + kappa S``.

With ``Omega = (m + sigma) Omega0`` and ``u`` the wavenumber of the
integral of `fourail.receptance._residues` (``omega(u) = sigma Omega0 - u c``),
the poles of the integrand are the zeros of the entire function

.. math::
    P(u) = D_s (C_1 - C)(C_2 - C) + \\frac{N}{L}\\,[A_1 (C_2 - C) + A_2 (C_1 - C)],
    \\qquad C = \\cos uL,

(the lattice sum ``S = A_1/(C_1 - C) + A_2/(C_2 - C)`` of the free-rail
receptance in partial fractions, ``kappa = N/(L D_s)`` the support stiffness
per bay; units rad/m for ``u``, see the `residues` docstring for the
derivation).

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

from ..components.track import DiscreteSupport, Track
from ..validation import InputError
from ._beam import BeamProperties

__all__ = ["Branch", "Problem", "floquet_poles", "count_zeros", "find_pole_sets", "newton", "unique"]

_TWO_PI = 2.0 * math.pi


class Branch:
    """The track's complex moduli and support springs on one side of ``omega = 0``, analytic in ``omega``.

    ``sign`` is ``+1`` or ``-1`` for hysteretic damping (the value of
    ``sgn omega`` continued analytically; in a joint Newton iteration of both
    branches, one sign per point), ``0`` for the analytic kinds. The loss
    factors come from the track's own `Damping.factor` through
    `Track.rail_moduli` and `Spring.dynamic`: with hysteretic damping
    evaluated at ``omega = sign`` (any frequency of the branch's sign gives
    the branch's factor) and with constant damping once, both being constant
    along a branch; with viscous damping at the (complex) frequency itself.
    The support is kept as the numerator and denominator of
    `DiscreteSupport.stiffness`, ``k_s = N / D_s`` (entire in ``omega``).
    """

    def __init__(self, track: Track, sign) -> None:
        if not isinstance(track.support, DiscreteSupport):
            raise InputError("residue_block needs a DiscreteSupport (pad, sleeper, ballast)")
        self.track = track
        self.sign = sign
        rail = track.rail
        self.rhoA = rail.density * rail.area
        self.timoshenko = rail.theory == "timoshenko"
        self.rhoI = rail.density * rail.second_moment if self.timoshenko else 0.0
        self.L = track.sleeper_spacing
        self.kind = track.damping.kind
        sup = track.support
        self.ms = sup.sleeper_mass
        self.EI0, self.GA0 = rail.bending_stiffness, rail.shear_stiffness
        if self.kind == "viscous":
            self._fixed = None
        else:  # constant on the branch: one evaluation
            at = np.asarray(sign, dtype=float) if self.kind == "hysteretic" else np.asarray(0.0)
            fixed = (*track.rail_moduli(at), sup.pad.dynamic(at, track.damping),
                     sup.ballast.dynamic(at, track.damping))
            # one branch: Python scalars (cheaper than 0-d arrays in the inner loop)
            self._fixed = tuple(complex(v) for v in fixed) if at.ndim == 0 else fixed

    def with_sign(self, sign) -> "Branch":
        """The same track on the branch(es) `sign` (a value or one per point; hysteretic only)."""
        return Branch(self.track, sign) if self.kind == "hysteretic" else self

    def moduli(self, om):
        """Complex ``(E I, kappa A G)`` [N m^2, N] on the branch at ``om`` [rad/s]."""
        if self._fixed is None:
            return self.track.rail_moduli(om)
        return self._fixed[0], self._fixed[1]

    def springs(self, om):
        """Complex pad and ballast stiffnesses ``(k_P, k_B)`` [N/m] on the branch at ``om``."""
        if self._fixed is None:
            sup = self.track.support
            return sup.pad.dynamic(om, self.track.damping), sup.ballast.dynamic(om, self.track.damping)
        return self._fixed[2], self._fixed[3]

    def beam(self, om) -> BeamProperties:
        """`BeamProperties` of the branch at ``om`` [rad/s] (any shape, complex allowed)."""
        bp = BeamProperties.__new__(BeamProperties)
        bp.rhoA, bp.rhoI, bp.timoshenko, bp.L = self.rhoA, self.rhoI, self.timoshenko, self.L
        bp.omega = om
        bp.EI, bp.GA = self.moduli(om)
        return bp

    def support(self, om):
        """``(N, D_s)`` with ``k_s = N/D_s`` [N/m]: the pad and ballast-plus-sleeper in series."""
        kp, kb = self.springs(om)
        kb = kb - self.ms * om * om
        return kp * kb, kp + kb

    def support_poles(self) -> np.ndarray:
        """Complex ``omega`` where ``D_s = 0`` (sleeper resonance) [rad/s]."""
        if self.kind == "viscous":
            # D_s = k_P(omega) + k_B(omega) - m_S omega^2, both springs linear in omega
            kp0, kb0 = self.springs(np.asarray(0.0))
            kp1, kb1 = self.springs(np.asarray(1.0))
            return np.roots([-self.ms, (kp1 - kp0) + (kb1 - kb0), kp0 + kb0])
        kp, kb = self.springs(0.0)
        r = np.sqrt((kp + kb) / self.ms)
        return np.array([r, -r])

    def lattice(self, om):
        """``(A1, A2, C1, C2)``: ``S = A1/(C1 - C) + A2/(C2 - C)``, ``C = cos uL``.

        ``b_i^2 = X_i`` are the roots of the free-rail dispersion relation
        (Timoshenko: ``EI GA X^2 - omega^2 (GA rho I + rho A EI) X - rho A
        omega^2 (GA - rho I omega^2) = 0``), ``c_i`` the partial-fraction
        coefficients of ``H`` in ``beta^2``, ``C_i = cos b_i L`` and ``A_i =
        c_i (L / 2 b_i) sin b_i L``. Written with few array operations: it is
        the inner loop of the pole search.
        """
        w2 = om * om
        EI, GA = self.moduli(om)
        L = self.L
        if self.timoshenko:
            a = EI * GA
            t = GA - self.rhoI * w2
            mb = w2 * (GA * self.rhoI + self.rhoA * EI)  # -b of the quadratic
            disc = np.sqrt(mb * mb + (4.0 * self.rhoA) * a * w2 * t)
            inv2a = 0.5 / a
            X1 = (mb + disc) * inv2a
            X2 = (mb - disc) * inv2a
            # a (X1 - X2) = disc
            idisc = 1.0 / disc
            c1 = (EI * X1 + t) * idisc
            c2 = -(EI * X2 + t) * idisc
        else:
            X1 = np.sqrt(self.rhoA * w2 / EI)
            X2 = -X1
            c1 = 0.5 / (EI * X1)
            c2 = -c1
        b1, b2 = np.sqrt(X1), np.sqrt(X2)
        # sin and cos from one exponential and its reciprocal each
        iL = 1j * L
        e1, e2 = np.exp(iL * b1), np.exp(iL * b2)
        i1, i2 = 1.0 / e1, 1.0 / e2
        A1 = (e1 - i1) * ((-0.25j * L) * c1 / b1)
        A2 = (e2 - i2) * ((-0.25j * L) * c2 / b2)
        return A1, A2, 0.5 * (e1 + i1), 0.5 * (e2 + i2)

    def dispersion(self, om, C, parts: bool = False):
        """Entire dispersion function ``P(C, omega)`` and ``dP/dC`` (and ``C1 - C``, ``C2 - C``, ``N``)."""
        A1, A2, C1, C2 = self.lattice(om)
        N, Ds = self.support(om)
        NL = N / self.L
        d1, d2 = C1 - C, C2 - C
        P = Ds * d1 * d2 + NL * (A1 * d2 + A2 * d1)
        dP = -Ds * (d1 + d2) - NL * (A1 + A2)
        if parts:
            return P, dP, d1, d2, N
        return P, dP

    def quadratic_roots(self, om):
        """The two roots ``C`` of ``P(C, omega) = 0`` at fixed ``omega``."""
        A1, A2, C1, C2 = self.lattice(om)
        N, Ds = self.support(om)
        NL = N / self.L
        a = Ds
        b = -(Ds * (C1 + C2) + NL * (A1 + A2))
        c0 = Ds * C1 * C2 + NL * (A1 * C2 + A2 * C1)
        d = np.sqrt(b * b - 4 * a * c0)
        return (-b + d) / (2 * a), (-b - d) / (2 * a)


class Problem:
    """The block problem at one speed and ``sigma``."""

    def __init__(self, track: Track, speed: float, sigma: float) -> None:
        self.track = track
        self.c = speed
        self.sigma = sigma
        self.L = track.sleeper_spacing
        self.b0 = track.beta0
        self.W0 = self.b0 * speed
        self.hysteretic = track.damping.kind == "hysteretic"

    def omega(self, u):
        return self.sigma * self.W0 - u * self.c

    def P(self, br: Branch, u):
        """The entire dispersion function ``P`` at complex ``u`` [rad/m]."""
        return br.dispersion(self.omega(u), np.cos(u * self.L))[0]

    def dP_du(self, br: Branch, u, radius: float = 0.5, points: int = 4, parts: bool = False):
        """``P'(u)``: analytic ``dP/dC`` and a circle rule for ``dP/domega``.

        Four points on a circle of radius 0.5 rad/s: relative error below
        2e-12 (measured against twelve points, paper track, 20-80 m/s).
        Returns ``(P, P')``, with `parts` also ``(C1 - C)(C2 - C)`` and ``N``
        at `u` (for the residues).
        """
        om = self.omega(u)
        C = np.cos(u * self.L)
        z = radius * np.exp(2j * np.pi * np.arange(points) / points)
        # the point itself and the circle in one evaluation
        Pall, dall, d1, d2, N = br.dispersion(om[..., None] + np.concatenate([[0.0], z]), C[..., None],
                                              parts=True)
        P, dPdC = Pall[..., 0], dall[..., 0]
        dPdw = np.mean(Pall[..., 1:] / z, axis=-1)
        dP = dPdC * (-self.L * np.sin(u * self.L)) - self.c * dPdw
        if parts:
            return P, dP, d1[..., 0] * d2[..., 0], N[..., 0]
        return P, dP

    def seeds(self, br: Branch, zones: np.ndarray, half: int = 0) -> np.ndarray:
        """Starting points for Newton's method in the given zones (integers ``n``).

        The roots ``C`` of the quadratic at the frequencies of ``u = (n -+ 1/4)
        beta0`` give ``u = +-arccos(C)/L`` shifted into the zone (of the two
        signs only the one in half plane `half` when it is ``+1`` or ``-1``).
        Added: rings of points around the poles of ``kappa`` (sleeper
        resonance), and the four poles of the moving load on the equivalent
        continuously supported Euler-Bernoulli rail with rings around them
        (near ``omega = 0``, where at high speed or on soft supports ``P`` has
        zeros that neither the stationary branches nor the rings reach).
        """
        b0, L = self.b0, self.L
        lo, hi = (zones.min() - 0.5) * b0, (zones.max() + 0.5) * b0
        # frequencies omega(u_c) of the quadratic: two per zone on the real axis,
        # and, near the poles of kappa (sleeper resonance), complex ones
        # omega(u_c + i y): with a heavily damped support the extra zeros of
        # 1 + kappa S lie far off the real axis, where real-axis seeds miss them
        uc = [np.concatenate([zones - 0.25, zones + 0.25]) * b0]
        extra = []
        for wk in br.support_poles():
            uk = (self.sigma * self.W0 - wk) / self.c
            if uk.real + 1.5 * b0 < lo or uk.real - 1.5 * b0 > hi:
                continue
            ang = np.exp(2j * np.pi * np.arange(12) / 12)
            extra.append(uk + b0 * np.concatenate([[0.0], *(r * ang for r in (0.1, 0.25, 0.45, 0.7))]))
            nk = np.round(uk.real / b0) + np.arange(-1, 2)
            ys = b0 * np.array([0.5])
            ys = np.concatenate([ys, -ys]) if not half else half * ys
            uc.append(((nk[:, None] + np.array([-0.25, 0.25])[None, :]).ravel() * b0)[:, None] + 1j * ys[None, :])
        uc = np.concatenate([a.ravel() for a in uc])
        C = np.stack(br.quadratic_roots(self.omega(uc) + 0j))  # (2, n): both roots
        th = np.arccos(C + 0j) / L
        if half:  # the sign that puts the seed in the wanted half plane
            v = np.where(th.imag * half < 0, -th, th)
        else:
            v = np.concatenate([th, -th])
        # shift into the zone of u_c
        seeds = [(v + np.round((uc.real - v.real) / b0) * b0).ravel()]
        # near omega = 0 (the zone of u = sigma beta0) the moving load on the
        # equivalent continuously supported rail has its own poles, far from the
        # stationary branches: EI u^4 - rho A (sigma Omega0 - u c)^2 + k_s(0)/L = 0
        kap0 = self._static_support() / L
        W = self.sigma * self.W0
        comp = np.zeros((4, 4))
        comp[np.arange(1, 4), np.arange(3)] = 1.0
        comp[:, -1] = -np.array([kap0 - br.rhoA * W * W, 2.0 * br.rhoA * W * self.c, -br.rhoA * self.c**2, 0.0]) / br.EI0
        wk_roots = np.linalg.eigvals(comp)
        ring = np.exp(2j * np.pi * np.arange(6) / 6)
        near0 = np.concatenate([wk_roots, (wk_roots[:, None] + 0.3 * np.abs(wk_roots)[:, None] * ring).ravel()])
        extra.append(near0[(near0.real >= lo - b0) & (near0.real <= hi + b0)])
        extra = np.concatenate(extra)
        if half:
            extra = extra[extra.imag * half > -0.05 * b0]
        seeds.append(extra)
        return np.concatenate(seeds)

    def _static_support(self) -> float:
        """Static stiffness of one support ``k_s(0)`` [N/m] (pad and ballast in series)."""
        sup = self.track.support
        kp, kb = sup.pad.stiffness, sup.ballast.stiffness
        return kp * kb / (kp + kb)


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
    """
    u = np.asarray(u, dtype=complex)
    # state, one column per seed: u, dP/domega, sigma, branch sign, group
    st = np.empty((5, u.size), dtype=complex)
    st[0], st[2], st[3], st[4] = u, sigma, sign, group
    b0, L, c, W0 = pr.b0, pr.L, pr.c, pr.W0
    iL, cap = 1j * L, 0.25 * b0
    converged = []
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
            PP, dd = br.with_sign(np.concatenate([sn, sn])).dispersion(np.concatenate([om, om + h]),
                                                                       np.concatenate([C, C]))
            P, dPdC = PP[:n], dd[:n]
            st[1] = (PP[n:] - P) / h
        else:
            P, dPdC = br.with_sign(sn).dispersion(om, C)
        step = P / (dPdC * (-L * Sn) - c * st[1])
        a = np.abs(step)
        finite = np.isfinite(a)
        if not finite.all():
            st, step, a = st[:, finite], step[finite], a[finite]
        big = a > cap
        if big.any():
            step = np.where(big, step * (cap / np.where(big, a, 1.0)), step)
        st[0] -= step
        done = a < 1e-12 * (1.0 + np.abs(st[0]))
        converged.append(st[:, done][[0, 4]])
        st = st[:, ~done]
        if it in (1, 4, 9):
            st = st[:, unique_index(st[0], 1e-6 * b0, st[4].real.astype(int))]
    res = np.concatenate(converged, axis=1)
    roots, groups = res[0], res[1].real.astype(int)
    keep = unique_index(roots, 1e-7 * b0, groups)
    return roots[keep], groups[keep]


def unique(u: np.ndarray, tol: float) -> np.ndarray:
    """`u` with points closer than `tol` to an earlier one removed (sorted by real part)."""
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
    """
    if not requests:
        return []
    pr0, br0 = requests[0][0], requests[0][1]
    b0 = pr0.b0
    seeds, sig, sgn, grp = [], [], [], []
    for g, (pr, br, rng, hh) in enumerate(requests):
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
    for g, (pr, br, rng, hh) in enumerate(requests):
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
