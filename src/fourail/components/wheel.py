"""Wheels: rigid unsprung masses (or tabulated receptance) with a linear contact spring.

Wheel displacement positive *upwards* (paper Eq. 1c), wheel/rail force ``P``
positive when compressive. The wheel receptance ``g(omega)`` is the upward
wheel displacement per unit compressive contact force (time factor
:math:`e^{+i\\omega t}`); a rigid mass has ``g = -1/(m*omega^2)`` (paper Eq.
11), undefined at ``omega = 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

from ..validation import check_finite, check_finite_array, check_positive

__all__ = ["Wheel", "TabulatedReceptance"]


@dataclass(frozen=True, kw_only=True)
class TabulatedReceptance:
    """Wheel receptance from a table of complex values against frequency (e.g. an FE model).

    Interpolated linearly in real and imaginary parts, conjugate at negative
    frequency; frequencies outside the table are an error.

    Attributes
    ----------
    frequency : tuple of float
        Frequencies [Hz], strictly increasing, > 0.
    receptance : tuple of complex
        Upward wheel displacement per unit compressive force [m/N].
    """

    frequency: tuple
    receptance: tuple

    def __post_init__(self) -> None:
        f = check_finite_array("wheel.receptance.frequency", self.frequency)
        g = np.asarray(self.receptance, dtype=complex)
        if f.ndim != 1 or f.size < 2 or g.shape != f.shape:
            raise InputError("wheel receptance table: frequency and receptance must be 1-D of equal length >= 2")
        if f[0] <= 0 or np.any(np.diff(f) <= 0):
            raise InputError("wheel receptance table: frequency must be > 0 Hz and strictly increasing")
        if not np.all(np.isfinite(g)):
            raise InputError("wheel receptance table: receptance values must be finite")
        object.__setattr__(self, "frequency", tuple(float(v) for v in f))
        object.__setattr__(self, "receptance", tuple(complex(v) for v in g))

    def __call__(self, omega: ArrayLike) -> np.ndarray:
        omega = np.asarray(omega, dtype=float)
        f = np.abs(omega) / (2 * math.pi)
        tf = np.asarray(self.frequency)
        if np.any((f < tf[0]) | (f > tf[-1])):
            raise InputError(
                f"wheel receptance table covers {tf[0]:g}-{tf[-1]:g} Hz; "
                f"frequencies {f.min():g}-{f.max():g} Hz were asked for"
            )
        tg = np.asarray(self.receptance)
        g = np.interp(f, tf, tg.real) + 1j * np.interp(f, tf, tg.imag)
        return np.where(omega < 0, np.conj(g), g)


@dataclass(frozen=True, kw_only=True)
class Wheel:
    """One wheel rolling on the rail.

    Attributes
    ----------
    position : float
        Initial position ``a_l`` [m]: the wheel is at ``x = a_l + c*t``.
    mass : float
        Unsprung mass per wheel ``m_W`` [kg] (rigid body, Eq. 11).
    static_load : float
        Static wheel load ``W`` [N] (half the axle load), > 0.
    contact_stiffness : float
        Linearised contact stiffness ``k_H`` [N/m].
    receptance : TabulatedReceptance or None
        If given, replaces the rigid-mass receptance.
    """

    position: float = 0.0
    mass: float = 1350.0
    static_load: float = 100e3
    contact_stiffness: float = 1.4e9
    receptance: TabulatedReceptance | None = field(default=None)

    def __post_init__(self) -> None:
        check_finite("wheel.position", self.position)
        check_positive("wheel.mass", self.mass, "kg")
        check_positive("wheel.static_load", self.static_load, "N")
        check_positive("wheel.contact_stiffness", self.contact_stiffness, "N/m")

    def wheel_receptance(self, omega: ArrayLike) -> np.ndarray:
        """Wheel receptance ``g(omega)`` [m/N], complex: upward wheel displacement per compressive force.

        Parameters
        ----------
        omega : array_like
            Radian frequency [rad/s], != 0 (the rigid wheel's ``-1/(m omega^2)`` is
            infinite at 0).

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega, dtype=float)
        if self.receptance is not None:
            return self.receptance(omega)
        with np.errstate(divide="ignore"):
            return -1.0 / (self.mass * omega.astype(complex) ** 2)

    def contact_receptance(self) -> float:
        """Receptance of the contact spring ``1/k_H`` [m/N]."""
        return 1.0 / self.contact_stiffness
