"""Critical speed of the track: the lowest phase velocity of its free waves.

A load moving at or above this speed radiates waves that are not damped out
ahead of it, and the steady periodic solution of the moving-load problem does
not exist (the wavenumber integrand acquires real poles in the undamped
limit). The track is represented by the equivalent continuously supported,
undamped rail (foundation ``Re k_s(omega)/L``); the discretely supported
track's value differs from it by the support discreteness only.
"""

from __future__ import annotations

import numpy as np

from functools import lru_cache

from ..components.track import Track

__all__ = ["critical_speed"]


@lru_cache(maxsize=64)
def critical_speed(track: Track, f_max: float = 20e3, points: int = 20000) -> float:
    """Minimum phase velocity ``omega/beta`` [m/s] of the free waves.

    Parameters
    ----------
    track : Track
    f_max : float
        Highest frequency scanned [Hz].
    points : int
        Number of scanned frequencies (geometric grid from 0.1 Hz).

    Notes
    -----
    For each real ``omega`` the undamped dispersion relation
    ``D(beta, omega) + k_f(omega) = 0`` is a quadratic in ``X = beta^2``
    (Timoshenko: ``GA EI X^2 + [(k_f - rho A w^2) EI - GA rho I w^2] X +
    (k_f - rho A w^2)(GA - rho I w^2) = 0``). Real positive roots give
    propagating waves of phase velocity ``omega/sqrt(X)``; ``k_f = k_s(0)/L``.
    """
    rail = track.rail
    omega = 2 * np.pi * np.geomspace(0.1, f_max, points)
    w2 = omega**2
    kf = track.static_support_stiffness() / track.sleeper_spacing
    EI = rail.youngs_modulus * rail.second_moment
    rhoA = rail.density * rail.area
    if rail.theory == "timoshenko":
        GA = rail.shear_coefficient * rail.area * rail.shear_modulus
        rhoI = rail.density * rail.second_moment
        a = GA * EI * np.ones_like(w2)
        b = (kf - rhoA * w2) * EI - GA * rhoI * w2
        c = (kf - rhoA * w2) * (GA - rhoI * w2)
        disc = b * b - 4 * a * c
        ok = disc >= 0
        sq = np.sqrt(np.where(ok, disc, 0.0))
        roots = np.stack([(-b + sq) / (2 * a), (-b - sq) / (2 * a)])
        roots = np.where(ok & (roots > 0), roots, np.nan)
    else:
        X2 = (rhoA * w2 - kf) / EI  # beta^4
        roots = np.where(X2 > 0, np.sqrt(np.abs(X2)), np.nan)[None, :]
    with np.errstate(invalid="ignore"):
        c_phase = omega / np.sqrt(roots)
    return float(np.nanmin(c_phase))
