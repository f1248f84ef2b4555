"""Resampling of measured periodic samples onto the uniform grid of a `fourail.roughness.Profile`."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError

from ..validation import check_finite_array, check_integer, check_positive
from ._lines import default_samples

__all__ = ["INTERPOLATIONS", "grid_heights", "resample_periodic"]

#: Interpolations accepted by `resample_periodic`.
INTERPOLATIONS = ("cubic", "linear", "fourier")


def _one_period(x: np.ndarray, z: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray]:
    """Samples within ``[x[0], x[0] + period)``: a last sample at ``x[0] + period`` is dropped."""
    if x.ndim != 1 or x.shape != z.shape or x.size < 4:
        raise InputError("profile x and z must be 1-D of equal length >= 4")
    if np.any(np.diff(x) <= 0):
        raise InputError("profile x must increase strictly (sort the samples, remove repeated positions)")
    span = x[-1] - x[0]
    tol = 1e-9 * period
    if span > period + tol:
        raise InputError(
            f"profile x spans {span:g} m, more than one period of {period:g} m; give one period of samples"
        )
    if span >= period - tol:  # the end point repeats the first sample
        x, z = x[:-1], z[:-1]
    return x, z


def _fourier(x: np.ndarray, z: np.ndarray, period: float, n: int) -> np.ndarray:
    m = x.size
    if np.max(np.abs(np.diff(x) - period / m)) > 1e-9 * period / m:
        raise InputError(
            "profile interpolation = 'fourier' needs uniform samples spaced period / len(x) "
            f"= {period / m:g} m (use 'cubic' or 'linear' for other samplings)"
        )
    c = np.fft.rfft(z) / m  # c_k = a_k exp(2 pi i k x0 / P) for samples from x0
    k = np.arange(c.size)
    a = c * np.exp(-2j * math.pi * k * x[0] / period)
    if m % 2 == 0 and n != m:
        a[-1] *= 0.5  # the Nyquist line of the samples is a cosine: half at +k, half at -k
    out = np.zeros(n // 2 + 1, dtype=complex)
    keep = min(out.size, a.size)
    out[:keep] = a[:keep]
    return np.fft.irfft(out * n, n=n)


def resample_periodic(x: np.ndarray, z: np.ndarray, period: float, n: int, interpolation: str) -> np.ndarray:
    """Heights at ``i period / n``, ``i < n``, of the periodic interpolant of ``(x, z)`` (`Profile.from_samples`)."""
    if interpolation not in INTERPOLATIONS:
        raise InputError(f"profile interpolation must be one of {', '.join(INTERPOLATIONS)}, got {interpolation!r}")
    x, z = _one_period(x, z, period)
    grid = np.arange(n) * (period / n)
    if interpolation == "fourier":
        return _fourier(x, z, period, n)
    x0 = x[0]
    xs = np.append(x, x0 + period)
    zs = np.append(z, z[0])
    at = x0 + np.mod(grid - x0, period)
    if interpolation == "linear":
        return np.interp(at, xs, zs)
    from scipy.interpolate import CubicSpline

    return CubicSpline(xs, zs, bc_type="periodic")(at)


def grid_heights(
    x: np.ndarray,
    z: np.ndarray,
    period_bays: int,
    sleeper_spacing: float,
    shortest_wavelength: float,
    *,
    resample: bool,
    interpolation: str,
    n_samples: int | None,
) -> np.ndarray:
    """Heights [m] on the uniform grid of one period (see `fourail.roughness.Profile.from_samples`)."""
    x = check_finite_array("profile x", x)
    z = check_finite_array("profile z", z)
    if x.shape != z.shape or x.ndim != 1:
        raise InputError("profile x and z must be 1-D of equal length")
    check_integer("roughness.period_bays", period_bays)
    if x.size < 4:
        raise InputError("roughness profile needs at least 4 samples")
    P = period_bays * sleeper_spacing
    dx = P / x.size
    expected = np.arange(x.size) * dx + x[0]
    on_grid = abs(x[0]) <= 1e-9 * P and np.max(np.abs(x - expected)) <= 1e-6 * dx
    if resample and not (on_grid and n_samples is None):
        lam_min = check_positive("roughness.shortest_wavelength", shortest_wavelength, "m")
        n = default_samples(P, lam_min) if n_samples is None else n_samples
        check_integer("profile n_samples", n, 4)
        z = resample_periodic(x, z, P, int(n), interpolation)
    elif not on_grid:
        raise InputError(
            f"profile x must be uniform samples x_i = i*{dx:.6g} m starting at 0 over one period "
            f"of {period_bays} bays ({P:g} m); pass resample=True to interpolate measured samples "
            "onto that grid"
        )
    return z
