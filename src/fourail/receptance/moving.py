"""Moving-load quasi-receptances of the periodically supported rail (paper Eq. 12).

A unit downward load ``exp(i Omega t)`` moves at ``x = c t`` (``c > 0``, over
a sleeper at ``t = 0``). In steady state the downward rail displacement at
``x = c t + d`` is

.. math::
    w(ct + d, t) = e^{i\\Omega t} \\sum_m r_m(\\Omega; d)\\, e^{-i m \\Omega_0 t},
    \\qquad \\Omega_0 = 2\\pi c / L.

The functions return blocks ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma)
Omega0; d)`` (rows ``k_i``, columns ``m_j``, fractional frequency
``0 <= sigma < 1``), the form the solver needs. Two independent methods
evaluate them: Floquet-pole residues (`residue_block`; pad/sleeper/ballast
supports, some 40 times faster and more accurate) and adaptive wavenumber
quadrature (`receptance_block`; any support, the reference);
`quasi_receptance_block` chooses by the solver settings. Derivation, the
regularised home term and the truncation: ``docs/theory.md`` Sections 3 and 7.
Units: speed [m/s], ``Omega`` [rad/s], offsets [m], receptances [m/N].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.supercell import SupercellTrack
from ..components.track import DiscreteSupport, Track
from ..errors import ReceptanceFallbackWarning, issue
from ..resources import check_memory
from ..settings import SolverSettings
from ..errors import InputError
from ..validation import check_finite_array, check_integer_array
from ._kernel import MIN_SPEED, BlockSpec, check_load_speed, receptance_scale
from ._quadrature import QuadratureInfo, fallback_segments, quadrature_block
from ._residues import TRUNCATION_RTOL, ResidueInfo, evaluate_blocks
from .continuous import critical_speed

__all__ = ["moving_receptance", "quasi_receptance_block", "quasi_receptance_blocks", "quasi_receptance_blocks_batch",
           "receptance_block",
           "residue_block", "residue_blocks", "QuadratureInfo", "ResidueInfo", "TRUNCATION_RTOL",
           "receptance_scale", "check_speed", "block_spec", "MIN_SPEED"]




def check_speed(track: Track | SupercellTrack, speed: float) -> float:
    """Check a load speed against `MIN_SPEED` and the track's critical speed.

    Parameters
    ----------
    track : Track or SupercellTrack
        (A super-cell track: the critical speed on its mean support,
        `fourail.receptance.supercell_moving.supercell_critical_speed`.)
    speed : float
        Load speed [m/s].

    Returns
    -------
    float
        `speed` [m/s].

    Raises
    ------
    InputError
        Unless `MIN_SPEED` ``<= speed <`` `fourail.receptance.continuous.critical_speed`
        (no steady periodic solution exists at or above it).
    """
    if isinstance(track, SupercellTrack):
        from .supercell_moving import check_supercell_speed

        return check_supercell_speed(track, speed)
    return check_load_speed(speed, critical_speed(track))


def block_spec(track: Track, speed: float, sigma: float, rows: ArrayLike, cols: ArrayLike | None = None,
               offsets: ArrayLike = (0.0,)) -> BlockSpec:
    """The checked request (a `BlockSpec`) for a block of `quasi_receptance_block`.

    Parameters
    ----------
    track, speed, sigma, rows, cols, offsets : As `quasi_receptance_block`.

    Returns
    -------
    BlockSpec
    """
    return BlockSpec.build(track, check_speed(track, speed), sigma, rows, cols, offsets)


def receptance_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    rtol: float = 1e-8,
    extra_segments: int = 24,
    max_panels: int = 200_000,
    return_info: bool = False,
):
    """Block of quasi-receptances by adaptive wavenumber quadrature (the reference method, any support).

    Parameters
    ----------
    track, speed, sigma, rows, cols, offsets : As `quasi_receptance_block`.
    rtol : float
        Quadrature tolerance relative to `receptance_scale`.
    extra_segments : int
        Brillouin-zone segments integrated beyond the index range (neglected
        remainder ``~ extra_segments^-3``).
    max_panels : int
        Safety limit on the number of panels.
    return_info : bool
        Also return a `QuadratureInfo`.

    Returns
    -------
    numpy.ndarray or (numpy.ndarray, QuadratureInfo)
        The block of `quasi_receptance_block`, complex
        ``(len(offsets), len(rows), len(cols))`` [m/N].
    """
    spec = block_spec(track, speed, sigma, rows, cols, offsets)
    out, info = quadrature_block(spec, rtol=rtol, extra_segments=extra_segments, max_panels=max_panels)
    return (out, info) if return_info else out


def residue_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    extra_segments: int | None = None,
    rtol: float = 1e-10,
    guard: str = "always",
    return_info: bool = False,
):
    """Block of quasi-receptances by Floquet-pole residues (contour integration).

    Parameters
    ----------
    track, speed, sigma, rows, cols, offsets : As `quasi_receptance_block`.
        The support must be a `DiscreteSupport` (pad, sleeper, ballast).
    extra_segments : int, optional
        Zones beyond the index range whose poles are kept (remainder
        ``~ extra_segments^-3``). Default: ``max(20, ceil(500 m/s / c))``,
        doubled while the estimated remainder
        (`ResidueInfo.truncation_estimate`) exceeds `TRUNCATION_RTOL` of max|E|
        (below 1e-9 of max|r| on the paper's track with the first choice).
    rtol : float
        Tolerance (relative to `receptance_scale`) of the real-axis quadrature
        around ``omega = 0`` (hysteretic damping only).
    guard : {"auto", "always", "never"}
        When the completeness guard runs (`fourail.SolverSettings.guard`).
    return_info : bool
        Also return a `ResidueInfo`.

    Returns
    -------
    numpy.ndarray or (numpy.ndarray, ResidueInfo)
        As `receptance_block`.
    """
    spec = block_spec(track, speed, sigma, rows, cols, offsets)
    guarded = SolverSettings(guard=guard).guard_on(spec.speed)
    block, info = _guarded(spec, evaluate_blocks([spec], extra_segments, rtol, return_info, guarded)[0],
                           extra_segments)
    return (block, info) if return_info else block


def _guarded(spec: BlockSpec, result: tuple, extra_segments: int | None) -> tuple:
    """``(block, info)`` of the residue method, or of the quadrature if its poles failed the guard."""
    if result[0] is not None:
        return result
    issue(f"moving-load receptances at {spec.speed:g} m/s, sigma = {spec.sigma:.6g}: the Floquet poles found do "
          "not pass the completeness guard (argument-principle count per zone, pole accuracy, finite terms); the "
          "block was computed by the wavenumber quadrature instead (slower, same quantity)", ReceptanceFallbackWarning,
          stacklevel=4)
    block, _ = quadrature_block(spec, rtol=1e-10, extra_segments=fallback_segments(spec.speed, extra_segments))
    return block, ResidueInfo(poles=0, leg_nodes=0, real_nodes=0, closure_difference=float("nan"), fallback=True)


def residue_blocks(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    extra_segments: int | None = None,
    rtol: float = 1e-10,
    guard: str = "always",
) -> list[np.ndarray]:
    """`residue_block` for several ``sigma`` at once, the poles of all blocks found by one Newton iteration.

    Parameters
    ----------
    track, speed, rows, cols, offsets, extra_segments, rtol, guard : As `residue_block`.
    sigmas : array_like of float
        Fractional frequencies, each ``0 <= sigma < 1``.

    Returns
    -------
    list of numpy.ndarray
        The blocks, in the order of `sigmas`.
    """
    specs = [block_spec(track, speed, sigma, rows, cols, offsets)
             for sigma in np.atleast_1d(np.asarray(sigmas, dtype=float))]
    guarded = SolverSettings(guard=guard).guard_on(specs[0].speed) if specs else False
    return [_guarded(spec, res, extra_segments)[0]
            for spec, res in zip(specs, evaluate_blocks(specs, extra_segments, rtol, False, guarded))]


def quasi_receptance_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    settings: SolverSettings | None = None,
) -> np.ndarray:
    """Block ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)`` of quasi-receptances.

    Parameters
    ----------
    track : Track or SupercellTrack
        A super-cell track (supports and dampers repeating every ``S_L``) is
        evaluated by its residue method (``docs/theory.md`` Section 11) or, with
        ``method = "quadrature"`` or where its guard fails, by
        `fourail.receptance.supercell_moving.supercell_receptance_block`, with
        ``L`` replaced by ``S_L`` below.
    speed : float
        Load speed ``c`` [m/s], `MIN_SPEED` ``<= c <`` the critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1``: column ``j`` is at
        ``Omega = (m_j + sigma) Omega0`` [rad/s], ``Omega0 = 2 pi c / L``.
    rows, cols : array_like of int
        Indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``); entry
        ``(i, j)`` is of order ``m_j - k_i``.
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load (negative:
        behind).
    settings : SolverSettings, optional
        ``method`` (``"residues"``: `residue_block`; ``"quadrature"``:
        `receptance_block`; ``"auto"``: residues where they apply), ``rtol``,
        ``extra_segments`` and ``guard``.

    Returns
    -------
    numpy.ndarray
        Complex ``(len(offsets), len(rows), len(cols))`` [m/N]: downward rail
        displacement at ``c t + d`` per unit downward load, coefficient of
        ``exp(i (Omega - (m_j - k_i) Omega0) t)``.

    Raises
    ------
    InputError
        For a speed outside the range above, ``sigma`` outside ``[0, 1)`` or a
        non-finite offset.
    """
    return quasi_receptance_blocks(track, speed, [sigma], rows, cols, offsets, settings)[0]


def quasi_receptance_blocks(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    settings: SolverSettings | None = None,
) -> list[np.ndarray]:
    """`quasi_receptance_block` for several ``sigma`` (the residue method evaluates them together).

    Parameters
    ----------
    track, speed, rows, cols, offsets, settings : As `quasi_receptance_block`.
    sigmas : array_like of float
        Fractional frequencies, each ``0 <= sigma < 1``.

    Returns
    -------
    list of numpy.ndarray
        One block per ``sigma``, in the order of `sigmas`.
    """
    s = SolverSettings() if settings is None else settings
    method = s.method
    sigmas = np.atleast_1d(np.asarray(sigmas, dtype=float))
    if isinstance(track, SupercellTrack):
        from .supercell_moving import supercell_receptance_block

        if method == "quadrature":
            return [supercell_receptance_block(track, speed, sg, rows, cols, offsets, rtol=s.rtol,
                                               extra_segments=s.extra_segments) for sg in sigmas]
        from ._supercell_residues import residue_block as cell_residue_block
        from .supercell_moving import check_supercell_speed

        c = check_supercell_speed(track, speed)
        out = []
        for sg in sigmas:
            block = cell_residue_block(track, c, sg, rows, cols, offsets, extra_zones=s.extra_segments,
                                       rtol=min(s.rtol, 1e-10), guard=s.guard_on(c))
            if block is None:
                issue(f"super-cell moving-load receptances at {c:g} m/s, sigma = {sg:.6g}: the Floquet poles found "
                      "do not pass the completeness guard (argument-principle count per zone); the block was "
                      "computed by the wavenumber quadrature instead (slower, same quantity)",
                      ReceptanceFallbackWarning, stacklevel=3)
                block = supercell_receptance_block(track, c, sg, rows, cols, offsets, rtol=s.rtol,
                                                   extra_segments=s.extra_segments)
            out.append(block)
        return out
    method = block_method(track, method)
    if method == "residues":
        return residue_blocks(track, speed, sigmas, rows, cols, offsets, rtol=min(s.rtol, 1e-10),
                              extra_segments=s.extra_segments, guard=s.guard)
    return [receptance_block(track, speed, sg, rows, cols, offsets, rtol=s.rtol,
                             extra_segments=24 if s.extra_segments is None else s.extra_segments)
            for sg in sigmas]


def quasi_receptance_blocks_batch(requests: Sequence[tuple]) -> list[list[np.ndarray]]:
    """`quasi_receptance_blocks` of several problems (study points: tracks and speeds) at once.

    The blocks of the periodic tracks that the residue method takes are evaluated together (one Newton
    iteration over every point's seeds where the problems share a sleeper spacing, rail theory and damping
    law; `fourail.receptance._pole_search.Stacked`); each block equals its problem's own evaluation (to
    rounding). Other requests are evaluated one by one.

    Parameters
    ----------
    requests : sequence of tuple
        ``(track, speed, sigmas, rows, cols, offsets, settings)``, the arguments of `quasi_receptance_blocks`.

    Returns
    -------
    list of list of numpy.ndarray
        The blocks of each request, in the order of its `sigmas`.
    """
    out: list = [None] * len(requests)
    groups: dict = {}
    for i, (track, speed, sigmas, rows, cols, offsets, settings) in enumerate(requests):
        s = SolverSettings() if settings is None else settings
        if isinstance(track, SupercellTrack) or block_method(track, s.method) != "residues":
            out[i] = quasi_receptance_blocks(track, speed, sigmas, rows, cols, offsets, s)
            continue
        specs = [block_spec(track, speed, sg, rows, cols, offsets)
                 for sg in np.atleast_1d(np.asarray(sigmas, dtype=float))]
        groups.setdefault((s.extra_segments, min(s.rtol, 1e-10)), []).append((i, specs, s))
    for (extra, rtol), members in groups.items():
        specs = [spec for _, sp, _ in members for spec in sp]
        guards = [s.guard_on(spec.speed) for _, sp, s in members for spec in sp]
        results = iter(evaluate_blocks(specs, extra, rtol, False, guards))
        for i, sp, _ in members:
            out[i] = [_guarded(spec, next(results), extra)[0] for spec in sp]
    return out


def block_method(track: Track, method: str) -> str:
    """The method of a periodic track's blocks for a ``solver.method``: ``"auto"`` is the residues for a
    `DiscreteSupport`, else the quadrature; ``"residues"`` where they do not apply is refused in one line.

    Parameters
    ----------
    track : Track
    method : {"auto", "residues", "quadrature"}

    Returns
    -------
    str
        ``"residues"`` or ``"quadrature"``.
    """
    fits = isinstance(track.support, DiscreteSupport)
    if method == "auto":
        return "residues" if fits else "quadrature"
    if method == "residues" and not fits:
        raise InputError("solver.method = \"residues\" is not available for a support other than pad, sleeper and "
                         "ballast: use \"auto\" or \"quadrature\"")
    return method


def _split_frequency(omega: np.ndarray, W0: float) -> tuple[np.ndarray, np.ndarray]:
    """``Omega = (j + sigma) Omega0`` with integer j and ``0 <= sigma < 1``."""
    x = omega / W0
    j = np.floor(x)
    sigma = x - j
    near_one = sigma > 1.0 - 1e-9
    j = np.where(near_one, j + 1, j)
    sigma = np.where(near_one | (sigma < 1e-9), 0.0, sigma)
    return j.astype(int), np.round(sigma, 12)


#: Peak bytes per fractional frequency of `moving_receptance`, 7 orders (tracemalloc: 534 kB, 500 at 40 m/s).
BYTES_PER_MOVING_GROUP = 6.0e5


def moving_receptance(
    track: Track,
    speed: float,
    omega: ArrayLike,
    orders: ArrayLike,
    offset: float = 0.0,
    settings: SolverSettings | None = None,
) -> np.ndarray:
    """Quasi-receptance coefficients ``r_m(Omega; d)`` of paper Eq. (12) at given frequencies and orders.

    Parameters
    ----------
    track, speed, settings : As `quasi_receptance_block`.
    omega : array_like
        Load frequencies ``Omega`` [rad/s] (any sign, 0 = moving static load).
    orders : array_like of int
        Orders ``m``.
    offset : float
        Observation point ``d`` [m] ahead of the load (negative: behind).

    Returns
    -------
    numpy.ndarray
        Complex ``r[i, j] = r_{orders[j]}(omega[i]; offset)`` [m/N]: the
        downward rail displacement at ``x = c t + d`` under a unit downward
        load ``exp(i Omega t)`` at ``x = c t`` is
        ``exp(i Omega t) sum_m r_m exp(-i m Omega0 t)``.
    """
    c = check_speed(track, speed)
    omega = check_finite_array("frequency", np.atleast_1d(omega))
    orders = check_integer_array("orders", orders)
    W0 = track.beta0 * c
    j, sigma = _split_frequency(omega, W0)
    groups = sorted_unique(sigma).size
    check_memory(f"the moving-load receptance at {omega.size} frequencies ({groups} fractional parts)",
                 BYTES_PER_MOVING_GROUP * groups * max(1.0, orders.size / 7.0),
                 "use fewer frequencies (e.g. fewer --points) or orders")
    out = np.empty((omega.size, orders.size), dtype=complex)
    for sg in sorted_unique(sigma):
        sel = np.nonzero(sigma == sg)[0]
        cols = sorted_unique(j[sel])
        rows = sorted_unique((cols[:, None] - orders[None, :]).ravel())
        E = quasi_receptance_block(track, c, float(sg), rows, cols, (offset,), settings)[0]
        for i in sel:
            jc = np.searchsorted(cols, j[i])
            ir = np.searchsorted(rows, j[i] - orders)
            out[i] = E[ir, jc]
    return out
