"""Lines ``m`` of a profile periodic over ``P`` (wavelength ``P/m``, mean square ``2 |Z_m|^2``) and their bands."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError

__all__ = ["check_samples", "line_bands", "line_mean_squares", "default_samples"]


def line_bands(
    period_length: float, short: np.ndarray, long_: np.ndarray, n_lines: int | None
) -> list[np.ndarray]:
    """Line numbers ``m`` (1 <= m <= n_lines, or unbounded) whose wavelength P/m lies in each band."""
    out = []
    for lo, hi in zip(short, long_):
        m_min = max(1, math.ceil(period_length / hi - 1e-9))
        m_max = math.ceil(period_length / lo + 1e-9)
        if n_lines is not None:
            m_max = min(n_lines, m_max)
        m = np.arange(m_min, m_max + 1)
        lam = period_length / m
        out.append(m[(lam > lo) & (lam <= hi)])
    return out


def default_samples(period_length: float, shortest_edge: float) -> int:
    """Samples per period: a power of two, at least 4 (twice Nyquist) per shortest wavelength ``shortest_edge``."""
    return int(2 ** math.ceil(math.log2(4.0 * period_length / shortest_edge)))


def line_mean_squares(z: np.ndarray) -> np.ndarray:
    """Mean square of lines m = 0 .. n//2 of a sampled periodic signal [m^2]."""
    n = z.size
    c = np.fft.rfft(z) / n
    ms = 2.0 * np.abs(c) ** 2
    ms[0] = np.abs(c[0]) ** 2
    if n % 2 == 0:
        ms[-1] = np.abs(c[-1]) ** 2  # the Nyquist line is its own conjugate
    return ms


def check_samples(x: np.ndarray, z: np.ndarray, period_length: float) -> None:
    """Raise `InputError` unless ``(x, z)`` are >= 4 samples evenly spaced by ``period_length / n``."""
    if x.ndim != 1 or z.ndim != 1 or x.size != z.size or x.size < 4:
        raise InputError(
            f"x and z must be 1-D arrays of equal length >= 4, got shapes {x.shape} and {z.shape}"
        )
    dx = period_length / x.size
    if np.max(np.abs(np.diff(x) - dx)) > 1e-6 * dx:
        raise InputError(
            f"x must be evenly spaced with x[i+1] - x[i] = period_length / n = {dx:g} m "
            "(one period, without the repeated end point)"
        )
