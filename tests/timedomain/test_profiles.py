"""Roughness input of the time-domain model: fourail.roughness types and plain callables."""

import numpy as np
import pytest

from fourail.roughness import Harmonic, Profile
from fourail.timedomain import roughness_period
from fourail.errors import InputError

L = 0.6


@pytest.mark.parametrize(
    "wavelength, n",
    [(0.04, 1), (0.08, 2), (0.16, 4), (0.02, 1), (0.6, 1), (1.2, 2)],
)
def test_harmonic_period_in_bays_matches_table_3(wavelength, n):
    """Paper Table 3: 0.08 m -> N = 2 (L/lambda = 7.5), 0.16 m -> N = 4 (3.75)."""
    rough = Harmonic(amplitude=1e-5, wavelength=wavelength)
    assert rough.period_bays(L) == n
    assert roughness_period(rough, L) == n
    x = np.linspace(-3, 3, 101)
    assert np.allclose(rough(x + n * L), rough(x), atol=1e-17)


def test_harmonic_values_and_phase():
    rough = Harmonic(amplitude=2e-6, wavelength=0.1, phase=0.5)
    x = np.array([0.0, 0.025, 0.37])
    assert np.allclose(rough(x), 2e-6 * np.cos(2 * np.pi * x / 0.1 + 0.5), rtol=0, atol=1e-20)


def test_irrational_wavelength_has_no_period():
    with pytest.raises(InputError, match="wavelength"):
        Harmonic(amplitude=1e-6, wavelength=0.6 / np.pi).period_bays(L)


def test_profile_passes_through_samples_and_repeats():
    n = 24
    period = 2 * L
    x = np.arange(n) * period / n
    z = 1e-6 * np.sin(2 * np.pi * 3 * x / period) + 0.3e-6 * np.cos(2 * np.pi * 5 * x / period)
    prof = Profile.from_samples(x, z, period_bays=2, sleeper_spacing=L)
    assert np.allclose(prof(x), z, rtol=0, atol=1e-18)
    xq = np.linspace(-5.0, 5.0, 77)
    assert np.allclose(prof(xq + period), prof(xq), rtol=0, atol=1e-18)
    assert prof.period_bays(L) == 2
    assert roughness_period(prof, L) == 2


def test_fourier_interpolation_reproduces_band_limited_profile_between_samples():
    """Trigonometric interpolation is exact for a profile whose harmonics lie below the Nyquist order."""
    n, period = 16, L
    x = np.arange(n) * period / n
    f = lambda s: 1e-6 * np.cos(2 * np.pi * 3 * s / period + 0.2) - 2e-7 * np.sin(2 * np.pi * 7 * s / period)
    prof = Profile.from_samples(x, f(x), period_bays=1, sleeper_spacing=L)
    xq = np.linspace(-1.0, 1.0, 203)
    assert np.allclose(prof(xq), f(xq), rtol=0, atol=1e-18)


def test_profile_input_errors():
    with pytest.raises(InputError, match="uniform"):
        Profile.from_samples([0.0, 0.1, 0.5, 0.55], [0, 0, 0, 0], period_bays=1, sleeper_spacing=L)
    with pytest.raises(InputError, match="sampled for L"):
        Profile.from_samples(np.arange(4) * 0.15, [0, 0, 0, 0], period_bays=1, sleeper_spacing=L).period_bays(0.7)
    with pytest.raises(InputError, match="period"):
        roughness_period(lambda x: 0 * x, L)
