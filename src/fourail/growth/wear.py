"""The wear law: depth one wheel removes from the rail head, from its normal force along the track.

Frictional-power (Archard-type) wear, ``dh/dt = k_w tau v_slip`` with ``tau = f_T p`` (full slip) and
``v_slip = xi0 c``: along the patch centre line ``h = k_w xi0 T 3/(4 b)``, ``b ∝ N^(1/3)`` (Hertz), so
``h ∝ N^(2/3)`` for ``T = f_T N``. The tangential force relaxes over ``l`` behind the normal force
(wheels move towards ``+x``): ``T_k = f_T N_k / (1 + i k l)`` for lines ``exp(+i k x)``. No wear where
the contact is lost (``N <= 0``). Forces [N], lengths [m], ``k_w`` [1/Pa]; ``docs/theory.md`` Section 9.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike

from ..components.hertz import contact_semi_axes
from ..roughness.contact_filter import ContactFilter
from ..errors import InputError
from ..validation import check_nonnegative, check_positive

__all__ = ["WearLaw", "DEFAULT_RAIL_RADIUS", "DEFAULT_WHEEL_RADIUS", "DEFAULT_WEAR_COEFFICIENT"]

#: Rolling radius of the paper wheel [m] (the preset's ``[wheel] radius``).
DEFAULT_WHEEL_RADIUS = 0.575
#: Crown radius of the rail head [m] (UIC 60 head, 300 mm).
DEFAULT_RAIL_RADIUS = 0.3
#: Default wear coefficient ``k_w`` [1/Pa]: about 1.3 mm mean depth per million passes of
#: a 100 kN wheel at creepage 0.003 and traction coefficient 0.3.
DEFAULT_WEAR_COEFFICIENT = 1e-13


@lru_cache(maxsize=256)
def _semi_axes(load: float, wheel_radius: float, rail_radius: float) -> tuple[float, float]:
    """Hertz semi-axes ``(a, b)`` [m], cached."""
    a, b = contact_semi_axes(load, wheel_radius, rail_radius)
    return float(a), float(b)


@dataclass(frozen=True, kw_only=True)
class WearLaw:
    """Frictional-power wear of the rail head under a rolling wheel (see the module notes).

    Parameters
    ----------
    wear_coefficient : float
        ``k_w`` [1/Pa], >= 0: depth rate per frictional power per area.
    creepage : float
        Steady longitudinal creepage ``xi0`` [-], >= 0 (traction or braking).
    traction_coefficient : float
        ``f_T`` [-], >= 0: tangential force ``T = f_T N`` (full slip: the friction coefficient).
    relaxation_length : float or None
        ``l`` [m], >= 0, of the non-steady tangential response; None: the Hertz ``a`` at the static load;
        0: steady.
    wheel_radius, rail_radius : float
        Rolling radius of the wheel and crown radius of the rail head [m] (the Hertz patch).
    contact_filter : bool
        Smooth the depth by the patch (the 1-D uniform filter of half-length ``a`` at the static load).
    """

    wear_coefficient: float = DEFAULT_WEAR_COEFFICIENT
    creepage: float = 0.003
    traction_coefficient: float = 0.3
    relaxation_length: float | None = None
    wheel_radius: float = DEFAULT_WHEEL_RADIUS
    rail_radius: float = DEFAULT_RAIL_RADIUS
    contact_filter: bool = True

    def __post_init__(self) -> None:
        check_nonnegative("wear.wear_coefficient", self.wear_coefficient, "1/Pa")
        check_nonnegative("wear.creepage", self.creepage)
        check_nonnegative("wear.traction_coefficient", self.traction_coefficient)
        if self.relaxation_length is not None:
            check_nonnegative("wear.relaxation_length", self.relaxation_length, "m")
        check_positive("wear.wheel_radius", self.wheel_radius, "m")
        check_positive("wear.rail_radius", self.rail_radius, "m")
        if not isinstance(self.contact_filter, bool):
            raise InputError(f"wear.contact_filter must be true or false, got {self.contact_filter!r}")

    @property
    def scale(self) -> float:
        """``k_w f_T xi0`` [1/Pa]; zero when any of the three is zero (no wear)."""
        return self.wear_coefficient * self.traction_coefficient * self.creepage

    def semi_axes(self, load: float) -> tuple[float, float]:
        """Hertz semi-axes ``(a, b)`` [m] along and across the rail.

        Parameters
        ----------
        load : float
            Normal force [N], > 0.

        Returns
        -------
        tuple of float
        """
        return _semi_axes(float(load), float(self.wheel_radius), float(self.rail_radius))

    def relaxation(self, load: float) -> float:
        """The relaxation length ``l`` [m] at a static load: ``relaxation_length``, or the Hertz ``a`` when None.

        Parameters
        ----------
        load : float
            Static wheel load [N].

        Returns
        -------
        float
        """
        return self.semi_axes(load)[0] if self.relaxation_length is None else float(self.relaxation_length)

    def mean_depth(self, load: float) -> float:
        """Depth ``h0 = k_w f_T xi0 3 W/(4 b(W))`` [m] one wheel removes on a smooth rail.

        Parameters
        ----------
        load : float
            Static wheel load ``W`` [N].

        Returns
        -------
        float
        """
        return self.scale * 3.0 * load / (4.0 * self.semi_axes(load)[1])

    def filter_transfer(self, wavenumber: ArrayLike, load: float) -> np.ndarray:
        """Real contact-patch smoothing factor [-] of the depth (1 without the filter).

        Parameters
        ----------
        wavenumber, load : As `linear_transfer` (the sign of ``wavenumber`` is ignored; ``load`` sets ``a``).

        Returns
        -------
        numpy.ndarray
        """
        k = np.abs(np.asarray(wavenumber, dtype=float))
        if not self.contact_filter:
            return np.ones_like(k)
        return np.asarray(ContactFilter(half_length=self.semi_axes(load)[0]).transfer(k), dtype=float)

    def linear_transfer(self, wavenumber: ArrayLike, load: float) -> np.ndarray:
        """``dh_k / dN_k = (h0/W) [1/(1 + i k l) - 1/3] H(k)`` [m/N]: depth per force coefficient, linearised.

        ``H`` is the patch smoothing; force compressive positive, depth positive for material removed, both as
        ``exp(+i k x)``.

        Parameters
        ----------
        wavenumber : array_like
            Wavenumbers ``k`` [rad/m] along the direction of travel.
        load : float
            Static wheel load ``W`` [N].

        Returns
        -------
        numpy.ndarray
        """
        k = np.asarray(wavenumber, dtype=float)
        ell = self.relaxation(load)
        tangential = 1.0 if ell == 0.0 else 1.0 / (1.0 + 1j * k * ell)
        return (self.mean_depth(load) / load) * (tangential - 1.0 / 3.0) * self.filter_transfer(k, load)

    def depth(self, force: ArrayLike, period_length: float, load: float, *, smooth: bool = True) -> np.ndarray:
        """Depth [m] (positive: removed) one wheel takes along one period, from its force at evenly spaced points.

        ``h = k_w xi0 3 T / (4 b(N))``, ``b(N) = b(W) (N/W)^(1/3)``, ``T`` relaxed over ``l``, no wear where
        ``N <= 0``, then smoothed by the patch.

        Parameters
        ----------
        force : array_like
            Compressive normal force [N] at ``x_j = j P / n`` (last axis: one period).
        period_length : float
            Period ``P`` [m].
        load : float
            Static wheel load ``W`` [N] (patch size at which ``b`` is scaled and the filter taken).
        smooth : bool
            Apply the patch smoothing (when `contact_filter` is set); False leaves it to `filter_transfer`.

        Returns
        -------
        numpy.ndarray
        """
        N = np.asarray(force, dtype=float)
        if self.scale == 0.0:
            return np.zeros_like(N)
        n = N.shape[-1]
        contact = N > 0.0
        Nc = np.where(contact, N, 0.0)
        k = 2.0 * math.pi * np.fft.rfftfreq(n, d=period_length / n)
        ell = self.relaxation(load)
        if ell == 0.0:
            T = self.traction_coefficient * Nc
        else:
            T = np.fft.irfft(np.fft.rfft(self.traction_coefficient * Nc, axis=-1) / (1.0 + 1j * k * ell), n, axis=-1)
        b0 = self.semi_axes(load)[1]
        with np.errstate(divide="ignore", invalid="ignore"):
            b = b0 * np.cbrt(Nc / load)
            h = np.where(contact, self.wear_coefficient * self.creepage * 3.0 * T / (4.0 * b), 0.0)
        if self.contact_filter and smooth:
            h = np.fft.irfft(np.fft.rfft(h, axis=-1) * self.filter_transfer(k, load), n, axis=-1)
        return h

    def tangential_factor(self, wavenumber: ArrayLike, load: float) -> np.ndarray:
        """``T_k / N_k = f_T / (1 + i k l)`` [-], the relaxed tangential per normal force (``f_T`` for ``l = 0``).

        Parameters
        ----------
        wavenumber, load : As `linear_transfer` (``l`` defaults to the patch's ``a`` at ``load``).

        Returns
        -------
        numpy.ndarray
        """
        k = np.asarray(wavenumber, dtype=float)
        ell = self.relaxation(load)
        if ell == 0.0:
            return np.full(k.shape, complex(self.traction_coefficient))
        return self.traction_coefficient / (1.0 + 1j * k * ell)

    def sensitivities(self, force: ArrayLike, period_length: float, load: float) -> tuple[np.ndarray, np.ndarray]:
        """Derivatives ``s_T``, ``s_N`` [m/N] of the unsmoothed depth at a reference force: ``dh = s_T dT + s_N dN``.

        With ``h = kappa T N^(-1/3)``: ``s_T = kappa N0^(-1/3)``, ``s_N = -(kappa/3) T0 N0^(-4/3)``, zero where
        ``N0 <= 0`` (``docs/theory.md`` Section 9).

        Parameters
        ----------
        force, period_length, load : As `depth` (``force`` the reference ``N0``).

        Returns
        -------
        s_T, s_N : numpy.ndarray
        """
        N0 = np.asarray(force, dtype=float)
        n = N0.shape[-1]
        contact = N0 > 0.0
        Nc = np.where(contact, N0, 0.0)
        k = 2.0 * math.pi * np.fft.fftfreq(n, d=period_length / n)
        T0 = np.fft.ifft(np.fft.fft(Nc, axis=-1) * self.tangential_factor(k, load), axis=-1).real
        kappa = self.wear_coefficient * self.creepage * 3.0 * load ** (1.0 / 3.0) / (4.0 * self.semi_axes(load)[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where(contact, np.cbrt(1.0 / np.where(contact, Nc, 1.0)), 0.0)
        return kappa * r, -(kappa / 3.0) * T0 * r ** 4

    def __repr__(self) -> str:
        ell = "a" if self.relaxation_length is None else f"{self.relaxation_length:g} m"
        return (f"WearLaw(k_w={self.wear_coefficient:g} 1/Pa, creepage={self.creepage:g}, "
                f"f_T={self.traction_coefficient:g}, relaxation={ell})")
