"""Results of solved interactions: frozen data filled at solve time.

`InteractionResult`, `HarmonicSweep` and the 1/3-octave band outputs; each has a one-line ``repr``,
``to_dict()``, ``to_csv(path)`` and ``plot(ax=None)``.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "EffectiveRoughness": "bands",
    "ForceBands": "bands",
    "ForceBandStatistics": "bands",
    "effective_roughness": "bands",
    "force_band_statistics": "bands",
    "force_bands": "bands",
    "mean_effective_roughness": "bands",
    "Component": "interaction",
    "Existence": "interaction",
    "InteractionResult": "interaction",
    "HarmonicSweep": "sweep",
    "SpeedSweep": "sweep",
    "BandLevels": "bands",
    "Receptances": "receptance",
    "CrossCheck": "crosscheck",
}

__all__ = [
    "InteractionResult",
    "Component",
    "Existence",
    "HarmonicSweep",
    "SpeedSweep",
    "BandLevels",
    "Receptances",
    "CrossCheck",
    "ForceBands",
    "ForceBandStatistics",
    "EffectiveRoughness",
    "force_bands",
    "force_band_statistics",
    "effective_roughness",
    "mean_effective_roughness",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
