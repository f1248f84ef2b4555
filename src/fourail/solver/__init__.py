"""The Fourier-series solver: N decoupled block systems (paper Eqs. 22 and 24) and sweeps.

`InteractionSolver` builds and factorises the blocks of one track, wheel set
and speed once; every `InteractionSolver.solve` with a new roughness is then a
triangular solve. `harmonic_sweep` and `sweep_speeds` run harmonic-roughness
sweeps over frequency (and speed); `moving_roughness_force` is the classical
moving-roughness model kept for comparison.
"""

from .interaction import DEFAULT_HARMONICS, InteractionSolver, solve
from .moving_roughness import moving_roughness_force
from .sweep import default_frequencies, grid_frequencies, harmonic_sweep, sweep_speeds

__all__ = [
    "DEFAULT_HARMONICS",
    "InteractionSolver",
    "solve",
    "harmonic_sweep",
    "sweep_speeds",
    "grid_frequencies",
    "default_frequencies",
    "moving_roughness_force",
]
