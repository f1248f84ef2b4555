"""Bay machinery of the stationary receptances: segment stiffness and Floquet solvents.

Each rail segment is represented by its exact 4x4 dynamic stiffness (paper
Eqs. 1a-1b in the frequency domain); a support adds ``k_s(omega)`` to the
vertical degree of freedom of its node (force ``-k_s w(jL)`` on the rail).
The nodal vector ``u_j = [w(jL), psi(jL)]`` of a right-decaying Floquet wave
obeys ``u_{j+1} = X u_j``, ``X`` the minimal solvent of ``K21 + (K11 + K22 +
S) X + K12 X^2 = 0`` (``K_ab`` the 2x2 blocks of the bay stiffness, ``S =
diag(k_s, 0)``); ``Y`` (``u_{j-1} = Y u_j``) solves the mirrored equation.
Both come from cyclic reduction, which works with the bay stiffness (bounded
at high frequency) and never inverts a transfer matrix growing like
``exp(beta L)``.

Quantities are non-dimensional with the spacing ``L`` and the real bending
stiffness ``EI0``; shear force ``Q = kappa A G (w' - psi)``, moment ``M = E I
psi'``. A segment's stiffness comes from the matrix exponential over
sub-segments across which no wave grows by more than ``e^2``, then repeated
condensation of two identical halves: exact, and well conditioned from
``omega = 0`` (where the closed-form hyperbolic stiffness cancels) to
5-10 kHz. With supports very soft against a bay's bending stiffness (decay
length ``l_d`` of many bays) rounding grows like ``1e-16 (l_d/L)^4``;
immaterial for ordinary tracks (``l_d ~ 1-2 L``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..errors import InputError
from ..validation import check_finite_array

__all__ = ["beam_data", "segment_stiffness", "solvents", "check_omega", "check_positions", "check_pairs"]

# Largest growth |Re(beta)| * l (non-dimensional) allowed over one exponentiated sub-segment.
_MAX_GROWTH = 2.0
_CR_MAX_ITER = 80


# ---------------------------------------------------------------------------
# non-dimensional beam data
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class _Beam:
    """Non-dimensional beam data: lengths in ``L``, ``w/L``, forces ``Q L^2/EI0``, moments ``M L/EI0``."""

    omega: np.ndarray  # (n,) rad/s
    state: np.ndarray  # (n, 4, 4) state matrix d/dxi [w~, psi, Q~, M~]
    support: np.ndarray  # (n,) k_s L^3 / EI0
    growth: np.ndarray  # (n,) max |Re beta| L of the free-beam waves
    scale: float  # L^3 / EI0 [m/N]: w = scale * w~ for a unit force


def _support_stiffness(track: Track, omega: np.ndarray) -> np.ndarray:
    """Complex ``k_s(omega)`` [N/m] of the track's support."""
    return np.asarray(track.support_stiffness(omega), dtype=complex)


def beam_data(track: Track, omega: np.ndarray) -> _Beam:
    """Non-dimensional beam data of the track at the 1-D frequencies `omega` [rad/s]."""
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
    """Matrix exponential of a stack ``(n, 4, 4)``: scaled to 1-norm <= 1/2, degree-18 Taylor, squared (vectorised)."""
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
    """Dynamic stiffness ``f = K u`` of a segment from its transfer matrix (state ``[w, psi, Q, M]``)."""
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
    """Exact non-dimensional dynamic stiffness ``(n, 4, 4)`` of a segment of `length` (units of ``L``)."""
    n = beam.omega.size
    out = np.empty((n, 4, 4), dtype=complex)
    need = beam.growth * length / _MAX_GROWTH
    levels = np.where(need > 1.0, np.ceil(np.log2(np.maximum(need, 1.0))), 0.0).astype(int)
    for level in sorted_unique(levels):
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
    """Right- and left-decaying Floquet propagators ``X``, ``Y`` ``(n, 2, 2)`` by cyclic reduction (Bini and Meini)."""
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
    """Radian frequencies [rad/s] as a finite 1-D array (`InputError` otherwise)."""
    w = check_finite_array("omega", omega)
    if w.ndim > 1:
        raise InputError(f"omega must be a scalar or 1-D array of rad/s, got shape {w.shape}")
    return np.atleast_1d(w)


def check_positions(name: str, x: ArrayLike) -> np.ndarray:
    """Positions [m] as a finite 1-D array (`InputError` naming `name` otherwise)."""
    v = check_finite_array(name, x)
    if v.ndim > 1:
        raise InputError(f"{name} must be a scalar or 1-D array of m, got shape {v.shape}")
    return np.atleast_1d(v)




def check_pairs(omega: ArrayLike, x_response: ArrayLike, x_load: ArrayLike) -> tuple[np.ndarray, np.ndarray,
                                                                                   np.ndarray]:
    """Checked frequencies and the response/load positions broadcast to 1-D pairs (`InputError` otherwise)."""
    w = check_omega(omega)
    xr = check_positions("x_response", x_response)
    xl = check_positions("x_load", x_load)
    try:
        xr, xl = np.broadcast_arrays(xr, xl)
    except ValueError:
        raise InputError(
            f"x_response and x_load must broadcast together, got {xr.shape} and {xl.shape}"
        ) from None
    return w, xr, xl
