"""Moving-load quasi-receptances of the periodically supported rail (paper Eq. 12).

A unit downward load ``exp(i*Omega*t)`` moves at ``x = c*t`` (over a sleeper
at ``t = 0``). In steady state the downward rail displacement at
``x = c*t + d`` is

.. math::
    w(ct + d, t) = e^{i\\Omega t} \\sum_m r_m(\\Omega; d)\\, e^{-i m \\Omega_0 t},
    \\qquad \\Omega_0 = 2\\pi c / L.

Derivation (see ``docs/theory.md``): Fourier-transforming the load in space,
each wavenumber ``beta`` is a travelling load at frequency ``omega = Omega -
beta*c``; by Floquet's theorem and Poisson summation over the supports its
response has wavenumbers ``beta + n*beta0`` with amplitudes

.. math::
    A_n = H_n\\,\\delta_{n0} - \\frac{\\kappa H_n H_0}{1 + \\kappa S},\\quad
    \\kappa = k_s(\\omega)/L,\\; H_n = H(\\beta + n\\beta_0, \\omega),\\;
    S = \\sum_n H_n,

and ``r_m = (1/2 pi) int A_{-m}(beta) exp(i (beta - m beta0) d) dbeta``.
Writing ``Omega = (j + sigma) Omega0`` and ``beta = q + p beta0`` with ``q``
in the Brillouin zone, the integrand of a whole block
``E[k, m] = r_{m-k}((m + sigma) Omega0; d)`` on segment ``s = j - p``
factorises: ``E[k, m] = sum_s int dq/(2 pi) [w a_{k-s} a_{m-s} e^{i(q+(k-s)
beta0) d} + delta_{km} a_{m-s} e^{...}]`` with ``a_n = H(q + n beta0,
omega_s)``, ``omega_s = (s + sigma) Omega0 - q c`` and ``w = -kappa/(1 +
kappa S)``. One set of quadrature nodes therefore serves every
``(Omega, m)`` pair and every offset ``d``, and the block is one matrix
product.

Two independent methods evaluate a block, and this module chooses between
them (`quasi_receptance_blocks`, ``method``):

* the reference quadrature (`receptance_block`, private module
  `_quadrature`, any support): adaptive Gauss-Kronrod (7, 15) on panels of
  every segment, all segments refined together; panels are split at
  ``omega_s = 0`` (where the hysteretic loss term changes sign). The one
  singular point, ``q = 0`` with ``omega = 0`` (moving static load on the
  free beam), is removed analytically: on every segment the home term
  (``beta = q``) is kept out of the lattice sum and the combinations ``w``,
  ``w a_h``, ``a_h (1 + w a_h)`` are evaluated in forms that stay finite
  (`_kernel.lattice_integrand`). The free-beam term beyond the segments used
  is added from its asymptotic expansion; the coupled term beyond them
  decays like ``n^-4`` and is controlled by the number of extra segments;
* the Floquet-pole residues (`residue_block`, private modules `_residues`,
  `_residue_sums`, `_contour`, `_pole_search`, `_floquet`; pad/sleeper/ballast supports), some 40 times
  faster and more accurate.

Both share only the physics of `_kernel` (the block request `BlockSpec`,
the integrand, the free-rail tail) and the adaptive loop of `_gauss_kronrod`.
Units: speed [m/s], ``Omega`` [rad/s], offsets [m], receptances [m/N].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..components.track import DiscreteSupport, Track
from ..errors import ReceptanceFallbackWarning, issue
from ..resources import check_memory
from ..settings import SolverSettings
from ..errors import InputError
from ..validation import check_finite_array, check_integer_array, check_positive
from ._kernel import BlockSpec, receptance_scale
from ._quadrature import QuadratureInfo, fallback_segments, quadrature_block
from ._residues import TRUNCATION_RTOL, ResidueInfo, evaluate_blocks
from .continuous import critical_speed

__all__ = ["moving_receptance", "quasi_receptance_block", "quasi_receptance_blocks", "receptance_block",
           "residue_block", "residue_blocks", "QuadratureInfo", "ResidueInfo", "TRUNCATION_RTOL",
           "receptance_scale", "check_speed", "block_spec", "MIN_SPEED"]


#: Slowest load speed accepted [m/s]: the residue method keeps ``500 m/s / c``
#: zones on either side (10 000 at 0.05 m/s, 50 000 at this limit).
MIN_SPEED = 0.01


def check_speed(track: Track, speed: float) -> float:
    """Check a load speed against the track's critical speed.

    Parameters
    ----------
    track : Track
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
    c = check_positive("speed", speed, "m/s")
    if c < MIN_SPEED:
        raise InputError(
            f"speed must be at least {MIN_SPEED:g} m/s, got {c:g} m/s: the number of wavenumber zones grows as "
            "1/c; for a load this slow use the stationary receptance (fourail receptance without --speed)"
        )
    ccr = critical_speed(track)
    if c >= ccr:
        raise InputError(
            f"speed must be below the critical speed of the track ({ccr:.1f} m/s), got {c:g} m/s: "
            "no steady periodic solution exists at or above it"
        )
    return c


def block_spec(track: Track, speed: float, sigma: float, rows: ArrayLike, cols: ArrayLike | None = None,
               offsets: ArrayLike = (0.0,)) -> BlockSpec:
    """The checked request for a block (speed below the critical speed, ``0 <= sigma < 1``).

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s].
    sigma : float
        Fractional frequency.
    rows, cols : array_like of int
        Row and column indices (``cols`` defaults to ``rows``).
    offsets : array_like of float
        Offsets ``d`` [m] ahead of the load.

    Returns
    -------
    BlockSpec

    Raises
    ------
    InputError
        For a speed at or above the critical speed, ``sigma`` outside
        ``[0, 1)`` or a non-finite offset.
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
    """Block of quasi-receptances ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)`` by quadrature.

    The reference method: adaptive wavenumber quadrature, any support.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s], ``0 < c <`` critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1``: column ``j`` is at
        ``Omega = (m_j + sigma) * Omega0`` [rad/s], ``Omega0 = 2 pi c/L``.
    rows, cols : array_like of int
        Integer indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``); the
        order of entry ``(i, j)`` is ``m_j - k_i``.
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    rtol : float
        Quadrature tolerance relative to `receptance_scale` (the static
        deflection of the equivalent continuously supported rail).
    extra_segments : int
        Brillouin-zone segments beyond the index range that are integrated;
        the neglected remainder decays like ``extra_segments^-3``.
    max_panels : int
        Safety limit on the number of panels.
    return_info : bool
        Also return a `QuadratureInfo`.

    Returns
    -------
    numpy.ndarray
        Complex array of shape ``(len(offsets), len(rows), len(cols))`` [m/N]:
        downward rail displacement at ``c t + d`` per unit downward load,
        coefficient of ``exp(i (Omega - (m_j - k_i) Omega0) t)``.

    Raises
    ------
    InputError
        For a speed at or above the critical speed, ``sigma`` outside
        ``[0, 1)`` or a non-finite offset.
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
    guard: str = "auto",
    return_info: bool = False,
):
    """Block ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)`` by Floquet-pole residues.

    Same quantity and return as `receptance_block`, by contour integration
    (see `fourail.receptance._residues`).

    Parameters
    ----------
    track : Track
        Must have a `DiscreteSupport` (pad, sleeper, ballast).
    speed : float
        Load speed ``c`` [m/s], below the critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1`` (``Omega = (m + sigma) Omega0``).
    rows, cols : array_like of int
        Indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``).
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    extra_segments : int, optional
        Zones beyond the index range whose poles are kept (remainder
        ``~ extra_segments^-3``). Default (None): ``max(20, ceil(500 m/s /
        c))``, doubled while the estimated remainder
        (`ResidueInfo.truncation_estimate`) exceeds `TRUNCATION_RTOL` = 1e-8
        of max|E|. Measured on the paper's track (sigma = 0 and 1/4, offsets
        0 and +-3.3 m), the first choice leaves below 1e-9 of max|r| (8e-10
        for ``k = -3..3`` at 20-80 m/s, whose edge rows are low frequencies
        with large receptances; 3e-10 for ``k = -50..50``; 1e-10 at 10 m/s);
        on other tracks up to 1e-7, which the doubling brings below 1e-8.
    rtol : float
        Tolerance (relative to `receptance_scale`) of the real-axis
        quadrature around ``omega = 0`` (hysteretic damping only).
    guard : {"auto", "always", "never"}
        When the completeness guard runs (`fourail.SolverSettings.guard`).
    return_info : bool
        Also return a `ResidueInfo`.

    Returns
    -------
    numpy.ndarray
        Complex ``(len(offsets), len(rows), len(cols))`` [m/N].

    Raises
    ------
    InputError
        As `receptance_block`, and for a support other than `DiscreteSupport`.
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
    guard: str = "auto",
) -> list[np.ndarray]:
    """`residue_block` for several ``sigma`` at once (same rows, columns, offsets).

    The Floquet poles of every block are found by one Newton iteration over
    all their seeds, which removes most of the per-block overhead of a sweep.

    Parameters
    ----------
    track, speed, rows, cols, offsets, extra_segments, rtol, guard
        As `residue_block`.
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
    """The block of `receptance_block` by the method `settings` choose.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s], below the critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1``: column ``j`` is at
        ``Omega = (m_j + sigma) Omega0`` [rad/s].
    rows, cols : array_like of int
        Indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``).
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    settings : SolverSettings, optional
        ``method`` (``"residues"``: `residue_block`, pad/sleeper/ballast
        supports, some 40 times faster and more accurate; ``"quadrature"``:
        `receptance_block`, any support; ``"auto"``: residues where they
        apply), ``rtol``, ``extra_segments`` and ``guard``.

    Returns
    -------
    numpy.ndarray
        Complex ``(len(offsets), len(rows), len(cols))`` [m/N], as `receptance_block`.

    Raises
    ------
    InputError
        For a speed at or above the critical speed, ``sigma`` outside
        ``[0, 1)`` or a non-finite offset.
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
    track, speed, rows, cols, offsets, settings
        As `quasi_receptance_block`.
    sigmas : array_like of float
        Fractional frequencies, each ``0 <= sigma < 1``.

    Returns
    -------
    list of numpy.ndarray
        One block per ``sigma``, in the order of `sigmas`.
    """
    s = SolverSettings() if settings is None else settings
    method = s.method
    if method == "auto":
        method = "residues" if isinstance(track.support, DiscreteSupport) else "quadrature"
    sigmas = np.atleast_1d(np.asarray(sigmas, dtype=float))
    if method == "residues":
        return residue_blocks(track, speed, sigmas, rows, cols, offsets, rtol=min(s.rtol, 1e-10),
                              extra_segments=s.extra_segments, guard=s.guard)
    return [receptance_block(track, speed, sg, rows, cols, offsets, rtol=s.rtol,
                             extra_segments=24 if s.extra_segments is None else s.extra_segments)
            for sg in sigmas]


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
    """Quasi-receptance coefficients ``r_m(Omega; d)`` of paper Eq. (12).

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s], below the critical speed.
    omega : array_like
        Load frequencies ``Omega`` [rad/s] (any sign, 0 = moving static load).
    orders : array_like of int
        Orders ``m``.
    offset : float
        Observation point ``d`` [m] ahead of the load (negative: behind).
    settings : SolverSettings, optional
        Method and tolerances (`quasi_receptance_block`).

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
    groups = np.unique(sigma).size
    check_memory(f"the moving-load receptance at {omega.size} frequencies ({groups} fractional parts)",
                 BYTES_PER_MOVING_GROUP * groups * max(1.0, orders.size / 7.0),
                 "use fewer frequencies (e.g. fewer --points) or orders")
    out = np.empty((omega.size, orders.size), dtype=complex)
    for sg in np.unique(sigma):
        sel = np.nonzero(sigma == sg)[0]
        cols = np.unique(j[sel])
        rows = np.unique((cols[:, None] - orders[None, :]).ravel())
        E = quasi_receptance_block(track, c, float(sg), rows, cols, (offset,), settings)[0]
        for i in sel:
            jc = np.searchsorted(cols, j[i])
            ir = np.searchsorted(rows, j[i] - orders)
            out[i] = E[ir, jc]
    return out
