"""The Fourier-series solver: N decoupled block systems (paper Eqs. 22 and 24) and sweeps.

`InteractionSolver` factorises the blocks of one track, wheel set and speed once; each
`InteractionSolver.solve` with a new roughness is then a triangular solve returning a filled
`fourail.results.InteractionResult`. `solve_realisations` solves many realisations at once,
`sweep_frequencies` and `sweep_speeds` run harmonic-roughness sweeps, and `moving_roughness_force` is the
classical moving-roughness model, for comparison. Derivations: ``docs/theory.md`` (section 5).
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "BlockSystem": "interaction",
    "InteractionSolver": "interaction",
    "moving_roughness_force": "moving_roughness",
    "solve_realisations": "realisations",
    "default_frequencies": "sweep",
    "grid_frequencies": "sweep",
    "sweep_frequencies": "sweep",
    "sweep_speeds": "sweep",
}

__all__ = [
    "InteractionSolver",
    "BlockSystem",
    "solve_realisations",
    "sweep_frequencies",
    "sweep_speeds",
    "grid_frequencies",
    "default_frequencies",
    "moving_roughness_force",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
