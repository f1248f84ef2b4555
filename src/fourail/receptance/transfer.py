"""Transfer receptance of the infinite periodically supported rail (stationary harmonic load).

The downward displacement at any position per unit downward harmonic load at
any other position, with its mobility and accelerance, from the exact bay
solution of `_loaded_bay` (no wavenumber integral). Conventions as in
`fourail.receptance.stationary`; a track without losses in a pass band raises
`InputError`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..components.track import Track
from ..resources import check_memory
from ._bay import check_omega, check_pairs
from ._loaded_bay import BaySolver, response

__all__ = ["transfer_receptance", "transfer_mobility", "transfer_accelerance"]


#: Peak bytes per frequency of the bay solver (measured with tracemalloc: 2.7-2.8 kB).
BYTES_PER_FREQUENCY = 3000.0


def transfer_receptance(
    track: Track, omega: ArrayLike, x_response: ArrayLike, x_load: ArrayLike
) -> np.ndarray:
    """Transfer receptance of the infinite periodically supported rail.

    Parameters
    ----------
    track : Track
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D, any sign, including 0.
    x_response, x_load : array_like
        Response and load positions [m] (any bay, negative allowed),
        broadcast against each other to a 1-D array of pairs.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), n_pairs)`` [m/N]: downward displacement
        at ``x_response`` per unit downward harmonic force ``exp(i omega t)``
        at ``x_load``.
    """
    w, xr, xl = check_pairs(omega, x_response, x_load)
    check_memory(f"the transfer receptance at {w.size} frequencies", BYTES_PER_FREQUENCY * w.size
                 + 16.0 * w.size * xr.size, "use fewer frequencies (e.g. fewer --points)")
    solver = BaySolver(track, w)
    spacing = track.sleeper_spacing
    out = np.empty((w.size, xr.size), dtype=complex)
    for i, (a, b) in enumerate(zip(xr / spacing, xl / spacing)):
        out[:, i] = response(solver, float(a), float(b))
    return out * solver.beam.scale


def transfer_mobility(
    track: Track, omega: ArrayLike, x_response: ArrayLike, x_load: ArrayLike
) -> np.ndarray:
    """Transfer mobility ``i omega alpha`` of the infinite periodically supported rail.

    Parameters
    ----------
    track, omega, x_response, x_load : As `transfer_receptance`.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), n_pairs)`` [m/(N s)]: downward rail velocity
        per unit downward force (0 at ``omega = 0``).
    """
    w = check_omega(omega)
    return 1j * w[:, None] * transfer_receptance(track, w, x_response, x_load)


def transfer_accelerance(
    track: Track, omega: ArrayLike, x_response: ArrayLike, x_load: ArrayLike
) -> np.ndarray:
    """Transfer accelerance ``-omega^2 alpha`` of the infinite periodically supported rail.

    Parameters
    ----------
    track, omega, x_response, x_load : As `transfer_receptance`.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), n_pairs)`` [m/(N s^2)]: downward rail
        acceleration per unit downward force (0 at ``omega = 0``).
    """
    w = check_omega(omega)
    return -(w[:, None] ** 2) * transfer_receptance(track, w, x_response, x_load)
