"""Results of solved interactions: frozen data filled at solve time.

`InteractionResult` (force spectra and histories, equivalent roughness,
validity checks), `HarmonicSweep` (force at the excitation frequency), and
the 1/3-octave band outputs `ForceBands`, `ForceBandStatistics` and
`EffectiveRoughness`. Every container has a one-line ``repr``, ``to_dict()``
(JSON-ready), ``to_csv(path)`` (through `fourail.export.write_csv`) and
``plot(ax=None)`` (through `fourail.plotting`).
"""

from .bands import (
    EffectiveRoughness,
    ForceBands,
    ForceBandStatistics,
    effective_roughness,
    force_band_statistics,
    force_bands,
    mean_effective_roughness,
)
from .interaction import Component, InteractionResult
from .sweep import HarmonicSweep

__all__ = [
    "InteractionResult",
    "Component",
    "HarmonicSweep",
    "ForceBands",
    "ForceBandStatistics",
    "EffectiveRoughness",
    "force_bands",
    "force_band_statistics",
    "effective_roughness",
    "mean_effective_roughness",
]
