"""1/3-octave band outputs of a solved interaction: force levels and the total effective roughness.

The force bands live in `fourail.results.band_forces`, the effective
roughness in `fourail.results.band_roughness`; this module gathers
both. The band plots are `fourail.plotting.plot_force_bands` and
`fourail.plotting.plot_effective_roughness`, solving several realisations is
`fourail.solver.solve_realisations`.
"""

from .band_roughness import (
    EffectiveRoughness,
    effective_roughness,
    equivalent_roughness_lines,
    mean_effective_roughness,
    roughness_lines,
)
from .band_forces import ForceBands, ForceBandStatistics, force_band_statistics, force_bands, force_lines

__all__ = [
    "ForceBands",
    "force_lines",
    "force_bands",
    "ForceBandStatistics",
    "force_band_statistics",
    "roughness_lines",
    "equivalent_roughness_lines",
    "EffectiveRoughness",
    "effective_roughness",
    "mean_effective_roughness",
]
