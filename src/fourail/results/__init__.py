"""Results of solved interactions: frozen data filled at solve time.

`InteractionResult` (force spectra and histories, equivalent roughness,
validity checks), `HarmonicSweep` (force at the excitation frequency), and
the 1/3-octave band outputs `ForceBands`, `ForceBandStatistics` and
`EffectiveRoughness`. Every container has a one-line ``repr``, ``to_dict()``
(JSON-ready), ``to_csv(path)`` (through `fourail.export.write_csv`) and
``plot(ax=None)`` (through `fourail.plotting`).
"""

from __future__ import annotations

import importlib
from typing import Any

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
    "InteractionResult": "interaction",
    "HarmonicSweep": "sweep",
}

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


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
