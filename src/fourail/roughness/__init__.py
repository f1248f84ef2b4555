"""Railhead roughness: periodic profiles for the solver, 1/3-octave spectra, random realisations, contact filter.

`Smooth`, `Harmonic`, `HarmonicSum`, `Profile` and `Coefficients` are
roughness profiles periodic over ``N`` sleeper bays (paper Eqs. 4-8;
roughness positive upwards, metres), each callable as ``z(x)``;
`RoughnessSpectrum` holds levels in 1/3-octave wavelength bands
(dB re 1 um), `realise_profile` / `spectrum_realisations` draw random
periodic profiles from one, and `ContactFilter` applies the contact filter of
the finite patch (paper Eq. 5).
"""

from .contact_filter import (
    ContactFilter,
    apply_contact_filter,
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_band_db,
    contact_filter_transfer,
)
from .periodic import (
    MAX_PERIOD_BAYS,
    WAVELENGTH_RTOL,
    Coefficients,
    Harmonic,
    HarmonicSum,
    Profile,
    Roughness,
    Smooth,
    decompose_wavelength,
)
from .spectrum import (
    REFERENCE_ROUGHNESS,
    RoughnessSpectrum,
    analyse_profile,
    available_spectrum_presets,
    energy_sum,
    load_spectrum_preset,
)
from .synthesis import realise_profile, spectrum_realisations

__all__ = [
    "Roughness",
    "Smooth",
    "Harmonic",
    "HarmonicSum",
    "Profile",
    "Coefficients",
    "decompose_wavelength",
    "WAVELENGTH_RTOL",
    "MAX_PERIOD_BAYS",
    "REFERENCE_ROUGHNESS",
    "RoughnessSpectrum",
    "energy_sum",
    "load_spectrum_preset",
    "available_spectrum_presets",
    "realise_profile",
    "spectrum_realisations",
    "analyse_profile",
    "ContactFilter",
    "contact_filter_transfer",
    "contact_filter_1d",
    "contact_filter_2d",
    "contact_filter_band_db",
    "apply_contact_filter",
]
