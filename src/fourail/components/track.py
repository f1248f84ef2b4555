"""Track components: rail, discrete supports, and the periodic track.

SI units, ``omega`` in rad/s unless a name says Hz, time factor
:math:`e^{+i\\omega t}`. Rail displacement ``w`` positive downwards; the rail
is an infinite Timoshenko (or Euler-Bernoulli) beam on supports at ``x =
j*L``, ``x = 0`` on a sleeper, each acting on the rail with the force
``-k_s(omega) * w(jL)`` (``k_s`` the complex dynamic stiffness of the support
seen from the rail). Loss factors enter through
:class:`fourail.components.damping.Damping`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Literal, Union

import numpy as np
from numpy.typing import ArrayLike

from .damping import Damping
from ..errors import InputError
from ..validation import check_finite_array, check_range

__all__ = [
    "Rail",
    "Spring",
    "DiscreteSupport",
    "TabulatedSupport",
    "FunctionSupport",
    "Support",
    "Track",
    "RAIL_RANGES",
    "SPRING_STIFFNESS_RANGE",
    "SPRING_LOSS_FACTOR_RANGE",
    "SLEEPER_MASS_RANGE",
    "SLEEPER_SPACING_RANGE",
]

BEAM_THEORIES = ("timoshenko", "euler-bernoulli")

#: Accepted ranges ``(low, high, unit)`` of the rail's properties: every railway rail (UIC60: 7850 kg/m^3,
#: 2.1e11 and 0.81e11 N/m^2, 7.69e-3 m^2, 30.55e-6 m^4, kappa 0.4, eta 0.01) lies well inside them; beyond
#: them the beam is not a rail and the solution loses its digits (a critical speed of 0 m/s, overflow).
RAIL_RANGES = {
    "density": (1e3, 2e4, "kg/m^3"),
    "youngs_modulus": (1e9, 1e12, "N/m^2"),
    "shear_modulus": (1e8, 1e12, "N/m^2"),
    "loss_factor": (0.0, 1.0, ""),
    "area": (1e-4, 0.1, "m^2"),
    "second_moment": (1e-8, 1e-3, "m^4"),
    "shear_coefficient": (0.01, 1.0, ""),
}
#: Accepted stiffness of a rail pad or ballast spring per support [N/m] (soft baseplates 1e7, stiff pads 3e9,
#: ballast 1e7-2e8; a support spacing shrunk to 0.04 m with its stiffness per length kept stays above 1e5).
SPRING_STIFFNESS_RANGE = (1e3, 1e11)  # down to a hanging (voided) sleeper's ballast
#: Accepted loss factor of a rail pad or ballast (measured up to about 2 for ballast).
SPRING_LOSS_FACTOR_RANGE = (0.0, 2.0)
#: Accepted (half-)sleeper mass [kg] and support spacing [m] (down to 1 mm: the continuous-support limit).
SLEEPER_MASS_RANGE = (1.0, 1e4)
SLEEPER_SPACING_RANGE = (1e-3, 5.0)


@dataclass(frozen=True, kw_only=True)
class Rail:
    """A uniform rail beam (Timoshenko by default).

    Every property must lie in its range of `RAIL_RANGES` (`InputError` naming it otherwise).

    Attributes
    ----------
    density : float
        Mass density ``rho`` [kg/m^3].
    youngs_modulus : float
        Young's modulus ``E`` [N/m^2].
    shear_modulus : float
        Shear modulus ``G`` [N/m^2].
    loss_factor : float
        Material loss factor ``eta_R`` [-]; it multiplies both ``E`` and ``G``.
    area : float
        Cross-sectional area ``A`` [m^2].
    second_moment : float
        Second moment of area ``I`` [m^4] about the horizontal axis.
    shear_coefficient : float
        Timoshenko shear coefficient ``kappa`` [-].
    theory : {"timoshenko", "euler-bernoulli"}
        Beam theory. Euler-Bernoulli drops shear deformation and rotary inertia.
    """

    density: float
    youngs_modulus: float
    shear_modulus: float
    loss_factor: float
    area: float
    second_moment: float
    shear_coefficient: float
    theory: Literal["timoshenko", "euler-bernoulli"] = "timoshenko"

    def __post_init__(self) -> None:
        for key, (low, high, unit) in RAIL_RANGES.items():
            check_range(f"rail.{key}", getattr(self, key), low, high, unit)
        if self.theory not in BEAM_THEORIES:
            raise InputError(
                f"rail.theory must be one of {', '.join(BEAM_THEORIES)}, got {self.theory!r}"
            )

    @property
    def mass_per_length(self) -> float:
        """Mass per unit length ``rho*A`` [kg/m]."""
        return self.density * self.area

    @property
    def bending_stiffness(self) -> float:
        """Real bending stiffness ``E*I`` [N m^2]."""
        return self.youngs_modulus * self.second_moment

    @property
    def shear_stiffness(self) -> float:
        """Real shear stiffness ``kappa*A*G`` [N]."""
        return self.shear_coefficient * self.area * self.shear_modulus


@dataclass(frozen=True, kw_only=True)
class Spring:
    """A spring with a loss factor (rail pad or ballast).

    Attributes
    ----------
    stiffness : float
        Real (storage) stiffness ``k`` [N/m], in `SPRING_STIFFNESS_RANGE`.
    loss_factor : float
        Loss factor ``eta`` [-], in `SPRING_LOSS_FACTOR_RANGE`.
    """

    stiffness: float
    loss_factor: float = 0.0

    def __post_init__(self) -> None:
        check_range("stiffness", self.stiffness, *SPRING_STIFFNESS_RANGE, "N/m")
        check_range("loss_factor", self.loss_factor, *SPRING_LOSS_FACTOR_RANGE)

    def dynamic(self, omega: ArrayLike, damping: Damping) -> np.ndarray:
        """Complex stiffness ``k * factor(eta, omega)`` [N/m], the shape of `omega`.

        Parameters
        ----------
        omega : array_like
            Radian frequency [rad/s], any sign.
        damping : Damping
            Loss-factor convention.

        Returns
        -------
        numpy.ndarray
        """
        return self.stiffness * damping.factor(self.loss_factor, omega)


@dataclass(frozen=True, kw_only=True)
class DiscreteSupport:
    """Rail pad, rigid sleeper mass and ballast spring in series.

    Attributes
    ----------
    pad : Spring
        Rail pad (between rail and sleeper).
    sleeper_mass : float
        Mass of the (half-)sleeper ``m_S`` [kg], in `SLEEPER_MASS_RANGE`.
    ballast : Spring
        Ballast (between sleeper and ground).
    """

    pad: Spring
    sleeper_mass: float
    ballast: Spring

    def __post_init__(self) -> None:
        check_range("sleeper.mass", self.sleeper_mass, *SLEEPER_MASS_RANGE, "kg")

    def stiffness(self, omega: ArrayLike, damping: Damping) -> np.ndarray:
        """Complex dynamic stiffness ``k_s = k_P (k_B - m_S w^2) / (k_P + k_B - m_S w^2)`` [N/m] seen from the rail.

        Parameters
        ----------
        omega, damping : As `Spring.dynamic`.

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega)
        kp = self.pad.dynamic(omega, damping)
        kb = self.ballast.dynamic(omega, damping) - self.sleeper_mass * omega**2
        return kp * kb / (kp + kb)


@dataclass(frozen=True, kw_only=True)
class TabulatedSupport:
    """Support given as a table of complex dynamic stiffness against frequency.

    Interpolated linearly in real and imaginary parts, the end values held
    outside the table, the conjugate of the value at ``|f|`` at negative
    frequency (real time responses). The table starts at 0 Hz with a real value
    (the static stiffness).

    Attributes
    ----------
    frequency : tuple of float
        Frequencies [Hz], strictly increasing, starting at 0.
    values : tuple of complex
        Complex dynamic stiffness at each frequency [N/m].
    """

    frequency: tuple
    values: tuple

    def __post_init__(self) -> None:
        f = check_finite_array("support.frequency", self.frequency)
        k = np.asarray(self.values, dtype=complex)
        if f.ndim != 1 or f.size < 1 or k.shape != f.shape:
            raise InputError("support.frequency and support.values must be 1-D of equal length")
        if f[0] != 0.0 or np.any(np.diff(f) <= 0):
            raise InputError("support.frequency must start at 0 Hz and increase strictly")
        if not np.all(np.isfinite(k)) or np.any(k.real <= 0):
            raise InputError("support.values must be finite with a real part > 0 N/m")
        if k[0].imag != 0.0:
            raise InputError("support.values at 0 Hz must be real (the static stiffness)")
        object.__setattr__(self, "frequency", tuple(float(v) for v in f))
        object.__setattr__(self, "values", tuple(complex(v) for v in k))

    def stiffness_at(self, omega: ArrayLike) -> np.ndarray:
        """Complex stiffness [N/m] interpolated in the table at ``|omega|``, conjugated for ``omega < 0``.

        Parameters
        ----------
        omega : array_like
            Radian frequency [rad/s], any sign.

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega, dtype=float)
        f = np.abs(omega) / (2 * math.pi)
        tab_f = np.asarray(self.frequency)
        tab_k = np.asarray(self.values)
        k = np.interp(f, tab_f, tab_k.real) + 1j * np.interp(f, tab_f, tab_k.imag)
        return np.where(omega < 0, np.conj(k), k)

    def stiffness(self, omega: ArrayLike, damping: Damping) -> np.ndarray:  # noqa: ARG002
        """Complex stiffness [N/m] from the table (`damping` unused: the convention is in the data).

        Parameters
        ----------
        omega, damping : As `Spring.dynamic`.

        Returns
        -------
        numpy.ndarray
        """
        return self.stiffness_at(omega)


@dataclass(frozen=True, kw_only=True)
class FunctionSupport:
    """Support given by a user function ``k_s(omega)`` [N/m] of radian frequency.

    Attributes
    ----------
    function : callable
        ``omega -> k_s`` [rad/s -> N/m]: takes an array of ``omega`` (any sign)
        and returns the complex dynamic stiffness of the same shape.
    name : str
        A label for printing.
    """

    function: Callable[[np.ndarray], np.ndarray] = field(compare=False)
    name: str = "user function"

    def stiffness(self, omega: ArrayLike, damping: Damping) -> np.ndarray:  # noqa: ARG002
        """Complex stiffness [N/m] from the user function (`damping` unused; non-finite values raise `InputError`).

        Parameters
        ----------
        omega, damping : As `Spring.dynamic`.

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega)
        k = np.asarray(self.function(omega), dtype=complex)
        if k.shape != omega.shape:
            k = np.broadcast_to(k, omega.shape).astype(complex)
        if not np.all(np.isfinite(k)):
            raise InputError(f"support function {self.name!r} returned non-finite stiffness")
        return k


Support = Union[DiscreteSupport, TabulatedSupport, FunctionSupport]


@dataclass(frozen=True, kw_only=True)
class Track:
    """Infinite rail on identical supports at ``x = j*sleeper_spacing``.

    Attributes
    ----------
    rail : Rail
    support : DiscreteSupport, TabulatedSupport or FunctionSupport
    sleeper_spacing : float
        Support spacing ``L`` [m], in `SLEEPER_SPACING_RANGE`.
    damping : Damping
        Convention for all loss factors of this track.
    """

    rail: Rail
    support: Support
    sleeper_spacing: float
    damping: Damping = field(default_factory=Damping)

    def __post_init__(self) -> None:
        check_range("track.sleeper_spacing", self.sleeper_spacing, *SLEEPER_SPACING_RANGE, "m")
        if self.damping.kind == "causal":  # every loss factor held by the ladder, or refused naming its key
            self.damping.ladder(self.rail.loss_factor, "track.rail.loss_factor")
            if isinstance(self.support, DiscreteSupport):
                self.damping.ladder(self.support.pad.loss_factor, "track.pad.loss_factor")
                self.damping.ladder(self.support.ballast.loss_factor, "track.ballast.loss_factor")

    # -- derived quantities ------------------------------------------------
    @property
    def beta0(self) -> float:
        """Lattice wavenumber ``2*pi/L`` [rad/m]."""
        return 2.0 * math.pi / self.sleeper_spacing

    @property
    def period(self) -> float:
        """Length [m] after which the track repeats: ``L``."""
        return self.sleeper_spacing

    def support_stiffness(self, omega: ArrayLike) -> np.ndarray:
        """Complex dynamic stiffness [N/m] of one support, with the track's damping convention.

        Parameters
        ----------
        omega : array_like
            Radian frequency [rad/s], any sign.

        Returns
        -------
        numpy.ndarray
        """
        return self.support.stiffness(omega, self.damping)

    def rail_moduli(self, omega: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Complex bending stiffness ``E I`` [N m^2] and shear stiffness ``kappa A G`` [N] with the rail's loss factor.

        Parameters
        ----------
        omega : array_like
            Radian frequency [rad/s], any sign.

        Returns
        -------
        EI, kGA : numpy.ndarray
        """
        f = self.damping.factor(self.rail.loss_factor, omega)
        return self.rail.bending_stiffness * f, self.rail.shear_stiffness * f

    def with_sleeper_spacing(self, spacing: float) -> "Track":
        """Copy with support spacing `spacing` [m] and the same support per unit length.

        Pad and ballast stiffnesses and the sleeper mass are scaled by ``spacing /
        L``, so ``k_s/L`` and the support mass per length are unchanged: halving the
        spacing repeatedly tends to the continuously supported rail. Only for a
        `DiscreteSupport`.

        Parameters
        ----------
        spacing : float
            New sleeper spacing [m], > 0.

        Returns
        -------
        Track
        """
        check_range("track.sleeper_spacing", spacing, *SLEEPER_SPACING_RANGE, "m")
        sup = self.support
        if not isinstance(sup, DiscreteSupport):
            raise InputError("with_sleeper_spacing needs a discrete (pad, sleeper, ballast) support")
        s = spacing / self.sleeper_spacing
        scaled = DiscreteSupport(
            pad=Spring(stiffness=sup.pad.stiffness * s, loss_factor=sup.pad.loss_factor),
            sleeper_mass=sup.sleeper_mass * s,
            ballast=Spring(stiffness=sup.ballast.stiffness * s, loss_factor=sup.ballast.loss_factor),
        )
        return replace(self, support=scaled, sleeper_spacing=spacing)

    def with_damping(self, kind: str, reference_frequency: float | None = None) -> "Track":
        """Copy of this track with another damping convention.

        Parameters
        ----------
        kind : {"hysteretic", "constant", "viscous", "causal"}
            The convention (see `Damping`; its other fields are the track's own).
        reference_frequency : float, optional
            ``f_ref`` [Hz] of the viscous kind; the track's own by default.

        Returns
        -------
        Track
        """
        ref = self.damping.reference_frequency if reference_frequency is None else reference_frequency
        return replace(self, damping=replace(self.damping, kind=kind, reference_frequency=ref))

    def static_support_stiffness(self) -> float:
        """Real static stiffness of one support [N/m]."""
        return float(np.real(self.support_stiffness(np.array(0.0))))
