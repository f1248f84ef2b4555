"""Harmonic-roughness sweeps: the force at the excitation frequency over frequencies and speeds.

A harmonic roughness (positive upwards) of ``L/lambda = f/f0 = k + n/N`` (``f0 = c/L``, paper Eq. 8)
excites block ``n`` of the ``N``-bay problem alone: a sweep solves one block per distinct ``n/N``, each
frequency moved to the nearest grid point.
"""

from __future__ import annotations

import math
import os
import pickle
from typing import Any, Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..components.wheel import Wheel
from ..errors import issue, noted_warnings
from ..pool import check_jobs, local_pool, run_tasks
from ..progress import progress_callback
from ..results.sweep import CHECK_DROP, HarmonicSweep
from ..roughness.periodic import Harmonic
from ..settings import SolverSettings
from ..errors import InputError
from ..validation import check_finite, check_integer, check_positive
from .interaction import InteractionSolver

__all__ = ["HarmonicSweep", "grid_frequencies", "sweep_frequencies", "sweep_speeds", "block_coefficients",
           "default_frequencies", "TRUNCATION_MARGIN"]

#: Orders kept above the highest excitation order when ``harmonics`` is not given.
TRUNCATION_MARGIN = 10
_CHECK_DROP = CHECK_DROP


def grid_frequencies(speed: float, sleeper_spacing: float, frequencies: ArrayLike,
                     max_bays: int = 8) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Nearest grid frequencies ``(k + n/N) c/L`` with ``N <= max_bays``.

    Parameters
    ----------
    speed, sleeper_spacing : float (``c`` [m/s] and ``L`` [m])
    frequencies : array_like (requested frequencies [Hz], positive)
    max_bays : int
        Largest period ``N`` [bays] allowed (1..64).

    Returns
    -------
    frequency_hz, k, N, n : numpy.ndarray
        Grid frequencies [Hz] and their ``k``, ``N``, ``n`` (``n/N`` in lowest terms).
    """
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError("sweep frequencies must be positive finite numbers [Hz]")
    check_integer("sweep max_bays", max_bays, 1, 64)
    f0 = speed / sleeper_spacing
    v = f / f0
    # nearest n/N for every N <= max_bays; the smallest N among equally near ones
    Ns = np.arange(1, int(max_bays) + 1)
    num = np.rint(v[:, None] * Ns[None, :])
    num = np.maximum(num, 1.0)  # below half a grid step: the first grid frequency of that N
    err = np.abs(v[:, None] - num / Ns[None, :])
    best = np.argmin(err + 1e-12 * v[:, None] * Ns[None, :], axis=1)
    N = Ns[best]
    tot = num[np.arange(v.size), best].astype(int)
    g = np.gcd(tot, N)
    tot, N = tot // g, N // g
    k, n = np.divmod(tot, N)
    return (k + n / N) * f0, k, N, n


def block_coefficients(orders: ArrayLike, sigma: float, harmonics: int, amplitude: float,
                       phase: float) -> np.ndarray:
    """Roughness coefficients ``Z_{nk}`` [m] of block ``sigma = n/N`` for harmonics of orders `orders`.

    ``z = A cos((k + n/N) beta0 x + phi)`` puts ``(A/2) e^{i phi}`` at order ``k`` of block ``n`` and its
    conjugate at order ``-(k + 1)`` of block ``N - n``, as `fourail.roughness.Harmonic`.

    Parameters
    ----------
    orders : array_like (integer orders ``k >= 0``, one harmonic each)
    sigma : float (fractional frequency ``n/N`` of the block, ``0 <= sigma < 1``)
    harmonics : int (truncation ``K``)
    amplitude, phase : float
        Roughness amplitude ``A`` [m] and phase ``phi`` at ``x = 0`` [rad].

    Returns
    -------
    numpy.ndarray
        Complex ``(len(orders), 2K+1)``: row ``i`` is block `sigma` of the harmonic of order ``orders[i]``.
    """
    orders = np.atleast_1d(np.asarray(orders, dtype=int))
    Z = np.zeros((orders.size, 2 * harmonics + 1), dtype=complex)
    for i, k in enumerate(orders):
        # with L = 1 m the wavelength is 1/(k + sigma) m: only L/lambda matters
        h = Harmonic(amplitude=amplitude, wavelength=1.0 / (int(k) + float(sigma)), phase=phase)
        coef = h.coefficients(1.0, harmonics)
        Z[i] = coef[int(round(float(sigma) * coef.shape[0]))]
    return Z


def _highest_order(k: np.ndarray, n: np.ndarray) -> int:
    """Highest ``|order|`` a sweep needs (the conjugate of block ``n > 0`` is at ``-(k+1)``)."""
    return int(np.max(k + (n > 0)))


def _check_harmonics(K: int, kmax: int, where: str) -> None:
    """``K`` must exceed the highest order by the orders dropped in the truncation check."""
    if kmax + _CHECK_DROP > K:
        raise InputError(
            f"solver.harmonics = {K} is too small for {where} "
            f"(order {kmax}); it must be at least {kmax + _CHECK_DROP}"
        )


def sweep_frequencies(
    track: Track,
    wheels: Sequence[Wheel] | Wheel,
    speed: float,
    frequencies: ArrayLike,
    *,
    amplitude: float = 10e-6,
    phase: float = 0.0,
    max_bays: int = 8,
    harmonics: int | None = None,
    settings: SolverSettings | None = None,
    solver: InteractionSolver | None = None,
) -> HarmonicSweep:
    """Force at the excitation frequency for harmonic roughnesses of many frequencies.

    Parameters
    ----------
    track : Track or SupercellTrack (a super-cell track: the grid and K in harmonics of c/S_L, N in super-cells)
    wheels : Wheel or sequence of Wheel (the wheels with their initial positions [m])
    speed : float (running speed [m/s])
    frequencies : array_like
        Excitation frequencies [Hz], each moved to the nearest ``(k + n/N) c/L`` (`grid_frequencies`).
    amplitude, phase : float
        Roughness amplitude ``A`` [m] (the response is linear in it) and phase at ``x = 0`` [rad].
    max_bays : int
        Largest period of the grid [bays]: one block per distinct ``n/N`` (at most 23 for ``N <= 8``).
    harmonics : int, optional
        Truncation ``K``, at least 5 above every excitation order (default: the highest plus `TRUNCATION_MARGIN`).
    settings : SolverSettings, optional (receptance method and tolerances)
    solver : InteractionSolver, optional
        Re-use the factorised blocks of this solver (same track, wheels, speed).

    Returns
    -------
    HarmonicSweep
    """
    wheels = [wheels] if isinstance(wheels, Wheel) else list(wheels)
    speed = check_positive("motion.speed", speed, "m/s")
    check_finite("roughness.amplitude", amplitude)
    check_finite("roughness.phase", phase)
    L = track.period  # a super-cell track: the grid (k + n/N) c/S_L, N in super-cells
    fq, k, N, n = grid_frequencies(speed, L, frequencies, max_bays)
    kmax = _highest_order(k, n)
    if solver is not None:
        if solver.speed != speed or solver.track != track or len(solver.wheels) != len(wheels):
            raise InputError("solver: the solver given must be of the same track, wheels and speed as the sweep")
        K = solver.harmonics
    else:
        K = kmax + TRUNCATION_MARGIN if harmonics is None else int(harmonics)
    _check_harmonics(K, kmax, f"{np.max(fq):.1f} Hz at {speed:g} m/s")
    if solver is None:
        solver = InteractionSolver(track, wheels, speed, K, settings=settings)
    check = solver.reduced(K - _CHECK_DROP)
    M = len(solver.wheels)
    # requested frequencies that fall on the same grid point are solved once
    _, first, back = np.unique(np.stack([k, N, n]), axis=1, return_index=True, return_inverse=True)
    uk, uN, un = k[first], N[first], n[first]
    U = first.size
    force_u = np.zeros((U, M), dtype=complex)
    coarse_u = np.zeros((U, M), dtype=complex)
    keys = np.round(un / uN, 12)
    back = np.ravel(back)
    R = fq.size
    axle = np.zeros((R, M), dtype=complex)
    on_f0 = np.nonzero(n == 0)[0]
    with noted_warnings() as noted:  # e.g. a receptance fallback: listed in the sweep's warnings
        solver.prepare(sorted_unique(keys))  # every receptance block in one pass
        for key in sorted_unique(keys):
            idx = np.nonzero(keys == key)[0]
            for s, KK, P_out in ((solver, K, force_u), (check, K - _CHECK_DROP, coarse_u)):
                Z = block_coefficients(uk[idx], float(key), KK, amplitude, phase)
                P = s.solve_block(float(key), Z)  # (R_b, M, 2KK+1)
                P_out[idx] = P[np.arange(idx.size), :, uk[idx] + KK]
        if on_f0.size:
            smooth = solver.force_coefficients(None)[1][0]  # (M, 2K+1)
            axle[on_f0] = smooth[:, k[on_f0] + K].T
    force, coarse = force_u[back], coarse_u[back]
    with np.errstate(divide="ignore", invalid="ignore"):
        change = np.max(np.abs(force - coarse) / np.abs(force), axis=1)
    change = np.where(np.isfinite(change), change, 0.0)
    sweep = HarmonicSweep(
        speed=float(speed), requested_hz=np.atleast_1d(np.asarray(frequencies, dtype=float)),
        frequency_hz=fq, order=k, bays=N, block=n, force=force, axle_part=axle,
        truncation_change=change, amplitude=float(amplitude), phase=float(phase), harmonics=K,
        static_load=solver.loads.copy(), notes=tuple(noted),
    )
    for w in sweep.warnings():
        if w not in sweep.notes:
            issue(w, stacklevel=2)
    return sweep


#: Most speeds of one task of `sweep_speeds` (their receptances evaluated together).
BATCH_SPEEDS = 16


def _sweep_task(args: tuple) -> list[HarmonicSweep]:
    """The sweeps of a list of speeds (a task of `sweep_speeds`), their receptances evaluated together
    (`prepare_together`), or those of a `_Batch` of speeds shared by several tasks in this process; a batch
    during which a warning is issued is left to each sweep, which lists it."""
    track, wheels, speeds, frequencies, options, *batch = args
    if batch:
        solvers = [batch[0].solver(c) for c in speeds]
    else:
        solvers = _prepared(track, wheels, speeds, frequencies, options) if len(speeds) > 1 else [None] * len(speeds)
    return [sweep_frequencies(track, wheels, c, frequencies, **options, **({"solver": s} if s else {}))
            for c, s in zip(speeds, solvers)]


class _Batch:
    """Solvers of a run of speeds, their receptances prepared together at the first speed's task (a sweep in
    this process: the speeds still reported one by one)."""

    def __init__(self, track, wheels, speeds: list, frequencies, options: dict) -> None:
        self._args = (track, wheels, speeds, frequencies, options)
        self._solvers: dict | None = None

    def solver(self, speed: float):
        if self._solvers is None:
            self._solvers = dict(zip(self._args[2], _prepared(*self._args)))
        return self._solvers.pop(speed, None)  # each solver goes with its sweep


def _prepared(track, wheels, speeds, frequencies, options) -> list:
    """A solver per speed with the sweep's blocks prepared together (None for all if that could not be done
    quietly: each sweep then prepares its own and notes its warnings)."""
    from .interaction import prepare_together

    wheels = [wheels] if isinstance(wheels, Wheel) else list(wheels)
    solvers, keys = [], []
    try:
        for c in speeds:
            _, k, N, n = grid_frequencies(c, track.period, frequencies, options.get("max_bays", 8))
            h = options.get("harmonics")
            K = _highest_order(k, n) + TRUNCATION_MARGIN if h is None else int(h)
            solvers.append(InteractionSolver(track, wheels, c, K, settings=options.get("settings")))
            keys.append(sorted_unique(np.round(n / N, 12)).tolist())
        with noted_warnings(reissue=False) as caught:
            prepare_together(solvers, keys)
    except Exception:  # noqa: BLE001 - each sweep meets it again and says it
        return [None] * len(speeds)
    return [None] * len(speeds) if caught else solvers


def sweep_speeds(
    track: Track,
    wheels: Sequence[Wheel] | Wheel,
    speeds: ArrayLike,
    frequencies: ArrayLike,
    *,
    jobs: int = 1,
    progress: bool | Callable[[int, int], None] = False,
    executor: Any = None,
    blas_threads: int | None = 1,
    **options: Any,
) -> list[HarmonicSweep]:
    """`sweep_frequencies` at several speeds, optionally in parallel processes.

    Parameters
    ----------
    track, wheels, frequencies, **options : As `sweep_frequencies` (the same frequencies at every speed).
    speeds : array_like (running speeds [m/s])
    jobs : int
        Worker processes (`fourail.pool.local_pool`, `blas_threads` BLAS threads each), >= 0; 1: this process;
        0: one per CPU.
    progress : bool or callable
        True: the progress display of `fourail.progress` on stderr; a callable receives ``(done, total)``
        speeds after each speed (on a local pool, after each task: up to `BATCH_SPEEDS` speeds whose
        receptances are evaluated together).
    executor : concurrent.futures.Executor, optional
        Runs the speeds instead of `jobs` (a process pool, a Dask ``Client.get_executor()``, ``mpi4py.futures``).
    blas_threads : int or None
        BLAS threads of each speed's task, in this process (``jobs = 1``) as in every worker (None: leave them).

    Returns
    -------
    list of HarmonicSweep
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.size == 0 or not np.all(np.isfinite(speeds)) or np.any(speeds <= 0):
        raise InputError("sweep speeds must be positive finite numbers [m/s]")
    wheels = [wheels] if isinstance(wheels, Wheel) else list(wheels)
    if check_jobs("jobs", jobs) == 0:
        jobs = os.cpu_count() or 1
    jobs = int(min(jobs, speeds.size))
    # input errors before any work starts: the slowest speed needs the highest orders
    slow = float(np.min(speeds))
    _, k, _, n = grid_frequencies(slow, track.period, frequencies, options.get("max_bays", 8))
    if options.get("harmonics") is not None:
        _check_harmonics(int(options["harmonics"]), _highest_order(k, n), f"the frequencies at {slow:g} m/s")
    total = int(speeds.size)
    # speeds in batches of up to BATCH_SPEEDS, their receptances evaluated together: in this process one task
    # per speed sharing its batch's solvers; on a local pool one task per batch (at least two per worker); on
    # an executor of unknown size one per speed
    if executor is None and jobs == 1:
        parts = [[i] for i in range(total)]
        batches = {}
        for lo in range(0, total, BATCH_SPEEDS):
            run = [float(c) for c in speeds[lo:lo + BATCH_SPEEDS]]
            shared = _Batch(track, wheels, run, frequencies, options) if len(set(run)) == len(run) > 1 else None
            batches.update({i: shared for i in range(lo, min(lo + BATCH_SPEEDS, total))})
        tasks = [(track, wheels, [float(speeds[i])], frequencies, options, *([batches[i]] if batches[i] else []))
                 for i in range(total)]
    else:
        size = 1 if executor is not None else max(1, min(BATCH_SPEEDS, total // (2 * jobs)))
        parts = [list(range(i, min(i + size, total))) for i in range(0, total, size)]
        tasks = [(track, wheels, [float(speeds[i]) for i in p], frequencies, options) for p in parts]
    if callable(progress):
        report, close = (lambda done: progress(done, total)), (lambda: None)
    else:
        report, close = progress_callback(progress, "sweep", total, "speed")
    results: list[HarmonicSweep | None] = [None] * total

    def done(i: int, chunk: list) -> None:
        for j, sw in zip(parts[i], chunk):
            results[j] = sw
        report(sum(r is not None for r in results))

    try:
        if executor is None and jobs > 1:
            try:
                pickle.dumps(tasks[0])
            except Exception as exc:  # e.g. a FunctionSupport holding a lambda
                raise InputError(f"jobs > 1 needs a track and wheels that can be pickled ({exc}); use jobs = 1") \
                    from None
        with local_pool(jobs if executor is None else 1, total, blas_threads=blas_threads) as pool:
            run_tasks(_sweep_task, tasks, executor or pool, on_result=done, blas_threads=blas_threads)
    finally:
        close()
    if executor is not None or jobs > 1:  # issued in the workers; issued again here, where the caller sees them
        for sw in results:
            for w in sw.warnings():
                issue(w, stacklevel=2)
    return results


def default_frequencies(fmin: float = 50.0, fmax: float = 3000.0, points: int = 300) -> np.ndarray:
    """Log-spaced frequencies [Hz] (the range of the paper's Fig. 9).

    Parameters
    ----------
    fmin, fmax : float (lowest and highest frequency [Hz], ``0 < fmin < fmax``)
    points : int (number of frequencies, >= 1)

    Returns
    -------
    numpy.ndarray
    """
    if not (math.isfinite(fmin) and math.isfinite(fmax) and 0 < fmin < fmax) or points < 1:
        raise InputError(f"sweep frequencies need 0 < fmin < fmax and points >= 1, got {fmin}, {fmax}, {points}")
    return np.geomspace(fmin, fmax, int(points))
