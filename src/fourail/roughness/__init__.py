"""Railhead roughness: periodic profiles for the solver, 1/3-octave spectra, random realisations.

`Smooth`, `Harmonic`, `HarmonicSum` and `Profile` are roughness profiles
periodic over ``N`` sleeper bays (paper Eqs. 4-8; roughness positive upwards,
metres); `RoughnessSpectrum` holds levels in 1/3-octave wavelength bands
(dB re 1 um) and `realise_profile` draws a random periodic profile from one.
"""

from .periodic import Coefficients, Harmonic, HarmonicSum, Profile, Roughness, Smooth, decompose_wavelength
from .spectrum import (
    REFERENCE_ROUGHNESS,
    RoughnessSpectrum,
    analyse_profile,
    available_spectrum_presets,
    energy_sum,
    load_spectrum_preset,
    realise_profile,
)

__all__ = [
    "Roughness",
    "Smooth",
    "Harmonic",
    "HarmonicSum",
    "Profile",
    "Coefficients",
    "decompose_wavelength",
    "REFERENCE_ROUGHNESS",
    "RoughnessSpectrum",
    "energy_sum",
    "load_spectrum_preset",
    "available_spectrum_presets",
    "realise_profile",
    "analyse_profile",
]
