"""Railhead roughness: periodic profiles for the solver, 1/3-octave spectra, random realisations, contact filter.

The profiles (`Smooth`, `Harmonic`, `HarmonicSum`, `Profile`, `Coefficients`; paper Eqs. 4-8) are periodic
over ``N`` sleeper bays, in metres, positive upwards; `RoughnessSpectrum` levels are in dB re 1 um.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "ContactFilter": "contact_filter",
    "apply_contact_filter": "contact_filter",
    "contact_filter_1d": "contact_filter",
    "contact_filter_2d": "contact_filter",
    "contact_filter_band_db": "contact_filter",
    "contact_filter_transfer": "contact_filter",
    "MAX_PERIOD_BAYS": "periodic",
    "WAVELENGTH_RTOL": "periodic",
    "Coefficients": "periodic",
    "Harmonic": "periodic",
    "HarmonicSum": "periodic",
    "Profile": "periodic",
    "Roughness": "periodic",
    "Smooth": "periodic",
    "decompose_wavelength": "periodic",
    "REFERENCE_ROUGHNESS": "spectrum",
    "RoughnessSpectrum": "spectrum",
    "analyse_profile": "spectrum",
    "available_spectrum_presets": "spectrum",
    "energy_sum": "spectrum",
    "load_spectrum_preset": "spectrum",
    "realise_profile": "synthesis",
    "spectrum_realisations": "synthesis",
}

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


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
