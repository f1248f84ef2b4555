"""Wheels: rigid unsprung masses (with their modes, or a tabulated receptance) with a linear contact spring.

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

__all__ = ["Wheel", "TabulatedReceptance", "WheelMode"]


@dataclass(frozen=True, kw_only=True)
class WheelMode:
    """One mode of the wheel seen at the contact point in the vertical direction.

    Its receptance is ``1 / (m_r [omega_r^2 (1 + i eta_r sgn omega) - omega^2])`` (upward displacement per
    compressive force [m/N]): a mass-normalised mode whose shape is 1/sqrt(m_r) at the contact point,
    hysteretic modal damping (real time responses, like the track's default).

    Attributes
    ----------
    frequency : float
        Natural frequency ``f_r`` [Hz] of the free wheel(set), 1 Hz .. 50 kHz.
    modal_mass : float
        Modal mass at the contact point ``m_r`` [kg] (the inverse of the modal residue), 1e-3 .. 1e7.
    loss_factor : float
        Modal loss factor ``eta_r`` [-], 0 .. 1 (for a wheel 1e-4 .. 1e-2; twice the damping ratio).
    """

    frequency: float
    modal_mass: float
    loss_factor: float = 1e-4

    def __post_init__(self) -> None:
        from ..validation import check_range

        check_range("wheels.modes.frequency", self.frequency, 1.0, 5e4, "Hz")
        check_range("wheels.modes.modal_mass", self.modal_mass, 1e-3, 1e7, "kg")
        check_range("wheels.modes.loss_factor", self.loss_factor, 0.0, 1.0)

    def receptance(self, omega: ArrayLike) -> np.ndarray:
        """The mode's receptance [m/N] at `omega` [rad/s] (any sign).

        Parameters
        ----------
        omega : array_like

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega, dtype=float)
        wr2 = (2.0 * math.pi * self.frequency) ** 2
        return 1.0 / (self.modal_mass * (wr2 * (1.0 + 1j * self.loss_factor * np.sign(omega)) - omega**2))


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
    modes : tuple of WheelMode
        The wheel's flexible modes at the contact point, added to the rigid mass: ``g = -1/(m omega^2) + sum_r
        1/(m_r [omega_r^2 (1 + i eta_r sgn omega) - omega^2])`` (not with `receptance`).
    """

    position: float = 0.0
    mass: float = 1350.0
    static_load: float = 100e3
    contact_stiffness: float = 1.4e9
    receptance: TabulatedReceptance | None = field(default=None)
    modes: tuple = ()

    def __post_init__(self) -> None:
        check_finite("wheel.position", self.position)
        check_positive("wheel.mass", self.mass, "kg")
        check_positive("wheel.static_load", self.static_load, "N")
        check_positive("wheel.contact_stiffness", self.contact_stiffness, "N/m")
        modes = tuple(self.modes)
        if not all(isinstance(m, WheelMode) for m in modes):
            raise InputError("wheel.modes must be WheelMode objects (frequency, modal_mass, loss_factor)")
        if modes and self.receptance is not None:
            raise InputError("wheel: give either a tabulated receptance or modes, not both")
        object.__setattr__(self, "modes", modes)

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
            g = -1.0 / (self.mass * omega.astype(complex) ** 2)
        for mode in self.modes:
            g = g + mode.receptance(omega)
        return g

    def contact_receptance(self) -> float:
        """Receptance of the contact spring ``1/k_H`` [m/N]."""
        return 1.0 / self.contact_stiffness
