"""Damping conventions: how a loss factor turns a real stiffness into a complex one.

With the time factor :math:`e^{+i\\omega t}` a spring of real stiffness ``k``
and loss factor ``eta`` has the complex dynamic stiffness ``k *
factor(eta, omega)`` with

``hysteretic`` (default)
    ``1 + i*eta*sgn(omega)``: the one kind whose responses at ``+omega`` and
    ``-omega`` are complex conjugates (real time responses); the static
    stiffness is real (``sgn 0 = 0``).
``constant``
    ``1 + i*eta`` at every ``omega``, negative and zero included (responses
    at ``-omega`` are not the conjugates of those at ``+omega``).
``viscous``
    ``1 + i*eta*omega/omega_ref``: a dashpot ``eta*k/omega_ref`` [N s/m]
    beside the spring, equal to the hysteretic value at ``omega_ref`` and
    exact in a time-domain model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

__all__ = ["Damping", "DAMPING_KINDS"]

DAMPING_KINDS = ("hysteretic", "constant", "viscous")


@dataclass(frozen=True, kw_only=True)
class Damping:
    """Convention by which loss factors enter the complex stiffnesses.

    Attributes
    ----------
    kind : {"hysteretic", "constant", "viscous"}
        See the module documentation.
    reference_frequency : float
        ``f_ref`` [Hz] at which a ``viscous`` element has the loss factor it is
        given (``omega_ref = 2*pi*f_ref``); unused by the other kinds.
    """

    kind: Literal["hysteretic", "constant", "viscous"] = "hysteretic"
    reference_frequency: float = 1000.0

    def __post_init__(self) -> None:
        if self.kind not in DAMPING_KINDS:
            raise InputError(
                f"track.damping: unknown kind {self.kind!r}; accepted: {', '.join(DAMPING_KINDS)}"
            )
        f = self.reference_frequency
        if not (isinstance(f, (int, float)) and math.isfinite(f) and f > 0):
            raise InputError(
                f"track.damping_reference_frequency must be a finite number > 0 Hz, got {f!r}"
            )

    @property
    def reference_omega(self) -> float:
        """Reference radian frequency ``omega_ref`` [rad/s] of the viscous kind."""
        return 2.0 * math.pi * self.reference_frequency

    def factor(self, loss_factor: float, omega: ArrayLike) -> np.ndarray:
        """Complex factor multiplying a real stiffness (``1 + i*eta*sgn(omega)`` for the default kind).

        Parameters
        ----------
        loss_factor : float
            Loss factor ``eta`` [-], ``>= 0``.
        omega : array_like
            Radian frequency [rad/s], any sign (complex only for ``constant`` and
            ``viscous``, which are analytic in omega).

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega)
        if self.kind == "hysteretic":
            return 1.0 + 1j * loss_factor * np.sign(np.real(omega))
        if self.kind == "constant":
            return np.full(np.shape(omega), 1.0 + 1j * loss_factor, dtype=complex)
        return 1.0 + 1j * loss_factor * omega / self.reference_omega

    def dashpot(self, stiffness: float, loss_factor: float) -> float:
        """Viscous dashpot coefficient ``c = eta*k/omega_ref`` [N s/m] (the ``viscous`` kind only, else `InputError`).

        Parameters
        ----------
        stiffness : float
            Real stiffness ``k`` [N/m].
        loss_factor : float
            Loss factor ``eta`` [-] at the reference frequency.

        Returns
        -------
        float
        """
        if self.kind != "viscous":
            raise InputError(
                f"damping.kind is {self.kind!r}: only 'viscous' damping maps exactly to dashpots"
            )
        return loss_factor * stiffness / self.reference_omega
