"""Measured samples off the uniform period grid: `Profile.from_samples(..., resample=True)`."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourail.roughness import Harmonic, Profile
from fourail.errors import InputError

L = 0.6
N = 2  # L / 0.08 = 7.5: period 2 bays
P = N * L
HARMONIC = Harmonic(amplitude=10e-6, wavelength=0.08, phase=0.3)


def _jittered(n: int, x0: float, seed: int = 1) -> np.ndarray:
    """n samples over one period from x0, each moved by up to +-40 % of the mean spacing, end point included."""
    rng = np.random.default_rng(seed)
    x = x0 + (np.arange(n) + rng.uniform(-0.4, 0.4, n)) * (P / n)
    x[0] = x0
    return np.append(x, x0 + P)


def _largest_gap(x: np.ndarray) -> float:
    return float(np.max(np.diff(x)))


@pytest.mark.parametrize("interpolation, bound", [
    ("cubic", lambda h: 5 / 384 * HARMONIC.amplitude * (2 * math.pi * h / HARMONIC.wavelength) ** 4),
    ("linear", lambda h: HARMONIC.amplitude * (2 * math.pi * h / HARMONIC.wavelength) ** 2 / 8),
])
def test_non_uniform_samples_of_a_harmonic_reproduce_it_within_the_stated_error(interpolation, bound):
    """Non-uniform samples from x0 = 0.137 m (end point included) resampled onto the grid.

    The resampled heights are within the documented interpolation error of
    the harmonic ((5/384) A (2 pi h/lambda)^4 for the cubic spline,
    A (2 pi h/lambda)^2 / 8 for linear), and so is the amplitude of its line.
    """
    x = _jittered(200, 0.137)
    z = HARMONIC(x)
    h = _largest_gap(x)
    err = bound(h)
    prof = Profile.from_samples(x, z, N, L, resample=True, interpolation=interpolation)
    grid = np.arange(len(prof.z)) * P / len(prof.z)
    assert len(prof.z) == 256  # power of two >= 4 P / 0.02 m
    assert np.max(np.abs(np.asarray(prof.z) - HARMONIC(grid))) <= err
    p, Zp = prof.line_coefficients()
    line = Zp[p == round(P / HARMONIC.wavelength)][0]
    assert abs(2 * abs(line) - HARMONIC.amplitude) <= err
    assert err < (0.01 if interpolation == "cubic" else 0.1) * HARMONIC.amplitude  # the bound is meaningful


def test_fourier_resampling_of_uniform_offset_samples_is_exact():
    n = 64
    x = 0.05 + np.arange(n) * P / n
    prof = Profile.from_samples(x, HARMONIC(x), N, L, resample=True, interpolation="fourier")
    xq = np.linspace(-1.0, 2.0, 301)
    assert np.allclose(prof(xq), HARMONIC(xq), rtol=0, atol=1e-12 * HARMONIC.amplitude)
    assert prof.coefficients(L, 30) == pytest.approx(HARMONIC.coefficients(L, 30), abs=1e-12 * HARMONIC.amplitude)


def test_samples_on_the_grid_are_used_as_they_are():
    x = np.arange(64) * P / 64
    z = HARMONIC(x)
    assert Profile.from_samples(x, z, N, L, resample=True) == Profile.from_samples(x, z, N, L)


def test_off_grid_samples_are_refused_without_resample_and_bad_samplings_are_named():
    x = _jittered(100, 0.137)
    with pytest.raises(InputError, match="resample=True"):
        Profile.from_samples(x, HARMONIC(x), N, L)
    with pytest.raises(InputError, match="more than one period"):
        Profile.from_samples(np.linspace(0, 1.5 * P, 50), np.zeros(50), N, L, resample=True)
    with pytest.raises(InputError, match="increase strictly"):
        Profile.from_samples(x[::-1], HARMONIC(x), N, L, resample=True)
    with pytest.raises(InputError, match="interpolation must be one of"):
        Profile.from_samples(x, HARMONIC(x), N, L, resample=True, interpolation="spline")
    with pytest.raises(InputError, match="'fourier' needs uniform samples"):
        Profile.from_samples(x, HARMONIC(x), N, L, resample=True, interpolation="fourier")
    with pytest.raises(InputError, match="n_samples"):
        Profile.from_samples(x, HARMONIC(x), N, L, resample=True, n_samples=2)
