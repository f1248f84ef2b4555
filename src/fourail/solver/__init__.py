"""The Fourier-series solver: N decoupled block systems (paper Eqs. 22 and 24) and sweeps.

`InteractionSolver` builds and factorises the blocks of one track, wheel set
and speed once; every `InteractionSolver.solve` with a new roughness is then a
triangular solve, and returns an `fourail.results.InteractionResult` filled
with everything it reports. `solve_realisations` solves many roughness
realisations at once; `harmonic_sweep` and `sweep_speeds` run
harmonic-roughness sweeps over frequency (and speed);
`moving_roughness_force` is the classical moving-roughness model kept for
comparison.
"""

from .interaction import DEFAULT_HARMONICS, BlockSystem, InteractionSolver, solve
from .moving_roughness import moving_roughness_force
from .realisations import solve_realisations
from .sweep import default_frequencies, grid_frequencies, harmonic_sweep, sweep_speeds

__all__ = [
    "DEFAULT_HARMONICS",
    "InteractionSolver",
    "BlockSystem",
    "solve",
    "solve_realisations",
    "harmonic_sweep",
    "sweep_speeds",
    "grid_frequencies",
    "default_frequencies",
    "moving_roughness_force",
]
