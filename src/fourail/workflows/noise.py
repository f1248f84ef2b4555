"""What people hear: rolling-noise sound power, the ISO 3095 pass-by level and the CNOSSOS-EU transfer functions."""

from __future__ import annotations

import os
from dataclasses import replace
from typing import Callable

from ..io.case import Case
from ..noise.sound import RollingNoise
from ..outputs import Inputs
from ._case import as_case, report_to, solving_track

__all__ = ["compute_noise"]


def compute_noise(case: Case | str | os.PathLike | None = None, *, vehicles: int | None = None,
                  train_length: float | None = None, report: Callable[[str], None] | None = None,
                  progress: Callable[[float], None] | None = None, jobs: int = 1) -> RollingNoise:
    """Sound power of rail, sleepers and wheels, the pass-by level and the transfer functions (``fourail noise``).

    The interaction is solved first (`fourail.solve`); the rail's and sleepers' vibration over a pass follows
    exactly from its series (`fourail.receptance.passage`), the wheels' from their receptance. Radiation, receiver,
    train and bands are the case's ``[noise]`` table (`fourail.noise.sound.NoiseSetup`); the force is spread
    over the contact patch of the case's ``[contact_filter]``; the wheels radiate with the rolling radius of
    ``[[wheels]] wheel_radius`` when every wheel gives the same one and ``[noise]`` none.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    vehicles : int, optional
        Vehicles of the passing train (default ``[noise] vehicles``).
    train_length : float, optional
        A measured train length [m] instead (default ``[noise] train_length``).
    report : callable, optional (receives a status line once the input is checked)
    progress : callable, optional (called with the fraction done, 0..1)
    jobs : int
        Worker processes of the vibration integrals (0: one per CPU; 1: this process).

    Returns
    -------
    RollingNoise
    """
    from ..noise.sound import NoiseSetup, rolling_noise
    from ..solver.interaction import InteractionSolver

    case = as_case(case)  # a super-cell track: sleepers one by one, rail dampers in the rail
    track = solving_track(case)
    setup = case.noise if case.noise is not None else NoiseSetup()
    setup = _wheel_radius_of_the_case(case, setup)
    if vehicles is not None:
        setup = replace(setup, vehicles=vehicles, train_length=None)
    if train_length is not None:
        setup = replace(setup, train_length=train_length)
    report_to(report)(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = InteractionSolver(track, case.wheels, case.speed, settings=case.solver).solve(case.roughness)
    if progress is not None:
        progress(0.1)
    cf = case.contact_filter
    noise = rolling_noise(track, result, setup, contact_half_length=None if cf is None else cf.half_length,
                          contact_weighting="pressure" if cf is not None and cf.weighting == "pressure" else "uniform",
                          progress=progress, jobs=jobs)
    solved = tuple(result.warnings())
    tables = {"noise": setup.to_table()}
    return replace(noise, notes=solved + tuple(n for n in noise.notes if n not in solved),
                   inputs=Inputs.of(case, **tables))


def _wheel_radius_of_the_case(case: Case, setup):
    """`setup` with the wheels' own rolling radius (their Hertz ``wheel_radius``) unless ``[noise]`` gives one."""
    tables = case.tables or {}
    noise = tables.get("noise") or {}
    radii = {w.get("wheel_radius") for w in tables.get("wheels") or [] if isinstance(w, dict)} - {None}
    if "wheel_radius" in noise or len(radii) != 1:
        return setup
    radius = float(radii.pop())
    if not 0.05 <= radius <= 2.0:
        return setup
    return replace(setup, radiation=replace(setup.radiation, wheel_radius=radius))
