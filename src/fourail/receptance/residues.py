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
`moving` (adaptive Gauss-Kronrod; it keeps the near-singular home term of
``sigma -> 0`` finite). Beyond it each side is closed on its own side with a
vertical leg at ``u_a`` (for ``F_+``) or ``u_b`` (for ``F_-``), with the
signs ``h = +1`` (upper) or ``-1`` (lower):

.. math::
    \\int_{-\\infty}^{u_a} F_+ = 2\\pi i h \\sum_{\\mathrm{Re}\\,u_p<u_a} \\mathrm{Res}
      - \\int_{u_a}^{u_a + ih\\infty} F_+,\\qquad
    \\int_{u_b}^{\\infty} F_- = 2\\pi i h \\sum_{\\mathrm{Re}\\,u_p>u_b} \\mathrm{Res}
      + \\int_{u_b}^{u_b + ih\\infty} F_-.

The legs are integrated by Gauss-Legendre on panels ``[2^j, 2^{j+1}]/2`` in
``t = Im u`` plus a mapped tail (`_legs`); their nodes enter the same matrix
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
(10 m/s: 1.1e-10 with ``E = 40``; 5 m/s: 1.3e-11 with ``E = 80``).

*Finding the poles.* For a fixed frequency ``P = 0`` is a quadratic in ``C =
cos uL``; its two roots at two frequencies per zone give seeds
``u = +-arccos(C)/L + n beta0``, and extra seeds are placed around the
poles of ``kappa`` (``D_s(omega) = 0``), where ``1 + kappa S`` has zeros that
the stationary dispersion relation alone misses. Every seed is refined by
Newton's method on ``P`` and duplicates are merged. The residue is
``-(N/L)(C_1 - C)(C_2 - C)/P'(u_p)`` with ``P'`` evaluated from the analytic
``dP/dC`` and a trapezoidal circle rule for ``dP/domega``. `count_zeros`
counts the zeros of ``P`` in a rectangle by the argument principle, so that a
missed pole can be detected (tests).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..track import DiscreteSupport, Track
from ..validation import InputError
from .beam import BeamProperties, receptance
from .moving import (
    _WDIFF,
    _WK,
    _XK,
    _Integrand,
    _indicator,
    _pole_window,
    block_arguments,
    receptance_scale,
)

__all__ = ["residue_block", "residue_blocks", "ResidueInfo", "floquet_poles", "count_zeros"]

_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class ResidueInfo:
    """How a block was evaluated by `residue_block`.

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
    """

    poles: int
    leg_nodes: int
    real_nodes: int
    closure_difference: float


class _Branch:
    """Analytic form of the track's complex moduli on one side of ``omega = 0``.

    ``sign`` is ``+1`` or ``-1`` for hysteretic damping (the value of
    ``sgn omega`` continued analytically), ``0`` for the analytic kinds.
    """

    def __init__(self, track: Track, sign: int) -> None:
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
        self.wref = track.damping.reference_omega
        sup = track.support
        self.kp0, self.etap = sup.pad.stiffness, sup.pad.loss_factor
        self.kb0, self.etab = sup.ballast.stiffness, sup.ballast.loss_factor
        self.ms = sup.sleeper_mass
        self.EI0, self.GA0, self.etar = rail.bending_stiffness, rail.shear_stiffness, rail.loss_factor

    def factor(self, eta: float, om):
        if self.kind == "hysteretic":
            # a scalar (or, in a joint Newton iteration of both branches, one sign per point)
            return 1.0 + 1j * eta * self.sign
        if self.kind == "constant":
            return complex(1.0, eta)
        return 1.0 + 1j * eta * om / self.wref

    def beam(self, om) -> BeamProperties:
        bp = BeamProperties.__new__(BeamProperties)
        bp.rhoA, bp.rhoI, bp.timoshenko, bp.L = self.rhoA, self.rhoI, self.timoshenko, self.L
        f = self.factor(self.etar, om)
        bp.omega, bp.EI, bp.GA = om, self.EI0 * f, self.GA0 * f
        return bp

    def support(self, om):
        """``(N, D_s)`` with ``k_s = N/D_s`` [N/m]."""
        kp = self.kp0 * self.factor(self.etap, om)
        kb = self.kb0 * self.factor(self.etab, om) - self.ms * om * om
        return kp * kb, kp + kb

    def support_poles(self) -> np.ndarray:
        """Complex ``omega`` where ``D_s = 0`` (sleeper resonance) [rad/s]."""
        if self.kind == "viscous":
            a = -self.ms
            b = 1j * (self.kp0 * self.etap + self.kb0 * self.etab) / self.wref
            c0 = self.kp0 + self.kb0
            return np.roots([a, b, c0])
        fp = self.factor(self.etap, 0.0)
        fb = self.factor(self.etab, 0.0)
        r = np.sqrt((self.kp0 * fp + self.kb0 * fb) / self.ms)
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
        f = self.factor(self.etar, om)
        EI, GA = self.EI0 * f, self.GA0 * f
        L = self.L
        if self.timoshenko:
            a = EI * GA
            t = GA - self.rhoI * w2
            bq = -w2 * (GA * self.rhoI + self.rhoA * EI)
            disc = np.sqrt(bq * bq + (4.0 * self.rhoA) * a * w2 * t)
            X1 = (disc - bq) / (2.0 * a)
            X2 = (-bq - disc) / (2.0 * a)
            # a (X1 - X2) = disc
            c1 = (EI * X1 + t) / disc
            c2 = -(EI * X2 + t) / disc
        else:
            X1 = np.sqrt(self.rhoA * w2 / EI)
            X2 = -X1
            c1 = 0.5 / (EI * X1)
            c2 = -c1
        b1, b2 = np.sqrt(X1), np.sqrt(X2)
        # sin and cos from one exponential and its reciprocal each
        e1, e2 = np.exp((1j * L) * b1), np.exp((1j * L) * b2)
        i1, i2 = 1.0 / e1, 1.0 / e2
        A1 = (-0.25j * L) * c1 * (e1 - i1) / b1
        A2 = (-0.25j * L) * c2 * (e2 - i2) / b2
        return A1, A2, 0.5 * (e1 + i1), 0.5 * (e2 + i2)

    def dispersion(self, om, C):
        """Entire dispersion function ``P(C, omega)`` and ``dP/dC``."""
        A1, A2, C1, C2 = self.lattice(om)
        N, Ds = self.support(om)
        NL = N / self.L
        d1, d2 = C1 - C, C2 - C
        P = Ds * d1 * d2 + NL * (A1 * d2 + A2 * d1)
        dP = -Ds * (d1 + d2) - NL * (A1 + A2)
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


class _Problem:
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

    def P(self, br: _Branch, u):
        """The entire dispersion function ``P`` at complex ``u`` [rad/m]."""
        return br.dispersion(self.omega(u), np.cos(u * self.L))[0]

    def dP_du(self, br: _Branch, u, radius: float = 0.5, points: int = 4):
        """``P'(u)``: analytic ``dP/dC`` and a circle rule for ``dP/domega``.

        Four points on a circle of radius 0.5 rad/s: relative error below
        2e-12 (measured against twelve points, paper track, 20-80 m/s).
        """
        om = self.omega(u)
        C = np.cos(u * self.L)
        P, dPdC = br.dispersion(om, C)
        z = radius * np.exp(2j * np.pi * np.arange(points) / points)
        Pc = br.dispersion(om[..., None] + z, C[..., None])[0]
        dPdw = np.mean(Pc / z, axis=-1)
        return P, dPdC * (-self.L * np.sin(u * self.L)) - self.c * dPdw

    def seeds(self, br: _Branch, zones: np.ndarray, half: int = 0) -> np.ndarray:
        """Starting points for Newton's method in the given zones (integers ``n``).

        The roots ``C`` of the quadratic at the frequencies of ``u = (n -+ 1/4)
        beta0`` give ``u = +-arccos(C)/L`` shifted into the zone (of the two
        signs only the one in half plane `half` when it is ``+1`` or ``-1``);
        rings of points around the poles of ``kappa`` are added.
        """
        b0, L = self.b0, self.L
        out = []
        for off in (-0.25, 0.25):
            uc = (zones + off) * b0
            om = self.omega(uc) + 0j
            for C in br.quadratic_roots(om):
                th = np.arccos(C + 0j) / L
                if half:  # the sign that puts the seed in the wanted half plane
                    th = np.where(th.imag * half < 0, -th, th)
                for sgn in ((1.0,) if half else (1.0, -1.0)):
                    v = sgn * th
                    # shift into the zone of uc
                    n = np.round((uc - v.real) / b0)
                    out.append(v + n * b0)
        seeds = [np.concatenate(out)]
        # around the poles of kappa (sleeper resonance): extra zeros of 1 + kappa S
        # (rings only where they reach the zones searched)
        lo, hi = (zones.min() - 0.5) * b0, (zones.max() + 0.5) * b0
        for wk in br.support_poles():
            uk = (self.sigma * self.W0 - wk) / self.c
            if uk.real + 0.7 * b0 < lo or uk.real - 0.7 * b0 > hi:
                continue
            ang = np.exp(2j * np.pi * np.arange(12) / 12)
            rings = uk + b0 * np.concatenate([r * ang for r in (0.1, 0.25, 0.45, 0.7)])
            if half:
                rings = rings[rings.imag * half > -0.05 * b0]
            seeds.append(np.concatenate([[uk], rings]))
        return np.concatenate(seeds)

    def newton(self, br: _Branch, u, iters: int = 16):
        """Refine the seeds `u` to zeros of ``P`` of branch `br` (duplicates merged)."""
        u = np.asarray(u, dtype=complex)
        zero = np.zeros(u.size)
        roots, _ = _newton(self, br, u, zero + self.sigma, zero + br.sign, zero.astype(int), iters)
        return roots


def _newton(pr: _Problem, br: _Branch, u, sigma, sign, group, iters: int = 12):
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
    work = _Branch.__new__(_Branch)
    work.__dict__.update(br.__dict__)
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
            work.sign = np.concatenate([sn, sn])
            PP, dd = work.dispersion(np.concatenate([om, om + h]), np.concatenate([C, C]))
            P, dPdC = PP[:n], dd[:n]
            st[1] = (PP[n:] - P) / h
        else:
            work.sign = sn
            P, dPdC = work.dispersion(om, C)
        step = P / (dPdC * (-L * Sn) - c * st[1])
        a = np.abs(step)
        finite = np.isfinite(a)
        if not np.all(finite):
            st, step, a = st[:, finite], step[finite], a[finite]
        big = a > cap
        if np.any(big):
            step = np.where(big, step * (cap / np.where(big, a, 1.0)), step)
        st[0] -= step
        done = a < 1e-12 * (1.0 + np.abs(st[0]))
        converged.append(st[:, done][[0, 4]])
        st = st[:, ~done]
        if it in (1, 4, 9):
            st = st[:, _unique_index(st[0], 1e-6 * b0, st[4].real.astype(int))]
    res = np.concatenate(converged, axis=1)
    roots, groups = res[0], res[1].real.astype(int)
    keep = _unique_index(roots, 1e-7 * b0, groups)
    return roots[keep], groups[keep]


def _unique(u: np.ndarray, tol: float) -> np.ndarray:
    """`u` with points closer than `tol` to an earlier one removed (sorted by real part)."""
    return u[_unique_index(u, tol)]


def _unique_index(u: np.ndarray, tol: float, group: np.ndarray | None = None) -> np.ndarray:
    """Indices into `u` of the points kept by `_unique` (merging only within a `group`)."""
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
    pr = _Problem(track, speed, sigma)
    br = _Branch(track, sign)
    return _find_poles(pr, br, u_range, half)


def _find_poles(pr: _Problem, br: _Branch, u_range, half: int = 0) -> np.ndarray:
    """Poles of branch `br` with ``Re u`` in `u_range` in half plane `half` (0: both)."""
    return _find_pole_sets([(pr, br, u_range, half)])[0]


def _find_pole_sets(requests) -> list[np.ndarray]:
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
        roots, groups = _newton(pr0, br0, np.concatenate(seeds), np.concatenate(sig),
                                np.concatenate(sgn), np.concatenate(grp))
    out = []
    for g, (pr, br, rng, hh) in enumerate(requests):
        sel = (groups == g) & (np.abs(roots.imag) > 1e-12) & (roots.real >= rng[0]) & (roots.real < rng[1])
        if hh:
            sel &= roots.imag * hh > 0
        r = roots[sel]
        out.append(r[np.argsort(r.real)])
    return out


def _residues(pr: _Problem, br: _Branch, up: np.ndarray) -> np.ndarray:
    """``Res_{u_p} w`` with ``w = -(N/L)(C1 - C)(C2 - C)/P``."""
    om = pr.omega(up)
    C = np.cos(up * pr.L)
    _, _, C1, C2 = br.lattice(om)
    N, _ = br.support(om)
    _, dP = pr.dP_du(br, up)
    return -(N / pr.L) * (C1 - C) * (C2 - C) / dP


def count_zeros(track: Track, speed: float, sigma: float, u_lo: float, u_hi: float,
                y_lo: float, y_hi: float, sign: int = 0, points: int = 4000) -> int:
    """Number of zeros of the entire dispersion function in a rectangle (argument principle).

    The rectangle is ``u_lo <= Re u <= u_hi``, ``y_lo <= Im u <= y_hi``
    [rad/m]; the phase of ``P`` is followed along its boundary with points
    added where it changes by more than 0.3 rad between neighbours.
    """
    pr = _Problem(track, speed, sigma)
    br = _Branch(track, sign)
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


def _columns(pr: _Problem, br: _Branch, u: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``H(u + k beta0, omega(u))`` for every node (rows) and index ``k`` (columns)."""
    om = pr.omega(u)
    bp = br.beam(om[:, None])
    with np.errstate(all="ignore"):
        return receptance(bp, u[:, None] + index[None, :] * pr.b0)


def _w(pr: _Problem, br: _Branch, u: np.ndarray) -> np.ndarray:
    om = pr.omega(u)
    with np.errstate(all="ignore"):
        C = np.cos(u * pr.L)
        A1, A2, C1, C2 = br.lattice(om)
        S = A1 / (C1 - C) + A2 / (C2 - C)
    N, Ds = br.support(om)
    kappa = N / (Ds * pr.L)
    # far from the real axis cos uL overflows and S vanishes exponentially
    S = np.where(np.abs(np.imag(u)) * pr.L > 600.0, 0.0, S)
    return -kappa / (1.0 + kappa * S)


_GL_CACHE: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    if n not in _GL_CACHE:
        _GL_CACHE[n] = np.polynomial.legendre.leggauss(n)
    return _GL_CACHE[n]


def _legs(pr: _Problem, u0: float, direction: int, t_max: float, nodes: int = 8):
    """Nodes ``u0 + i h t`` and weights (including ``i h dt``) of a vertical leg to infinity.

    The integrand decays like ``t^-2`` beyond ``|u0 + k beta0|``, a scale that
    differs from column to column, so ``t`` is split into panels growing by a
    factor 2 (Gauss-Legendre on each) from ``0.5`` to `t_max`, and the rest is
    mapped by ``t = t_max/(1 - tau)``. With `t_max` the power of 2 at or
    above the largest ``|k| beta0`` of the block (the caller's choice) the
    legs are exact to rounding: measured on the paper's track (K = 50), the
    block changes by 2e-14 of max|r| between ``t_max = 512`` and ``2^14``
    rad/m, by 3e-11 at 256 and 4e-9 at 128; 7 nodes per panel leave 1e-9.
    """
    x, wg = _gauss_legendre(nodes)
    edges = np.concatenate([[0.0], 0.5 * 2.0 ** np.arange(0, int(math.log2(t_max / 0.5)) + 1)])
    a, b = edges[:-1, None], edges[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * x).ravel()
    wt = (0.5 * (b - a) * wg).ravel()
    tau = 0.5 * (x + 1.0)
    t = np.concatenate([t, edges[-1] / (1.0 - tau)])
    wt = np.concatenate([wt, 0.5 * wg * edges[-1] / (1.0 - tau) ** 2])
    return u0 + 1j * direction * t, 1j * direction * wt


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


def _free_poles(pr: _Problem, br: _Branch, ks: np.ndarray) -> np.ndarray:
    """Poles in ``u`` of ``H(u + k beta0, omega(u))`` for the indices `ks`.

    Roots of the numerator polynomial of ``D(beta, omega)`` with ``beta = u +
    k beta0`` and ``omega = sigma Omega0 - u c`` (coefficients in ascending
    powers of ``u``), all indices at once as eigenvalues of companion matrices.
    """
    ks = np.asarray(ks, dtype=float)
    if ks.size == 0:
        return np.zeros(0, complex)
    W = np.array([pr.sigma * pr.W0, -pr.c], dtype=complex)
    W2 = _pmul(W, W)
    if br.kind == "viscous":  # the rail's damping factor, linear in u
        f = np.array([1.0 + 1j * br.etar / br.wref * W[0], 1j * br.etar / br.wref * W[1]])
    else:
        f = np.array([br.factor(br.etar, 0.0)], dtype=complex)
    EI, GA = br.EI0 * f, br.GA0 * f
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


def _leg_position(poles: np.ndarray, lo: float, hi: float, jump_side: str,
                  clearance: float = 1.5, candidates: int = 17) -> float:
    """Abscissa ``x`` in ``[lo, hi]`` of a vertical leg, chosen away from `poles`.

    The clearance of ``x`` is the smallest ``hypot(Re p - x, Im p / 4)``
    over the poles ``p`` (both half planes; a pole high above the axis
    matters less, as the leg's integrand is largest near the axis). Of
    `candidates` equally spaced values, the one nearest to the jump
    (`jump_side`: ``"lo"`` or ``"hi"`` end) with clearance at least
    `clearance` [rad/m] (or 0.9 of the best available) is taken.
    """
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


def _real_parts(track, speed, index, rtol, jobs):
    """Direct real-axis quadrature over ``u_a <= u <= u_b`` (regularised integrand of `moving`).

    `jobs` lists ``(sigma, u_a, u_b)`` of several blocks, integrated by one
    adaptive loop (panels of all blocks evaluated together). Each interval
    is split at the zone boundaries ``u = (n + 1/2) beta0`` and at the jump
    ``u = sigma beta0``; on segment ``s``, ``q = u + s beta0``. Returns, per
    job, nodes ``q``, segments, weights ``dq/2pi``, ``X``, ``A`` (as in
    `moving._Integrand`) and the home data.
    """
    f = _Integrand(track, speed, 0.0, index)
    b0 = f.b0
    lo_l, hi_l, sg_l, bl_l = [], [], [], []
    sigmas = np.array([j[0] for j in jobs], dtype=float)
    for b, (sigma, u_a, u_b) in enumerate(jobs):
        cuts = [u_a, u_b, sigma * b0]
        cuts += [(n + 0.5) * b0 for n in range(math.floor(u_a / b0) - 1, math.ceil(u_b / b0) + 1)]
        cuts = np.unique([v for v in cuts if u_a <= v <= u_b])
        for a, bb in zip(cuts[:-1], cuts[1:]):
            s = -int(round(0.5 * (a + bb) / b0))  # the segment holding u in (a, bb)
            e = np.linspace(a, bb, 5) + s * b0
            lo_l.append(e[:-1])
            hi_l.append(e[1:])
            sg_l.append(np.full(e.size - 1, s))
            bl_l.append(np.full(e.size - 1, b))
    lo, hi, seg, blk = (np.concatenate(lo_l), np.concatenate(hi_l), np.concatenate(sg_l),
                        np.concatenate(bl_l))
    omega_max = (max(abs(int(index.min())), abs(int(index.max()))) + 3) * f.W0
    window = _pole_window(track, omega_max)
    atol = rtol * receptance_scale(track)
    acc = []
    panels = 0
    while lo.size:
        half = 0.5 * (hi - lo)
        mid = 0.5 * (hi + lo)
        q = (mid[:, None] + half[:, None] * _XK[None, :]).ravel()
        s = np.repeat(seg, _XK.size)
        bn = np.repeat(blk, _XK.size)
        f.sigma = sigmas[bn]
        X, A, home = f(s, q)
        ind = _indicator(X, A, home, s, index, window).reshape(lo.size, _XK.size, -1)
        err = np.max(np.abs(np.einsum("pnk,n->pk", ind, _WDIFF)), axis=1) * half / _TWO_PI
        ok = (err <= 0.25 * atol * (2 * half / b0)) | (panels > 20000)
        panels += lo.size
        okn = np.repeat(ok, _XK.size)
        wt = (half[:, None] * _WK[None, :]).ravel() / _TWO_PI
        acc.append((q[okn], s[okn], wt[okn], X[okn], A[okn], tuple(h[okn] for h in home), bn[okn]))
        bad = ~ok
        lo, hi, seg, blk = (np.concatenate([lo[bad], mid[bad]]), np.concatenate([mid[bad], hi[bad]]),
                            np.concatenate([seg[bad], seg[bad]]), np.concatenate([blk[bad], blk[bad]]))
    cat = [np.concatenate([a[i] for a in acc]) for i in (0, 1, 2, 3, 4, 6)]
    home = [np.concatenate([a[5][i] for a in acc]) for i in range(3)]
    out = []
    for b in range(len(jobs)):
        m = cat[5] == b
        out.append((cat[0][m], cat[1][m], cat[2][m], cat[3][m], cat[4][m], tuple(h[m] for h in home)))
    return out


def residue_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    extra_segments: int | None = None,
    rtol: float = 1e-10,
    return_info: bool = False,
):
    """Block ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)`` by residues.

    Same quantity, arguments and return as
    `fourail.receptance.moving.receptance_block`.

    Parameters
    ----------
    track : Track
        Must have a `DiscreteSupport` (pad, sleeper, ballast).
    speed : float
        Load speed ``c`` [m/s], below the critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1`` (``Omega = (m + sigma) Omega0``).
    rows, cols : array_like of int
        Indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``).
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    extra_segments : int, optional
        Zones beyond the index range whose poles are kept (remainder
        ``~ extra_segments^-3``). Default ``max(20, ceil(500 m/s / c))``:
        measured on the paper's track (sigma = 0 and 1/4, offsets 0 and
        +-3.3 m), the truncation stays below 1e-9 of max|r| (8e-10 for
        ``k = -3..3`` at 20-80 m/s, whose edge rows are low frequencies with
        large receptances; 3e-10 for ``k = -50..50``; 1e-10 at 10 m/s).
    rtol : float
        Tolerance (relative to `receptance_scale`) of the real-axis
        quadrature around ``omega = 0`` (hysteretic damping only).
    return_info : bool
        Also return a `ResidueInfo`.

    Returns
    -------
    numpy.ndarray
        Complex ``(len(offsets), len(rows), len(cols))`` [m/N].
    """
    c, sigma, rows, cols, offsets, index, ri, ci = block_arguments(track, speed, sigma, rows, cols, offsets)
    return _run_steps([_block_steps(track, c, sigma, rows, cols, offsets, index, ri, ci,
                                    extra_segments, rtol, return_info)])[0]


def residue_blocks(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    extra_segments: int | None = None,
    rtol: float = 1e-10,
) -> list[np.ndarray]:
    """`residue_block` for several ``sigma`` at once (same rows, columns, offsets).

    The Floquet poles of every block are found by one Newton iteration over
    all their seeds, which removes most of the per-block overhead of a sweep.
    Returns the list of blocks, in the order of `sigmas`.
    """
    gens = []
    for sigma in np.atleast_1d(np.asarray(sigmas, dtype=float)):
        c, sg, r, cl, off, index, ri, ci = block_arguments(track, speed, sigma, rows, cols, offsets)
        gens.append(_block_steps(track, c, sg, r, cl, off, index, ri, ci, extra_segments, rtol, False))
    return _run_steps(gens)


def _run_steps(gens: list) -> list:
    """Drive `_block_steps` generators through their two joint stages.

    Each generator first yields its pole requests (all searched by one
    Newton iteration), then, with hysteretic damping, its real-axis
    interval around ``omega = 0`` (all integrated by one adaptive
    quadrature), and finally returns its block.
    """
    reqs = [g.send(None) for g in gens]
    sets = _find_pole_sets([r for rs in reqs for r in rs])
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
        parts = _real_parts(*jobs[g0][0], [jobs[i][1] for i in jobs])
        for i, part in zip(jobs, parts):
            try:
                gens[i].send(part)
            except StopIteration as stop:
                out[i] = stop.value
            else:  # pragma: no cover - two stages only
                raise RuntimeError("residue block asked for a third stage")
    return out


def _block_steps(track, c, sigma, rows, cols, offsets, index, ri, ci, extra_segments, rtol, return_info):
    """One block as a generator: yields its pole requests, receives the poles, returns the block."""
    pr = _Problem(track, c, sigma)
    b0 = pr.b0
    E_ = max(20, math.ceil(500.0 / c)) if extra_segments is None else int(extra_segments)
    u_lo = -(int(index.max()) + E_ + 0.5) * b0
    u_hi = -(int(index.min()) - E_ - 0.5) * b0

    # half planes needed: d >= 0 closes upwards, d < 0 downwards (both for the
    # closure difference); a single one halves the pole search
    needed = sorted({1 if d >= 0 else -1 for d in offsets} | ({1, -1} if return_info else set()),
                    reverse=True)
    half = needed[0] if len(needed) == 1 else 0

    # pieces: list of (nodes u, weights incl. 1/2pi and orientation, branch, half plane)
    pieces = []
    n_poles = 0
    if not pr.hysteretic:
        br = _Branch(track, 0)
        shift = 2.0 * sigma * b0
        if track.damping.kind == "constant" and sigma in (0.0, 0.5) and not half:
            # constant damping: P depends on omega only through omega^2, and
            # u -> 2 sigma beta0 - u maps omega to -omega and cos uL to itself,
            # so P(2 sigma beta0 - u) = P(u): search one half and mirror it
            u0 = 0.5 * shift
            (part,) = yield [(pr, br, (min(u_lo, shift - u_hi), u0 + 0.01 * b0), 0)]
            up = _unique(np.concatenate([part, shift - part]), 1e-7 * b0)
            up = np.sort_complex(up[(up.real >= u_lo) & (up.real < u_hi)])
        else:
            (up,) = yield [(pr, br, (u_lo, u_hi), half)]
        res = _residues(pr, br, up)
        n_poles += up.size
        for h in needed:
            sel = np.sign(up.imag) == h
            pieces.append((up[sel], 1j * h * res[sel], br, h, "pole"))
        real = None
    else:
        # Real-axis interval [u0 - a_l, u0 + a_r] around the jump at u0 = sigma beta0.
        # The legs start at |omega| >= 80 rad/s (partial fractions accurate) and
        # are placed as far as possible from the poles of their branch.
        u0 = sigma * b0
        a_min = min(max(0.25 * b0, 80.0 / c), 0.5 * b0)
        a_max = max(a_min, 0.75 * b0)
        # For sigma = 0 or 1/2, u -> 2 sigma beta0 - conj(u) maps omega to
        # -conj(omega) and cos uL to conj(cos uL): the poles of F_- are the
        # mirror images of those of F_+ (same half plane), so only one branch
        # is searched.
        mirror = sigma in (0.0, 0.5)
        shift = 2.0 * sigma * b0
        br_p, br_m = _Branch(track, 1), _Branch(track, -1)
        # the legs keep clear of the poles of both half planes near the axis
        # (with one half plane needed, the other is searched only around the
        # legs) and of the free-rail poles of the columns (nearly on the real
        # axis): F is regular there, its terms are not
        win_l = ((u0 - a_max - 12.0, u0 - a_min + 12.0), -half)
        win_r = ((u0 + a_min - 12.0, u0 + a_max + 12.0), -half)
        near_l = near_r = np.zeros(0, complex)
        if mirror:
            rng = (min(u_lo, shift - u_hi), u0 - a_min)
            if half:
                left, near_l = yield [(pr, br_p, rng, half), (pr, br_p, *win_l)]
                near_r = shift - np.conj(near_l)
            else:
                (left,) = yield [(pr, br_p, rng, 0)]
            right = shift - np.conj(left)
        elif half:
            left, near_l, right, near_r = yield [
                (pr, br_p, (u_lo, u0 - a_min), half), (pr, br_p, *win_l),
                (pr, br_m, (u0 + a_min, u_hi), half), (pr, br_m, *win_r)]
        else:
            left, right = yield [(pr, br_p, (u_lo, u0 - a_min), 0), (pr, br_m, (u0 + a_min, u_hi), 0)]
        near_k = index[np.abs(index * b0 + u0) < a_max + 2.5]
        t_max = 2.0 ** math.ceil(math.log2(max(64.0, (np.max(np.abs(index)) + 1) * b0)))
        ua = _leg_position(np.concatenate([left, near_l, _free_poles(pr, br_p, near_k)]),
                           u0 - a_max, u0 - a_min, "hi")
        ub = _leg_position(np.concatenate([right, near_r, _free_poles(pr, br_m, near_k)]),
                           u0 + a_min, u0 + a_max, "lo")
        for sign, br, up, rng, u_leg in ((1, br_p, left, (u_lo, ua), ua),
                                        (-1, br_m, right, (ub, u_hi), ub)):
            up = np.sort_complex(up[(up.real >= rng[0]) & (up.real < rng[1])])
            res = _residues(pr, br, up)
            n_poles += up.size
            for h in needed:
                sel = np.sign(up.imag) == h
                pieces.append((up[sel], 1j * h * res[sel], br, h, "pole"))
                nodes, wts = _legs(pr, u_leg, h, t_max)
                fac = -1.0 if sign == 1 else 1.0
                pieces.append((nodes, fac * wts / _TWO_PI, br, h, "leg"))
        real = yield ((track, c, index, rtol), (sigma, ua, ub))

    # Reality (hysteretic and viscous damping): r_mu(-Omega; d) = conj r_{-mu}(Omega; d),
    # so for sigma = 0 or 1/2 row k' = -k - 2 sigma is the conjugate mirror of
    # row k: only rows with k >= k' are assembled when both index sets are closed
    # under the map.
    shift_k = int(round(2.0 * sigma))
    real_time = track.damping.kind in ("hysteretic", "viscous") and sigma in (0.0, 0.5)
    mirror_rows = (real_time and np.all(np.isin(-rows - shift_k, rows))
                   and np.all(np.isin(-cols - shift_k, cols)))
    calc = rows >= -rows - shift_k if mirror_rows else np.ones(rows.size, bool)
    rc, ric = rows[calc], ri[calc]

    # every pole and leg node of one half plane in one matrix (receptance columns
    # shared by every offset): E = (Y_r^T diag(coef)) Y_c, one product for all offsets
    halves = {}
    for h in needed:
        sel = [p for p in pieces if p[3] == h and p[0].size]
        if not sel:
            halves[h] = None
            continue
        u = np.concatenate([p[0] for p in sel])
        Y = np.concatenate([_columns(pr, p[2], p[0], index) for p in sel])
        # pole terms: wts; leg terms: wts * w (and the free-rail term wts on the diagonal)
        wpole = np.concatenate([p[1] * _w(pr, p[2], p[0]) if p[4] == "leg" else p[1] for p in sel])
        wfree = np.concatenate([p[1] if p[4] == "leg" else np.zeros(p[0].size, complex) for p in sel])
        halves[h] = (u, Y, wpole, wfree, np.any(wfree != 0))

    def assemble(h: int, ds: np.ndarray) -> np.ndarray:
        """Rows `calc` of the blocks of offsets `ds` (all closed in half plane `h`)."""
        E = np.zeros((ds.size, rc.size, cols.size), dtype=complex)
        rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])  # (D, n_index)
        if halves[h] is not None:
            u, Y, wpole, wfree, has_free = halves[h]
            nu = np.exp(1j * ds[:, None] * u[None, :])  # exp(i u d), (D, P)
            left = (wpole[None, :] * nu)[:, None, :] * Y[:, ric].T[None]  # (D, R, P)
            E += (left.reshape(-1, u.size) @ Y[:, ci]).reshape(E.shape)
            E *= rho[:, ric][:, :, None]
            if has_free:
                free = ((wfree[None, :] * nu) @ Y) * rho  # (D, n_index)
                ii, jj = np.nonzero(rc[:, None] == cols[None, :])
                E[:, ii, jj] += free[:, ci[jj]]
        if real is not None:
            E += _real_contribution(real, index, rc, cols, ric, ci, b0, ds)
        return E

    def full(h: int, ds: np.ndarray) -> np.ndarray:
        part = assemble(h, ds)
        if not mirror_rows:
            return part
        out = np.empty((ds.size, rows.size, cols.size), dtype=complex)
        out[:, calc] = part
        pos_r = np.searchsorted(rc, -rows[~calc] - shift_k) if np.all(np.diff(rc) > 0) else \
            np.array([int(np.nonzero(rc == v)[0][0]) for v in -rows[~calc] - shift_k])
        order = np.argsort(cols)
        pos_c = order[np.searchsorted(cols, -cols - shift_k, sorter=order)]
        out[:, ~calc] = np.conj(part[:, pos_r][:, :, pos_c])
        return out

    out = np.zeros((offsets.size, rows.size, cols.size), dtype=complex)
    for h in (1, -1):
        sel = np.nonzero((offsets >= 0) if h == 1 else (offsets < 0))[0]
        if sel.size:
            out[sel] = full(h, offsets[sel].astype(float))
    if return_info:
        zero = np.zeros(1)
        Eu, El = full(1, zero)[0], full(-1, zero)[0]
        diff = float(np.max(np.abs(Eu - El)) / np.max(np.abs(Eu)))
        legs = sum(p[0].size for p in pieces if p[4] == "leg")
        info = ResidueInfo(poles=n_poles, leg_nodes=legs,
                           real_nodes=0 if real is None else int(real[0].size),
                           closure_difference=diff)
        return out, info
    return out


def _real_contribution(real, index, rows, cols, ri, ci, b0, ds):
    """Real-axis part over the segments around ``omega = 0`` (as in `moving`), offsets `ds`.

    Returns the complex ``(len(ds), len(rows), len(cols))`` contribution [m/N].
    """
    q, s, wt, X, A, (uh, fh, dh) = real
    D = ds.size
    nu = np.exp(1j * ds[:, None] * (q - s * b0)[None, :])  # (D, Q)
    rho = np.exp(1j * ds[:, None] * (index * b0)[None, :])  # (D, n_index)
    wn = wt[None, :] * nu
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
        V = A[hn][:, ri][None] * (wt[hn] * fh[hn])[None, :, None] * nu[:, hn][:, :, None]  # (D, H, R)
        same = rows[None, :] == s[hn][:, None]
        V = np.where(same[None], (wt[hn] * dh[hn])[None, :, None] * nu[:, hn][:, :, None], V)
        M = np.zeros((hn.size, cols.size))
        M[np.arange(hn.size), jh] = 1.0
        E += np.swapaxes(V, 1, 2) @ M
    E *= rho[:, ri][:, :, None]
    ii, jj = np.nonzero(rows[:, None] == cols[None, :])
    E[:, ii, jj] += free[:, ci[jj]] * rho[:, ci[jj]]
    return E
