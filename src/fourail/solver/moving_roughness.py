r"""The classical moving-roughness model, for comparison with the moving-wheel solution.

The wheel stays at ``x0`` while the roughness moves under it, so a harmonic ``z = Z exp(i omega t)`` gives

.. math::
    P(\omega) = \frac{Z}{g(\omega) + 1/k_H + \alpha(x_0, \omega)},

``g`` the wheel receptance (upward per compressive force) and ``alpha`` the rail's point receptance
(downward per downward force); axle load and speed do not enter (paper, Section 1 and Fig. 9).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..receptance.stationary import stationary_receptance
from ..components.supercell import SupercellTrack
from ..components.track import Track
from ..errors import InputError
from ..validation import check_finite_array
from ..components.wheel import Wheel

__all__ = ["moving_roughness_force"]


def moving_roughness_force(
    track: Track, wheel: Wheel, frequency_hz: ArrayLike, amplitude: float = 1.0, position: float = 0.0
) -> np.ndarray:
    """Complex force amplitude [N] for a roughness harmonic of `amplitude` [m] at `frequency_hz`.

    Parameters
    ----------
    track : Track or SupercellTrack
    wheel : Wheel (wheel mass or receptance, and contact stiffness)
    frequency_hz : array_like (excitation frequencies [Hz], non-zero)
    amplitude : float
        Roughness amplitude ``A`` [m] of ``z = A cos(omega t)``.
    position : float
        Wheel position ``x0`` [m] in the bay (0: above a sleeper; ``L/2``: mid-span).

    Returns
    -------
    numpy.ndarray
        Complex ``P`` [N], ``P(t) = Re(P exp(i omega t))``; ``|P|`` is the single-sided amplitude.
    """
    f = check_finite_array("frequency_hz", np.atleast_1d(frequency_hz))
    if np.any(f == 0):
        raise InputError("frequency_hz must be non-zero for the moving-roughness model")
    om = 2 * np.pi * f
    if isinstance(track, SupercellTrack):
        from ..receptance.supercell import supercell_transfer_receptance

        alpha = supercell_transfer_receptance(track, om, position, position)[:, 0]
    else:
        alpha = stationary_receptance(track, om, [position])[:, 0]
    g = wheel.wheel_receptance(om)
    return amplitude / (g + wheel.contact_receptance() + alpha)
