"""The contact-force workflows: a case solved, swept over speeds and frequencies, and in bands."""

from __future__ import annotations

import os
import time
from dataclasses import replace
from typing import Any, Callable

from ..errors import InputDroppedWarning, WarningMessage, issue
from ..io.case import Case
from ..outputs import Inputs
from ..results.bands import BandLevels, band_levels
from ..results.interaction import InteractionResult
from ..results.sweep import SpeedSweep
from ..errors import InputError
from ._case import as_case, report_to, solving_track

__all__ = ["solve", "sweep", "compute_bands"]

CaseLike = Case | str | os.PathLike | None


def solve(case: CaseLike = None, *, existence: bool = False, report: Callable[[str], None] | None = None,
          solver: Any = None) -> InteractionResult:
    """Solve a case: the wheel/rail force coefficients of the Fourier series (``fourail run``).

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    existence : bool
        Also check existence and uniqueness of the periodic solution (paper Eq. 32) over 4 values of
        ``sigma``; verdict in ``result.existence.passed``.
    report : callable, optional (receives a status line once the input is checked)
    solver : InteractionSolver, optional
        A solver of the same track, wheels, speed and settings whose factorised blocks are reused.

    Returns
    -------
    InteractionResult
        With the case (``inputs``) and the wall times (``timing_s``); its warnings are issued.
    """
    from ..solver.interaction import InteractionSolver

    case = as_case(case)  # a super-cell track: harmonics of c/S_L, roughness over super-cells
    t0 = time.perf_counter()
    track = solving_track(case)
    if solver is None:
        solver = InteractionSolver(track, case.wheels, case.speed, settings=case.solver)
    elif not (solver.track == track and solver.wheels == case.wheels and solver.speed == case.speed
              and solver.settings == case.solver):
        raise InputError("solver: the solver given must be of the case's track, wheels, speed and [solver] settings")
    report_to(report)(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics} ...")
    result = solver.solve(case.roughness, check_existence=existence)
    notes = result.notes
    if case.timedomain_options.table:
        keys = ", ".join(k for k, _ in case.timedomain_options.table)
        notes += (issue(f"[timedomain] ({keys}) is used by fourail simulate and crosscheck only; fourail run "
                        "ignores it", InputDroppedWarning),)
    timing = {"receptances": solver.timing["receptances"], "solve": solver.timing["solve"],
              "total": time.perf_counter() - t0}
    return replace(result, notes=notes, timing_s=timing, inputs=Inputs.of(case))


def sweep(case: CaseLike = None, *, jobs: int | None = None, progress: bool | Callable[[int, int], None] = False,
          executor: Any = None, blas_threads: int | None = 1) -> SpeedSweep:
    """Force at the excitation frequency of harmonic roughnesses over frequencies and speeds (``fourail sweep``).

    Speeds, frequencies, amplitude, largest period and truncation are the case's ``[sweep]`` table (change
    them with `fourail.Case.with_tables`); the case's own roughness is not used.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    jobs : int, optional
        Worker processes over the speeds (default: 2 for several speeds, 1 for one).
    progress : bool or callable
        A progress display on stderr, or a callable receiving ``(done, total)`` speeds.
    executor : concurrent.futures.Executor, optional
        Runs the speeds instead of `jobs` (e.g. a Dask client's executor).
    blas_threads : int or None
        BLAS threads of each speed, in this process (``jobs = 1``) as in every worker (None: leave them).

    Returns
    -------
    SpeedSweep
    """
    import numpy as np

    from ..io.sweep_table import sweep_setup
    from ..solver.sweep import sweep_speeds

    case = as_case(case)  # a super-cell track: the grid (k + n/N) c/S_L
    setup = case.sweep if case.sweep is not None else sweep_setup({}, case.speed)
    speeds = np.asarray(setup.speeds, dtype=float)
    jobs = jobs if jobs is not None else (2 if speeds.size > 1 else 1)
    t0 = time.perf_counter()
    sweeps = sweep_speeds(case.layout_track, case.wheels, speeds, setup.frequency_hz(), jobs=jobs, progress=progress,
                          executor=executor, amplitude=setup.amplitude, max_bays=setup.max_bays,
                          harmonics=setup.harmonics, settings=case.solver, blas_threads=blas_threads)
    return SpeedSweep(tuple(sweeps), time.perf_counter() - t0, Inputs.of(case))


def compute_bands(case: CaseLike = None, *, wheel: int = 0, all_bands: bool = False,
                  report: Callable[[str], None] | None = None) -> BandLevels:
    """Force levels and total effective roughness in 1/3-octave bands, over realisations (``fourail bands``).

    Every realisation (``[roughness] realisations``) is solved with one factorised solver. Force levels are
    dB of the rms re 1 N, with their statistics over the realisations; the total effective roughness (actual
    plus equivalent to the moving axle load) is dB re 1 um.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    wheel : int
        Wheel index (0-based, order of ``[[wheels]]``).
    all_bands : bool
        Also list bands only partly inside the truncation (``K c/L``, ``L/(K+1)``).
    report : callable, optional (receives a status line once the input is checked)

    Returns
    -------
    BandLevels
        Its warnings (loss of contact in any realisation, the truncation check of the first) are issued.
    """
    from ..errors import ContactLossWarning
    from ..solver.interaction import InteractionSolver
    from ..solver.realisations import solve_realisations

    case = as_case(case)  # a super-cell track: harmonics of c/S_L
    if not isinstance(wheel, int) or not (0 <= wheel < len(case.wheels)):
        raise InputError(f"--wheel must be in 0..{len(case.wheels) - 1} (wheels from 0 in [[wheels]] order), "
                         f"got {wheel}")
    roughnesses = list(case.realisations)
    R = len(roughnesses)
    report_to(report)(f"solving: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, K = {case.harmonics}, "
                      f"{R} roughness realisation{'s' if R > 1 else ''} ...")
    solver = InteractionSolver(solving_track(case), case.wheels, case.speed, settings=case.solver)
    results = solve_realisations(solver, roughnesses)
    notes = []
    for i, r in enumerate(results, start=1):  # loss of contact in any realisation, the others of the first
        where = f"realisation {i}, " if R > 1 else ""
        notes += [WarningMessage(where + m, ContactLossWarning) for m in r.warnings()
                  if m.category is ContactLossWarning]
    notes += [m for m in results[0].warnings() if m.category is not ContactLossWarning]
    for m in notes:
        issue(m)
    return band_levels(results, wheel, complete=not all_bands, contact_filter=case.contact_filter,
                       notes=tuple(notes), inputs=Inputs.of(case))
