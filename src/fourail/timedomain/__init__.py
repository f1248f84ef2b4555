"""Independent time-domain model: wheels rolling over a finite-element track.

A cross-check of the Fourier-series method and a model in its own right
(nonlinear Hertz contact with loss of contact and re-contact). It shares with
the rest of fourail only the parameter classes (`fourail.Track`,
`fourail.Wheel`, `fourail.Damping`) and the roughness types.

Timoshenko or Euler-Bernoulli rail elements with a node on every sleeper,
sleeper masses on pad and ballast springs and dashpots (``viscous`` damping
only), damping layers at the ends of a model that follows the wheels bay by
bay (`model`); rigid wheels at constant speed on a linear (`LinearLaw`) or
Hertz (`HertzLaw`) contact spring, solved implicitly in each Newmark step
(`simulation`, `stepping`); a lead-in chosen by convergence (`leadin`).

Conventions: SI units; rail displacement and contact force positive
downwards (force compressive), wheel displacement and roughness positive
upwards; ``t = 0`` when wheel ``l`` is at its ``position``; harmonics
``P(t) = sum P~ exp(i omega t)`` over ``+-omega``, single-sided amplitude
``2 |P~|``.

>>> import fourail
>>> from fourail.roughness import Harmonic
>>> from fourail.timedomain import simulate
>>> track = fourail.paper_track(damping="viscous")
>>> res = simulate(track, fourail.paper_wheel(position=0.0), 40.0)  # doctest: +SKIP
>>> [c.amplitude_n for c in res.harmonics(40.0 / 0.6, 8)[0]]  # doctest: +SKIP
>>> rough = Harmonic(amplitude=10e-6, wavelength=40.0 / 500.0)  # 500 Hz at 40 m/s
>>> res = simulate(track, fourail.paper_wheel(), 40.0, roughness=rough, contact="hertz")  # doctest: +SKIP
"""

from ..lazy import lazy_exports

# names served on first use (PEP 562): the result containers load without the model and scipy.sparse
_EXPORTS = {
    "HertzLaw": "contact", "LinearLaw": "contact",
    "ForceComponent": "history", "Simulation": "history", "TimeDomainResult": "history",
    "AbsorbingLayer": "model", "TrackModel": "model",
    "SimulationError": "settings", "TimeDomainSettings": "settings",
    "simulate": "simulation",
    "roughness_period": "timegrid",
}

__all__ = [
    "AbsorbingLayer",
    "ForceComponent",
    "HertzLaw",
    "LinearLaw",
    "SimulationError",
    "TimeDomainResult",
    "Simulation",
    "TimeDomainSettings",
    "TrackModel",
    "roughness_period",
    "simulate",
]

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
