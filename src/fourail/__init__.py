"""fourail: steady-state interaction of wheels rolling on a periodically supported rail.

The Fourier-series method: the track is an infinite periodic structure (rail on
discrete pad/sleeper/ballast supports), the roughness is periodic over ``N``
sleeper bays, and every wheel/rail force is a Fourier series whose
coefficients solve ``N`` decoupled linear systems.

Conventions: SI units; time factor ``exp(+i*omega*t)``; rail displacement and
wheel/rail force positive downwards (compressive), roughness positive upwards;
supports at ``x = j*L`` with ``x = 0`` on a sleeper; hysteretic damping
``k(1 + i*eta*sgn(omega))`` by default.

The package follows the data flow components -> receptance | roughness ->
solver -> results -> plotting / io -> command line:

========================  ==================================================
`fourail.components`      damping, rail, supports, track, wheel, Hertz, presets
`fourail.receptance`      stationary and moving-load receptances of the track
`fourail.roughness`       periodic roughness profiles, 1/3-octave spectra
`fourail.solver`          `InteractionSolver`, `solve`, harmonic sweeps
`fourail.results`         `InteractionResult`, sweeps, 1/3-octave bands
`fourail.timedomain`      the independent finite-element time-domain model
`fourail.io`              case files (TOML) and CSV inputs
`fourail.crosscheck`      Fourier series against the time-domain model
`fourail.plotting`        every figure (``ax=None`` in, Axes out)
`fourail.reproduce`       every table and figure of the reference paper
========================  ==================================================

The names below are importable from ``fourail`` directly; they are loaded on
first use, so ``import fourail`` itself imports neither scipy nor matplotlib.
"""

from __future__ import annotations

from .errors import FourailWarning, InputError, SimulationError
from .lazy import lazy_exports

__version__ = "0.1.0"

_LAZY = {
    # components
    "Damping": "fourail.components",
    "Rail": "fourail.components",
    "Spring": "fourail.components",
    "DiscreteSupport": "fourail.components",
    "TabulatedSupport": "fourail.components",
    "FunctionSupport": "fourail.components",
    "Track": "fourail.components",
    "Wheel": "fourail.components",
    "TabulatedReceptance": "fourail.components",
    "hertz_stiffness": "fourail.components",
    "paper_track": "fourail.components",
    "paper_wheel": "fourail.components",
    "paper_locomotive": "fourail.components",
    # receptance
    "stationary_receptance": "fourail.receptance",
    "transfer_receptance": "fourail.receptance",
    "moving_receptance": "fourail.receptance",
    # roughness
    "Smooth": "fourail.roughness",
    "Harmonic": "fourail.roughness",
    "HarmonicSum": "fourail.roughness",
    "Profile": "fourail.roughness",
    "Coefficients": "fourail.roughness",
    "RoughnessSpectrum": "fourail.roughness",
    # solver and results
    "InteractionSolver": "fourail.solver",
    "solve": "fourail.solver",
    "harmonic_sweep": "fourail.solver",
    "sweep_speeds": "fourail.solver",
    "InteractionResult": "fourail.results",
    "HarmonicSweep": "fourail.results",
    # case files
    "Case": "fourail.io",
    "load_case": "fourail.io",
    # time domain
    "simulate": "fourail.timedomain",
    "TimeDomainSettings": "fourail.timedomain",
    # roughness growth by wear
    "WearLaw": "fourail.growth",
    "Traffic": "fourail.growth",
    "GrowthModel": "fourail.growth",
    "growth_rates": "fourail.growth",
    "evolve": "fourail.growth",
    # parameter studies (needs the extra fourail[study])
    "study": "fourail.studies",
}

__all__ = ["FourailWarning", "InputError", "SimulationError", "__version__", *_LAZY]


__getattr__, __dir__ = lazy_exports(__name__, _LAZY, globals())
