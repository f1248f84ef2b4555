"""Components of the wheel/track system: damping, rail, supports, track, wheel, Hertz contact, presets.

Frozen, keyword-only dataclasses with SI units (see each class's attributes):
`Rail` (Timoshenko or Euler-Bernoulli beam), `Spring`, `DiscreteSupport`
(pad, sleeper, ballast), `TabulatedSupport` and `FunctionSupport` (a
support's dynamic stiffness given as data or a function), `Track`, `Wheel`
(rigid mass or `TabulatedReceptance`) and `Damping` (the loss-factor
convention). `hertz_stiffness` and friends give the linearised contact
stiffness; `paper_track`, `paper_wheel` and `paper_locomotive` the reference
paper's components.
"""

from .damping import DAMPING_KINDS, Damping
from .hertz import contact_semi_axes, effective_modulus, hertz_constant, hertz_contact, hertz_stiffness
from .presets import (
    available_presets,
    load_preset,
    paper_locomotive,
    paper_track,
    paper_wheel,
    track_from_mapping,
    track_from_preset,
    wheel_from_preset,
)
from .track import DiscreteSupport, FunctionSupport, Rail, Spring, Support, TabulatedSupport, Track
from .wheel import TabulatedReceptance, Wheel

__all__ = [
    "DAMPING_KINDS",
    "Damping",
    "Rail",
    "Spring",
    "DiscreteSupport",
    "TabulatedSupport",
    "FunctionSupport",
    "Support",
    "Track",
    "Wheel",
    "TabulatedReceptance",
    "effective_modulus",
    "hertz_contact",
    "hertz_constant",
    "hertz_stiffness",
    "contact_semi_axes",
    "available_presets",
    "load_preset",
    "track_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "paper_track",
    "paper_wheel",
    "paper_locomotive",
]
