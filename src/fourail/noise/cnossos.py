"""CNOSSOS-EU definitions: the 24 one-third-octave bands, A-weighting, and transfer functions to sound power.

Directive (EU) 2015/996, Annex II, 2.3.2 (amended by Directive (EU) 2021/1226): a vehicle's rolling-noise sound
power in band ``i`` is

    L_W,0,tr,i  = L_R,TOT,i + L_H,TR,i  + 10 lg N_a     (the track: rail and sleepers),
    L_W,0,veh,i = L_R,TOT,i + L_H,VEH,i + 10 lg N_a     (the vehicle: its wheels),

``L_R,TOT,i`` the combined effective roughness (rail and wheel, contact filter applied) [dB re 1 um] at the
wavelength ``v/f_i``, ``N_a`` the vehicle's axles; the transfer functions ``L_H`` are sound power per axle
[dB re 1e-12 W] for 0 dB of roughness. fourail computes them for the case's own track and wheels (`fourail.noise`)
and, given ``L_R,TOT``, the power back (`sound_power_levels`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError
from ..validation import check_integer

__all__ = ["CNOSSOS_BANDS", "a_weighting_db", "combined_roughness_db", "sound_power_levels", "REFERENCE_POWER",
           "REFERENCE_PRESSURE"]

#: The Directive's 24 bands, as band numbers ``n`` (centres ``10^(n/10)`` Hz, 50 Hz .. 10 kHz).
CNOSSOS_BANDS = tuple(range(17, 41))
#: Reference sound power [W] of the levels.
REFERENCE_POWER = 1e-12
#: Reference sound pressure [Pa].
REFERENCE_PRESSURE = 2e-5


def a_weighting_db(frequency_hz: ArrayLike) -> np.ndarray:
    """The A-weighting [dB] of IEC 61672-1:2013, Eq. (E.6), at `frequency_hz` (0 dB at 1 kHz).

    Parameters
    ----------
    frequency_hz : array_like (> 0)

    Returns
    -------
    numpy.ndarray
    """
    f2 = np.asarray(frequency_hz, dtype=float) ** 2
    if np.any(~np.isfinite(f2)) or np.any(f2 <= 0):
        raise InputError("A-weighting: frequencies must be finite and > 0 Hz")
    ra = (12194.0**2 * f2**2) / ((f2 + 20.6**2) * np.sqrt((f2 + 107.7**2) * (f2 + 737.9**2)) * (f2 + 12194.0**2))
    return 20.0 * np.log10(ra) + 2.0


def sound_power_levels(transfer_db: ArrayLike, roughness_db: ArrayLike, axles: int) -> np.ndarray:
    """Sound power levels ``L_R,TOT + L_H + 10 lg N_a`` [dB re 1e-12 W] of a vehicle (see the module).

    Parameters
    ----------
    transfer_db : array_like
        ``L_H`` per axle [dB] per band (NaN where unknown).
    roughness_db : array_like
        ``L_R,TOT`` [dB re 1 um] in the same bands.
    axles : int
        ``N_a``, >= 1.

    Returns
    -------
    numpy.ndarray
    """
    h = np.asarray(transfer_db, dtype=float)
    r = np.asarray(roughness_db, dtype=float)
    if h.shape != r.shape:
        raise InputError(f"transfer functions and roughness levels must have the same bands, got {h.size} and "
                         f"{r.size}")
    check_integer("axles", axles)
    return r + h + 10.0 * math.log10(axles)


def combined_roughness_db(rail_db: ArrayLike, wheel_db: ArrayLike, contact_filter_db: ArrayLike = 0.0) -> np.ndarray:
    """The Directive's combined effective roughness ``L_R,TOT = 10 lg(10^(L_r,TR/10) + 10^(L_r,VEH/10)) + A_3``.

    Parameters
    ----------
    rail_db, wheel_db : array_like
        Rail and wheel roughness ``L_r,TR``, ``L_r,VEH`` [dB re 1 um] in the same bands (at ``lambda = v/f``).
    contact_filter_db : array_like
        The contact filter ``A_3`` [dB] per band (0: none).

    Returns
    -------
    numpy.ndarray
        [dB re 1 um].
    """
    r, w, a = (np.asarray(v, dtype=float) for v in (rail_db, wheel_db, contact_filter_db))
    try:
        r, w, a = np.broadcast_arrays(r, w, a)
    except ValueError:
        raise InputError(f"rail, wheel roughness and contact filter must have the same bands, got {r.size}, "
                         f"{w.size} and {a.size}") from None
    return 10.0 * np.log10(10.0 ** (r / 10.0) + 10.0 ** (w / 10.0)) + a
