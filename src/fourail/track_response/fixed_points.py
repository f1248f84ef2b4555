"""Pass-by responses at fixed points from a solved Fourier-series interaction.

The downward rail displacement at a fixed point ``x`` sums the quasi-receptances of paper Eq. (12) at
the wheels' offsets ``d_l = x - a_l - c t`` (`fourail.receptance.fields.quasi_receptance_fields`), every
wheel from the series at every sample (the waves radiated as the wheels pass the sleepers decay only at
the track decay rate). The sleeper ``x_j = jL`` is driven by ``w(x_j, t)``:
``w_S = k_P w_R / (k_P + k_B - m_S omega^2)``, ``F_P = k_P (w_R - w_S)``, ``F_B = k_B w_S``. Displacements
positive downwards, forces total (elastic and damping) and positive in compression, SI units
(``docs/theory.md`` Section 8).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..bands import (REFERENCE_ACCELERATION, REFERENCE_VELOCITY, band_centre, band_numbers, level_db,
                     nominal)
from ..components.track import DiscreteSupport, Track
from ..errors import warnings_json
from ..export import Column, finite_or_none, write_csv
from ..outputs import Inputs, Outputs, write_json
from ..settings import SolverSettings
from ..validation import check_range
from ..receptance.fields import pole_runs, prepare_fields
from ._signals import band_mean_squares as _band_mean_squares
from ..errors import InputError
from ..resources import check_memory, estimate_passby

from ._support import (_filter_lead, _load_point_cusps, _Records, _sleeper_kink, _static_peaks,
                       _support_responses)
from ._tail import far_field

__all__ = ["PassBy", "passby", "fixed_point_displacement", "check_points", "check_passby", "distinct_offsets"]

#: Most response orders kept beyond ``+-K`` (the pass-by's peaks converge to 0.1 % with 40).
MAX_EXTRA_ORDERS = 100
_CHUNK = 8192  # offsets per field evaluation (memory: the real-axis stencils, CHUNK x 20 x points x wheels)


def check_points(track: Track, wheel_positions: ArrayLike, positions: ArrayLike, sleepers: ArrayLike,
                 margin_bays: float = 30.0) -> tuple[np.ndarray, np.ndarray]:
    """Check pass-by observation points against the modelled range (1000 bays around the wheels).

    Parameters
    ----------
    track, wheel_positions : Track, array_like
        The track, and the initial wheel positions ``a_l`` [m] (at least one).
    positions, sleepers : array_like
        Rail points [m] and sleeper indices ``j`` (integers).
    margin_bays : float
        Record margin [bays], at least 2.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Positions [m] and sleeper indices; `InputError` names ``--positions``, ``--sleepers`` or the wheels.
    """
    a = np.atleast_1d(np.asarray(wheel_positions, dtype=float))
    if a.size == 0:
        raise InputError("passby needs a case with at least one wheel ([[wheels]])")
    L = track.sleeper_spacing
    x = np.atleast_1d(np.asarray(positions, dtype=float))
    j = np.atleast_1d(np.asarray(sleepers))
    lo, hi = a.min() - 1000 * L, a.max() + 1000 * L
    if x.ndim != 1 or not np.all(np.isfinite(x)) or np.any((x < lo) | (x > hi)):
        raise InputError(f"--positions must be finite rail positions in m within {lo:g} .. {hi:g} m "
                         "(1000 sleeper bays around the wheels)")
    if j.size and (not np.all(np.isfinite(j.astype(float))) or np.any(j != np.round(j))):
        raise InputError(f"--sleepers must be integer sleeper indices j (x = jL), got {j.tolist()}")
    j = j.astype(int)
    if j.size and np.any((j * L < lo) | (j * L > hi)):
        raise InputError(f"--sleepers must be within {math.ceil(lo / L)} .. {math.floor(hi / L)} "
                         "(1000 sleeper bays around the wheels)")
    if not isinstance(track.support, DiscreteSupport) and j.size:
        raise InputError("--sleepers needs a pad/sleeper/ballast support ([track.pad], [track.sleeper], [track.ballast])")
    if not (math.isfinite(margin_bays) and margin_bays >= 2):
        raise InputError(f"margin_bays must be >= 2 sleeper bays, got {margin_bays!r}")
    return x, j


def fixed_point_displacement(track: Track, result: Any, x: ArrayLike, t: ArrayLike, *,
                             margin_bays: float | None = None,
                             extra_orders: int = 8, settings: SolverSettings | None = None,
                             progress: Callable[[float], None] | None = None) -> np.ndarray:
    """Downward rail displacement [m] at fixed points ``x`` at times ``t`` from a solved interaction.

    Parameters
    ----------
    track : Track
        The track the interaction was solved on.
    result : InteractionResult
        The solved interaction (wheel ``l`` at ``a_l + c t``).
    x, t : array_like
        Fixed rail positions [m] and times [s] (the solver's time), 1-D.
    margin_bays : float, optional
        None (default): every wheel from the series. A number: wheels farther than this many bays give only
        the ``1/d`` far field of hysteretic damping, without their radiated waves (~1 % at 30 bays, 80 m/s).
    extra_orders : int
        Response orders beyond ``+-K`` kept.
    settings : SolverSettings, optional
        Method and accuracy of the receptance fields (the case's ``[solver]``).
    progress : callable, optional
        Called with the fraction done (0..1).

    Returns
    -------
    numpy.ndarray
        Real, ``(len(x), len(t))`` [m], with the static deflection when the result includes the axle load.
    """
    x = np.atleast_1d(np.asarray(x, dtype=float))
    t = np.atleast_1d(np.asarray(t, dtype=float))
    xs, back = sorted_unique(x, return_inverse=True)
    if xs.size < x.size:  # a point given twice (a rail position on a sleeper beside the sleeper) is computed once
        return fixed_point_displacement(track, result, xs, t, margin_bays=margin_bays, extra_orders=extra_orders,
                                        settings=settings, progress=progress)[back]
    L, c, K, N = result.sleeper_spacing, result.speed, result.harmonics, result.period_bays
    b0 = 2 * math.pi / L
    a = result.positions
    m = np.arange(-K, K + 1)
    k = np.arange(-K - extra_orders, K + extra_orders + 1)
    d = x[:, None, None] - a[None, :, None] - c * t[None, None, :]  # (X, l, T)
    near = np.ones(d.shape, dtype=bool) if margin_bays is None else np.abs(d) <= margin_bays * L
    sig = np.arange(N) / N
    Q = result.coefficients * np.exp(-1j * (m[None, None, :] + sig[:, None, None]) * b0 * a[None, :, None])
    # b0 (a_l + c t) = b0 (x - d_l): the phase of order k splits into exp(i (k + sigma) b0 x), contracted with
    # the rows before the offsets enter, and exp(-i (k + sigma) b0 d), whose integer part cancels the rows' own
    # index phase (`quasi_receptance_fields` with `row_weights`)
    rw = np.exp(1j * b0 * np.multiply.outer(k[None, :] + sig[:, None], x))  # (N, R, X)
    runs = _offset_runs(d, near, t)
    prepared = None if not runs else prepare_fields(track, c, sig, k, m, np.concatenate([r[0] for r in runs]),
                                                    np.swapaxes(Q, 1, 2), settings, row_weights=rw)
    if prepared is not None and margin_bays is None and _uniform(t):
        # every wheel at every sample of a uniform record: the wheels on one side of a point summed before the
        # offsets enter (poles), the blocks summed before the interpolation (real-axis parts)
        return _fields_together(prepared, sig * b0, d, runs, progress).real
    total = sum(r[0].size for r in runs)
    out = np.zeros(d.shape, dtype=complex)
    _add_runs(prepared, sig * b0, runs, out, None, progress, 0, total)
    w = out.real.sum(axis=1)
    return w if margin_bays is None else w + far_field(track, result, x, d, margin_bays * L).sum(axis=1)


def _add_runs(prepared, shifts: np.ndarray, runs: list, out: np.ndarray, blocks: list | None, progress,
              done: int, total: int) -> int:
    """Add the fields of the `blocks` (all if None) at the runs' offsets to `out` ``(X, l, T)``, each wheel at its
    own offsets (block ``n`` times ``exp(-i shifts[n] d)``). Returns the samples done."""
    for du, targets in runs:
        xs = sorted_unique(np.concatenate([tg[0] for tg in targets]))  # only the points and wheels of the run
        ls = sorted_unique(np.concatenate([tg[1] for tg in targets]))
        S = np.zeros((du.size, xs.size, ls.size), dtype=complex)
        for lo in range(0, du.size, _CHUNK):
            sl = slice(lo, min(lo + _CHUNK, du.size))
            for n, F in enumerate(prepared.at(du[sl], xs, ls, blocks=blocks)):
                if F is not None:
                    S[sl] += F * np.exp(-1j * shifts[n] * du[sl])[:, None, None]
            done += sl.stop - sl.start
            if progress is not None:
                progress(done / total)
        for ix, il, it, pos in targets:
            out[ix, il, it] = S[pos, np.searchsorted(xs, ix), np.searchsorted(ls, il)]
    return done


def _fields_together(prepared, shifts: np.ndarray, d: np.ndarray, runs: list, progress) -> np.ndarray:
    """``(X, T)``: the sum over the wheels and blocks of the fields at the offsets ``d`` ``(X, l, T)`` of a uniform
    record; the pole and leg terms by `_wheel_sums`, the real-axis parts from `PreparedFields.real_sum`, the
    blocks by the quadrature (failed guard) wheel by wheel."""
    X, W, T = d.shape
    jobs = _wheel_sum_jobs(d)
    failed = prepared.failed
    per_block = sum(j[2] - j[1] for j in jobs)
    total = (shifts.size - len(failed)) * per_block + X * W * T + (sum(r[0].size for r in runs) if failed else 0)
    out = np.zeros((X, T), dtype=complex)
    grid = prepared.real_sum(shifts, float(d.min()), float(d.max()))
    done = 0
    for ix in range(X):
        for il in range(W):
            if grid is not None:
                out[ix] += grid.at(d[ix, il], [ix], [il])[:, 0, 0]
            done += T
    for n in sorted(set(range(shifts.size)) - set(failed)):
        _wheel_sums(prepared, n, shifts[n], d, jobs, out)
        done += per_block
        if progress is not None:
            progress(done / total)
    if failed:
        full = np.zeros(d.shape, dtype=complex)
        _add_runs(prepared, shifts, runs, full, failed, progress, done, total)
        out += full.sum(axis=1)
    return out


def _uniform(t: np.ndarray) -> bool:
    """Whether `t` is a uniform grid of at least two rising samples (the `_offset_runs` criterion)."""
    steps = np.diff(t)
    return bool(t.size >= 2 and steps[0] > 0 and np.all(np.abs(steps - steps[0]) <= 1e-9 * abs(steps[0])))


def _wheel_sum_jobs(d: np.ndarray) -> list[tuple]:
    """The runs of samples over which the wheels on each side of each point stay the same.

    Along a uniform record the offsets ``d_l = x - a_l - c t`` fall: the first ``n_l`` samples have ``d_l >= 0``.
    Between two of the ``n_l`` the wheels ahead of the point (``d_l >= 0``, the upper half plane's poles) and
    behind it are fixed sets. Returns ``(point, first, stop, h, wheels, reference)``: over samples ``first ..
    stop - 1`` the wheels `wheels` on side `h`, `reference` the one of them nearest the point (whose offset the
    sum is evaluated at: the others are ``s_l = d_l - d_ref`` further out, a constant).
    """
    X, W, T = d.shape
    jobs = []
    for ix in range(X):
        ahead = np.count_nonzero(d[ix] >= 0.0, axis=1)  # n_l
        cuts = sorted_unique(np.concatenate([[0, T], ahead]))
        for first, stop in zip(cuts[:-1], cuts[1:]):
            for h in (1, -1):
                ls = np.flatnonzero(ahead > first) if h == 1 else np.flatnonzero(ahead <= first)
                if ls.size:
                    ref = ls[np.argmin(np.abs(d[ix, ls, first]))]
                    jobs.append((ix, int(first), int(stop), h, ls, int(ref)))
    return jobs


def _wheel_sums(prepared, n: int, sb: float, d: np.ndarray, jobs: list, out: np.ndarray) -> None:
    """Add block `n`'s pole and leg terms to `out` ``(X, T)``, the wheels of each job summed at its reference's
    offsets: ``sum_l node_l exp(i u d_l) exp(-i sigma b0 d_l) = [sum_l node_l exp(i (u - sigma b0) s_l)]
    exp(i u d_ref) exp(-i sigma b0 d_ref)``, each factor of modulus <= 1 on its side (``s_l >= 0`` with
    ``Im u >= 0``, ``s_l <= 0`` with ``Im u <= 0``); the jobs of one side in one `pole_runs`."""
    for h in (1, -1):
        terms = prepared.pole_terms(n, h)
        mine = [job for job in jobs if job[3] == h]
        if terms is None or not mine:
            continue
        u, node, ramps = terms
        cols, starts, lengths = [], [], []
        for ix, first, stop, _, ls, ref in mine:
            s_l = d[ix, ls, first] - d[ix, ref, first]
            cols.append(np.einsum("pl,pl->p", node[:, ix, ls], np.exp(1j * np.multiply.outer(u - sb, s_l))))
            e = d[ix, ref, first:stop]
            starts.append(e[-1] if h == 1 else e[0])  # the offset nearest the load: the runs go outwards
            lengths.append(stop - first)
        step = h * abs(float(d[0, 0, 0] - d[0, 0, -1])) / (d.shape[2] - 1)  # outwards, from the whole record
        sums = pole_runs(u, np.stack(cols, axis=1), np.array(starts), np.array(lengths), step, ramps)
        for (ix, first, stop, _, _, ref), v in zip(mine, sums):
            out[ix, first:stop] += (v[::-1] if h == 1 else v) * np.exp(-1j * sb * d[ix, ref, first:stop])


def _offset_runs(d: np.ndarray, near: np.ndarray, t: np.ndarray) -> list[tuple[np.ndarray, list]]:
    """The offsets ``d`` ``(X, l, T)`` kept by `near`, as runs of equally spaced offsets, each computed once.

    On a uniform time grid every (point, wheel) pair's offsets step by ``c dt``; pairs a whole number of steps
    apart share one grid (their common offsets are computed once), and a run of equally spaced offsets has
    its pole terms from one exponential per pole and block (`fourail.receptance._residue_sums`). Returns
    ``(offsets, targets)`` per run, ``targets`` the ``(ix, il, it, position in the run)`` index arrays that
    take its values. On another time grid: one run of the distinct offsets (snapped to ``L/2^36``).
    """
    X, W, T = d.shape
    steps = np.diff(t)
    if T < 2 or not np.all(np.abs(steps - steps[0]) <= 1e-9 * abs(steps[0])) or steps[0] <= 0:
        key = np.round(d[near] / 2.0**-36)
        uniq, inv = sorted_unique(key, return_inverse=True)
        ix, il, it = np.nonzero(near)
        return [(uniq * 2.0**-36, [(ix, il, it, inv)])]
    step = float(d[0, 0, 0] - d[0, 0, -1]) / (T - 1)  # c dt (from the whole record): the offsets fall with t
    kept = [(ix, il, np.nonzero(near[ix, il])[0]) for ix in range(X) for il in range(W)]
    kept = [k for k in kept if k[2].size]  # the samples kept are contiguous: |d| falls, then rises along t
    pos = np.array([d[ix, il, 0] / step for ix, il, _ in kept])
    first, last = np.array([k[2][0] for k in kept]), np.array([k[2][-1] for k in kept])
    runs = []
    for f, j0, j1, items, base in _grid_runs(pos, first, last):
        offsets = (f + np.arange(j0, j1 + 1)) * step
        targets = [(np.full(kept[k][2].size, kept[k][0]), np.full(kept[k][2].size, kept[k][1]), kept[k][2],
                    (base[k] - kept[k][2]).astype(int) - j0) for k in items]
        runs.append((offsets, targets))
    return runs


def _grid_runs(pos: np.ndarray, first: np.ndarray, last: np.ndarray) -> list[tuple]:
    """Runs of a union of offset grids, in steps: item ``k`` (``pos_k = base_k + frac_k`` steps, a fraction within
    1e-9 of a whole step taken as 0) covers ``j = base_k - last_k .. base_k - first_k`` of its grid, ``(frac_k + j)``
    steps; items of one grid whose ranges touch or overlap share a run. Returns ``(frac, j0, j1, items, base)``
    per run."""
    pos = np.asarray(pos, dtype=float)
    whole = np.abs(pos - np.round(pos)) < 1e-9  # on the grid of whole steps (either side of an integer)
    base = np.where(whole, np.round(pos), np.floor(pos))
    frac = np.where(whole, 0.0, np.round(pos - base, 9))
    lo, hi = base - last, base - first
    runs = []
    for f in sorted_unique(frac):
        items = np.nonzero(frac == f)[0]
        group: list = []
        for k in items[np.argsort(lo[items], kind="stable")]:
            if group and lo[k] > reach + 1:
                runs.append((f, int(lo[group[0]]), int(reach), group, base))
                group = []
            reach = hi[k] if not group else max(reach, hi[k])
            group.append(int(k))
        if group:
            runs.append((f, int(lo[group[0]]), int(reach), group, base))
    return runs


def check_passby(track: Track, wheel_positions: ArrayLike, speed: float, harmonics: int, positions: ArrayLike,
                 sleepers: ArrayLike, *, extra_orders: int = 8, samples_per_bay: int | None = None,
                 margin_bays: float = 30.0, period_bays: int = 1) -> tuple:
    """Check a pass-by's input and estimate its records' memory before any solve (`InputError` otherwise).

    Parameters
    ----------
    track : Track
    wheel_positions : array_like (initial wheel positions ``a_l`` [m])
    speed : float (``c`` [m/s])
    harmonics : int (the solution's truncation ``K``)
    positions, sleepers, extra_orders, samples_per_bay, margin_bays : As `passby`.
    period_bays : int (the roughness period ``N`` [bays]: the solution's blocks)

    Returns
    -------
    tuple
        Rail points, sleeper indices, samples per bay and the record grid ``(t0, dt, n, before, after)``: ``n``
        samples of ``dt`` from ``t0``, extended by ``before`` and ``after`` samples for the filters.
    """
    if (isinstance(extra_orders, bool) or not isinstance(extra_orders, (int, np.integer))
            or not 0 <= extra_orders <= MAX_EXTRA_ORDERS):
        raise InputError(f"extra_orders (--extra-orders) must be an integer in 0..{MAX_EXTRA_ORDERS}, "
                         f"got {extra_orders!r}")
    a = np.atleast_1d(np.asarray(wheel_positions, dtype=float))
    x, j = check_points(track, a, positions, sleepers, float(margin_bays))
    if x.size + j.size == 0:
        raise InputError("passby needs at least one --positions point or --sleepers index")
    L, c, K = track.sleeper_spacing, float(speed), int(harmonics)
    spb = int(samples_per_bay) if samples_per_bay is not None else 4 * (K + extra_orders) + 4
    if spb < 8:
        raise InputError(f"samples_per_bay must be >= 8, got {samples_per_bay!r}")
    pts = np.concatenate([x, j * L])
    dt = L / (c * spb)
    t0 = (pts.min() - margin_bays * L - a.max()) / c
    t1 = (pts.max() + margin_bays * L - a.min()) / c
    n = int(math.ceil((t1 - t0) / dt)) + 1
    # the filters (kink, support, derivatives) see the record extended by the support's memory, then cut back
    before, after = _filter_lead(track, dt, 2 * margin_bays * L / c, L / c)
    samples = before + n + after
    check_memory(f"the pass-by records ({samples} samples at {pts.size} points, {a.size} wheels)",
                 estimate_passby(samples, pts.size, a.size, distinct_offsets(pts, a, c * dt, samples),
                                 int(period_bays), 2 * (K + int(extra_orders)) + 1),
                 "give fewer --positions/--sleepers, points closer to the wheels, fewer wheels or fewer "
                 "--extra-orders (samples per bay)")
    return x, j, spb, (t0, dt, n, before, after)


def distinct_offsets(x: ArrayLike, a: ArrayLike, step: float, samples: int) -> int:
    """Distinct offsets ``d = x_p - a_l - i step`` (``i = 0 .. samples-1``) over every point and wheel.

    The points and wheels whose offsets lie on one grid (``x_p - a_l`` a whole number of steps apart) share
    theirs; the count is that of the union of their ranges, without making the offsets.

    Parameters
    ----------
    x, a : array_like (points and initial wheel positions [m])
    step : float (``c dt`` [m])
    samples : int

    Returns
    -------
    int
    """
    s = (np.subtract.outer(np.atleast_1d(np.asarray(x, dtype=float)),
                           np.atleast_1d(np.asarray(a, dtype=float))) / step).ravel()
    return sum(j1 - j0 + 1 for _, j0, j1, _, _ in _grid_runs(s, np.zeros(s.size), np.full(s.size, samples - 1)))


def _hysteretic_distortion(disp: np.ndarray, ballast: np.ndarray, static: np.ndarray, speed: float) -> list[str]:
    """Notes measuring how far a hysteretic pass-by is from the static track where it should be close to it.

    ``k(1 + i eta sgn omega)`` has no static limit (its ``omega -> 0`` stiffness is ``k(1 +- i eta)``): at low
    speed the histories keep an odd part of relative size ~``eta``, seen as an uplift of the rail ahead of the
    wheel and a ballast force peak off the static one.
    """
    out = []
    if ballast.size and np.all(static > 0):
        ratio = float(np.max(ballast.max(axis=1) / static))
        tension = float(ballast.min())
        if abs(ratio - 1.0) > 0.02 or tension < -0.01 * float(static.max()):
            out.append(f"at {speed:g} m/s the hysteretic law distorts the quasi-static pass: peak ballast force "
                       f"{ratio:.3f} x the static influence line's" + (f", ballast tension {tension / 1e3:.2g} kN"
                                                                         if tension < 0 else ""))
    if disp.size:
        lift = -float(disp.min())
        if lift > 0.01 * float(disp.max()):
            out.append(f"the rail lifts by {lift * 1e3:.3g} mm away from the wheels ({100 * lift / disp.max():.0f} % "
                       "of the peak deflection), part of hysteretic damping's odd tail")
    return out


@dataclass(frozen=True, eq=False)
class PassBy(Outputs):
    """Track responses at fixed points during a pass-by.

    Attributes
    ----------
    time_s : numpy.ndarray
        Times [s] (the solver's time: wheel ``l`` at ``a_l + c t``).
    speed : float
        ``c`` [m/s].
    wheel_positions_m, static_loads_n : numpy.ndarray
        ``a_l`` [m] and ``W_l`` [N].
    rail_x_m : numpy.ndarray
        Rail observation points [m].
    rail_displacement, rail_velocity, rail_acceleration : numpy.ndarray
        ``(len(rail_x_m), len(time_s))`` [m, m/s, m/s^2], downwards positive.
    sleeper_index, sleeper_x_m : numpy.ndarray
        Sleeper indices ``j`` and positions ``jL`` [m].
    pad_force, ballast_force : numpy.ndarray
        ``(len(sleeper_index), len(time_s))`` [N], total, compression positive.
    sleeper_displacement, sleeper_velocity, sleeper_acceleration : numpy.ndarray
        [m, m/s, m/s^2], downwards positive.
    static_pad_force, static_ballast_force : numpy.ndarray
        Peak static (c -> 0) forces [N] per sleeper over the pass.
    band_numbers : numpy.ndarray
        1/3-octave band numbers of the band levels.
    notes, inputs : tuple of str, Inputs or None
        Validity notes, and the case (`fourail.compute_passby`).
    shortest_wavelength_m : float
        Shortest roughness wavelength of the solution [m] (NaN: smooth rail); ``speed`` over it is the
        roughness's cut-off frequency, marked in ``bands.png``.
    passage_values : dict
        Per history name, ``(points, 2 x wheels)`` values just before and just after each wheel's passage over
        the point, where a history jumps (the shear cusp's velocity jump) or peaks between samples (the fast
        relaxation of a viscous rail's shear, ``eta_R / omega_ref``); `peak` includes them.
    density_band_numbers : numpy.ndarray
        The 1/3-octave bands of the ballast-force density (4-250 Hz, inside ``K c/L``; empty without sleepers).
    ballast_force_energy : numpy.ndarray
        ``<int F_B^2 dt>_j / L`` [N^2 s/m] per band: the ballast force's energy per metre of track over a pass of
        the wheels, averaged over the sleepers of the roughness period (`fourail.receptance.pass_energies`).
    vehicle_length_m : float
        The length of track the wheels' vehicle occupies [m] (default their span plus 5 m): a train of such
        vehicles loads the ground with the force density ``sqrt(E c / l_v)`` [N/sqrt(m)].
    damping : str
        The damping law of the histories (`fourail.components.Damping.describe`).
    """

    FILES = {".json": "passby.json", ".csv": "passby.csv", ".png": "bands.png"}
    COMMAND = "passby"

    time_s: np.ndarray
    speed: float
    wheel_positions_m: np.ndarray
    static_loads_n: np.ndarray
    rail_x_m: np.ndarray
    rail_displacement: np.ndarray
    rail_velocity: np.ndarray
    rail_acceleration: np.ndarray
    sleeper_index: np.ndarray
    sleeper_x_m: np.ndarray
    pad_force: np.ndarray
    ballast_force: np.ndarray
    sleeper_displacement: np.ndarray
    sleeper_velocity: np.ndarray
    sleeper_acceleration: np.ndarray
    static_pad_force: np.ndarray
    static_ballast_force: np.ndarray
    band_numbers: np.ndarray
    notes: tuple = ()
    inputs: Inputs | None = field(default=None, repr=False, compare=False)
    passage_values: dict = field(default_factory=dict, repr=False, compare=False)
    shortest_wavelength_m: float = field(default=float("nan"), compare=False)
    density_band_numbers: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int), compare=False)
    ballast_force_energy: np.ndarray = field(default_factory=lambda: np.zeros(0), compare=False)
    vehicle_length_m: float = field(default=float("nan"), compare=False)
    damping: str = field(default="", compare=False)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __repr__(self) -> str:
        return (f"PassBy({len(self.wheel_positions_m)} wheel(s) at {self.speed:g} m/s, {len(self.rail_x_m)} rail "
                f"point(s), {len(self.sleeper_index)} sleeper(s), {len(self.time_s)} samples)")

    @property
    def band_hz(self) -> np.ndarray:
        """Nominal band centres [Hz] of the band levels."""
        return np.asarray(nominal(10.0 ** (self.band_numbers / 10.0)), dtype=float)

    def passage_times(self, x: float) -> np.ndarray:
        """Times ``(x - a_l)/c`` [s] at which each wheel passes ``x``.

        Parameters
        ----------
        x : float
            Rail position [m].

        Returns
        -------
        numpy.ndarray
        """
        return (float(x) - self.wheel_positions_m) / self.speed

    def peak(self, quantity: str, index: int = 0, absolute: bool = False) -> float:
        """Largest value (or ``|value|``) of a history over the samples and the passage instants.

        The accelerations leave out what happens at a passage within the contact patch the point load stands for:
        an elastic shear's impulse, a viscous one's relaxation (``c P / (kappa G A) * omega_ref / eta_R`` for
        ``eta_R / omega_ref``, microseconds), which they hold band-limited to the record.

        Parameters
        ----------
        quantity : str
            A history name (``"rail_velocity"``, ``"pad_force"``, ...).
        index : int
            Rail point or sleeper index in this result.
        absolute : bool
            The largest ``|value|``.

        Returns
        -------
        float
        """
        at = self.passage_values.get(quantity)
        values = getattr(self, quantity)[index]
        values = values if at is None or at.size == 0 else np.concatenate([values, at[index]])
        return float(np.abs(values).max() if absolute else values.max())

    def band_levels(self, quantity: str, index: int = 0) -> np.ndarray:
        """1/3-octave levels [dB] of the rms of a velocity or acceleration over the whole record.

        Parameters
        ----------
        quantity : {"rail_velocity", "rail_acceleration", "sleeper_velocity", "sleeper_acceleration"}
            Velocities in dB re 1e-9 m/s, accelerations in dB re 1e-6 m/s^2 (ISO 1683).
        index : int
            Rail point or sleeper index in this result.

        Returns
        -------
        numpy.ndarray
        """
        if quantity not in ("rail_velocity", "rail_acceleration", "sleeper_velocity", "sleeper_acceleration"):
            raise InputError(f"band quantity must be rail_/sleeper_velocity or _acceleration, got {quantity!r}")
        key = ("bands", quantity)
        if key not in self._cache:
            dt = float(self.time_s[1] - self.time_s[0])
            ms = _band_mean_squares(getattr(self, quantity), dt, self.band_numbers)
            ref = REFERENCE_VELOCITY if quantity.endswith("velocity") else REFERENCE_ACCELERATION
            self._cache[key] = level_db(ms, ref)
        return self._cache[key][index]

    @property
    def density_hz(self) -> list[float]:
        """Nominal centres [Hz] of the bands of the ballast-force density."""
        return [float(v) for v in np.atleast_1d(nominal(band_centre(self.density_band_numbers)))]

    def ballast_force_density_db(self) -> np.ndarray:
        """Ballast-force density level per band [dB re 1 N/sqrt(m)]: ``10 lg(E c / l_v)``, the rms force per root
        metre of track under a train of the wheels' vehicles (the line-source force density of ground-vibration
        predictions, e.g. the FTA detailed assessment and ISO 14837-1), ``E`` the `ballast_force_energy`.

        Returns
        -------
        numpy.ndarray
        """
        return level_db(self.ballast_force_energy * self.speed / self.vehicle_length_m, 1.0)

    def _density_dict(self) -> dict[str, Any]:
        if not self.density_band_numbers.size:
            return {}
        return {"ballast_force_density": {
            "frequency_hz": self.density_hz,
            "energy_n2_s_per_m": finite_or_none(self.ballast_force_energy),
            "level_db_re_1n_per_sqrt_m": finite_or_none(self.ballast_force_density_db()),
            "vehicle_length_m": float(self.vehicle_length_m)}}

    def to_dict(self) -> dict[str, Any]:
        """The JSON form of ``fourail passby --json``.

        Returns
        -------
        dict
            ``time_s``, ``rail`` (per point: histories, peaks, rms, band levels), ``sleepers`` (per sleeper:
            forces, displacement, acceleration, peaks, amplification over the static peak),
            ``ballast_force_density`` (with sleepers: ``frequency_hz``, ``energy_n2_s_per_m``,
            ``level_db_re_1n_per_sqrt_m``, ``vehicle_length_m``), ``damping`` (the law, `Damping.describe`),
            ``warnings``.
        """
        rail = [{"x_m": float(x), "displacement_m": self.rail_displacement[i].tolist(),
                 "velocity_m_s": self.rail_velocity[i].tolist(),
                 "acceleration_m_s2": self.rail_acceleration[i].tolist(),
                 "peak_displacement_m": self.peak("rail_displacement", i),
                 "peak_velocity_m_s": self.peak("rail_velocity", i, absolute=True),
                 "rms_velocity_m_s": float(np.sqrt(np.mean(self.rail_velocity[i] ** 2))),
                 "peak_acceleration_m_s2": self.peak("rail_acceleration", i, absolute=True),
                 "velocity_band_db": finite_or_none(self.band_levels("rail_velocity", i)),
                 "acceleration_band_db": finite_or_none(self.band_levels("rail_acceleration", i))}
                for i, x in enumerate(self.rail_x_m)]
        sl = [{"index": int(j), "x_m": float(x), "pad_force_n": self.pad_force[i].tolist(),
               "ballast_force_n": self.ballast_force[i].tolist(),
               "sleeper_displacement_m": self.sleeper_displacement[i].tolist(),
               "sleeper_acceleration_m_s2": self.sleeper_acceleration[i].tolist(),
               "peak_pad_force_n": self.peak("pad_force", i),
               "peak_ballast_force_n": self.peak("ballast_force", i),
               "static_peak_ballast_force_n": float(self.static_ballast_force[i]),
               "ballast_force_amplification": self.peak("ballast_force", i) / float(self.static_ballast_force[i]),
               "pad_force_amplification": self.peak("pad_force", i) / float(self.static_pad_force[i]),
               "sleeper_acceleration_band_db": finite_or_none(self.band_levels("sleeper_acceleration", i))}
              for i, (j, x) in enumerate(zip(self.sleeper_index, self.sleeper_x_m))]
        return {"time_s": self.time_s.tolist(), "speed_m_s": float(self.speed), "damping": self.damping,
                "band_hz": self.band_hz.tolist(), "rail": rail, "sleepers": sl, **self._density_dict(),
                "warnings": warnings_json(self.warnings())}

    def table(self) -> list[Column]:
        """The histories as CSV columns (one per point and quantity).

        Returns
        -------
        list of Column
        """
        cols = [Column("time_s", self.time_s.tolist(), "s", "solver time: wheel l at a_l + c t")]
        rail = (("displacement", "m", "m"), ("velocity", "m_s", "m/s"), ("acceleration", "m_s2", "m/s^2"))
        for i, x in enumerate(self.rail_x_m):
            for name, suffix, unit in rail:
                cols.append(Column(f"rail_{name}_{i}_{suffix}", getattr(self, f"rail_{name}")[i].tolist(), unit,
                                   f"rail {name} at x = {x:g} m, downwards positive"))
        sleeper = (("pad_force", "n", "N", "pad force, total (elastic and damping), compression positive"),
                   ("ballast_force", "n", "N", "ballast force, total (elastic and damping), compression positive"),
                   ("sleeper_displacement", "m", "m", "sleeper displacement, downwards positive"),
                   ("sleeper_velocity", "m_s", "m/s", "sleeper velocity, downwards positive"),
                   ("sleeper_acceleration", "m_s2", "m/s^2", "sleeper acceleration, downwards positive"))
        for i, j in enumerate(self.sleeper_index):
            for name, suffix, unit, what in sleeper:
                cols.append(Column(f"{name}_{j}_{suffix}", getattr(self, name)[i].tolist(), unit,
                                   f"sleeper j = {j}: {what}"))
        return cols

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the histories with the fourail CSV header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        return write_csv(path, self.table(), title=f"pass-by responses at {self.speed:g} m/s",
                         source="fourail.track_response.fixed_points",
                         notes=([f"damping: {self.damping}"] if self.damping else []) + list(self.notes))

    def density_csv(self, path: str | os.PathLike) -> Path:
        """Write the ballast-force density per band with the fourail CSV header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        cols = [Column("frequency_hz", self.density_hz,
                       "Hz", "nominal one-third-octave centre"),
                Column("energy_n2_s_per_m", finite_or_none(self.ballast_force_energy), "N^2 s/m",
                       "ballast force energy per metre of track over a pass, mean over the sleepers"),
                Column("level_db", finite_or_none(self.ballast_force_density_db()), "dB re 1 N/sqrt(m)",
                       "force density 10 lg(E c / l_v) of a train of the vehicles")]
        return write_csv(path, cols, title=f"ballast-force density at {self.speed:g} m/s",
                         source="fourail.track_response.fixed_points",
                         notes=[f"vehicle length l_v = {self.vehicle_length_m:g} m", *self.notes])

    def warnings(self) -> list:
        """The warnings of the case, then the validity notes of the pass-by."""
        from ..errors import merged_warnings

        return merged_warnings([] if self.inputs is None else self.inputs.notes, self.notes)

    def text(self) -> str:
        """The summary ``fourail passby`` prints: peaks per rail point and sleeper."""
        data = self.to_dict()
        lines = [repr(self)] + ([f"damping: {self.damping}"] if self.damping else [])
        lines += [f"rail x = {r['x_m']:g} m: peak displacement {r['peak_displacement_m']:.4e} m, "
                  f"peak |velocity| {r['peak_velocity_m_s']:.4e} m/s, rms velocity {r['rms_velocity_m_s']:.4e} m/s, "
                  f"peak |acceleration| "
                  f"{r['peak_acceleration_m_s2']:.4e} m/s^2" for r in data["rail"]]
        lines += [f"sleeper {s['index']} (x = {s['x_m']:g} m): peak pad force {s['peak_pad_force_n']:.1f} N, "
                  f"peak ballast force {s['peak_ballast_force_n']:.1f} N "
                  f"(x {s['ballast_force_amplification']:.3f} of the static {s['static_peak_ballast_force_n']:.1f} N)"
                  for s in data["sleepers"]]
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting

        write_json(folder / "passby.json", self.to_dict())
        self.to_csv(folder / "passby.csv")
        if self.density_band_numbers.size:
            self.density_csv(folder / "force_density.csv")
        title = (self.inputs.title if self.inputs else "") or None
        histories = (("rail_displacement.png", "rail_displacement", self.rail_x_m.size),
                     ("pad_force.png", "pad_force", self.sleeper_index.size),
                     ("ballast_force.png", "ballast_force", self.sleeper_index.size))
        for name, quantity, count in histories:  # every rail point and sleeper asked for, a panel each
            if count and wanted(name):
                plotting.save(self.plot(quantity=quantity, index=None, title=title), folder / name)
        if wanted("bands.png"):
            plotting.save(plotting.plot_passby_bands(self, title=title), folder / "bands.png")
        if self.density_band_numbers.size and wanted("force_density.png"):
            plotting.save(plotting.plot_force_density(self, title=title), folder / "force_density.png")

    def plot(self, ax: Any = None, quantity: str = "rail_displacement", index: int | None = 0, **kwargs: Any) -> Any:
        """A history with the wheel passages marked (`fourail.plotting.plot_passby_history`).

        Parameters
        ----------
        ax, quantity, index, **kwargs : As `fourail.plotting.plot_passby_history` (``index=None``: every
            point, a panel each; ``title`` defaults to the case's title).

        Returns
        -------
        matplotlib.axes.Axes or numpy.ndarray of them
        """
        from ..plotting.track_response import plot_passby_history

        if "title" not in kwargs and "label" not in kwargs and self.inputs is not None and self.inputs.title:
            kwargs["title"] = self.inputs.title
        return plot_passby_history(self, quantity, index, ax=ax, **kwargs)


def passby(
    track: Track,
    result: Any,
    positions: ArrayLike = (),
    sleepers: ArrayLike = (),
    *,
    samples_per_bay: int | None = None,
    margin_bays: float = 30.0,
    extra_orders: int = 8,
    fmin: float = 20.0,
    fmax: float = 5000.0,
    settings: SolverSettings | None = None,
    progress: Callable[[float], None] | None = None,
    vehicle_length: float | None = None,
) -> PassBy:
    """Rail, pad, sleeper and ballast responses at fixed points over a whole pass-by.

    Parameters
    ----------
    track : Track
        The track the interaction was solved on (same sleeper spacing).
    result : InteractionResult
        A solved interaction (any wheels, roughness, speed).
    positions, sleepers : array_like
        Rail observation points [m] and sleeper indices ``j`` (``x = jL``), within 1000 bays of the wheels;
        sleepers need a support with sleepers (pad, sleeper, ballast).
    samples_per_bay : int, optional
        Time samples per ``L/c``; default ``4 (K + extra_orders) + 4`` (the highest order four times per period).
    margin_bays : float
        The record starts when the first wheel is this many bays ahead of the first point and ends when the
        last is as far past the last point.
    extra_orders : int
        Response orders kept beyond ``+-K``, >= 0.
    fmin, fmax : float
        Range [Hz] of the 1/3-octave band levels.
    settings, progress : As `fixed_point_displacement`.
    vehicle_length : float, optional
        Length [m] of track the wheels' vehicle occupies, for the ballast-force density (default the wheels'
        span plus 5 m).

    Returns
    -------
    PassBy
    """
    if abs(track.sleeper_spacing - result.sleeper_spacing) > 1e-12 * track.sleeper_spacing:
        raise InputError(f"track sleeper spacing {track.sleeper_spacing:g} m differs from the result's "
                         f"{result.sleeper_spacing:g} m")
    L, c, K = track.sleeper_spacing, result.speed, result.harmonics
    a = result.positions
    x, j, spb, (t0, dt, n, before, after) = check_passby(track, a, c, K, positions, sleepers,
                                                         extra_orders=extra_orders, samples_per_bay=samples_per_bay,
                                                         margin_bays=margin_bays, period_bays=result.period_bays)
    xj = j * L
    pts = np.concatenate([x, xj])
    t = t0 + dt * np.arange(n)
    te = t0 + dt * np.arange(-before, n + after)
    w = fixed_point_displacement(track, result, pts, te, extra_orders=extra_orders, settings=settings,
                                 progress=progress)
    # at a sleeper the Timoshenko rail kinks: every filter of a point on a sleeper restores the truncated
    # orders' share of the kink
    kink = _sleeper_kink(track, K + extra_orders)
    cut = slice(before, before + n)
    on = np.abs(x / L - np.round(x / L)) < 1e-9
    at: dict[str, list] = {}
    vel, acc, disp = np.zeros((x.size, t.size)), np.zeros((x.size, t.size)), np.zeros((x.size, t.size))
    for group, pre in ((np.flatnonzero(~on), None), (np.flatnonzero(on), kink)):
        rail = _Records(w[group], dt, _load_point_cusps(track, result, x[group], te), pre)
        parts = {"rail_displacement": rail.filtered(),
                 "rail_velocity": rail.filtered(lambda o: 1j * o),
                 "rail_acceleration": rail.filtered(lambda o: -(o**2) + 0j, layer=False)}
        for (name, (h, v)), out in zip(parts.items(), (disp, vel, acc)):
            out[group] = h[:, cut]
            at.setdefault(name, [None] * x.size)
            for i, g in enumerate(group):
                at[name][g] = v[i]
    names = ("sleeper_displacement", "pad_force", "ballast_force", "sleeper_velocity", "sleeper_acceleration")
    if j.size:
        responses = _support_responses(track, w[x.size:], dt, _load_point_cusps(track, result, xj, te), kink)
        sup = {k: h[:, cut] for k, (h, _) in responses.items()}
        at.update({k: v for k, (_, v) in responses.items()})
        static = _static_peaks(track, result, xj, t, margin_bays)
    else:
        sup = {k: np.zeros((0, t.size)) for k in names}
        at.update({k: [] for k in names})
        static = np.zeros(0)
    bands, notes, lv = _record_bands_and_notes(track.damping, fmin, fmax, dt, a, vehicle_length)
    if track.damping.kind == "hysteretic":
        notes += _hysteretic_distortion(disp, sup["ballast_force"], static, c)
    if spb < 2 * (K + extra_orders) + 2:
        notes.append(f"{spb} samples per bay under-sample order K + {extra_orders}")
    from ..results.band_roughness import shortest_roughness_wavelength

    density_bands, energy = _ballast_force_energy(track, result)
    return PassBy(t, c, a, np.array([wh.static_load for wh in result.wheels]), x, disp, vel, acc, j, xj,
                  sup["pad_force"], sup["ballast_force"], sup["sleeper_displacement"], sup["sleeper_velocity"],
                  sup["sleeper_acceleration"], static, static, bands, tuple(notes),
                  passage_values={k: np.array(v, dtype=float).reshape(len(v), -1) if len(v) else np.zeros((0, 0))
                                  for k, v in at.items()},
                  shortest_wavelength_m=shortest_roughness_wavelength(result), density_band_numbers=density_bands,
                  ballast_force_energy=energy, vehicle_length_m=lv, damping=track.damping.describe())


def _record_bands_and_notes(damping: Any, fmin: float, fmax: float, dt: float, positions: np.ndarray,
                            vehicle_length: float | None) -> tuple[np.ndarray, list, float]:
    """A pass-by record's band numbers (those of ``fmin..fmax`` below its Nyquist frequency), its first notes
    (bands left out; hysteretic damping's tails) and the vehicle length [m] (default the wheels' span plus 5 m)."""
    asked = band_numbers(fmin, fmax)
    bands = asked[asked <= math.floor(10 * math.log10(0.5 / dt / 1.12))]  # below the Nyquist frequency
    notes = [] if bands.size == asked.size else [
        f"no band levels above {0.5 / dt:.4g} Hz (the record's Nyquist frequency); raise samples_per_bay"]
    if damping.kind == "hysteretic":
        notes.append("hysteretic damping (k(1 + i eta sgn omega)) is not causal: the histories carry slowly "
                     "decaying tails of odd symmetry about each wheel; use damping = 'causal' (the pass-by's "
                     "default) or 'viscous' for transients")
    lv = float(np.ptp(positions)) + 5.0 if vehicle_length is None else check_range(
        "vehicle_length", vehicle_length, 1.0, 1000.0, "m")
    return bands, notes, lv


#: Bands of the ballast-force density: 4 Hz .. 250 Hz (ground-borne vibration and noise, ISO 14837-1).
DENSITY_BANDS = np.arange(6, 25)


def _ballast_force_energy(track: Track, result: Any) -> tuple[np.ndarray, np.ndarray]:
    """The bands of `DENSITY_BANDS` inside ``K c/L`` and ``<int F_B^2 dt>_j / L`` in each (none without sleepers)."""
    from ..bands import band_edges
    from ..receptance.passage import pass_energies

    if not isinstance(track.support, DiscreteSupport):
        return np.zeros(0, dtype=int), np.zeros(0)
    limit = result.harmonics * result.speed / result.sleeper_spacing
    hi = np.atleast_1d(band_edges(np.atleast_1d(band_centre(DENSITY_BANDS)))[1])
    bands = DENSITY_BANDS[hi <= limit]
    if not bands.size:
        return bands, np.zeros(0)
    pe = pass_energies(track, result, bands, rail=False)  # the ballast's alone
    return bands, pe.ballast_force / track.sleeper_spacing
