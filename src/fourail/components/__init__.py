"""Components of the wheel/track system: damping, rail, supports, track, wheel, Hertz contact, presets.

Frozen, keyword-only dataclasses in SI units: `Rail` (Timoshenko or
Euler-Bernoulli beam), `Spring`, `DiscreteSupport` (pad, sleeper, ballast),
`TabulatedSupport` and `FunctionSupport` (a support's dynamic stiffness as
data or a function), `Track`, `SupercellTrack` (a `Supercell` of bays with their own
supports and `RailDamper` s), `Wheel` (rigid mass with its `WheelMode` s, or `TabulatedReceptance`)
and `Damping` (the loss-factor convention); `hertz_stiffness` and friends
give the linearised contact stiffness, `paper_track`, `paper_wheel` and
`paper_locomotive` the reference paper's components.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "DAMPING_KINDS": "damping",
    "Damping": "damping",
    "contact_semi_axes": "hertz",
    "effective_modulus": "hertz",
    "hertz_constant": "hertz",
    "hertz_contact": "hertz",
    "hertz_stiffness": "hertz",
    "available_presets": "presets",
    "load_preset": "presets",
    "paper_locomotive": "presets",
    "paper_track": "presets",
    "paper_wheel": "presets",
    "track_from_mapping": "presets",
    "track_from_preset": "presets",
    "wheel_from_preset": "presets",
    "RailDamper": "supercell",
    "Supercell": "supercell",
    "SupercellTrack": "supercell",
    "DiscreteSupport": "track",
    "FunctionSupport": "track",
    "Rail": "track",
    "Spring": "track",
    "Support": "track",
    "TabulatedSupport": "track",
    "Track": "track",
    "TabulatedReceptance": "wheel",
    "WheelMode": "wheel",
    "Wheel": "wheel",
}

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
    "Supercell",
    "SupercellTrack",
    "RailDamper",
    "Wheel",
    "TabulatedReceptance",
    "WheelMode",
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


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
