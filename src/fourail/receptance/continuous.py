"""Closed-form receptances of a rail on a continuous (Winkler) foundation.

The continuous-support limits against which the periodic-track receptances
are checked, and the critical speed of a track: a Timoshenko (or
Euler-Bernoulli) beam on a foundation of complex dynamic stiffness per unit
length ``k_f(omega)`` [N/m^2] (for a discretely supported track
``k_f = k_s / L``). SI units, time factor ``exp(+i omega t)``, displacement
and load positive downwards. For a field ``exp(i (beta x + omega t))`` the
dynamic stiffness is

.. math::

    D(\\beta, \\omega) = \\frac{P(\\beta, \\omega)}{EI\\beta^2 + \\kappa AG - \\rho I\\omega^2},\\quad
    P = EI\\,\\kappa AG\\,\\beta^4
        + \\beta^2\\,[EI(k_f - \\rho A\\omega^2) - \\kappa AG\\,\\rho I\\omega^2]
        + (k_f - \\rho A\\omega^2)(\\kappa AG - \\rho I\\omega^2)

(Euler-Bernoulli: ``D = EI beta^4 - rho A omega^2 + k_f``). A unit load
``exp(i Omega t)`` moving at ``x = c t`` gives at ``x = c t + d`` the
displacement ``exp(i Omega t) r(Omega; d)`` with
``r = (1/2 pi) int exp(i beta d) / D(beta, Omega - beta c) dbeta``; the
stationary load is ``c = 0``, ``d = x``. The integrals are evaluated by
residues, closed upwards for ``d >= 0`` and downwards for ``d < 0``: from the
roots of ``P`` in ``beta^2`` (stationary), or from the companion-matrix roots
of the polynomial in ``beta (EI/k_f(0))^(-1/4)`` refined by Newton steps
(moving). The moving load needs ``1/D`` rational in ``beta``: loss factors
analytic in ``omega`` (``constant`` or ``viscous`` damping) and a
`RationalFoundation`; with hysteretic damping (``sgn omega`` switches at
``beta = Omega/c``) it raises `InputError`.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np
from numpy.polynomial import Polynomial
from numpy.typing import ArrayLike

from ..components.damping import Damping
from ..components.track import Rail, Track
from ..errors import InputError
from ..validation import check_finite_array, check_positive
from ._foundation import RationalFoundation, loss_polynomial, track_foundation

__all__ = [
    "RationalFoundation",
    "track_foundation",
    "winkler_wavenumber_stiffness",
    "winkler_stationary_receptance",
    "winkler_moving_receptance",
    "winkler_critical_speed",
    "critical_speed",
]


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------
def _moduli(rail: Rail, damping: Damping, omega: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    f = damping.factor(rail.loss_factor, omega)
    return rail.bending_stiffness * f, rail.shear_stiffness * f


def winkler_wavenumber_stiffness(
    rail: Rail,
    damping: Damping,
    foundation: Callable[[np.ndarray], np.ndarray],
    beta: ArrayLike,
    omega: ArrayLike,
) -> np.ndarray:
    """Dynamic stiffness ``D(beta, omega)`` [N/m^2] of the beam on a Winkler foundation.

    Parameters
    ----------
    rail : Rail
    damping : Damping
        Convention of the rail loss factor.
    foundation : callable
        ``omega -> k_f`` [rad/s -> N/m^2], complex.
    beta, omega : array_like
        Wavenumber [rad/m] of the field ``exp(i beta x)`` and radian frequency
        [rad/s], broadcast together.

    Returns
    -------
    numpy.ndarray
        ``D`` such that ``D W = F`` for ``w = W exp(i (beta x + omega t))``.
    """
    beta = np.asarray(beta)
    omega = np.asarray(omega)
    ei, ga = _moduli(rail, damping, omega)
    kf = np.asarray(foundation(omega))
    ra = rail.mass_per_length * omega**2
    if rail.theory == "euler-bernoulli":
        return ei * beta**4 - ra + kf
    ri = rail.density * rail.second_moment * omega**2
    return ga * beta**2 - ra + kf - ga**2 * beta**2 / (ei * beta**2 + ga - ri)


def _check_1d(name: str, v: ArrayLike) -> np.ndarray:
    a = check_finite_array(name, v)
    if a.ndim > 1:
        raise InputError(f"{name} must be a scalar or 1-D array, got shape {a.shape}")
    return np.atleast_1d(a)


_REAL_ROOT = (
    "a real wavenumber (undamped propagating wave): give the rail or foundation a loss factor > 0"
)


def _upper(beta: np.ndarray) -> np.ndarray:
    """The square root with positive imaginary part."""
    return np.where(beta.imag < 0, -beta, beta)


# ---------------------------------------------------------------------------
# stationary load
# ---------------------------------------------------------------------------
def winkler_stationary_receptance(
    rail: Rail,
    damping: Damping,
    foundation: Callable[[np.ndarray], np.ndarray],
    omega: ArrayLike,
    x: ArrayLike,
) -> np.ndarray:
    """Receptance of a beam on a Winkler foundation to a stationary point load.

    Parameters
    ----------
    rail, damping, foundation : As `winkler_wavenumber_stiffness`.
        Any damping kind; for a track, e.g. ``foundation = lambda w:
        track.support_stiffness(w) / track.sleeper_spacing``.
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D, any sign, including 0.
    x : array_like
        Distances from the load [m], scalar or 1-D (the result depends on
        ``|x|``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), len(x))`` [m/N]: downward displacement
        per unit downward load ``exp(i omega t)`` at ``x = 0``.

    Raises
    ------
    InputError
        If a wavenumber is real (no losses and a propagating wave): the
        decaying solution is not defined.
    """
    w = _check_1d("omega", omega)
    xs = np.abs(_check_1d("x", x))
    ei, ga = _moduli(rail, damping, w)
    ei = np.broadcast_to(ei, w.shape).astype(complex)
    ga = np.broadcast_to(ga, w.shape).astype(complex)
    kf = np.broadcast_to(np.asarray(foundation(w), dtype=complex), w.shape)
    ra = rail.mass_per_length * w**2
    if rail.theory == "euler-bernoulli":
        s4 = (ra - kf) / ei
        root = s4.astype(complex) ** 0.25
        cands = root[:, None] * np.array([1, 1j, -1, -1j])[None, :]
        im = cands.imag
        if np.any(np.min(np.abs(im), axis=1) <= 1e-14 * np.abs(root)):
            raise InputError(_REAL_ROOT)
        order = np.argsort(-im, axis=1)[:, :2]
        b = np.take_along_axis(cands, order, axis=1)  # two roots with Im > 0
        terms = np.exp(1j * b[:, :, None] * xs[None, None, :]) / (4 * ei[:, None, None] * b[:, :, None] ** 3)
        return 1j * terms.sum(axis=1)
    ri = rail.density * rail.second_moment * w**2
    a = ei * ga
    bq = ei * (kf - ra) - ga * ri
    c = (kf - ra) * (ga - ri)
    disc = np.sqrt(bq * bq - 4 * a * c)
    sgn = np.where((np.conj(bq) * disc).real >= 0, 1.0, -1.0)
    q = -0.5 * (bq + sgn * disc)
    s1 = q / a
    s2 = c / q
    s = np.stack([s1, s2], axis=1)
    b = _upper(np.sqrt(s))
    if np.any(np.abs(b.imag) <= 1e-14 * np.abs(b)):
        raise InputError(_REAL_ROOT)
    numer = ei[:, None] * s + (ga - ri)[:, None]
    diff = np.stack([s1 - s2, s2 - s1], axis=1)
    coef = 1j * numer / (2 * a[:, None] * b * diff)
    return np.einsum("nj,njx->nx", coef, np.exp(1j * b[:, :, None] * xs[None, None, :]))


# ---------------------------------------------------------------------------
# moving load
# ---------------------------------------------------------------------------
def winkler_critical_speed(rail: Rail, static_stiffness: float) -> float:
    """Critical speed [m/s] of the undamped beam on a static Winkler foundation.

    The lowest speed ``c`` at which ``D(beta, c beta) = 0`` (real moduli,
    foundation ``k_f(0)``) has a real root: the load then resonates with a free
    wave of phase speed ``c``. Euler-Bernoulli: ``(4 k EI / (rho A)^2)^(1/4)``;
    Timoshenko: the minimum over ``beta`` of the phase speed of the lowest branch.

    Parameters
    ----------
    rail : Rail
    static_stiffness : float
        Foundation stiffness per length ``k_f(0)`` [N/m^2], > 0.

    Returns
    -------
    float
        [m/s].
    """
    k = check_positive("static_stiffness", static_stiffness, "N/m^2")
    ei, ra = rail.bending_stiffness, rail.mass_per_length
    c_eb = (4 * k * ei / ra**2) ** 0.25
    if rail.theory == "euler-bernoulli":
        return c_eb
    ga, ri = rail.shear_stiffness, rail.density * rail.second_moment

    def phase_speed(beta: np.ndarray) -> np.ndarray:
        # P(beta, omega) = 0 as a quadratic in omega^2: A W^2 + B W + C = 0
        qa = ra * ri
        qb = -(ra * (ei * beta**2 + ga) + ri * (k + ga * beta**2))
        qc = ei * ga * beta**4 + ei * k * beta**2 + k * ga
        disc = np.sqrt(qb * qb - 4 * qa * qc)
        w2 = 2 * qc / (-qb + disc)  # the smaller root, free of cancellation
        return np.sqrt(w2) / beta

    beta0 = (k / ei) ** 0.25
    grid = beta0 * np.logspace(-2, 2, 4001)
    v = phase_speed(grid)
    i = int(np.argmin(v))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    for _ in range(100):  # golden-section refinement
        m1 = hi - 0.618033988749895 * (hi - lo)
        m2 = lo + 0.618033988749895 * (hi - lo)
        if phase_speed(np.array(m1)) < phase_speed(np.array(m2)):
            hi = m2
        else:
            lo = m1
    return float(phase_speed(np.array(0.5 * (lo + hi))))


@lru_cache(maxsize=64)
def critical_speed(track: Track) -> float:
    """Critical speed [m/s] of a track: the lowest phase velocity of its free waves.

    At or above it the steady periodic solution of the moving-load problem does
    not exist; the moving-load functions check their speed against it. It is
    `winkler_critical_speed` of the equivalent continuously supported, undamped
    rail on ``k_f = Re k_s(0) / L`` (the sleeper mass left out on purpose,
    ``docs/theory.md`` Section 3.2).

    Parameters
    ----------
    track : Track
        Any support.

    Returns
    -------
    float
        [m/s].
    """
    return winkler_critical_speed(track.rail, track.static_support_stiffness() / track.sleeper_spacing)


def _moving_polynomials(
    rail: Rail, damping: Damping, foundation: RationalFoundation, big_omega: float, speed: float, ell: float
) -> tuple[Polynomial, Polynomial]:
    """``(N, P)`` with ``1/D(beta, Omega - beta c) = N(t)/P(t)``, ``t = beta*ell``."""
    beta = Polynomial([0.0, 1.0 / ell])
    om = big_omega - speed * beta
    fac = loss_polynomial(damping, rail.loss_factor)(om)
    num_f, den_f = foundation.polynomials()
    kn, kd = num_f(om), den_f(om)
    ra = rail.mass_per_length * om**2
    ei = rail.bending_stiffness * fac
    if rail.theory == "euler-bernoulli":
        return kd, ei * beta**4 * kd + kn - ra * kd
    ga = rail.shear_stiffness * fac
    ri = rail.density * rail.second_moment * om**2
    numer = kd * (ei * beta**2 + ga - ri)
    p = ei * ga * beta**4 * kd + beta**2 * (ei * (kn - ra * kd) - ga * ri * kd) + (kn - ra * kd) * (ga - ri)
    return numer, p


def _trim(p: Polynomial) -> Polynomial:
    coef = p.coef
    scale = np.max(np.abs(coef))
    keep = np.nonzero(np.abs(coef) > 1e-14 * scale)[0]
    return Polynomial(coef[: keep[-1] + 1])


def winkler_moving_receptance(
    rail: Rail,
    damping: Damping,
    foundation: RationalFoundation,
    Omega: ArrayLike,
    speed: float,
    offset: ArrayLike = 0.0,
) -> np.ndarray:
    """Steady receptance of a Winkler beam to a moving harmonic point load.

    Parameters
    ----------
    rail : Rail
    damping : Damping
        ``constant`` or ``viscous`` (analytic in omega): the frequency dependence
        of the rail loss factor (the foundation carries its own).
    foundation : RationalFoundation
        ``k_f(omega)`` [N/m^2], e.g. :func:`track_foundation`.
    Omega : array_like
        Load frequencies [rad/s], scalar or 1-D, any sign, including 0.
    speed : float
        Load speed ``c`` [m/s] towards ``+x``, below
        :func:`winkler_critical_speed` at ``foundation.static_stiffness``.
    offset : array_like
        Observation point relative to the load, ``d`` [m] (``d > 0`` ahead),
        scalar or 1-D.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(Omega), len(offset))`` [m/N]: ``r(Omega; d)``, the
        downward displacement at ``x = c t + d`` per unit downward load
        ``exp(i Omega t)`` at ``x = c t``.

    Raises
    ------
    InputError
        For hysteretic damping, a speed at or above the critical speed, or a
        pole on the real ``beta`` axis (an undamped wave travelling with the load).
    """
    if not isinstance(foundation, RationalFoundation):
        raise InputError("foundation must be a RationalFoundation (polynomial ratio in omega)")
    loss_polynomial(damping, 0.0)  # rejects hysteretic damping
    om = _check_1d("Omega", Omega)
    d = _check_1d("offset", offset)
    c = check_positive("speed", speed, "m/s")
    c_cr = winkler_critical_speed(rail, foundation.static_stiffness)
    if c >= c_cr:
        raise InputError(
            f"speed must be below the critical speed {c_cr:.6g} m/s of the beam on its "
            f"foundation (no steady solution at or above it), got {c!r}"
        )
    ell = (rail.bending_stiffness / foundation.static_stiffness) ** 0.25
    out = np.empty((om.size, d.size), dtype=complex)
    for i, big in enumerate(om):
        numer, p = _moving_polynomials(rail, damping, foundation, float(big), c, ell)
        p = _trim(p)
        norm = np.max(np.abs(p.coef))
        p, numer = p / norm, numer / norm
        dp = p.deriv()
        roots = p.roots()
        for _ in range(3):
            step = p(roots) / dp(roots)
            ok = np.isfinite(step)
            roots = np.where(ok, roots - np.where(ok, step, 0), roots)
        if np.any(np.abs(roots.imag) <= 1e-12 * np.maximum(np.abs(roots), 1.0)):
            raise InputError(
                f"a pole on the real wavenumber axis at Omega = {big!r} rad/s (undamped wave "
                "travelling with the load): the steady receptance is not defined"
            )
        res = numer(roots) / dp(roots)  # residues in t = beta*ell; d beta = dt/ell
        upper = roots.imag > 0
        for j, dj in enumerate(d):
            kb = roots * (dj / ell)
            if dj >= 0:
                out[i, j] = 1j * np.sum(res[upper] * np.exp(1j * kb[upper])) / ell
            else:
                out[i, j] = -1j * np.sum(res[~upper] * np.exp(1j * kb[~upper])) / ell
    return out
