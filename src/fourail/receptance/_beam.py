"""Free-rail dynamic stiffness in the wavenumber domain and its lattice sum (``docs/theory.md`` Section 2).

``D(beta, omega)`` of the free Timoshenko or Euler-Bernoulli rail, with the
complex moduli of the track's damping convention, for a field ``W exp(i (beta
x + omega t))``; ``H = 1/D`` [m^2/N]. The lattice sum ``S(q, omega) = sum_n
H(q + n beta0, omega)`` is evaluated in closed form from the partial
fractions of ``H`` in ``beta^2``, and below ``|omega| = 50`` rad/s, where they
cancel, from the static sums (Hurwitz zeta) plus a direct correction.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..components.track import Track

__all__ = [
    "BeamProperties",
    "dynamic_stiffness",
    "receptance",
    "lattice_sum",
    "lattice_sum_without_home",
    "partial_fractions",
    "hurwitz_zeta",
]

#: Below this |omega| [rad/s] the lattice sum uses the static-sum route.
_SMALL_OMEGA = 50.0
#: Terms summed directly in the static-sum route (|n| <= _N_DIRECT).
_N_DIRECT = 40


class BeamProperties:
    """Rail constants and complex moduli at an array of frequencies ``omega`` [rad/s] (any shape, any sign)."""

    __slots__ = ("rhoA", "rhoI", "EI", "GA", "omega", "timoshenko", "L")

    def __init__(self, track: Track, omega: np.ndarray) -> None:
        rail = track.rail
        self.omega = np.asarray(omega, dtype=float)
        self.rhoA = rail.density * rail.area
        self.timoshenko = rail.theory == "timoshenko"
        self.rhoI = rail.density * rail.second_moment if self.timoshenko else 0.0
        self.EI, self.GA = track.rail_moduli(self.omega)
        self.L = track.sleeper_spacing

    def with_arrays(self, omega: np.ndarray, EI: np.ndarray, GA: np.ndarray) -> "BeamProperties":
        """Copy with the same rail constants and other arrays ``omega``, ``EI``, ``GA`` (e.g. reshaped or masked)."""
        out = BeamProperties.__new__(BeamProperties)
        out.rhoA, out.rhoI, out.timoshenko, out.L = self.rhoA, self.rhoI, self.timoshenko, self.L
        out.omega, out.EI, out.GA = omega, EI, GA
        return out


def receptance(bp: BeamProperties, beta: np.ndarray) -> np.ndarray:
    """Free-rail wavenumber receptance ``H = 1/D(beta, bp.omega)`` [m^2/N] (one division)."""
    w2 = bp.omega**2
    b2 = beta * beta
    if not bp.timoshenko:
        return 1.0 / (bp.EI * b2 * b2 - bp.rhoA * w2)
    GA = bp.GA
    t = bp.EI * b2 - bp.rhoI * w2
    den = t + GA
    return den / (GA * b2 * t - bp.rhoA * w2 * den)


def dynamic_stiffness(bp: BeamProperties, beta: np.ndarray) -> np.ndarray:
    """Free-rail dynamic stiffness ``D(beta, bp.omega)`` [N/m^2]."""
    w2 = bp.omega**2
    b2 = beta * beta
    if not bp.timoshenko:
        return bp.EI * b2 * b2 - bp.rhoA * w2
    EI, GA = bp.EI, bp.GA
    t = EI * b2 - bp.rhoI * w2
    return -bp.rhoA * w2 + GA * b2 * t / (t + GA)


# Bernoulli numbers B_2 ... B_12 for the Euler-Maclaurin tail of `hurwitz_zeta`
_BERNOULLI = (1.0 / 6.0, -1.0 / 30.0, 1.0 / 42.0, -1.0 / 30.0, 5.0 / 66.0, -691.0 / 2730.0)
_ZETA_DIRECT = 16


def hurwitz_zeta(s: int, a: ArrayLike) -> np.ndarray:
    """``sum_{n >= 0} (n + a)^-s``, ``s >= 2``, ``a >= 1/2``: 16 terms plus Euler-Maclaurin (numpy only)."""
    a = np.asarray(a, dtype=float)
    n = np.arange(_ZETA_DIRECT)
    direct = np.sum((a[..., None] + n) ** (-float(s)), axis=-1)
    x = a + _ZETA_DIRECT
    tail = x ** (1.0 - s) / (s - 1.0) + 0.5 * x ** (-float(s))
    rising = float(s)  # s (s+1) ... (s + 2k - 2)
    fact = 2.0  # (2k)!
    for k, B in enumerate(_BERNOULLI, start=1):
        tail = tail + B / fact * rising * x ** (-float(s) - 2 * k + 1)
        rising *= (s + 2 * k - 1) * (s + 2 * k)
        fact *= (2 * k + 1) * (2 * k + 2)
    return direct + tail


def _static_sums(q: np.ndarray, L: float, without_home: bool) -> tuple[np.ndarray, np.ndarray]:
    """``sum_n (q+n b0)^-2`` and ``^-4``; without ``n = 0`` by the Hurwitz zeta, for real ``|q| < b0/2``."""
    u = 0.5 * L * q
    h2 = (0.5 * L) ** 2
    if without_home:
        v = np.real(u) / np.pi
        z2 = (hurwitz_zeta(2, 1.0 + v) + hurwitz_zeta(2, 1.0 - v)) / np.pi**2
        z4 = (hurwitz_zeta(4, 1.0 + v) + hurwitz_zeta(4, 1.0 - v)) / np.pi**4
        return h2 * z2, h2 * h2 * z4
    c2 = 1.0 / np.sin(u) ** 2
    return h2 * c2, h2 * h2 * (c2 * c2 - 2.0 / 3.0 * c2)


def _static_route(bp: BeamProperties, q: np.ndarray, without_home: bool) -> np.ndarray:
    """Lattice sum by the static closed form plus a direct correction (small ``|omega|``)."""
    q = np.asarray(q)
    if np.iscomplexobj(q) and np.any(np.imag(q) != 0):
        if without_home:
            raise ValueError("lattice sum without the home term needs real q")
        return _static_route_terms(bp, q, without_home=False)
    rest = _static_route_terms(bp, np.real(q), without_home=True)
    if without_home:
        return rest
    return rest + 1.0 / dynamic_stiffness(bp, np.real(q))


def _static_route_terms(bp: BeamProperties, q: np.ndarray, without_home: bool) -> np.ndarray:
    L = bp.L
    b0 = 2 * np.pi / L
    s2, s4 = _static_sums(q, L, without_home)
    EI, GA = bp.EI, bp.GA
    total = s4 / EI + (s2 / GA if bp.timoshenko else 0.0)
    # direct sum of H - H_static, which decays like n^-4 (Timoshenko) or n^-8 (EB)
    n = np.arange(-_N_DIRECT, _N_DIRECT + 1)
    if without_home:
        n = n[n != 0]
    beta = q[..., None] + n * b0
    sub = bp.with_arrays(bp.omega[..., None], EI[..., None], GA[..., None])
    b2 = beta * beta
    h_static = 1.0 / (sub.EI * b2 * b2)
    if bp.timoshenko:
        h_static = h_static + 1.0 / (sub.GA * b2)
    corr = np.sum(1.0 / dynamic_stiffness(sub, beta) - h_static, axis=-1)
    if bp.timoshenko:
        # tail of H - H_static ~ rho A omega^2 / (GA^2 beta^4) beyond |n| > N
        tail = 2.0 * hurwitz_zeta(4, _N_DIRECT + 1.0) / b0**4
        corr = corr + bp.rhoA * bp.omega**2 / GA**2 * tail
    return total + corr


def _pole_term(X: np.ndarray, q: np.ndarray, L: float) -> np.ndarray:
    """``sum_n 1/((q + n b0)^2 - X)`` in closed form (``b = sqrt(X)``)."""
    b = np.sqrt(X.astype(complex))
    # cos bL - cos qL = -2 sin((b+q)L/2) sin((b-q)L/2): no cancellation near 0
    den = -2.0 * np.sin(0.5 * (b + q) * L) * np.sin(0.5 * (b - q) * L)
    return (0.5 * L / b) * np.sin(b * L) / den


def partial_fractions(bp: BeamProperties) -> list[tuple[np.ndarray, np.ndarray]]:
    """``H = sum_r c_r / (beta^2 - X_r)``: the pairs ``(c_r, X_r)`` at ``bp.omega`` (two for either theory)."""
    w2 = bp.omega**2
    EI, GA, rhoA, rhoI = bp.EI, bp.GA, bp.rhoA, bp.rhoI
    if not bp.timoshenko:
        X1 = np.sqrt(rhoA * w2 / EI)
        c1 = 1.0 / (2.0 * EI * X1)
        return [(c1, X1), (-c1, -X1)]
    a = EI * GA
    bq = -w2 * (GA * rhoI + rhoA * EI)
    cq = -rhoA * w2 * (GA - rhoI * w2)
    disc = np.sqrt(bq * bq - 4 * a * cq)
    X1 = (-bq + disc) / (2 * a)
    X2 = (-bq - disc) / (2 * a)
    c1 = (EI * X1 + GA - rhoI * w2) / (a * (X1 - X2))
    c2 = (EI * X2 + GA - rhoI * w2) / (a * (X2 - X1))
    return [(c1, X1), (c2, X2)]


def _partial_fraction_route(bp: BeamProperties, q: np.ndarray) -> np.ndarray:
    return sum(c * _pole_term(X, q, bp.L) for c, X in partial_fractions(bp))


def lattice_sum(bp: BeamProperties, q: np.ndarray) -> np.ndarray:
    """``S(q, omega) = sum_n H(q + n*beta0, omega)`` [m^2/N], ``q`` real or complex, shaped as ``bp.omega``."""
    q = np.asarray(q)
    out = np.empty(np.broadcast(q, bp.omega).shape, dtype=complex)
    small = np.abs(bp.omega) < _SMALL_OMEGA
    if np.any(small):
        out[small] = _static_route(_subset(bp, small), q[small], without_home=False)
    big = ~small
    if np.any(big):
        out[big] = _partial_fraction_route(_subset(bp, big), q[big])
    return out


def lattice_sum_without_home(bp: BeamProperties, q: np.ndarray) -> np.ndarray:
    """``sum_{n != 0} H(q + n*beta0, omega)`` [m^2/N], real ``|q| <= beta0/2``, accurate as ``q, omega -> 0``."""
    q = np.asarray(q, dtype=float)
    out = np.empty(q.shape, dtype=complex)
    small = np.abs(bp.omega) < _SMALL_OMEGA
    if np.any(small):
        out[small] = _static_route(_subset(bp, small), q[small], without_home=True)
    big = ~small
    if np.any(big):
        sub = _subset(bp, big)
        out[big] = _partial_fraction_route(sub, q[big]) - 1.0 / dynamic_stiffness(sub, q[big])
    return out


def _subset(bp: BeamProperties, mask: np.ndarray) -> BeamProperties:
    shape = bp.omega.shape
    return bp.with_arrays(bp.omega[mask], np.broadcast_to(bp.EI, shape)[mask], np.broadcast_to(bp.GA, shape)[mask])
