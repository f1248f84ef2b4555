"""Random periodic roughness profiles with given 1/3-octave band levels.

A band's mean square ``sigma_b^2`` is shared equally by its ``M_b`` lines of wavelength ``P/m``:
``z(x) = sum_m A_m cos(2 pi m x / P + phi_m)``, ``A_m = sqrt(2 sigma_b^2 / M_b)``, phases independent and
uniform on ``[0, 2 pi)``. Only the phases are random: each realisation has the band levels exactly.
`realise_profile` gives the samples, `spectrum_realisations` the `Profile` objects.
"""

from __future__ import annotations

import math

import numpy as np

from ..bands import band_edges, band_name
from ..resources import check_memory, estimate_synthesis
from ..errors import InputError
from ..validation import check_integer, check_positive
from ._lines import default_samples, line_bands
from .periodic import Profile
from .spectrum import RoughnessSpectrum
from .contact_filter import ContactFilter


__all__ = ["realise_profile", "spectrum_realisations"]


def realise_profile(
    spectrum: RoughnessSpectrum,
    period_length: float,
    n_samples: int | None = None,
    seed: int | np.random.Generator | None = None,
    realisations: int = 1,
) -> tuple[np.ndarray, np.ndarray]:
    """Random-phase roughness samples, periodic over ``period_length``, with the band levels of ``spectrum``.

    Parameters
    ----------
    spectrum : RoughnessSpectrum
        Target band levels [dB re 1 um]; each band must hold a line ``P/m`` (else use more bays).
    period_length : float
        Period ``P = N L`` [m].
    n_samples : int, optional
        Samples per period, even, with the shortest band's lines below Nyquist; default: the power of two
        with at least four samples per shortest band-edge wavelength.
    seed : int or numpy.random.Generator, optional
        Seed of the random phases (reproducible when given).
    realisations : int
        Number of independent profiles (phase sets); the memory needed is checked against
        `fourail.resources.memory_limit` before any array is made.

    Returns
    -------
    x : ndarray, shape (n_samples,)
        Positions ``x_i = i P / n_samples`` [m] on ``[0, P)``.
    z : ndarray, shape (n_samples,) or (realisations, n_samples)
        Roughness [m], positive upwards, zero mean; 1-D when ``realisations == 1``.
    """
    if not isinstance(spectrum, RoughnessSpectrum):
        raise InputError(f"spectrum must be a RoughnessSpectrum, got {type(spectrum).__name__}")
    p = check_positive("period_length", period_length, "m")
    check_integer("realisations", realisations)
    short, long_ = band_edges(np.asarray(spectrum.wavelength_m))
    short, long_ = np.atleast_1d(short), np.atleast_1d(long_)
    if np.any(short[:-1] < long_[1:] * (1.0 - 1e-12)):
        raise InputError(
            "spectrum bands overlap: centres closer than 1/3 octave cannot each own the lines of "
            "their band; interpolate the spectrum onto 1/3-octave bands first"
        )
    if n_samples is not None:
        check_integer("n_samples", n_samples, 4)
        if n_samples % 2:
            raise InputError(f"n_samples must be even, got {n_samples}")
    n = _synthesis_samples(p, spectrum, int(realisations), n_samples,
                          "lower period_length (a shorter period), n_samples or realisations")
    n_lines = n // 2 - 1  # lines strictly below the Nyquist line
    all_lines = line_bands(p, short, long_, None)
    bands = line_bands(p, short, long_, n_lines)
    for lam, m_all in zip(spectrum.wavelength_m, all_lines):
        if m_all.size == 0:
            raise InputError(
                f"the {band_name(lam)} band contains no wavelength P/m of the period "
                f"P = {p:g} m: lengthen the period (more bays)"
            )
    m_needed = max(int(m_all.max()) for m_all in all_lines)
    if m_needed > n_lines:
        raise InputError(
            f"n_samples = {n} is too coarse for the {band_name(spectrum.wavelength_m[-1])} band "
            f"(Nyquist): its lines need n_samples >= {2 * (m_needed + 1)}"
        )
    amp = np.zeros(n // 2 + 1)
    for ms, m in zip(spectrum.mean_square, bands):
        amp[m] = np.sqrt(2.0 * ms / m.size)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=(int(realisations), n // 2 + 1))
    coef = 0.5 * n * amp * np.exp(1j * phase)
    coef[:, 0] = 0.0
    z = np.fft.irfft(coef, n=n, axis=-1)
    x = np.arange(n) * (p / n)
    return x, (z[0] if realisations == 1 else z)


def _synthesis_samples(period_length: float, spectrum: RoughnessSpectrum, realisations: int,
                      n_samples: int | None, change: str) -> int:
    """Samples per period of a synthesis, after checking its memory (lines to ``P / lambda_min``)."""
    short, _ = band_edges(np.asarray(spectrum.wavelength_m))
    shortest = float(np.min(np.atleast_1d(short)))
    needed = 4.0 * period_length / shortest
    if not math.isfinite(needed) or needed > 2.0**62:
        raise InputError(f"the roughness synthesis over a {period_length:g} m period would need more than 2^62 "
                         f"samples: {change}")
    n = int(n_samples) if n_samples is not None else default_samples(period_length, shortest)
    size = max(float(n), needed / 4.0)
    check_memory(
        f"the roughness synthesis ({realisations} realisation(s) of a {period_length:g} m period, "
        f"{size:.3g} samples each)",
        estimate_synthesis(size, realisations), change)
    return n


def spectrum_realisations(
    spectrum: RoughnessSpectrum,
    period_bays: int,
    sleeper_spacing: float,
    *,
    seed: int | np.random.Generator | None = None,
    realisations: int = 1,
    shortest_wavelength: float = 0.02,
    contact_filter: "ContactFilter | None" = None,
) -> list[Profile]:
    """Random-phase `Profile` objects with the band levels of ``spectrum``, one per realisation.

    Parameters
    ----------
    spectrum, seed : As `realise_profile`.
        Realisation ``i`` uses the ``i``-th row of phases drawn from ``seed`` (the first is the profile
        of a single realisation with that seed).
    period_bays, sleeper_spacing : int, float
        Period ``N`` [sleeper bays], >= 1, and sleeper spacing ``L`` [m]: the period is ``N L``.
    realisations : int
        Number of profiles ``R`` >= 1.
    shortest_wavelength : float
        Wavelength limit [m] of the profiles (see `Profile`).
    contact_filter : ContactFilter, optional
        Applied to the samples (FFT) before the profiles are made.

    Returns
    -------
    list of Profile
    """
    check_integer("roughness.period_bays", period_bays)
    L = check_positive("track.sleeper_spacing", sleeper_spacing, "m")
    period = period_bays * L
    if (isinstance(spectrum, RoughnessSpectrum) and isinstance(realisations, (int, np.integer))
            and not isinstance(realisations, bool) and realisations >= 1):
        _synthesis_samples(period, spectrum, int(realisations), None,
                          "lower roughness.period_bays or roughness.realisations")
    x, z = realise_profile(spectrum, period, seed=seed, realisations=realisations)
    z = np.atleast_2d(z)
    if contact_filter is not None:
        z = contact_filter.apply_samples(z, period)
    return [Profile.from_samples(x, zi, int(period_bays), L, shortest_wavelength) for zi in z]
