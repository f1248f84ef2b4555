"""Wheel/rail contact laws: linear spring and nonlinear Hertz with loss of contact.

Sign conventions
----------------
The contact compression (approach) of wheel ``l`` is

``delta = z(x_l) - w_R(x_l) - w_W``

with the roughness ``z`` [m] positive upwards, the rail displacement at the
contact point ``w_R`` [m] positive downwards and the wheel displacement
``w_W`` [m] positive upwards, measured from the position in which the
undeformed wheel touches the undeformed, smooth rail. The compressive
contact force ``P`` [N] (positive pushing the rail down and the wheel up)
is ``P = k_H delta`` for the linear spring, which is paper Eq. (2)
``w_R + w_W + delta_0 + (P - W)/k_H = z`` with ``delta_0 = W / k_H``, and
``P = C_H max(delta, 0)^(3/2)`` for Hertz contact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..validation import InputError, check_positive

__all__ = ["CONTACT_LAWS", "LinearContact", "HertzContact", "make_contact"]

CONTACT_LAWS = ("linear", "hertz")


@dataclass(frozen=True)
class LinearContact:
    """Linear contact spring ``P = k_H delta`` (tension allowed: the wheel never leaves the rail).

    Attributes
    ----------
    stiffness : float
        ``k_H`` [N/m].
    """

    stiffness: float

    def __post_init__(self) -> None:
        check_positive("contact_stiffness", self.stiffness, "N/m")

    def force(self, delta: np.ndarray) -> np.ndarray:
        """Contact force [N] at compression `delta` [m]."""
        return self.stiffness * np.asarray(delta)

    def static_compression(self, load: float) -> float:
        """Compression ``delta_0 = W / k_H`` [m] under the static load `load` [N]."""
        return load / self.stiffness

    def solve(self, e: float, flexibility: float) -> float:
        """Force ``P`` [N] with ``P = F(e - flexibility P)``.

        `e` [m] is the compression the contact would have at ``P = 0``,
        `flexibility` [m/N] the displacement of the contact point pair per
        unit force (rail, element bubble and wheel in series).
        """
        return e / (1.0 / self.stiffness + flexibility)


@dataclass(frozen=True)
class HertzContact:
    """Nonlinear Hertz contact ``P = C_H delta^(3/2)`` for ``delta > 0``, else 0.

    Attributes
    ----------
    coefficient : float
        ``C_H`` [N/m^1.5].
    """

    coefficient: float

    def __post_init__(self) -> None:
        check_positive("hertz coefficient", self.coefficient, "N/m^1.5")

    @classmethod
    def from_linearised(cls, stiffness: float, load: float) -> "HertzContact":
        """Hertz law whose tangent stiffness at `load` [N] equals `stiffness` [N/m].

        ``k_H = dP/d delta = 1.5 C_H^(2/3) W^(1/3)``, i.e.
        ``C_H = (2 k_H / 3)^(3/2) / sqrt(W)``.
        """
        check_positive("contact_stiffness", stiffness, "N/m")
        check_positive("static_load", load, "N")
        return cls((2.0 * stiffness / 3.0) ** 1.5 / math.sqrt(load))

    def force(self, delta: np.ndarray) -> np.ndarray:
        """Contact force [N] at compression `delta` [m] (zero when ``delta <= 0``)."""
        d = np.maximum(np.asarray(delta, dtype=float), 0.0)
        return self.coefficient * d**1.5

    def static_compression(self, load: float) -> float:
        """Compression ``(W / C_H)^(2/3)`` [m] under the static load `load` [N]."""
        return (load / self.coefficient) ** (2.0 / 3.0)

    def solve(self, e: float, flexibility: float) -> float:
        """Force ``P`` [N] with ``P = C_H max(e - flexibility P, 0)^(3/2)``.

        Solved for the compression ``d``: ``phi(d) = d + f C_H d^1.5 - e = 0``
        is increasing and convex on ``d >= 0``, so Newton's method started at
        ``d = e`` (where ``phi >= 0``) converges monotonically from above.
        ``e <= 0`` means loss of contact: ``P = 0``.
        """
        if e <= 0.0:
            return 0.0
        c = self.coefficient
        fc = flexibility * c
        d = e
        for _ in range(60):
            s = math.sqrt(d)
            phi = d + fc * d * s - e
            dphi = 1.0 + 1.5 * fc * s
            step = phi / dphi
            d -= step
            if d <= 0.0:  # cannot happen for exact arithmetic; guard round-off
                d = 0.0
                break
            if abs(step) <= 1e-15 * e:
                break
        return c * d**1.5


def make_contact(law: str, stiffness: float, load: float) -> LinearContact | HertzContact:
    """Contact law ``law`` ('linear' or 'hertz') with linearised stiffness `stiffness` [N/m] at `load` [N]."""
    if law == "linear":
        return LinearContact(stiffness)
    if law == "hertz":
        return HertzContact.from_linearised(stiffness, load)
    raise InputError(f"contact must be one of {', '.join(CONTACT_LAWS)}, got {law!r}")
