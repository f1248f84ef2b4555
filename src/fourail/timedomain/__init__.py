"""Independent time-domain model: wheels rolling over a finite-element track.

A cross-check of the Fourier-series method and a model in its own right
(nonlinear Hertz contact with loss of contact). It shares with the rest of
fourail only the parameter classes (`fourail.Track`, `fourail.Wheel`).

Quick start
-----------
>>> import fourail
>>> from fourail.timedomain import simulate
>>> res = simulate(fourail.paper_track(damping="viscous"), fourail.paper_wheel(), 40.0)  # doctest: +SKIP
>>> res.harmonics(40.0 / 0.6, 8)[0][0].amplitude_n  # doctest: +SKIP

Conventions: SI units; rail displacement and contact force positive
downwards (force compressive), wheel displacement positive upwards,
roughness positive upwards; ``t = 0`` when wheel ``l`` is at its
``position``; harmonics ``P(t) = sum P~ exp(i omega t)`` over ``+-omega``.
"""

from .contact import HertzContact, LinearContact
from .history import ForceComponent, TimeDomainResult
from .model import AbsorbingLayer, TrackModel
from .profiles import HarmonicRoughness, PeriodicProfile
from .settings import SimulationError, TimeDomainSettings
from .simulation import simulate

__all__ = [
    "AbsorbingLayer",
    "ForceComponent",
    "HarmonicRoughness",
    "HertzContact",
    "LinearContact",
    "PeriodicProfile",
    "SimulationError",
    "TimeDomainResult",
    "TimeDomainSettings",
    "TrackModel",
    "simulate",
]
