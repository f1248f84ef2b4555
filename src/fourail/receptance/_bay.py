"""Bay machinery of the stationary receptances: segment stiffness and Floquet solvents.

Used by `fourail.receptance.stationary` and, through `_loaded_bay`, by
`fourail.receptance.transfer`.

The route needs no wavenumber integral. Each rail segment between two
nodes is represented by its exact 4x4 dynamic stiffness matrix (the
frequency-domain solution of paper Eqs. 1a-1b, Timoshenko or
Euler-Bernoulli); the supports at ``x = j*L`` add ``k_s(omega)`` to the
vertical degree of freedom of their node. Waves in the periodic rail are
Floquet waves: the nodal displacement vector ``u_j = [w(jL), psi(jL)]``
of a wave that decays to the right obeys ``u_{j+1} = X u_j``, where the
2x2 matrix ``X`` (eigenvalues ``|lambda| < 1``) is the minimal solvent of
the quadratic matrix equation

.. math:: K_{21} + (K_{11} + K_{22} + S) X + K_{12} X^2 = 0

(``K_ab`` the 2x2 blocks of the bay dynamic stiffness, ``S = diag(k_s, 0)``).
The left-decaying solvent ``Y`` (``u_{j-1} = Y u_j``) solves the mirrored
equation. Both are found together by cyclic reduction, which converges
quadratically and works directly with the bay stiffness, whose entries stay
bounded at high frequency; no transfer matrix with entries growing like
``exp(beta*L)`` is ever inverted or diagonalised. The semi-infinite track on
either side of the loaded bay then acts on the bay's end nodes with the
stiffnesses ``K11 + K12 X`` (right) and ``K22 + K21 Y`` (left), and the
loaded bay, split at the load point, is a 6x6 linear system per frequency.

Conventions
-----------
SI units; ``omega`` in rad/s (any sign, including 0); time factor
``exp(+i*omega*t)``; displacement ``w`` and load positive downwards;
supports at ``x = j*L`` with ``x = 0`` on a sleeper; a support acts on the
rail with the force ``-k_s(omega) * w(jL)``; rail moduli and support
stiffness are the complex values of :meth:`fourail.components.track.Track.rail_moduli`
and :meth:`fourail.components.track.Track.support_stiffness`, so the damping
convention of the track applies. Internal forces: shear force
``Q = kappa*A*G*(w' - psi)`` and bending moment ``M = E*I*psi'``; a downward
point force ``F`` at ``x0`` makes ``Q`` jump by ``-F``.

Numerical notes
---------------
The dynamic stiffness of a segment of length ``l`` is obtained from the
matrix exponential of the (non-dimensional) first-order state matrix over a
sub-segment short enough that no wave grows by more than ``e^2`` across it,
followed by repeated condensation of the middle node of two identical
sub-segments (doubling). This is exact (no discretisation error) and
remains well conditioned at 5-10 kHz and at ``omega = 0``, where the
closed-form hyperbolic-trigonometric dynamic stiffness suffers cancellation.

The formulation works with one bay as the periodic cell. When the supports
are very soft compared with the bending stiffness of a bay (decay length
``l_d`` of the rail many bays long, e.g. a continuous-support limit with
millimetre spacing), the Floquet problem approaches that of the free beam
and rounding errors grow roughly like ``1e-16 (l_d/L)^4``; for ordinary
tracks (``l_d ~ 1-2 L``) this is immaterial.

A track with no losses has Floquet waves with ``|lambda| = 1`` in its
pass bands; the steady response of the infinite track is then not defined
by decay, and an `InputError` is raised (give the rail or the supports a
loss factor > 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..components.track import Track
from ..errors import InputError
from ..validation import check_finite_array

__all__ = ["beam_data", "segment_stiffness", "solvents", "check_omega", "check_positions"]

# Largest growth |Re(beta)| * l (non-dimensional) allowed over one exponentiated sub-segment.
_MAX_GROWTH = 2.0
_CR_MAX_ITER = 80


# ---------------------------------------------------------------------------
# non-dimensional beam data
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class _Beam:
    """Frequency-dependent beam data, non-dimensionalised with the spacing ``L``.

    Lengths are in units of ``L``, displacements ``w/L``, forces ``Q L^2/EI0``,
    moments ``M L/EI0`` and stiffnesses accordingly (``EI0`` the real bending
    stiffness).
    """

    omega: np.ndarray  # (n,) rad/s
    state: np.ndarray  # (n, 4, 4) state matrix d/dxi [w~, psi, Q~, M~]
    support: np.ndarray  # (n,) k_s L^3 / EI0
    growth: np.ndarray  # (n,) max |Re beta| L of the free-beam waves
    scale: float  # L^3 / EI0 [m/N]: w = scale * w~ for a unit force


def _support_stiffness(track: Track, omega: np.ndarray) -> np.ndarray:
    """Complex ``k_s(omega)`` [N/m] of the track's support."""
    return np.asarray(track.support_stiffness(omega), dtype=complex)


def beam_data(track: Track, omega: np.ndarray) -> _Beam:
    """Non-dimensional beam data of the track at the frequencies `omega`.

    Parameters
    ----------
    track : Track
    omega : numpy.ndarray
        Radian frequencies [rad/s], 1-D.

    Returns
    -------
    _Beam

    Raises
    ------
    InputError
        If the support stiffness is not finite at some frequency.
    """
    rail = track.rail
    spacing = track.sleeper_spacing
    ei0 = rail.bending_stiffness
    ei, ga = track.rail_moduli(omega)
    ei = np.broadcast_to(np.asarray(ei, dtype=complex), omega.shape)
    ga = np.broadcast_to(np.asarray(ga, dtype=complex), omega.shape)
    mass = rail.mass_per_length * omega**2 * spacing**4 / ei0
    n = omega.size
    a = np.zeros((n, 4, 4), dtype=complex)
    a[:, 0, 1] = 1.0
    a[:, 1, 3] = ei0 / ei
    a[:, 2, 0] = -mass
    a[:, 3, 2] = -1.0
    if rail.theory == "timoshenko":
        a[:, 0, 2] = ei0 / (ga * spacing**2)
        a[:, 3, 1] = -rail.density * rail.second_moment * omega**2 * spacing**2 / ei0
    ks = np.broadcast_to(_support_stiffness(track, omega), omega.shape) * spacing**3 / ei0
    if not np.all(np.isfinite(ks)):
        raise InputError("support stiffness must be finite at every omega")
    growth = np.max(np.abs(np.linalg.eigvals(a).real), axis=-1)
    return _Beam(omega=omega, state=a, support=ks, growth=growth, scale=spacing**3 / ei0)


def _expm(a: np.ndarray) -> np.ndarray:
    """Matrix exponential of a stack (n, 4, 4) by scaling, Taylor series and squaring.

    Each matrix is scaled by ``2^-s`` to a 1-norm <= 1/2, where a degree-18
    Taylor polynomial is accurate to below 1e-22 relative, then squared
    ``s`` times. Vectorised over the stack (``scipy.linalg.expm`` loops over
    it in Python).
    """
    norm = np.max(np.sum(np.abs(a), axis=-2), axis=-1)
    squarings = np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / 0.5))).astype(int)
    scaled = a * (0.5 ** squarings)[:, None, None]
    eye = np.broadcast_to(np.eye(a.shape[-1], dtype=complex), a.shape)
    result = eye + scaled / 18.0
    for k in range(17, 0, -1):  # Horner: I + A/1 (I + A/2 (I + ... ))
        result = eye + (scaled @ result) / k
    for level in range(1, int(squarings.max(initial=0)) + 1):
        sel = squarings >= level
        result[sel] = result[sel] @ result[sel]
    return result


def _stiffness_from_transfer(phi: np.ndarray) -> np.ndarray:
    """Dynamic stiffness ``f = K u`` of a segment from its transfer matrix.

    State ``[w, psi, Q, M]``; end generalised forces are ``-[Q, M](0)`` at the
    left end and ``+[Q, M](l)`` at the right end.
    """
    p11, p12 = phi[:, :2, :2], phi[:, :2, 2:]
    p21, p22 = phi[:, 2:, :2], phi[:, 2:, 2:]
    inv12 = np.linalg.inv(p12)
    k = np.empty(phi.shape, dtype=complex)
    k[:, :2, :2] = inv12 @ p11
    k[:, :2, 2:] = -inv12
    k[:, 2:, :2] = p21 - p22 @ inv12 @ p11
    k[:, 2:, 2:] = p22 @ inv12
    return k


def _double(k: np.ndarray) -> np.ndarray:
    """Stiffness of two identical segments in series (middle node condensed)."""
    a, b = k[:, :2, :2], k[:, :2, 2:]
    c, d = k[:, 2:, :2], k[:, 2:, 2:]
    s = a + d
    sb = np.linalg.solve(s, b)
    sc = np.linalg.solve(s, c)
    out = np.empty_like(k)
    out[:, :2, :2] = a - b @ sc
    out[:, :2, 2:] = -b @ sb
    out[:, 2:, :2] = -c @ sc
    out[:, 2:, 2:] = d - c @ sb
    return out


def segment_stiffness(beam: _Beam, length: float) -> np.ndarray:
    """Exact non-dimensional dynamic stiffness (n, 4, 4) of a segment.

    Parameters
    ----------
    beam : _Beam
        From `beam_data`.
    length : float
        Segment length in units of ``L``.

    Returns
    -------
    numpy.ndarray
        Complex ``(n, 4, 4)``: end forces ``f = K u`` of the end displacements ``[w, psi]``.
    """
    n = beam.omega.size
    out = np.empty((n, 4, 4), dtype=complex)
    need = beam.growth * length / _MAX_GROWTH
    levels = np.where(need > 1.0, np.ceil(np.log2(np.maximum(need, 1.0))), 0.0).astype(int)
    for level in np.unique(levels):
        sel = levels == level
        sub = length / 2.0**level
        k = _stiffness_from_transfer(_expm(beam.state[sel] * sub))
        for _ in range(level):
            k = _double(k)
        out[sel] = k
    return out


# ---------------------------------------------------------------------------
# Floquet solvents by cyclic reduction
# ---------------------------------------------------------------------------
def solvents(k_bay: np.ndarray, support: np.ndarray, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Right- and left-decaying Floquet propagators ``X``, ``Y`` (n, 2, 2).

    ``X`` is the minimal solvent of ``A0 + A1 X + A2 X^2 = 0`` with
    ``A0 = K21``, ``A1 = K11 + K22 + S``, ``A2 = K12``; ``Y`` that of
    ``A2 + A1 Y + A0 Y^2 = 0``. Cyclic reduction (Bini and Meini) converges
    when no Floquet multiplier lies on the unit circle.

    Parameters
    ----------
    k_bay : numpy.ndarray
        Non-dimensional bay stiffness ``(n, 4, 4)``.
    support : numpy.ndarray
        Non-dimensional support stiffness ``k_s L^3 / EI0`` per frequency.
    omega : numpy.ndarray
        Radian frequencies [rad/s] (for the error message).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``X`` and ``Y``, complex ``(n, 2, 2)``.

    Raises
    ------
    InputError
        If a Floquet multiplier lies on the unit circle (lossless pass band).
    """
    a0 = k_bay[:, 2:, :2].copy()
    a2 = k_bay[:, :2, 2:].copy()
    a1 = k_bay[:, :2, :2] + k_bay[:, 2:, 2:]
    a1[:, 0, 0] += support
    hat_x = a1.copy()
    hat_y = a1.copy()
    ref = np.linalg.norm(a1, axis=(1, 2))
    active = np.ones(omega.size, dtype=bool)
    with np.errstate(all="ignore"):  # lossless pass bands diverge; detected below
        for _ in range(_CR_MAX_ITER):
            idx = np.nonzero(active)[0]
            if idx.size == 0:
                break
            b0, b1, b2 = a0[idx], a1[idx], a2[idx]
            finite = np.all(np.isfinite(b1), axis=(1, 2))
            if not np.all(finite):
                active[idx[~finite]] = False  # left marked as failed through `hat_x`
                hat_x[idx[~finite]] = np.nan
                idx, b0, b1, b2 = idx[finite], b0[finite], b1[finite], b2[finite]
            s0 = np.linalg.solve(b1, b0)
            s2 = np.linalg.solve(b1, b2)
            a0[idx] = -b0 @ s0
            a2[idx] = -b2 @ s2
            a1[idx] = b1 - b0 @ s2 - b2 @ s0
            hat_x[idx] -= b2 @ s0
            hat_y[idx] -= b0 @ s2
            small = np.maximum(np.linalg.norm(a0[idx], axis=(1, 2)), np.linalg.norm(a2[idx], axis=(1, 2)))
            active[idx[small <= 1e-17 * ref[idx]]] = False
        ok = ~active & np.all(np.isfinite(hat_x), axis=(1, 2)) & np.all(np.isfinite(hat_y), axis=(1, 2))
        x = np.full_like(hat_x, np.nan)
        y = np.full_like(hat_y, np.nan)
        x[ok] = -np.linalg.solve(hat_x[ok], k_bay[ok, 2:, :2])
        y[ok] = -np.linalg.solve(hat_y[ok], k_bay[ok, :2, 2:])
        ok &= np.all(np.isfinite(x), axis=(1, 2)) & np.all(np.isfinite(y), axis=(1, 2))
        rho = np.full(omega.size, np.inf)
        rho[ok] = np.maximum(
            np.max(np.abs(np.linalg.eigvals(x[ok])), axis=-1),
            np.max(np.abs(np.linalg.eigvals(y[ok])), axis=-1),
        )
    bad = ~ok | (rho >= 1.0 - 1e-12)
    if np.any(bad):
        f_bad = omega[np.argmax(bad)] / (2 * math.pi)
        raise InputError(
            "track has an undamped propagating wave at "
            f"{f_bad:.6g} Hz (Floquet multiplier on the unit circle): the infinite-track "
            "receptance needs rail or support loss factors > 0"
        )
    return x, y


# ---------------------------------------------------------------------------
# input checks and responses
# ---------------------------------------------------------------------------
def check_omega(omega: ArrayLike) -> np.ndarray:
    """Radian frequencies [rad/s] as a finite 1-D array.

    Parameters
    ----------
    omega : array_like
        Scalar or 1-D [rad/s].

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InputError
        If not finite or not at most 1-D.
    """
    w = check_finite_array("omega", omega)
    if w.ndim > 1:
        raise InputError(f"omega must be a scalar or 1-D array of rad/s, got shape {w.shape}")
    return np.atleast_1d(w)


def check_positions(name: str, x: ArrayLike) -> np.ndarray:
    """Positions [m] as a finite 1-D array.

    Parameters
    ----------
    name : str
        Field name for the error message.
    x : array_like
        Scalar or 1-D [m].

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InputError
        If not finite or not at most 1-D.
    """
    v = check_finite_array(name, x)
    if v.ndim > 1:
        raise InputError(f"{name} must be a scalar or 1-D array of m, got shape {v.shape}")
    return np.atleast_1d(v)


