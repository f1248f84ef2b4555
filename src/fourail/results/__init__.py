"""Results of solved interactions: force spectra and histories, sweeps, 1/3-octave bands."""

from .bands import EffectiveRoughness, ForceBands, ForceBandStatistics, effective_roughness, force_bands
from .interaction import Component, InteractionResult

__all__ = [
    "InteractionResult",
    "Component",
    "ForceBands",
    "ForceBandStatistics",
    "EffectiveRoughness",
    "force_bands",
    "effective_roughness",
]
