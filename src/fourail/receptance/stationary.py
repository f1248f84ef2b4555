"""Receptance of the infinite periodically supported rail to a stationary harmonic load.

`stationary_receptance` (point receptance, or the response at several
positions to one load) and `floquet_multipliers`; the transfer receptance
between any positions is in `fourail.receptance.transfer`. Exact bay dynamic
stiffness and Floquet waves by cyclic reduction, no wavenumber integral
(``docs/theory.md`` Section 4).

SI units; ``omega`` in rad/s (any sign, including 0); time factor
``exp(+i omega t)``; displacement and load positive downwards; supports at
``x = j L`` with ``x = 0`` on a sleeper; the track's damping convention
applies. A track without losses in a pass band raises `InputError` (the
steady response of the infinite track is not defined there).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..components.track import Track
from ..errors import InputError
from ._bay import beam_data, check_omega, segment_stiffness, solvents
from .transfer import transfer_receptance

__all__ = ["stationary_receptance", "transfer_receptance", "floquet_multipliers"]


def floquet_multipliers(track: Track, omega: ArrayLike) -> np.ndarray:
    """Floquet multipliers ``lambda`` of the two right-decaying waves of a bay.

    Parameters
    ----------
    track : Track
    omega : array_like
        Radian frequencies [rad/s], any sign.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), 2)``: ``u_{j+1} = lambda u_j`` for each
        wave, ``|lambda| < 1``, sorted by increasing ``|lambda|``. The
        left-decaying waves have the same multipliers towards ``-x``.
    """
    w = check_omega(omega)
    beam = beam_data(track, w)
    x, _ = solvents(segment_stiffness(beam, 1.0), beam.support, w)
    lam = np.linalg.eigvals(x)
    order = np.argsort(np.abs(lam), axis=-1)
    return np.take_along_axis(lam, order, axis=-1)


def stationary_receptance(
    track: Track, omega: ArrayLike, x: ArrayLike, load_position: float | None = None
) -> np.ndarray:
    """Receptance of the infinite periodically supported rail to a stationary point load.

    Parameters
    ----------
    track : Track
        Rail (Timoshenko or Euler-Bernoulli) on any support type.
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D, any sign, including 0 (the
        static flexibility). Hysteretic damping gives
        ``alpha(-omega) = conj(alpha(omega))``.
    x : array_like
        Response positions [m], scalar or 1-D.
    load_position : float, optional
        Position of the load [m]. Default: the load is at each response
        position (point receptance ``alpha(x, omega)``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), len(x))`` [m/N]: downward rail
        displacement per unit downward harmonic load.

    Examples
    --------
    >>> import numpy as np, fourail
    >>> from fourail.receptance.stationary import stationary_receptance
    >>> f = np.array([100.0, 1070.0])
    >>> a = stationary_receptance(fourail.paper_track(), 2 * np.pi * f, [0.0, 0.3])
    >>> a.shape
    (2, 2)
    """
    if load_position is None:
        return transfer_receptance(track, omega, x, x)
    if np.ndim(load_position) != 0:
        raise InputError("load_position must be a single position in m (or None)")
    return transfer_receptance(track, omega, x, load_position)
