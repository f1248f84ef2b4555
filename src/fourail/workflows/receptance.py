"""The receptances of the case's track: stationary point or transfer receptances, or moving-load ones."""

from __future__ import annotations

import math
import os
from typing import Callable, Sequence

import numpy as np

from ..io.case import Case
from ..outputs import Inputs
from ..results.receptance import Receptances
from ..errors import InputError
from ..resources import SECONDS_PER_MOVING_FREQUENCY, format_duration
from ..validation import check_finite_array
from ._case import as_case, report_to

__all__ = ["compute_receptance"]


def compute_receptance(case: Case | str | os.PathLike | None, frequencies: Sequence[float], *,
                       positions: Sequence[float] | None = None, force_at: float | None = None,
                       speed: float | None = None, orders: Sequence[int] = (0,), offset: float = 0.0,
                       report: Callable[[str], None] | None = None) -> Receptances:
    """Receptances of the case's track against frequency (``fourail receptance``).

    Without `speed`: the stationary receptance at the rail points `positions` of a load at each point (point
    receptance) or at `force_at` (transfer). With `speed`: the moving-load quasi-receptances
    ``r_m(2 pi f; offset)`` of paper Eq. (12), by the case's ``[solver]`` method and tolerances.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    frequencies : sequence of float (frequencies [Hz])
    positions : sequence of float, optional
        Stationary response points [m] (default ``0`` and ``L/2``).
    force_at : float, optional (stationary load point [m])
    speed : float, optional (load speed [m/s]: moving-load receptances)
    orders : sequence of int (orders ``m`` of the moving-load receptance)
    offset : float (observation point ``d`` [m] ahead of the moving load)
    report : callable, optional (receives a status line before a moving-load computation)

    Returns
    -------
    Receptances
    """
    case = as_case(case)  # a super-cell track: moving-load orders in harmonics of c/S_L
    track = case.track
    f = check_finite_array("frequencies", np.atleast_1d(np.asarray(frequencies, dtype=float)))
    if speed is None:
        L = track.sleeper_spacing
        x = np.array([0.0, 0.5 * L]) if positions is None else np.atleast_1d(np.asarray(positions, dtype=float))
        if case.layout is None:
            from ..receptance.stationary import stationary_receptance

            alpha = stationary_receptance(track, 2 * math.pi * f, x, load_position=force_at)
        else:
            from ..receptance.supercell import supercell_transfer_receptance

            if force_at is not None and np.ndim(force_at) != 0:
                raise InputError("force_at (--force-at) must be a single position in m")
            alpha = supercell_transfer_receptance(case.layout_track, 2 * math.pi * f, x,
                                                  x if force_at is None else force_at)
        return Receptances(f, alpha, positions=x, force_position=force_at, inputs=Inputs.of(case))
    from ..receptance.moving import moving_receptance

    if force_at is not None:
        raise InputError("--force-at applies to stationary receptances (without --speed)")
    if positions is not None:
        raise InputError("--positions applies to stationary receptances; with --speed use --offset")
    orders = np.atleast_1d(np.asarray(orders, dtype=int))
    took = format_duration(SECONDS_PER_MOVING_FREQUENCY * f.size)
    report_to(report)(f"moving-load receptances at {speed:g} m/s for {f.size} frequencies (about {took}) ...")
    moving = case.layout_track
    r = moving_receptance(moving, speed, 2 * math.pi * f, orders, offset, case.solver)
    return Receptances(f, r, speed=float(speed), orders=orders, offset=float(offset), inputs=Inputs.of(case),
                       supercell_length=None if case.layout is None else moving.length)
