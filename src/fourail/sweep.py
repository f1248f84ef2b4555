"""Old import path of the harmonic-roughness sweeps; they live in `fourail.solver.sweep`."""

from .solver.sweep import *  # noqa: F401,F403
from .solver.sweep import __all__  # noqa: F401
