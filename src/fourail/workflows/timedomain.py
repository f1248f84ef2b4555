"""The independent time-domain model on a case, alone and against the Fourier-series solution.

Its exact dashpots represent ``viscous`` damping and its Maxwell arms ``causal`` damping: another damping of the
case (hysteretic, constant) is converted to viscous at the case's reference frequency, with a
`fourail.errors.DampingConversionWarning`.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import asdict
from typing import Any, Callable

import numpy as np

from ..components.track import Track
from ..errors import DampingConversionWarning, InputDroppedWarning, WarningMessage, issue
from ..export import jsonable
from ..io.case import Case, timedomain_table
from ..lines import line_orders
from ..outputs import Inputs
from ..results.crosscheck import CrossCheck
from ..timedomain.history import Simulation
from ..errors import InputError
from ..validation import check_integer
from ._case import as_case, report_to, solving_track

__all__ = ["simulate", "cross_check", "viscous_track", "reported_harmonics"]


def viscous_track(track: Track) -> tuple[Track, WarningMessage | None]:
    """`track` with damping the time-domain model holds exactly (``viscous`` or ``causal`` kept; the others made
    ``viscous``), and the (not issued) warning saying so when its damping was converted.

    Viscous damping equals the hysteretic ``k(1 + i eta sgn omega)`` at the reference frequency only: smaller
    below it, larger above.

    Parameters
    ----------
    track : Track (the case's track)

    Returns
    -------
    track : Track
        With ``viscous`` damping (the same reference frequency) or its own ``causal`` damping.
    warning : WarningMessage or None
        A `DampingConversionWarning` naming ``f_ref``; None when the damping was kept.
    """
    kind = track.damping.kind
    if kind in ("viscous", "causal"):  # exact dashpots, or Maxwell arms
        return track, None
    f_ref = track.damping.reference_frequency
    message = (f"damping converted: the case's '{kind}' damping is replaced by 'viscous' k(1 + i eta f/f_ref) "
               f"with f_ref = {f_ref:g} Hz (equal to '{kind}' only at f_ref; lower below, higher above), as the "
               "time-domain model has exact dashpots only; set [track] damping_reference_frequency to the "
               "frequency of interest, or damping = \"viscous\" to solve both ways with the same damping")
    return track.with_damping("viscous"), WarningMessage(message, DampingConversionWarning)


def reported_harmonics(roughness: Any, speed: float, sleeper_spacing: float, fundamental_frequency: float) -> int:
    """Harmonics of ``f1`` a time-domain run reports: up to ``max(8 c/L, 1.5 x the highest roughness frequency)``.

    Parameters
    ----------
    roughness : Roughness or None
        The roughness (its lines up to order 400).
    speed, sleeper_spacing, fundamental_frequency : float (``c`` [m/s], ``L`` [m] and ``f1`` [Hz])

    Returns
    -------
    int
    """
    fmax = 8 * speed / sleeper_spacing
    if roughness is not None:
        Z = roughness.coefficients(sleeper_spacing, 400)
        if np.any(Z):
            f = line_orders(Z.shape[0], 400) * speed / sleeper_spacing
            fmax = max(fmax, 1.5 * float(np.max(np.abs(f[Z != 0]))))
    return int(math.floor(fmax / fundamental_frequency + 1e-9))


def _timedomain_setup(case: Case) -> tuple:
    """The viscous track, the damping conversion note, the checked time-domain settings and periods."""
    from ..timedomain.settings import TimeDomainSettings

    track, converted = viscous_track(case.track)
    if converted is not None:
        issue(converted)
    options = case.timedomain_options
    return track, converted, TimeDomainSettings(**options.settings_kwargs()), options.periods


def simulate(case: Case | str | os.PathLike | None = None, *, contact: str | None = None,
             harmonics: int | None = None, report: Callable[[str], None] | None = None,
             progress: bool | Callable[[float], None] | None = None) -> Simulation:
    """Run a case by the independent finite-element time-domain model (``fourail simulate``).

    The case's ``[timedomain]`` table sets mesh, time step, lead-in, periods, harmonics and contact law. A
    ``[track.supercell]`` of sleepers with their own supports (a hanging sleeper, mixed pads), bays of their own
    lengths and ``[[track.dampers]]`` on rail nodes are modelled sleeper by sleeper, bay by bay and damper by damper.

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    contact : {"linear", "hertz"}, optional
        Contact law (default: ``[timedomain] contact``, else linear).
    harmonics : int, optional
        Harmonics of the fundamental reported (default: ``[timedomain] harmonics``, else `reported_harmonics`).
    report : callable, optional
        Receives status lines (what runs, then the size and time of the run).
    progress : bool or callable, optional
        Progress of the run (as for `fourail.timedomain.simulate`).

    Returns
    -------
    Simulation

    Raises
    ------
    SimulationError
        If the time-domain run stops (instability, reflections).
    """
    from ..timedomain.simulation import simulate as run

    case = as_case(case)  # [track.supercell] sleepers, bays and dampers: the model takes them
    track, converted, settings, periods = _timedomain_setup(case)
    options = case.timedomain_options
    contact = contact or options.contact
    n = options.harmonics if harmonics is None else harmonics
    if n is not None:
        check_integer("harmonics", n)
    roughness = None if case.roughness.is_smooth() else case.roughness
    say = report_to(report)
    say(f"fourail simulate: {len(case.wheels)} wheel(s) at {case.speed:g} m/s, {contact} contact, "
        f"{'smooth rail' if roughness is None else type(roughness).__name__.lower() + ' roughness'}")
    result = run(track, list(case.wheels), case.speed, roughness=roughness, contact=contact, periods=periods,
                 settings=settings, progress=progress, cell=case.layout)
    if n is None:
        L = track.sleeper_spacing
        n = reported_harmonics(roughness, case.speed, L, result.fundamental_frequency)
    lead = result.lead_in
    size = f"{result.dofs} DOFs, {result.time.size - 1} steps of {result.time_step:.4g} s, {result.runtime_s:.2f} s"
    say(f"{size}; lead-in {lead.time_s:.3g} s ({'converged' if lead.converged else 'NOT converged'})"
        if lead is not None and lead.automatic else size)
    damping = {"kind": track.damping.kind, "reference_frequency_hz": track.damping.reference_frequency,
               "converted": converted is not None, "from": case.track.damping.kind}
    notes = tuple(case.notes) + ((converted,) if converted is not None else ())
    table = timedomain_table(dict(options.table), settings, contact=contact, harmonics=int(n), periods=periods)
    return Simulation(result, int(n), damping, jsonable(asdict(settings)), track.sleeper_spacing, notes,
                      Inputs.of(case, timedomain=table))


def cross_check(case: Case | str | os.PathLike | None = None, *, threshold: float = 1e-3,
                n_harmonics: int | None = None, fundamental_frequency: float | None = None,
                report: Callable[[str], None] | None = None,
                progress: bool | Callable[[float], None] | None = None) -> CrossCheck:
    """Solve a case by the Fourier series and by the time-domain model, and compare the force harmonics.

    Both use viscous damping (or the case's causal law), a linear contact spring and rigid wheels; the
    time-domain settings are the case's ``[timedomain]`` table (``fourail crosscheck``).

    Parameters
    ----------
    case : Case, case-file path, or None for the default case
    threshold : float
        Components below this fraction of a wheel's largest are not listed, in (0, 1).
    n_harmonics : int, optional
        Harmonics ``f1 .. n f1`` compared (default `reported_harmonics`).
    fundamental_frequency : float, optional
        ``f1`` [Hz] (default ``c / (N L)``, ``N`` the roughness period).
    report : callable, optional (receives a status line between the two solutions)
    progress : bool or callable, optional (progress of the time-domain run)

    Returns
    -------
    CrossCheck

    Raises
    ------
    SimulationError
        If the time-domain run stops.
    """
    from ..solver.interaction import InteractionSolver
    from ..timedomain.simulation import simulate as run

    if not (0 < threshold < 1):
        raise InputError(f"--threshold must be in (0, 1), got {threshold!r}")
    case = as_case(case)  # both models take the super-cell's sleepers, bays and dampers
    track, converted, settings, periods = _timedomain_setup(case)
    wheels = list(case.wheels)
    L = track.sleeper_spacing
    fs_track = solving_track(case, track)  # the viscous track with the case's layout
    t0 = time.perf_counter()
    fs = InteractionSolver(fs_track, wheels, case.speed, settings=case.solver).solve(case.roughness)
    t_fs = time.perf_counter() - t0
    f1 = (case.speed / (fs.period_bays * fs.sleeper_spacing) if fundamental_frequency is None
          else float(fundamental_frequency))
    smooth = case.roughness.is_smooth()
    n = reported_harmonics(None if smooth else case.roughness, case.speed, L, f1) if n_harmonics is None \
        else int(n_harmonics)
    report_to(report)(f"Fourier series: {t_fs:.2f} s; time-domain model up to {n} x {f1:.4g} Hz ...")
    t1 = time.perf_counter()
    td = run(track, wheels, case.speed, roughness=None if smooth else case.roughness, contact="linear",
             fundamental_frequency=f1, settings=settings, periods=periods, progress=progress, cell=case.layout)
    t_td = time.perf_counter() - t1
    p_td = np.array([[c.amplitude for c in comps] for comps in td.harmonics(f1, n)], dtype=complex)
    p_fs, largest = _fourier_harmonics(fs, f1, n)
    original = case.track.damping.kind
    dropped = ()
    if case.timedomain_options.contact != "linear":
        dropped = (issue(f"[timedomain] contact = {case.timedomain_options.contact!r} is used by fourail simulate; "
                         "the cross-check compares both methods with linear contact", InputDroppedWarning),)
    return CrossCheck(
        speed=float(case.speed), fundamental_frequency=f1, reference_frequency=track.damping.reference_frequency,
        positions=tuple(w.position for w in wheels), fourier=p_fs, timedomain=p_td, fourier_largest=largest,
        seconds_fourier=t_fs, seconds_timedomain=t_td, elements_per_bay=settings.elements_per_bay,
        notes=tuple(dict.fromkeys((*case.notes, *((converted,) if converted is not None else ()), *dropped,
                                   *fs.warnings(), *td.warnings))),
        damping=track.damping.kind if converted is None else f"viscous (converted from {original})",
        threshold=threshold,
        inputs=Inputs.of(case, timedomain=timedomain_table(dict(case.timedomain_options.table), settings,
                                                           periods=periods)),
    )


def _fourier_harmonics(result: Any, f1: float, n: int) -> tuple[np.ndarray, tuple]:
    """Coefficients at ``m f1``, ``m = 1..n`` (NaN where not solved), and the largest ``2|P|`` per wheel."""
    P = np.asarray(result.coefficients)  # (N, M, 2K+1)
    f = result.frequencies()
    M = P.shape[1]
    out = np.full((M, n), np.nan, dtype=complex)
    positive = f > 0
    m = np.rint(f / f1).astype(int)
    for nn, kk in zip(*np.nonzero(positive & (m >= 1) & (m <= n))):
        out[:, m[nn, kk] - 1] = P[nn, :, kk]
    amp = result.amplitudes()
    largest = tuple(float(amp[:, l][positive].max()) if np.any(positive) else 0.0 for l in range(M))
    return out, largest
