"""The contact filter of a finite wheel/rail contact patch.

A patch of half-length ``a`` cannot follow roughness of wavelength
comparable to ``2a``: the roughness that excites the wheel/track system is the
roughness averaged over the patch (paper Eq. 5: "roughness expressed in
Eq. (4) is understood to be the filtered roughness"). For wavenumber
``k = 2 pi / lambda`` [rad/m] this module gives the power transfer
``|H(k)|^2`` of

* the one-dimensional filter (roughness the same across the patch width),
  with the patch-averaging weight either uniform over the elliptical area
  (``2 J_1(ka)/(ka)``) or the full Hertz pressure (``3 j_1(ka)/(ka)``), and
* the two-dimensional filter of Remington (1987) and Thompson (1993, 1996) for
  roughness that is incoherent across the patch width, with its correlation
  parameter ``alpha``,

their 1/3-octave band attenuations in dB, their application to a sampled
periodic profile by FFT, and `ContactFilter`, which applies one of them to a
`fourail.roughness` object. The patch semi-axes follow from Hertz theory
(`fourail.components.hertz.contact_semi_axes`, `ContactFilter.from_hertz`).

References
----------
P. J. Remington, "Wheel/rail rolling noise, I: Theoretical analysis",
J. Acoust. Soc. Am. 81 (1987) 1805-1823.
D. J. Thompson, "Wheel-rail noise generation, part II: contact filter",
J. Sound Vib. 161 (1993) 421-446.
D. J. Thompson, "On the relationship between wheel and rail surface roughness
and rolling noise", J. Sound Vib. 193 (1996) 149-160.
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
from ..validation import check_finite_array, check_positive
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
    """Contact-filter attenuation in 1/3-octave wavelength bands [dB].

    Parameters
    ----------
    wavelength_m : array_like
        Band centre wavelengths [m] (IEC 61260-1 base-10 centres or their
        nominal values; see `fourail.bands.band_edges`).
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model : {"1d", "2d"}
        `contact_filter_1d` (with ``weighting``) or `contact_filter_2d`
        (needs ``half_width`` [m] and ``alpha`` [-]).
    weighting : {"uniform", "pressure"}
        Patch averaging of the ``"1d"`` filter (see `contact_filter_transfer`).
    half_width : float, optional
        Patch semi-axis across the rail ``b`` [m] (``"2d"`` only, required there).
    alpha : float, optional
        Lateral correlation parameter [-] (``"2d"`` only, required there).
    points_per_band : int
        Minimum number of wavenumbers per band; more are used where ``|H|^2``
        oscillates within the band.

    Returns
    -------
    ndarray
        ``10 log10 <|H|^2>`` [dB] (<= 0), the band mean taken with the
        roughness energy spread evenly over ``ln k`` within each band (a
        spectrum flat in its 1/3-octave band level density). Add it to a
        roughness level to obtain the filtered level.

    Raises
    ------
    InputError
        For non-positive wavelengths or half-length, an unknown model or
        weighting, or a ``"2d"`` model without ``half_width`` and ``alpha``.
    """
    lam = check_finite_array("wavelength_m", wavelength_m)
    if np.any(lam <= 0):
        raise InputError("wavelength_m must be > 0 m")
    a = check_positive("half_length", half_length, "m")
    if not isinstance(points_per_band, (int, np.integer)) or points_per_band < 1:
        raise InputError(f"points_per_band must be an integer >= 1, got {points_per_band!r}")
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
    """Filter a sampled periodic roughness profile by the contact filter (FFT).

    Parameters
    ----------
    z : array_like
        Roughness [m] sampled at ``x_i = x_0 + i * period_length / n`` along
        the last axis (one period, ``n`` samples, without the repeated end
        point); leading axes are separate profiles.
    period_length : float
        Period ``N L`` [m].
    half_length : float
        Patch semi-axis along the rail ``a`` [m].
    model : {"1d", "2d"}
        The one-dimensional (signed amplitude) or two-dimensional (power)
        filter.
    weighting : {"uniform", "pressure"}
        Patch averaging of the ``"1d"`` filter.
    half_width : float, optional
        Patch semi-axis across the rail ``b`` [m] (``"2d"`` only, required there).
    alpha : float, optional
        Lateral correlation parameter [-] (``"2d"`` only, required there).

    Returns
    -------
    ndarray
        Filtered roughness [m], same shape as ``z``. The mean is kept.

    Raises
    ------
    InputError
        For fewer than 2 samples, non-positive lengths or an unknown model.

    Notes
    -----
    Line ``m`` (wavenumber ``2 pi m / (N L)``) is multiplied by the signed
    ``H(k)`` of `contact_filter_transfer` for ``model="1d"`` (the exact patch
    average of laterally uniform roughness, phase included) and by
    ``sqrt(|H|^2)`` of `contact_filter_2d` for ``model="2d"``, which is a
    statistical (power) filter with no phase of its own.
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
    model : {"1d", "2d"}
        `contact_filter_1d` / `contact_filter_transfer` or `contact_filter_2d`.
    weighting : {"uniform", "pressure"}
        Patch averaging of the ``"1d"`` filter.
    half_width : float or None
        Patch semi-axis across the rail ``b`` [m] (``"2d"``, required there).
    alpha : float or None
        Lateral correlation parameter [-] (``"2d"``, required there).
    source : str
        How ``a`` was obtained (free text).

    Raises
    ------
    InputError
        Naming the field (``contact_filter.<name>``) and its accepted range.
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
        """The filter of the Hertz patch of a wheel on a rail head.

        Parameters
        ----------
        load : float
            Static wheel load ``W`` [N], > 0.
        wheel_radius : float
            Wheel rolling radius ``R_w`` [m], > 0.
        rail_radius : float
            Crown radius of the rail head ``R_r`` [m], > 0.
        model : {"1d", "2d"}
            Filter model.
        weighting : {"uniform", "pressure"}
            Patch averaging of the ``"1d"`` filter.
        alpha : float, optional
            Lateral correlation parameter [-] (``"2d"``).
        half_width : float, optional
            Patch semi-axis across the rail [m] (``"2d"``); default: the Hertz ``b``.
        **hertz : float
            ``wheel_transverse_radius`` [m], ``youngs_modulus`` [Pa],
            ``poisson`` [-] of `fourail.components.hertz.hertz_contact`.

        Returns
        -------
        ContactFilter
            With ``half_length`` the Hertz semi-axis ``a`` along the rail.

        Raises
        ------
        InputError
            For bad Hertz inputs (message prefixed ``contact_filter:``) or
            filter fields.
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
        wavenumber : array_like
            Wavenumbers ``k`` [rad/m], >= 0.

        Returns
        -------
        ndarray
            ``|H(k)|^2`` [-].
        """
        if self.model == "1d":
            return contact_filter_1d(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return contact_filter_2d(wavenumber, self.half_length, self.half_width, self.alpha)  # type: ignore[arg-type]

    def transfer(self, wavenumber: ArrayLike) -> np.ndarray:
        """Amplitude factor [-] applied to a roughness line of wavenumber ``k``.

        Parameters
        ----------
        wavenumber : array_like
            Wavenumbers ``k`` [rad/m], >= 0.

        Returns
        -------
        ndarray
            The signed ``H(k)`` of the one-dimensional filter; ``sqrt(|H|^2)``
            of the two-dimensional one (a power filter without phase).
        """
        if self.model == "1d":
            return contact_filter_transfer(wavenumber, self.half_length, weighting=self.weighting)  # type: ignore[arg-type]
        return np.sqrt(self.power(wavenumber))

    def band_db(self, wavelength_m: ArrayLike) -> np.ndarray:
        """Attenuation in 1/3-octave wavelength bands [dB] (<= 0; see `contact_filter_band_db`).

        Parameters
        ----------
        wavelength_m : array_like
            Band centre wavelengths [m].

        Returns
        -------
        ndarray
            ``10 log10 <|H|^2>`` [dB] per band.
        """
        return contact_filter_band_db(wavelength_m, self.half_length, model=self.model,  # type: ignore[arg-type]
                                      weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                      alpha=self.alpha)

    def apply_samples(self, z: ArrayLike, period_length: float) -> np.ndarray:
        """Filter sampled periodic profiles by FFT (see `apply_contact_filter`).

        Parameters
        ----------
        z : array_like
            Roughness [m]; the last axis holds one period of uniform samples.
        period_length : float
            Period [m].

        Returns
        -------
        ndarray
            Filtered roughness [m], same shape as ``z``.
        """
        return apply_contact_filter(z, period_length, self.half_length, model=self.model,  # type: ignore[arg-type]
                                    weighting=self.weighting, half_width=self.half_width,  # type: ignore[arg-type]
                                    alpha=self.alpha)

    def apply(self, roughness: Roughness) -> Roughness:
        """The filtered roughness, of the same type.

        Parameters
        ----------
        roughness : Roughness
            `Smooth` (returned unchanged), `Profile` (filtered line by line by
            FFT), `Harmonic` (amplitude times ``H(2 pi / lambda)``; a negative
            ``H`` of the one-dimensional filter turns the phase by ``pi``) or
            `HarmonicSum` (each harmonic).

        Returns
        -------
        Roughness
            The filtered roughness.

        Raises
        ------
        InputError
            For another roughness type.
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
