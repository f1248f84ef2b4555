"""The Fourier-series solver: N decoupled block systems (paper Eqs. 22 and 24) and sweeps.

`InteractionSolver` factorises the blocks of one track, wheel set and speed once, so each further roughness
is a triangular solve; `solve_realisations`, `sweep_frequencies`, `sweep_speeds` build on it and
`moving_roughness_force` is the classical model, for comparison. Theory: ``docs/theory.md``.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "BlockSystem": "interaction",
    "InteractionSolver": "interaction",
    "prepare_together": "interaction",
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
    "prepare_together",
    "solve_realisations",
    "sweep_frequencies",
    "sweep_speeds",
    "grid_frequencies",
    "default_frequencies",
    "moving_roughness_force",
]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
