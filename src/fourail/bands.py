"""One-third-octave band arithmetic, dB levels and their references.

Frequency [Hz] and wavelength [m] bands share the IEC 61260-1 base-10 series: band ``n`` is centred on
``10^(n/10)`` (1 kHz, 1 km: ``n = 30``); a frequency belongs to ``lower <= f < upper``, a wavelength (EN 15610)
to ``short < lambda <= long``. Levels are dB of the rms, ``10 log10(x_rms^2 / x_ref^2)``, re 1 N, 1 um,
1e-9 m/s and 1e-6 m/s^2 (ISO 1683).
"""

from __future__ import annotations

import math

from decimal import Decimal
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .arrays import sorted_unique
from .errors import InputError

from .validation import check_finite_array, check_positive

__all__ = [
    "REFERENCE_FORCE",
    "REFERENCE_ROUGHNESS",
    "REFERENCE_VELOCITY",
    "REFERENCE_ACCELERATION",
    "FORCE_LEVEL_CONVENTION",
    "level_db",
    "band_number",
    "band_numbers",
    "band_centre",
    "band_edges",
    "nominal",
    "band_energies",
    "containing_band_number",
    "band_label",
    "band_name",
    "check_wavelengths",
    "HALF_BAND",
    "SNAP_RTOL",
]

#: Reference force of the dB levels [N].
REFERENCE_FORCE = 1.0
#: The one definition of every force level of fourail (stated in its CSV and JSON outputs).
FORCE_LEVEL_CONVENTION = ("force levels in dB of the rms re 1 N: 20 log10(F_rms / 1 N), F_rms = 2|P| / sqrt(2) "
                          "for a harmonic component of single-sided (peak) amplitude 2|P| [N]")
#: Reference roughness ``z0`` of the dB levels [m].
REFERENCE_ROUGHNESS = 1e-6
#: Reference velocity of vibration levels [m/s] (ISO 1683).
REFERENCE_VELOCITY = 1e-9
#: Reference acceleration of vibration levels [m/s^2] (ISO 1683).
REFERENCE_ACCELERATION = 1e-6

#: Ratio of a band's upper edge to its centre, ``10^(1/20)`` (IEC 61260-1, base 10).
HALF_BAND = 10.0 ** (1.0 / 20.0)
Axis = Literal["frequency", "wavelength"]


def level_db(mean_square: ArrayLike, reference: float) -> float | np.ndarray:
    """Level ``10 log10(mean_square / reference^2)`` [dB] of a mean square.

    Parameters
    ----------
    mean_square : array_like
        Mean square ``x_rms^2`` (e.g. N^2 or m^2), >= 0; 0 gives ``-inf``.
    reference : float
        Reference value ``x_ref`` in the unit of ``x`` (e.g. `REFERENCE_FORCE`).

    Returns
    -------
    float or ndarray
    """
    with np.errstate(divide="ignore"):
        out = 10.0 * np.log10(np.asarray(mean_square, dtype=float) / float(reference) ** 2)
    return float(out) if out.ndim == 0 else out


# ---------------------------------------------------------------------------
# Frequency bands
# ---------------------------------------------------------------------------


def band_numbers(lo: float, hi: float) -> np.ndarray:
    """Numbers ``n`` of the bands whose centres lie in ``[lo, hi]`` (Hz or m), nominal limits selecting their band.

    Parameters
    ----------
    lo, hi : float (lowest and highest band centre [Hz or m], ``0 < lo``)

    Returns
    -------
    numpy.ndarray
        Consecutive integer band numbers, ascending; empty if none.
    """
    return np.arange(math.ceil(10 * math.log10(lo) - 0.15), math.floor(10 * math.log10(hi) + 0.15) + 1)


def containing_band_number(values: np.ndarray, axis: Axis) -> np.ndarray:
    """Numbers ``n`` of the bands that contain `values`.

    Parameters
    ----------
    values : ndarray (frequencies [Hz] or wavelengths [m], > 0)
    axis : {"frequency", "wavelength"}
        Which edge rule: ``lower <= f < upper`` or ``short < lambda <= long``.

    Returns
    -------
    ndarray of int
    """
    with np.errstate(divide="ignore"):
        d = 10.0 * np.log10(values)
    if axis == "frequency":
        return np.floor(d + 0.5).astype(int)  # lower <= f < upper
    return np.ceil(d - 0.5).astype(int)  # short < lambda <= long


def band_energies(
    values: ArrayLike, mean_square: ArrayLike, axis: Axis
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Energy sum of discrete lines in 1/3-octave bands.

    Parameters
    ----------
    values : array_like (line frequencies [Hz] or wavelengths [m], > 0)
    mean_square : array_like
        Mean square of each line (e.g. N^2 or m^2), >= 0.
    axis : {"frequency", "wavelength"} (which band series and edge rule)

    Returns
    -------
    band, energy, lines : ndarray
        The numbers ``n`` of the bands holding a line (ascending in frequency, long to short in wavelength),
        the sum of `mean_square` and the number of lines in each.
    """
    if axis not in ("frequency", "wavelength"):
        raise InputError(f"axis must be 'frequency' or 'wavelength', got {axis!r}")
    v = np.ravel(check_finite_array("values", values))
    ms = np.ravel(check_finite_array("mean_square", mean_square))
    if v.shape != ms.shape:
        raise InputError(f"values and mean_square must have the same length, got {v.size} and {ms.size}")
    if np.any(v <= 0):
        raise InputError("line frequencies/wavelengths must be > 0")
    if np.any(ms < 0):
        raise InputError("mean squares must be >= 0")
    if v.size == 0:
        empty = np.zeros(0)
        return empty.astype(int), empty, empty.astype(int)
    n = containing_band_number(v, axis)
    band, inv = sorted_unique(n, return_inverse=True)
    energy = np.bincount(inv, weights=ms, minlength=band.size)
    lines = np.bincount(inv, minlength=band.size)
    if axis == "wavelength":
        band, energy, lines = band[::-1], energy[::-1], lines[::-1]
    return band, energy, lines


# ---------------------------------------------------------------------------
# Wavelength bands
# ---------------------------------------------------------------------------

#: R10 preferred numbers of the nominal band labels.
_R10 = ("1", "1.25", "1.6", "2", "2.5", "3.15", "4", "5", "6.3", "8")

SNAP_RTOL = 0.03


def _band_number_or_none(wavelength: np.ndarray) -> np.ndarray:
    """Band numbers ``n`` as float array, NaN where not within 3 % of a centre."""
    n = np.rint(10.0 * np.log10(wavelength))
    near = np.abs(wavelength / 10.0 ** (n / 10.0) - 1.0) <= SNAP_RTOL
    return np.where(near, n, np.nan)


def check_wavelengths(name: str, wavelength: ArrayLike) -> np.ndarray:
    """Wavelengths [m] as a float array; `InputError` naming `name` unless all finite and > 0.

    Parameters
    ----------
    name : str (field name for the message)
    wavelength : array_like (wavelengths [m])

    Returns
    -------
    ndarray
    """
    lam = check_finite_array(name, wavelength)
    if np.any(lam <= 0):
        raise InputError(f"{name} must be > 0 m, got {wavelength!r}")
    return lam


def band_number(wavelength: ArrayLike) -> int | np.ndarray:
    """Number ``n`` of the 1/3-octave band centred on `wavelength` [m] (nominal values within 3 % accepted).

    Parameters
    ----------
    wavelength : float or array_like
        Band centre wavelength(s) [m], > 0, e.g. 0.00315 m for ``n = -25``.

    Returns
    -------
    int or ndarray of int

    Raises
    ------
    InputError
        If a wavelength is not within 3 % of a base-10 band centre.
    """
    lam = check_wavelengths("wavelength", wavelength)
    n = _band_number_or_none(lam)
    if np.any(np.isnan(n)):
        bad = lam[np.isnan(n)].ravel()[0]
        raise InputError(
            f"wavelength {bad:g} m is not a 1/3-octave band centre 10^(n/10) m "
            "(nor its nominal value within 3 %)"
        )
    out = n.astype(int)
    return int(out) if out.ndim == 0 else out


def band_centre(n: ArrayLike) -> float | np.ndarray:
    """Exact centre ``10^(n/10)`` [Hz or m] of band number ``n`` (1 kHz: ``n = 30``; 40 cm: ``n = -4``).

    Parameters
    ----------
    n : int or array_like of int
        Band number(s).

    Returns
    -------
    float or ndarray
    """
    c = 10.0 ** (np.asarray(n, dtype=float) / 10.0)
    return float(c) if c.ndim == 0 else c


def band_edges(centre: ArrayLike) -> tuple[float | np.ndarray, float | np.ndarray]:
    """Edges ``(lower, upper)`` [Hz or m] of the 1/3-octave bands centred on `centre`.

    ``c 10^(-+1/20)``, with ``c`` the exact centre when `centre` is within 3 % of one (so nominal labels give
    the exact edges), else `centre` itself. For wavelengths the edges are ``(short, long)``.

    Parameters
    ----------
    centre : float or array_like
        Band centre(s) [Hz or m], > 0.

    Returns
    -------
    lower, upper : float or ndarray
    """
    lam = check_wavelengths("centre", centre)
    n = _band_number_or_none(lam)
    c = np.where(np.isnan(n), lam, 10.0 ** (np.nan_to_num(n) / 10.0))
    short, long_ = c / HALF_BAND, c * HALF_BAND
    if c.ndim == 0:
        return float(short), float(long_)
    return short, long_


def _nominal_decimal(n: int) -> Decimal:
    q, r = divmod(n, 10)
    return Decimal(_R10[r]).scaleb(q)


def nominal(centre: ArrayLike) -> float | np.ndarray:
    """Nominal (R10) value of the band centred on `centre` [Hz or m], e.g. 31.5 Hz for ``10^1.5 = 31.62`` Hz.

    Parameters
    ----------
    centre : float or array_like
        Band centre(s), exact or nominal (within 3 %).

    Returns
    -------
    float or ndarray
    """
    n = np.atleast_1d(band_number(centre))
    out = np.array([float(_nominal_decimal(int(v))) for v in n.ravel()]).reshape(n.shape)
    return float(out[0]) if np.ndim(centre) == 0 else out


def band_label(wavelength: float, unit: str = "cm") -> str:
    """Nominal label of the band centred on `wavelength` [m] (EN 15610): ``band_label(0.398)`` is ``"40"`` (cm).

    Parameters
    ----------
    wavelength : float (band centre [m])
    unit : {"m", "cm", "mm"} (unit of the label)

    Returns
    -------
    str
    """
    scale = {"m": 0, "cm": 2, "mm": 3}
    if unit not in scale:
        raise InputError(f"unit must be one of 'm', 'cm', 'mm', got {unit!r}")
    n = band_number(wavelength)
    if not isinstance(n, int):
        raise InputError("band_label takes a single wavelength")
    d = _nominal_decimal(n).scaleb(scale[unit]).normalize()
    return format(d, "f")


def band_name(wavelength: float) -> str:
    """``"31.5 cm"`` for a standard band, ``"0.3 m"`` otherwise (for messages).

    Parameters
    ----------
    wavelength : float (band centre [m])

    Returns
    -------
    str
    """
    try:
        return f"{band_label(wavelength)} cm"
    except InputError:
        return f"{wavelength:g} m"
