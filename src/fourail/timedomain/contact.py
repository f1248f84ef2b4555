"""Wheel/rail contact laws: linear spring and nonlinear Hertz with loss of contact.

The compression (approach) of wheel ``l`` is ``delta = z(x_l) - w_R(x_l) -
w_W``: roughness ``z`` positive upwards, rail displacement at the contact
``w_R`` positive downwards, wheel displacement ``w_W`` positive upwards, from
the position in which the undeformed wheel touches the undeformed smooth
rail. The compressive force ``P`` [N] is ``k_H delta`` for the linear spring
(paper Eq. 2, ``w_R + w_W + delta_0 + (P - W)/k_H = z`` with ``delta_0 = W /
k_H``) and ``C_H max(delta, 0)^(3/2)`` for Hertz contact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError

from ..validation import check_positive

__all__ = ["CONTACT_LAWS", "LinearLaw", "HertzLaw", "make_contact"]

CONTACT_LAWS = ("linear", "hertz")


@dataclass(frozen=True)
class LinearLaw:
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
        """Compressive contact force ``k_H delta`` [N] (tensile, negative, for ``delta < 0``).

        Parameters
        ----------
        delta : numpy.ndarray
            Compression (approach) [m], positive pressing wheel and rail together.

        Returns
        -------
        numpy.ndarray
        """
        return self.stiffness * np.asarray(delta)

    def static_compression(self, load: float) -> float:
        """Compression ``W / k_H`` [m] under a static load.

        Parameters
        ----------
        load : float
            ``W`` [N].

        Returns
        -------
        float
        """
        return load / self.stiffness

    def solve(self, e: float, flexibility: float) -> float:
        """Force ``P`` [N] with ``P = k_H (e - flexibility P)`` (tensile, negative, when ``e < 0``).

        Parameters
        ----------
        e : float
            Compression [m] the contact would have at ``P = 0``.
        flexibility : float
            Displacement [m/N] of the contact point pair per unit force (rail,
            element bubble and wheel in series), >= 0.

        Returns
        -------
        float
        """
        return e / (1.0 / self.stiffness + flexibility)

    def stored_energy(self, force: float) -> float:
        """Strain energy [J] ``P^2 / (2 k_H)`` of the contact spring.

        Parameters
        ----------
        force : float
            Contact force ``P`` [N].

        Returns
        -------
        float
        """
        return 0.5 * force * force / self.stiffness


@dataclass(frozen=True)
class HertzLaw:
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
    def from_linearised(cls, stiffness: float, load: float) -> "HertzLaw":
        """Hertz law whose tangent stiffness at `load` is `stiffness`: ``C_H = (2 k_H / 3)^(3/2) / sqrt(W)``.

        Parameters
        ----------
        stiffness : float
            Linearised contact stiffness ``k_H`` [N/m], > 0.
        load : float
            Static load ``W`` [N], > 0.

        Returns
        -------
        HertzLaw
        """
        check_positive("contact_stiffness", stiffness, "N/m")
        check_positive("static_load", load, "N")
        return cls((2.0 * stiffness / 3.0) ** 1.5 / math.sqrt(load))

    def force(self, delta: np.ndarray) -> np.ndarray:
        """Contact force ``C_H max(delta, 0)^1.5`` [N] (zero when ``delta <= 0``: loss of contact).

        Parameters
        ----------
        delta : As `LinearLaw.force`.

        Returns
        -------
        numpy.ndarray
        """
        d = np.maximum(np.asarray(delta, dtype=float), 0.0)
        return self.coefficient * d**1.5

    def static_compression(self, load: float) -> float:
        """Compression ``(W / C_H)^(2/3)`` [m] under a static load.

        Parameters
        ----------
        load : As `LinearLaw.static_compression`.

        Returns
        -------
        float
        """
        return (load / self.coefficient) ** (2.0 / 3.0)

    def solve(self, e: float, flexibility: float) -> float:
        """Force ``P`` [N], >= 0, with ``P = C_H max(e - flexibility P, 0)^(3/2)``.

        ``phi(d) = d + f C_H d^1.5 - e`` is increasing and convex for ``d >= 0``, so
        Newton's method from ``d = e`` converges monotonically; ``e <= 0`` is loss
        of contact.

        Parameters
        ----------
        e, flexibility : As `LinearLaw.solve`.

        Returns
        -------
        float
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

    def stored_energy(self, force: float) -> float:
        """Strain energy [J] ``0.4 C_H delta^2.5`` of the Hertz contact.

        Parameters
        ----------
        force : float
            Contact force ``P`` [N]; a negative value counts as 0.

        Returns
        -------
        float
        """
        p = max(force, 0.0)
        return 0.4 * self.coefficient * (p / self.coefficient) ** (5.0 / 3.0)


def make_contact(law: str, stiffness: float, load: float) -> LinearLaw | HertzLaw:
    """The contact law named `law` with a given linearised stiffness.

    Parameters
    ----------
    law : {"linear", "hertz"}
    stiffness : float
        ``k_H`` [N/m] (for Hertz contact the tangent stiffness at `load`).
    load : float
        Static wheel load ``W`` [N].

    Returns
    -------
    LinearLaw or HertzLaw
    """
    if law == "linear":
        return LinearLaw(stiffness)
    if law == "hertz":
        return HertzLaw.from_linearised(stiffness, load)
    raise InputError(f"contact must be one of {', '.join(CONTACT_LAWS)}, got {law!r}")
