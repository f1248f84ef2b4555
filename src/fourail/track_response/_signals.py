"""Derivatives and one-third-octave band mean squares of sampled pass-by records."""

from __future__ import annotations

import math

import numpy as np

from ..bands import band_centre, band_edges

__all__ = ["derivatives", "band_mean_squares"]


def derivatives(w: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """First and second time derivatives of records ``w`` (last axis, step ``dt``) by zero-padded FFT."""
    n = w.shape[-1]
    W = np.fft.fft(w, 2 * n, axis=-1)
    om = 2 * math.pi * np.fft.fftfreq(2 * n, dt)
    return (np.fft.ifft(1j * om * W, axis=-1)[..., :n].real, np.fft.ifft(-(om**2) * W, axis=-1)[..., :n].real)


def band_mean_squares(y: np.ndarray, dt: float, bands: np.ndarray) -> np.ndarray:
    """Mean square over the record per band (Parseval on the rfft), shape ``(rows, bands)``."""
    n = y.shape[-1]
    if not np.size(bands):
        return np.zeros(y.shape[:-1] + (0,))
    Y = np.fft.rfft(y, axis=-1)
    f = np.fft.rfftfreq(n, dt)
    e = 2 * np.abs(Y) ** 2 * dt / n
    e[..., 0] /= 2
    lo, hi = band_edges(band_centre(bands))
    T = n * dt
    return np.stack([e[..., (f >= l) & (f < h)].sum(axis=-1) / T for l, h in zip(lo, hi)], axis=-1)
