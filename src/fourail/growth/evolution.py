"""Nonlinear evolution of the roughness: the full wear law, pass group by pass group, factorisations kept.

Each update solves every traffic entry with the current roughness, evaluates the wear law on the force
along the period and removes ``g`` times the depth of one cycle, ``g`` the cycles of the group: an
explicit (Euler) step in the number of passes, converging as ``g`` is reduced.
"""

from __future__ import annotations

import time
from typing import Callable, Sequence

import numpy as np

from ..errors import ContactLossWarning, FourailWarning, WarningMessage
from ..roughness.periodic import Roughness
from ..roughness.spectrum import analyse_profile
from ..errors import InputError
from ..validation import check_finite
from .model import LINEAR_CONTACT_RANGE, GrowthModel
from .results import GrowthEvolution

__all__ = ["evolve", "roughness_lines", "MAX_UPDATES", "MAX_PASSES"]

#: Most pass groups (re-solves) of an evolution: 1000 updates of the locomotive on a 20-bay period take
#: about 3 s, so this bound is minutes to hours; the explicit step has converged far below it.
MAX_UPDATES = 100_000
#: Most axle passes of an evolution: a rail's life is of the order of 1e8 axle passes.
MAX_PASSES = 1e10


def roughness_lines(model: GrowthModel, roughness: Roughness | np.ndarray | None) -> np.ndarray:
    """Coefficients ``Z[n, k + K]`` [m] of ``roughness`` on the model's period.

    Parameters
    ----------
    model : GrowthModel
        Its period ``N`` and truncation ``K``.
    roughness : Roughness, array or None
        A periodic roughness whose period divides ``N`` bays, an ``(N, 2K+1)`` array, or None (smooth).

    Returns
    -------
    numpy.ndarray
        Complex ``(N, 2K+1)``; lines without their conjugate partner set to 0.
    """
    N, K = model.period_bays, model.harmonics
    if roughness is None:
        return np.zeros((N, 2 * K + 1), dtype=complex)
    if isinstance(roughness, np.ndarray):
        Z = np.asarray(roughness, dtype=complex)
        if Z.shape != (N, 2 * K + 1):
            raise InputError(f"roughness coefficients must have shape {(N, 2 * K + 1)}, got {Z.shape}")
        return np.where(model.paired, Z, 0.0)
    L = model.track.period
    Nr = roughness.period_bays(L)
    if N % Nr:
        raise InputError(f"wear.period_bays = {N} must be a multiple of the roughness period ({Nr} bays)")
    Zr = roughness.coefficients(L, K)
    q = (np.arange(-K, K + 1)[None, :] * Nr + np.arange(Nr)[:, None]) * (N // Nr)
    Z = np.zeros((N, 2 * K + 1), dtype=complex)
    n = q % N
    Z[n, (q - n) // N + K] = Zr
    return np.where(model.paired, Z, 0.0)


def _spectrum(model: GrowthModel, Z: np.ndarray):
    z = model.to_samples(Z)
    if not np.any(z):
        return None
    try:
        return analyse_profile(model.positions(), z, model.period_length)
    except InputError:
        return None


def check_updates(updates: int, name: str = "updates") -> int:
    """`updates` as an int if it is a whole number in ``1..MAX_UPDATES``, else an `InputError` naming `name`.

    Parameters
    ----------
    updates : int (pass groups of an evolution)
    name : str (the field or option, e.g. ``"--updates"``)

    Returns
    -------
    int
    """
    if not isinstance(updates, (int, np.integer)) or isinstance(updates, bool) or not 1 <= updates <= MAX_UPDATES:
        raise InputError(f"{name} must be an integer in 1..{MAX_UPDATES} (pass groups, one solve each), "
                         f"got {updates!r}")
    return int(updates)


def _check_schedule(cycles: float, updates: int, outputs: Sequence[float] | None) -> list[float]:
    cycles = check_finite("growth.passes", cycles)
    if cycles < 0:
        raise InputError(f"growth.passes must be >= 0, got {cycles!r}")
    check_updates(updates, "growth.updates")
    outs = sorted({float(o) for o in (outputs or [cycles])} | {0.0})
    if outs[-1] > cycles * (1 + 1e-12) or outs[0] < 0:
        raise InputError(f"growth output passes must lie in 0..{cycles:g}, got {outputs!r}")
    return outs


def evolve(
    model: GrowthModel,
    initial: Roughness | np.ndarray | None = None,
    cycles: float = 1e6,
    updates: int = 100,
    *,
    outputs: Sequence[float] | None = None,
    progress: Callable[[float], None] | None = None,
    report: Callable[[str], None] | None = None,
) -> GrowthEvolution:
    """Evolve the roughness over ``cycles`` traffic cycles in ``updates`` pass groups.

    Parameters
    ----------
    model : GrowthModel
    initial : Roughness, array or None
        Initial roughness (see `roughness_lines`).
    cycles : float
        Traffic cycles to run (a cycle is each entry's passes once), >= 0.
    updates : int
        Pass groups (re-solves), >= 1; each is ``cycles / updates`` cycles.
    outputs : sequence of float, optional
        Cycle counts at which the profile is kept (rounded to the nearest update); default the start and end.
    progress : callable, optional
        Called with the fraction done after every update.
    report : callable, optional
        Receives, after the first update, a status line with the estimated time of the whole evolution.

    Returns
    -------
    GrowthEvolution
    """
    outs = _check_schedule(cycles, updates, outputs)
    t0 = time.perf_counter()
    s0, w0 = model.timing["solve"], model.timing["wear"]
    Z = roughness_lines(model, initial)
    g = cycles / updates
    at = sorted({int(round(o / g)) if g > 0 else 0 for o in outs})
    snaps, mean, lo, hi = {}, 0.0, np.inf, -np.inf
    for u in range(updates + 1):
        H, m, fr = model.cycle_wear(Z)
        lo, hi = min(lo, fr[0]), max(hi, fr[1])
        if u in at:
            snaps[u] = (Z.copy(), fr, mean)
        if u == updates or u > at[-1]:
            break
        if model.wear.scale != 0.0:
            Z = Z - g * H
            mean += g * m
        if u == 0 and report is not None and updates > 1:
            from ..resources import format_duration

            each = time.perf_counter() - t0
            report(f"growth: {updates} updates of about {format_duration(each)} each, about "
                   f"{format_duration(each * updates)} in all")
        if progress is not None:
            progress((u + 1) / updates)
    warn = _warnings(lo, hi)
    apc = model.axles_per_cycle
    keys = sorted(snaps)
    total = time.perf_counter() - t0
    return GrowthEvolution(
        cycles=tuple(u * g for u in keys), axle_passes=tuple(u * g * apc for u in keys),
        coefficients=tuple(snaps[u][0] for u in keys), spectra=tuple(_spectrum(model, snaps[u][0]) for u in keys),
        force_range=tuple(snaps[u][1] for u in keys), mean_wear_m=tuple(snaps[u][2] for u in keys),
        period_length=model.period_length, updates=int(updates), warnings_list=tuple(warn),
        timing_s={"total": total, "solves": model.timing["solve"] - s0, "wear": model.timing["wear"] - w0},
        positions=model.positions(), profiles=tuple(model.to_samples(snaps[u][0]) for u in keys),
        traffic=tuple(model.traffic),
    )


def _warnings(lo: float, hi: float) -> list[WarningMessage]:
    out = []
    if lo <= 0.0:
        out.append(WarningMessage(
            f"minimum contact force {lo:.3g} W <= 0 during the evolution: loss of contact (no wear there), "
            "the linear interaction model is not valid", ContactLossWarning))
    elif max(hi - 1.0, 1.0 - lo) > LINEAR_CONTACT_RANGE:
        out.append(WarningMessage(
            f"the contact force ranges over {lo:.3g}..{hi:.3g} W, beyond the linear contact range "
            f"(+-{LINEAR_CONTACT_RANGE:g} W): the roughness is too large for the linearised contact spring",
            FourailWarning))
    return out
