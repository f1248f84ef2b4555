"""What the track feels: the EN 15461 decay rates and the responses of rail and supports during a pass-by."""

from __future__ import annotations

import os
from dataclasses import replace
from typing import Callable, Sequence

from ..components.supercell import SupercellTrack
from ..io.case import Case
from ..outputs import Inputs
from ..track_response.decay import DecayRates
from ..track_response.fixed_points import PassBy
from ._case import as_case, report_to, solving_track

__all__ = ["compute_decay_rates", "compute_passby"]


def compute_decay_rates(case: Case | str | os.PathLike | None = None, *, fmin: float = 50.0, fmax: float = 5000.0,
                        per_band: int = 24, bay: int = 0) -> DecayRates:
    """Track decay rates per one-third-octave band (EN 15461) of the case's track (``fourail decay``).

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    fmin, fmax : float (bands whose centres lie in ``[fmin, fmax]`` [Hz])
    per_band : int (narrow-band frequencies averaged per band)
    bay : int (the bay of a super-cell track whose mid-span holds the accelerometer, ``0 .. S-1``)

    Returns
    -------
    DecayRates
        With each band marked against the ISO 3095 minimum.
    """
    from ..track_response.decay import track_decay_rates

    case = as_case(case)
    rates = track_decay_rates(case.layout_track, bay=bay, fmin=fmin, fmax=fmax, frequencies_per_band=per_band)
    return replace(rates, inputs=Inputs.of(case))


def compute_passby(case: Case | str | os.PathLike | None = None, positions: Sequence[float] = (0.3,),
                   sleepers: Sequence[int] = (0,), *, extra_orders: int = 8, samples_per_bay: int | None = None,
                   margin_bays: float = 30.0, fmin: float = 20.0, fmax: float = 5000.0,
                   damping: str | None = None, report: Callable[[str], None] | None = None,
                   progress: Callable[[float], None] | None = None) -> PassBy:
    """Rail, pad, sleeper and ballast responses at fixed points as the case's wheels pass (``fourail passby``).

    The interaction is solved first (`fourail.solve`); the responses are its series evaluated at the points.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    positions : sequence of float (rail points ``x`` [m])
    sleepers : sequence of int
        Sleeper indices ``j`` (``x = jL``; on a super-cell track sleeper ``j mod S`` of super-cell ``j // S``,
        each with its own support: `fourail.track_response.supercell_passby`).
    extra_orders : int (response orders kept beyond ``+-K``, 0..100)
    samples_per_bay : int, optional (time samples per ``L/c``; default ``4 (K + extra_orders) + 4``)
    margin_bays : float
        The record runs from the first wheel this many bays ahead of the first point to the last wheel as far
        past the last point.
    fmin, fmax : float (range [Hz] of the one-third-octave band levels)
    damping : {"hysteretic", "constant", "viscous", "causal"}, optional
        The damping law of the pass-by (its other keys, ``damping_band`` ..., the case's). Default: the case's
        when its ``[track]`` names one, else ``"causal"`` (`fourail.components.Damping`: a static limit that is
        the static track, so slow passes and the rail ahead of the wheels are right; the contact-force solve's
        default stays hysteretic, the paper's).
    report : callable, optional (receives a status line once the input is checked)
    progress : callable, optional
        Called with the fraction of the pass-by evaluated (0..1).

    Returns
    -------
    PassBy
    """
    from ..solver.interaction import InteractionSolver
    from ..track_response.fixed_points import check_passby, passby

    case = as_case(case)  # a super-cell track: every sleeper with its own support
    named = "damping" in (((case.spec if case.tables is None else case.tables) or {}).get("track") or {})
    kind = damping if damping is not None else (case.track.damping.kind if named else "causal")
    if kind != case.track.damping.kind:
        case = (replace(case, track=case.track.with_damping(kind), spec=None) if getattr(case, "_built", False)
                else case.with_tables(track={"damping": kind}))
    track = solving_track(case)
    if case.layout is None:
        check_passby(case.track, [w.position for w in case.wheels], case.speed, case.harmonics, positions, sleepers,
                     extra_orders=extra_orders, samples_per_bay=samples_per_bay, margin_bays=margin_bays,
                     period_bays=case.roughness.period_bays(case.track.sleeper_spacing))
    report_to(report)(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = InteractionSolver(track, case.wheels, case.speed, settings=case.solver).solve(case.roughness)
    if not isinstance(track, SupercellTrack):
        pb = passby(case.track, result, positions, sleepers, extra_orders=extra_orders,
                    samples_per_bay=samples_per_bay, margin_bays=margin_bays, fmin=fmin, fmax=fmax,
                    settings=case.solver, progress=progress)
    else:
        from ..track_response.supercell import supercell_passby

        pb = supercell_passby(track, result, positions, sleepers, extra_orders=extra_orders,
                              samples_per_bay=samples_per_bay, margin_bays=margin_bays, fmin=fmin, fmax=fmax,
                              progress=progress)
    solved = tuple(result.warnings())  # the interaction's own (truncation, contact loss), with their categories
    return replace(pb, notes=solved + tuple(n for n in pb.notes if n not in solved), inputs=Inputs.of(case))
