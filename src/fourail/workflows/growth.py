"""Roughness growth by wear: the growth rates of the linearised map and the evolution pass group by pass group."""

from __future__ import annotations

import os
from dataclasses import replace
from typing import Callable, Sequence

from ..growth.results import GrowthEvolution, GrowthRates
from ..io.case import Case
from ..io.resolved import wear_table
from ..outputs import Inputs
from ..errors import InputError
from ._case import as_case, report_to

__all__ = ["compute_growth_rates", "evolve_roughness", "growth_model", "MIN_DEFAULT_PERIOD_BAYS"]

#: Shortest default period [bays] of the growth computation (``[wear] period_bays`` not given).
MIN_DEFAULT_PERIOD_BAYS = 20


def growth_model(case: Case):
    """The `fourail.growth.GrowthModel` of a case's ``[wear]`` and ``[[traffic]]``, and its linearisation.

    Without ``[wear] period_bays`` the period is the roughness's, repeated to at least
    `MIN_DEFAULT_PERIOD_BAYS` bays (else a smooth rail would give the sleeper harmonics ``L/k`` only).

    Parameters
    ----------
    case : Case

    Returns
    -------
    model : GrowthModel
    linearisation : {"smooth", "static"}
    """
    from ..growth.model import GrowthModel

    from ..io.growth_table import growth_setup

    setup = case.growth if case.growth is not None else growth_setup({}, case.wheels, case.speed)
    track = case.layout_track
    S = 1 if case.layout is None else case.layout.bays  # a super-cell track: periods of S bays
    Nr = case.roughness.period_bays(track.period)
    if setup.period_bays is not None and setup.period_bays % S:
        raise InputError(f"wear.period_bays = {setup.period_bays} must be a whole number of super-cells "
                         f"(a multiple of track.supercell.bays = {S})")
    cells = -(-MIN_DEFAULT_PERIOD_BAYS // S)  # periods in the default's bays, rounded up
    N = setup.period_bays // S if setup.period_bays else Nr * -(-cells // Nr)
    if N % Nr:
        raise InputError(f"wear.period_bays = {N * S} must be a multiple of the roughness period ({Nr * S} bays)")
    model = GrowthModel(track, setup.traffic, setup.wear, N, case.harmonics, settings=case.solver)
    return model, setup.linearisation


def _inputs(case: Case) -> Inputs:
    """The inputs of a growth computation: the case with its ``[wear]`` table filled in."""
    from ..io.growth_table import growth_setup

    setup = case.growth if case.growth is not None else growth_setup({}, case.wheels, case.speed)
    return Inputs.of(case, wear=wear_table(setup))


def _describe(model) -> str:
    n = len(model.traffic)
    S = getattr(getattr(model.track, "cell", None), "bays", 1)
    period = (f"N = {model.period_bays} bays" if S == 1 else
              f"N = {model.period_bays} super-cells of {S} bays, K in harmonics of c/S_L")
    return f"growth: {n} traffic entr{'y' if n == 1 else 'ies'}, {period}, K = {model.harmonics}, {model.wear!r}"


def compute_growth_rates(case: Case | str | os.PathLike | None = None, *,
                         report: Callable[[str], None] | None = None) -> GrowthRates:
    """Growth rate of every roughness pattern of the period under the case's traffic and wear law.

    Rates are dB per 10^6 axle passes of the linearised wear map (``fourail growth --rates``).

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    report : callable, optional (receives a status line once the model is built)

    Returns
    -------
    GrowthRates
    """
    from ..growth.rates import growth_rates

    case = as_case(case)  # a super-cell track: periods and harmonics of S_L
    model, about = growth_model(case)
    report_to(report)(_describe(model))
    return replace(growth_rates(model, about=about), inputs=_inputs(case))


def evolve_roughness(case: Case | str | os.PathLike | None = None, *, passes: float = 1e6, updates: int = 100,
                     at: Sequence[float] | None = None, report: Callable[[str], None] | None = None,
                     progress: Callable[[float], None] | None = None) -> GrowthEvolution:
    """Evolve the case's roughness by the full wear law over `passes` axle passes (``fourail growth``).

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    passes : float (axle passes of the run, > 0 and at most `fourail.growth.evolution.MAX_PASSES`)
    updates : int
        Pass groups (re-solves), ``1..MAX_UPDATES`` and at most `passes`.
    at : sequence of float, optional
        Axle passes in ``0..passes`` at which profile and spectrum are kept (default: a tenth, a third and all
        of `passes`; the start is always kept).
    report : callable, optional
        Receives a status line once the model is built, and the estimated time after the first update.
    progress : callable, optional (called with the fraction done after every update)

    Returns
    -------
    GrowthEvolution
        With the growth rates of the same model (``rates``).
    """
    from ..growth.evolution import evolve
    from ..growth.rates import growth_rates

    from ..growth.evolution import MAX_PASSES, check_updates

    if isinstance(passes, bool) or not (isinstance(passes, (int, float)) and 0 < passes <= MAX_PASSES):
        raise InputError(f"--passes must be > 0 and at most {MAX_PASSES:g} axle passes, got {passes!r}")
    updates = check_updates(updates, "--updates")
    if updates > passes:
        raise InputError(f"--updates {updates} is more than --passes {passes:g}: a pass group holds at least one "
                         "axle pass; lower --updates")
    at = [passes / 10, passes / 3, passes] if at is None else [float(v) for v in at]
    if at and (min(at) < 0 or max(at) > passes):
        raise InputError(f"--at must lie in 0..--passes = {passes:g} axle passes, got {at!r}")
    case = as_case(case)  # a super-cell track: periods and harmonics of S_L
    model, about = growth_model(case)
    report_to(report)(_describe(model))
    rates = replace(growth_rates(model, about=about), inputs=_inputs(case))
    apc = model.axles_per_cycle
    cycles = passes / apc
    evo = evolve(model, case.roughness, cycles, updates, outputs=[0.0, *(min(p / apc, cycles) for p in at)],
                 progress=progress, report=report)
    return replace(evo, rates=rates, inputs=_inputs(case))
