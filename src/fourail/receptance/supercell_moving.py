"""Moving-load quasi-receptances of a super-cell track, by wavenumber quadrature (``docs/theory.md`` Section 11).

The supports and rail dampers repeat with the period ``S_L`` (`SupercellTrack`),
so a unit load ``exp(i Omega t)`` moving at ``x = c t`` (over sleeper 0 at
``t = 0``) gives at ``x = c t + d``

.. math::
    w(ct + d, t) = e^{i\\Omega t} \\sum_m r_m(\\Omega; d)\\, e^{-i m \\Omega_S t},
    \\qquad \\Omega_S = 2\\pi c / S_L,

and the block ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega_S; d)`` has the
layout of `fourail.receptance.moving.quasi_receptance_block` with ``L``
replaced by ``S_L`` (for ``S = 1`` without dampers the two are the same).

On segment ``s`` at the Brillouin-zone wavenumber ``q`` the rail sees
``omega_s = (s + sigma) Omega_S - q c``; the load's wave ``e^{i beta x}``,
``beta_m = q + (m - s) b_S``, drives the ``P`` point elements of the super-cell
(sleeper supports ``k_s,p(omega)`` and dampers ``Z_p(omega)`` at ``x_p``),
whose displacements solve ``(I + G Sd) u = H_m e^{i beta_m x}``,
``G_pq = (1/S_L) sum_n H(beta_n) e^{i beta_n (x_p - x_q)}``, ``Sd = diag(k_p)``.
The response's wave ``beta_k`` has the amplitude

.. math::
    H_k \\delta_{km} - \\frac{1}{S_L} H_k H_m\\, g_k^T T \\hat g_m, \\qquad
    T = Sd (I + G Sd)^{-1}, \\; g_{k,p} = e^{-i\\beta_k x_p}, \\; \\hat g_{m,p} = e^{i\\beta_m x_p}.

The home wave (``k`` or ``m = s``, ``beta = q``; ``H(q)`` is singular as
``q, omega_s -> 0`` and on the free rail's dispersion curve) is split off
by Sherman-Morrison: with ``A = I + G' Sd`` (``G'`` without it,
`_phased_lattice.phased_lattice_sum`), ``T' = Sd A^{-1}``, ``b = T' \\hat g_h``,
``a = g_h^T T'``, ``gamma = a \\hat g_h`` and ``den = S_L D(q) + gamma``:
``T = T' - b a^T/den``, the home-home entry is ``S_L/den``, the home column
``-H_k g_k^T b / den`` and the home row ``-a^T \\hat g_m H_m / den``, all
finite. Panels, the adaptive rule and the free-rail tail are those of the
periodic reference method (`_quadrature`).

Conventions: SI units, ``exp(+i omega t)``, load and displacement positive
downwards, ``x = 0`` on sleeper 0 of a super-cell.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..components.supercell import SupercellTrack
from ..errors import InputError
from ._kernel import BlockSpec, check_load_speed, free_rail_tail, pole_window
from ._quadrature import QuadratureInfo
from ._supercell_quadrature import Cell, integrate_panels, segment_panels

__all__ = ["supercell_receptance_block", "supercell_critical_speed"]

_MIRROR = True


def supercell_critical_speed(track: SupercellTrack) -> float:
    """Critical speed [m/s] of a super-cell track, the rule of the periodic track over the super-cell.

    `fourail.receptance.continuous.winkler_critical_speed` of the equivalent continuously supported rail on the
    super-cell's mean support ``k_f = sum_j Re k_s,j(0) / S_L``, the dampers' masses spread along it (far below
    their tuning they move with the rail: ``c`` scales as ``(m / (m + sum m_d / S_L))^(1/2)``). For ``S``
    identical bays without dampers it is `fourail.receptance.continuous.critical_speed` of the periodic track.

    Parameters
    ----------
    track : SupercellTrack

    Returns
    -------
    float
    """
    from .continuous import winkler_critical_speed

    base = track.track
    kf = sum(float(np.real(track.support_stiffness(j, np.array([0.0]))[0])) for j in range(track.cell.bays))
    c = winkler_critical_speed(base.rail, kf / track.length)
    m = base.rail.mass_per_length
    md = sum(d.mass for d in track.cell.dampers) / track.length
    return c * math.sqrt(m / (m + md))


def check_supercell_speed(track: SupercellTrack, speed: float) -> float:
    """`fourail.receptance.moving.check_speed` for a super-cell track (`supercell_critical_speed`).

    Parameters
    ----------
    track : SupercellTrack
    speed : float
        Load speed [m/s].

    Returns
    -------
    float
        `speed` [m/s] (`InputError` below ``MIN_SPEED`` or at or above `supercell_critical_speed`).
    """
    return check_load_speed(speed, supercell_critical_speed(track), ", on the super-cell's mean support")


def supercell_receptance_block(
    track: SupercellTrack,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    rtol: float = 1e-8,
    extra_segments: int | None = None,
    max_panels: int = 400_000,
    return_info: bool = False,
):
    """Block of quasi-receptances of a super-cell track by adaptive wavenumber quadrature.

    Parameters
    ----------
    track : SupercellTrack
    speed : float
        Load speed ``c`` [m/s], below `supercell_critical_speed`.
    sigma : float
        Fractional frequency, ``0 <= sigma < 1`` (in units of ``Omega_S = 2 pi c / S_L``).
    rows, cols : array_like of int
        Row indices ``k`` and column indices ``m`` (cols default to rows).
    offsets : array_like of float
        Offsets ``d`` [m] of the response point from the load.
    rtol : float
        Quadrature tolerance relative to the static deflection of the continuously supported rail.
    extra_segments : int, optional
        Brillouin-zone segments (of width ``2 pi / S_L``) integrated beyond the index range on each side;
        default ``24 S``, the wavenumber range of the periodic method's 24.
    max_panels : int
        Panel limit of the adaptive rule (`QuadratureInfo.converged` False if reached).
    return_info : bool
        Also return a `QuadratureInfo`.

    Returns
    -------
    numpy.ndarray
        ``(len(offsets), len(rows), len(cols))`` complex [m/N]; with `return_info`, ``(block, info)``.
    """
    if not isinstance(track, SupercellTrack):
        raise InputError(f"track must be a SupercellTrack, got {type(track).__name__}")
    c = check_supercell_speed(track, speed)
    spec = BlockSpec.build(track.track, c, sigma, rows, cols, offsets)  # the checks; track is the base rail
    cell = Cell.of(track)
    bs = cell.beta_s
    Os = bs * c
    if extra_segments is None:
        extra_segments = 24 * track.cell.bays
    smin, smax = int(spec.index.min()) - extra_segments, int(spec.index.max()) + extra_segments
    segments = np.arange(smin, smax + 1)
    split = track.track.damping.kind == "hysteretic" or spec.sigma == 0.0
    lo, hi, seg = segment_panels(segments, spec.sigma, bs, split)
    window = pole_window(track.track, (max(abs(smin), abs(smax)) + 1.5) * Os, beta0=bs)
    res, out = integrate_panels(cell, c, spec, lo, hi, seg, window, rtol, max_panels, mirror=_MIRROR)
    for j, m in enumerate(spec.index):  # each column's tails at all offsets at once
        out[:, j, j] += free_rail_tail(track.track, c, (m + spec.sigma) * Os, (m - smax - 0.5) * bs,
                                       (m - smin + 0.5) * bs, spec.offsets)
    qn = res.nodes
    block = out[:, spec.ri][:, :, spec.ci]
    if return_info:
        return block, QuadratureInfo(panels=res.panels, nodes=int(qn.size), segments=smax - smin + 1,
                                     error_estimate=res.error, converged=res.converged)
    return block
