"""The contact filter of a finite wheel/rail contact patch.

The roughness exciting the wheel/track system is the roughness averaged over the patch (paper Eq. 5).
With roughness the same across the patch width (1-D filter), ``H(k) = int w(x) exp(i k x) dx`` for the
patch weight ``w``: ``"uniform"`` (the elliptical area, or the Hertz pressure on the centre line),
``H = 2 J_1(ka)/(ka)``, band mean ``|H|^2 -> 4/(pi (ka)^3)`` (30 dB per decade); ``"pressure"`` (the
Hertz pressure integrated across the width), ``H = 3 j_1(ka)/(ka)``, band mean ``9/(2 (ka)^4)`` (40 dB
per decade). The 2-D filter of Remington (1987) and Thompson (1993, 1996), for roughness incoherent
across the width, fills in the zeros of the 1-D filter, tends to it as ``alpha -> 0`` and to
``4/(pi sqrt(1 + beta^2) (ka)^3)``, ``beta = alpha b/a``, at short wavelength.

References
----------
P. J. Remington, "Wheel/rail rolling noise, I: Theoretical analysis", J. Acoust. Soc. Am. 81 (1987) 1805-1823.
D. J. Thompson, "Wheel-rail noise generation, part II: contact filter", J. Sound Vib. 161 (1993) 421-446;
"On the relationship between wheel and rail surface roughness and rolling noise", 193 (1996) 149-160.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ..bands import band_edges, level_db
from ..components.hertz import contact_semi_axes
from ..errors import InputError
from ..validation import check_finite_array, check_integer, check_positive
from ._contact_transfer import (
    Weighting,
    _check_weighting,
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_transfer,
)
from .periodic import Harmonic, HarmonicSum, Profile, Roughness, Smooth

__all__ = [
    "ContactFilter",
    "contact_filter_transfer",
    "contact_filter_1d",
    "contact_filter_2d",
    "contact_filter_band_db",
    "apply_contact_filter",
]

FilterModel = Literal["1d", "2d"]


def _band_wavenumbers(centre_wavelength: np.ndarray, points: int, half_length: float) -> list[np.ndarray]:
    short, long_ = band_edges(centre_wavelength)
    out = []
    for lo, hi in zip(np.atleast_1d(short), np.atleast_1d(long_)):
        k_lo, k_hi = 2 * math.pi / hi, 2 * math.pi / lo
        # |H|^2 oscillates with period ~pi/a in k: resolve it within the band.
        n = max(points, int(math.ceil(16.0 * (k_hi - k_lo) * half_length / math.pi)))
        edges = np.geomspace(k_lo, k_hi, n + 1)
        out.append(np.sqrt(edges[:-1] * edges[1:]))
    return out


def contact_filter_band_db(
    wavelength_m: ArrayLike,
    half_length: float,
    *,
    model: FilterModel = "1d",
    weighting: Weighting = "uniform",
    half_width: float | None = None,
    alpha: float | None = None,
    points_per_band: int = 64,
) -> np.ndarray:
    """Contact-filter attenuation ``10 log10 <|H|^2>`` [dB] (<= 0) in 1/3-octave wavelength bands.

    Parameters
    ----------
    wavelength_m : array_like
        Band centre wavelengths [m] (exact base-10 or nominal, see `fourail.bands.band_edges`).
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model : {"1d", "2d"}
        `contact_filter_1d` (with ``weighting``) or `contact_filter_2d` (with ``half_width``, ``alpha``).
    weighting : {"uniform", "pressure"}
        Patch averaging of the ``"1d"`` filter (see `contact_filter_transfer`).
    half_width, alpha : float, optional
        Patch semi-axis across the rail ``b`` [m] and lateral correlation [-]; ``"2d"`` only, required there.
    points_per_band : int
        Minimum number of wavenumbers per band (more where ``|H|^2`` oscillates within it).

    Returns
    -------
    ndarray
        Band means with the energy spread evenly over ``ln k``, shaped like ``wavelength_m``; add them
        to roughness levels to get the filtered levels.
    """
    lam = check_finite_array("wavelength_m", wavelength_m)
    if np.any(lam <= 0):
        raise InputError("wavelength_m must be > 0 m")
    a = check_positive("half_length", half_length, "m")
    check_integer("points_per_band", points_per_band)
    if model == "1d":
        _check_weighting(weighting)

        def power(k: np.ndarray) -> np.ndarray:
            return contact_filter_1d(k, a, weighting=weighting)

    elif model == "2d":
        if half_width is None or alpha is None:
            raise InputError("model '2d' needs half_width [m] and alpha [-]")

        def power(k: np.ndarray) -> np.ndarray:
            return contact_filter_2d(k, a, half_width, alpha)

    else:
        raise InputError(f"model must be '1d' or '2d', got {model!r}")
    flat = lam.ravel()
    means = np.array([power(k).mean() for k in _band_wavenumbers(flat, int(points_per_band), a)])
    return np.reshape(level_db(means, 1.0), lam.shape)


def apply_contact_filter(
    z: ArrayLike,
    period_length: float,
    half_length: float,
    *,
    model: FilterModel = "1d",
    weighting: Weighting = "uniform",
    half_width: float | None = None,
    alpha: float | None = None,
) -> np.ndarray:
    """Filter sampled periodic roughness profiles by the contact filter (FFT); the mean is kept.

    Line ``m`` (``k = 2 pi m / P``) is multiplied by the signed ``H(k)`` of `contact_filter_transfer`
    (``"1d"``) or by ``sqrt(|H|^2)`` of `contact_filter_2d` (``"2d"``, a power filter without phase).

    Parameters
    ----------
    z : array_like
        Roughness [m], one period of ``n >= 2`` uniform samples (no repeated end point) along the last
        axis; leading axes are separate profiles.
    period_length : float
        Period ``P = N L`` [m].
    half_length, model, weighting, half_width, alpha : As `contact_filter_band_db`.

    Returns
    -------
    ndarray
        Filtered roughness [m], shaped like ``z``.
    """
    zz = check_finite_array("z", z)
    if zz.ndim == 0 or zz.shape[-1] < 2:
        raise InputError("z must hold at least 2 samples along its last axis")
    p = check_positive("period_length", period_length, "m")
    a = check_positive("half_length", half_length, "m")
    n = zz.shape[-1]
    k = 2.0 * math.pi * np.arange(n // 2 + 1) / p
    if model == "1d":
        h = contact_filter_transfer(k, a, weighting=weighting)
    elif model == "2d":
        if half_width is None or alpha is None:
            raise InputError("model '2d' needs half_width [m] and alpha [-]")
        h = np.sqrt(contact_filter_2d(k, a, half_width, alpha))
    else:
        raise InputError(f"model must be '1d' or '2d', got {model!r}")
    return np.fft.irfft(np.fft.rfft(zz, axis=-1) * h, n=n, axis=-1)


@dataclass(frozen=True, kw_only=True)
class ContactFilter:
    """The contact filter of a finite patch, ready to apply to a roughness.

    Parameters
    ----------
    half_length : float
        Patch semi-axis along the rail ``a`` [m], > 0.
    model, weighting : str
        ``"1d"`` (`contact_filter_transfer`; ``weighting`` ``"uniform"``/``"pressure"``) or ``"2d"``.
    half_width, alpha : float or None
        Patch semi-axis across the rail ``b`` [m] and lateral correlation [-] (``"2d"``, required there).
    source : str
        How ``a`` was obtained (free text).
    """

    half_length: float
    model: str = "1d"
    weighting: str = "uniform"
    half_width: float | None = None
    alpha: float | None = None
    source: str = ""

    def __post_init__(self) -> None:
        check_positive("contact_filter.half_length", self.half_length, "m")
        if self.model not in ("1d", "2d"):
            raise InputError(f"contact_filter.model must be '1d' or '2d', got {self.model!r}")
        if self.weighting not in ("uniform", "pressure"):
            raise InputError(f"contact_filter.weighting must be 'uniform' or 'pressure', got {self.weighting!r}")
        if self.model == "2d":
            if self.half_width is None or self.alpha is None:
                raise InputError("contact_filter.model = '2d' needs half_width [m] (or Hertz inputs) and alpha [-]")
            check_positive("contact_filter.half_width", self.half_width, "m")
            check_positive("contact_filter.alpha", self.alpha)

    @classmethod
    def from_hertz(
        cls,
        load: float,
        wheel_radius: float,
        rail_radius: float,
        *,
        model: str = "1d",
        weighting: str = "uniform",
        alpha: float | None = None,
        half_width: float | None = None,
        **hertz: float,
    ) -> "ContactFilter":
        """The filter of the Hertz patch of a wheel on a rail head (``half_length`` the Hertz ``a``).

        Parameters
        ----------
        load : float
            Static wheel load ``W`` [N], > 0.
        wheel_radius, rail_radius : float
            Wheel rolling radius ``R_w`` and rail-head crown radius ``R_r`` [m], > 0.
        model, weighting, alpha : As the fields of `ContactFilter`.
        half_width : float, optional
            Patch semi-axis across the rail [m] (``"2d"``); default the Hertz ``b``.
        **hertz : float
            ``wheel_transverse_radius`` [m], ``youngs_modulus`` [Pa], ``poisson`` [-] of
            `fourail.components.hertz.hertz_contact`.

        Returns
        -------
        ContactFilter
        """
        try:
            a_h, b_h = contact_semi_axes(load, wheel_radius, rail_radius, **hertz)
        except InputError as exc:
            raise InputError(f"contact_filter: {exc}") from None
        a = float(a_h)
        if half_width is None:
            half_width = float(b_h)
        source = (f"Hertz half-length a = {a * 1e3:.4g} mm (W = {load:g} N, R_w = {wheel_radius:g} m, "
                  f"R_r = {rail_radius:g} m)")
        return cls(half_length=a, model=model, weighting=weighting,
                   half_width=half_width if model == "2d" else None, alpha=alpha, source=source)

    def power(self, wavenumber: ArrayLike) -> np.ndarray:
        """Power transfer ``|H(k)|^2`` [-].

        Parameters
        ----------
        wavenumber : As `contact_filter_transfer`.

        Returns
        -------
        ndarray
        """
        if self.model == "1d":
            return contact_filter_1d(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return contact_filter_2d(wavenumber, self.half_length, self.half_width, self.alpha)  # type: ignore[arg-type]

    def transfer(self, wavenumber: ArrayLike) -> np.ndarray:
        """Amplitude factor [-] of a roughness line of wavenumber ``k``.

        Parameters
        ----------
        wavenumber : As `contact_filter_transfer`.

        Returns
        -------
        ndarray
            Signed ``H(k)`` of the 1-D filter; ``sqrt(|H|^2)`` of the 2-D one (no phase).
        """
        if self.model == "1d":
            return contact_filter_transfer(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return np.sqrt(self.power(wavenumber))

    def band_db(self, wavelength_m: ArrayLike) -> np.ndarray:
        """Attenuation [dB] (<= 0) in 1/3-octave wavelength bands (see `contact_filter_band_db`).

        Parameters
        ----------
        wavelength_m : As `contact_filter_band_db`.

        Returns
        -------
        ndarray
        """
        return contact_filter_band_db(wavelength_m, self.half_length, model=self.model,  # type: ignore[arg-type]
                                      weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                      alpha=self.alpha)

    def apply_samples(self, z: ArrayLike, period_length: float) -> np.ndarray:
        """Filter sampled periodic profiles [m] by FFT, keeping their shape (see `apply_contact_filter`).

        Parameters
        ----------
        z, period_length : As `apply_contact_filter`.

        Returns
        -------
        ndarray
        """
        return apply_contact_filter(z, period_length, self.half_length, model=self.model,  # type: ignore[arg-type]
                                    weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                    alpha=self.alpha)

    def apply(self, roughness: Roughness) -> Roughness:
        """The filtered roughness, of the same type.

        Parameters
        ----------
        roughness : Roughness
            `Smooth` (unchanged), `Profile` (filtered by FFT), `Harmonic` (amplitude times
            ``H(2 pi / lambda)``, possibly negative) or `HarmonicSum` (each harmonic).

        Returns
        -------
        Roughness
        """
        if isinstance(roughness, Smooth):
            return roughness
        if isinstance(roughness, Profile):
            period = roughness.period_bays_ * roughness.sleeper_spacing
            z = self.apply_samples(np.asarray(roughness.z), period)
            return replace(roughness, z=tuple(z))
        if isinstance(roughness, Harmonic):
            h = float(self.transfer(2.0 * math.pi / roughness.wavelength))
            return replace(roughness, amplitude=roughness.amplitude * h)
        if isinstance(roughness, HarmonicSum):
            return HarmonicSum(tuple(self.apply(h) for h in roughness.harmonics))
        raise InputError(f"the contact filter cannot be applied to roughness of type {type(roughness).__name__}")
