"""fourail: steady-state interaction of wheels rolling on a periodically supported rail.

The Fourier-series method: the track is an infinite periodic structure (rail on
discrete pad/sleeper/ballast supports), the roughness is periodic over ``N``
sleeper bays, and every wheel/rail force is a Fourier series whose
coefficients solve ``N`` decoupled linear systems.

Conventions: SI units; time factor ``exp(+i*omega*t)``; rail displacement and
wheel/rail force positive downwards (compressive), roughness positive upwards;
supports at ``x = j*L`` with ``x = 0`` on a sleeper; hysteretic damping
``k(1 + i*eta*sgn(omega))`` by default.
"""

from .damping import Damping
from .track import DiscreteSupport, FunctionSupport, Rail, Spring, TabulatedSupport, Track
from .validation import InputError
from .wheel import TabulatedReceptance, Wheel

__version__ = "0.1.0"

__all__ = [
    "Damping",
    "DiscreteSupport",
    "FunctionSupport",
    "InputError",
    "Rail",
    "Spring",
    "TabulatedReceptance",
    "TabulatedSupport",
    "Track",
    "Wheel",
    "paper_track",
    "paper_wheel",
]


def paper_track(damping: str = "hysteretic") -> Track:
    """The track of the reference paper's Table 1 (with I = 30.55e-6 m^4)."""
    from .config import track_from_preset

    track = track_from_preset("paper")
    return track if damping == "hysteretic" else track.with_damping(damping)


def paper_wheel(position: float = 0.0) -> Wheel:
    """The paper's locomotive wheel: 1350 kg, 100 kN, k_H = 1.4e9 N/m."""
    from .config import wheel_from_preset

    return wheel_from_preset("paper", position=position)
