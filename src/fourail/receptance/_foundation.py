"""Foundation models of the Winkler closed forms of `fourail.receptance.continuous` (which exports the public ones)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import Polynomial
from numpy.typing import ArrayLike

from ..components.damping import Damping
from ..components.track import DiscreteSupport, Track
from ..errors import InputError
from ..validation import check_positive

__all__ = ["RationalFoundation", "track_foundation", "loss_polynomial"]


# ---------------------------------------------------------------------------
# foundation models
# ---------------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class RationalFoundation:
    """Foundation stiffness per length as a ratio of polynomials in ``omega``.

    ``k_f(omega) = sum_i numerator[i] omega^i / sum_i denominator[i] omega^i``
    [N/m^2], ``omega`` in rad/s; calling it evaluates ``k_f``.

    Attributes
    ----------
    numerator : tuple of complex
        Coefficients in increasing powers of ``omega`` [N/m^2 (s/rad)^i].
    denominator : tuple of complex
        Coefficients in increasing powers of ``omega`` [(s/rad)^i]; default 1.
    static_stiffness : float
        Real static stiffness per length ``k_f(0)`` used for the critical
        speed [N/m^2]; default ``Re(numerator[0]/denominator[0])``.
    """

    numerator: tuple
    denominator: tuple = (1.0,)
    static_stiffness: float | None = None

    def __post_init__(self) -> None:
        num = np.asarray(self.numerator, dtype=complex)
        den = np.asarray(self.denominator, dtype=complex)
        if num.ndim != 1 or den.ndim != 1 or num.size == 0 or den.size == 0:
            raise InputError("foundation.numerator and foundation.denominator must be non-empty 1-D")
        if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
            raise InputError("foundation coefficients must be finite")
        if den[0] == 0:
            raise InputError("foundation.denominator[0] must be non-zero (finite static stiffness)")
        object.__setattr__(self, "numerator", tuple(complex(v) for v in num))
        object.__setattr__(self, "denominator", tuple(complex(v) for v in den))
        k0 = (num[0] / den[0]).real if self.static_stiffness is None else self.static_stiffness
        k0 = check_positive("foundation.static_stiffness", k0, "N/m^2")
        object.__setattr__(self, "static_stiffness", k0)

    def __call__(self, omega: ArrayLike) -> np.ndarray:
        """Complex ``k_f(omega)`` [N/m^2] at radian frequencies ``omega`` [rad/s] (complex allowed)."""
        omega = np.asarray(omega)
        return Polynomial(self.numerator)(omega) / Polynomial(self.denominator)(omega)

    def polynomials(self) -> tuple[Polynomial, Polynomial]:
        """``(numerator, denominator)`` as :class:`numpy.polynomial.Polynomial` in ``omega``."""
        return Polynomial(self.numerator), Polynomial(self.denominator)


def loss_polynomial(damping: Damping, loss_factor: float) -> Polynomial:
    """``damping.factor(loss_factor, omega)`` as a polynomial in omega [rad/s]; `InputError` for the other kinds."""
    if damping.kind == "constant":
        return Polynomial([1.0 + 1j * loss_factor])
    if damping.kind == "viscous":
        return Polynomial([1.0, 1j * loss_factor / damping.reference_omega])
    raise InputError(
        f"damping.kind must be 'constant' or 'viscous' for a moving load on a Winkler beam, got {damping.kind!r}: "
        "its loss factors are not a polynomial in omega (hysteretic: sgn omega; causal: Maxwell arms), so the "
        "residue method does not apply"
    )


def track_foundation(track: Track) -> RationalFoundation:
    """Continuous foundation ``k_f = k_s / L`` of a discretely supported track.

    Parameters
    ----------
    track : Track
        A track with a :class:`~fourail.components.track.DiscreteSupport` (pad,
        sleeper mass, ballast) and ``constant`` or ``viscous`` damping (else
        `InputError`; with hysteretic damping use ``lambda w:
        track.support_stiffness(w) / track.sleeper_spacing`` and
        :func:`winkler_stationary_receptance`).

    Returns
    -------
    RationalFoundation
        ``k_f(omega) = k_P (k_B - m_S omega^2) / (L (k_P + k_B - m_S omega^2))``
        with complex ``k_P``, ``k_B`` [N/m].
    """
    sup = track.support
    if not isinstance(sup, DiscreteSupport):
        raise InputError("track_foundation needs a DiscreteSupport (pad, sleeper mass, ballast)")
    kp = sup.pad.stiffness * loss_polynomial(track.damping, sup.pad.loss_factor)
    kb = sup.ballast.stiffness * loss_polynomial(track.damping, sup.ballast.loss_factor)
    kb = kb - Polynomial([0.0, 0.0, sup.sleeper_mass])
    num = kp * kb
    den = (kp + kb) * track.sleeper_spacing
    k0 = sup.pad.stiffness * sup.ballast.stiffness / (sup.pad.stiffness + sup.ballast.stiffness)
    return RationalFoundation(
        numerator=tuple(num.coef),
        denominator=tuple(den.coef),
        static_stiffness=k0 / track.sleeper_spacing,
    )
