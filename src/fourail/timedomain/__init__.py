"""Independent time-domain model: wheels rolling over a finite-element track.

A cross-check of the Fourier-series method and a model in its own right
(nonlinear Hertz contact with loss of contact and re-contact). It shares
with the rest of fourail only the parameter classes (`fourail.Track`,
`fourail.Wheel`, `fourail.Damping`) and the roughness types
(`fourail.roughness`), of which it needs only ``z(x)``, ``period_bays(L)``
and ``max_height``.

Model
-----
* Rail: exact-stiffness (interdependent interpolation) Timoshenko elements,
  consistent mass with rotary inertia, or Hermite Euler-Bernoulli elements
  (``rail.theory``); 20 elements per bay by default, a node on every sleeper
  (`elements`, `model`).
* Supports: pad spring and dashpot, rigid sleeper mass, ballast spring and
  dashpot at every sleeper; ``viscous`` damping only (exact dashpots; the
  rail's loss factor gives stiffness-proportional damping).
* Ends: graded Rayleigh-damping layers; the model follows the wheels bay by
  bay, so its length does not grow with the distance rolled.
* Wheels: rigid masses at constant speed; the contact force is distributed
  by the element's shape functions, and the rail displacement under the
  wheel is read by the same functions plus the clamped-element flexibility
  (the shear kink a cubic cannot represent).
* Contact: linear spring ``k_H`` (`LinearLaw`) or Hertz ``C_H delta^1.5``
  (`HertzLaw`) with the same tangent stiffness at the static load (`contact`).
* Time stepping: Newmark average acceleration; the effective matrix is
  factorised once per time step size (banded Cholesky); the contact forces
  are solved implicitly each step against precomputed local responses
  (`simulation`, `stepping`, `influence`, `timegrid`, `guards`).
* Start: static deflection convected at the wheel speed; a coarse-step
  lead-in lets the lightly damped low-frequency transient decay, then a
  fine-step lead-in and the analysis window ``t >= 0``.

Quick start
-----------
>>> import fourail
>>> from fourail.roughness import Harmonic
>>> from fourail.timedomain import simulate
>>> track = fourail.paper_track(damping="viscous")
>>> res = simulate(track, fourail.paper_wheel(position=0.0), 40.0)  # doctest: +SKIP
>>> [c.amplitude_n for c in res.harmonics(40.0 / 0.6, 8)[0]]  # doctest: +SKIP
>>> rough = Harmonic(amplitude=10e-6, wavelength=40.0 / 500.0)  # 500 Hz at 40 m/s
>>> res = simulate(track, fourail.paper_wheel(), 40.0, roughness=rough, contact="hertz")  # doctest: +SKIP

Conventions: SI units; rail displacement and contact force positive
downwards (force compressive), wheel displacement positive upwards,
roughness positive upwards; ``t = 0`` when wheel ``l`` is at its
``position``; harmonics ``P(t) = sum P~ exp(i omega t)`` over ``+-omega``,
single-sided amplitude ``2 |P~|``.
"""

from .contact import HertzLaw, LinearLaw
from .history import ForceComponent, TimeDomainResult
from .model import AbsorbingLayer, TrackModel
from .settings import SimulationError, TimeDomainSettings
from .simulation import simulate
from .timegrid import roughness_period

__all__ = [
    "AbsorbingLayer",
    "ForceComponent",
    "HertzLaw",
    "LinearLaw",
    "SimulationError",
    "TimeDomainResult",
    "TimeDomainSettings",
    "TrackModel",
    "roughness_period",
    "simulate",
]
