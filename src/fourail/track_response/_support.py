"""The support at a sleeper seen from the rail displacement there: sleeper, pad and ballast responses,
the shear kink of a Timoshenko rail that the truncated response orders miss, and the static peak force.

Conventions as `fourail.track_response.fixed_points`: displacements positive
downwards, forces total (elastic and damping) and positive in compression.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..components.track import Track

__all__: list[str] = []


def _support_kink_tail(track: Track, orders: int) -> float:
    """``T_M`` [m]: the truncated response orders' share of a unit slope jump at a sleeper (negative; 0 for
    Euler-Bernoulli).

    A Timoshenko rail's slope jumps by ``J = F_s / (kappa G A)`` at a sleeper
    carrying the pad force ``F_s``. Seen at a fixed offset from a load, the
    response is a series in the load's position ``s`` in the bay whose
    coefficients of a unit jump are ``-1 / (L (beta0 k)^2)``; at the sleeper
    itself the terms beyond ``|k| <= M`` sum to
    ``T_M = -(2 / (L beta0^2)) psi_1(M + 1)`` (trigamma), about ``-L / (2 pi^2 M)``:
    the truncated series misses ``T_M J`` there. (With a roughness period of
    ``N`` bays the orders are ``k + n/N``; the tail changes by ``O(1/M^2)`` of
    itself, below 1e-3 of it for ``M >= 20``.)
    """
    if track.rail.theory != "timoshenko":
        return 0.0
    from scipy.special import polygamma

    L = track.sleeper_spacing
    b0 = 2 * math.pi / L
    return -2.0 / (L * b0**2) * float(polygamma(1, orders + 1))


def _sleeper_point_correction(track: Track, w: np.ndarray, dt: float, orders: int) -> np.ndarray:
    """Rail displacement at sleepers with the truncated orders' share of the shear kink restored.

    ``w = w_M + T_M J`` with ``J = K_s(omega) w / (kappa G A)`` and ``K_s`` the
    pad force per rail displacement (`_support_kink_tail`): per frequency
    ``w = w_M / (1 - T_M K_s / (kappa G A))``.
    """
    tail = _support_kink_tail(track, orders)
    if tail == 0.0 or w.size == 0:
        return w
    n = w.shape[-1]
    nfft = 2 * n
    W = np.fft.fft(w, nfft, axis=-1)
    om = 2 * math.pi * np.fft.fftfreq(nfft, dt)
    sup, rail = track.support, track.rail
    kp, kb = sup.pad.dynamic(om, track.damping), sup.ballast.dynamic(om, track.damping)
    ks = kp * (kb - sup.sleeper_mass * om**2) / (kp + kb - sup.sleeper_mass * om**2)
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    return np.fft.ifft(W / (1.0 - tail * ks / kga), axis=-1)[..., :n].real


def _support_responses(track: Track, w: np.ndarray, dt: float) -> dict[str, np.ndarray]:
    """Sleeper displacement, pad and ballast force histories of rail displacement histories `w` (rows)."""
    n = w.shape[-1]
    nfft = 2 * n
    W = np.fft.fft(w, nfft, axis=-1)
    om = 2 * math.pi * np.fft.fftfreq(nfft, dt)
    sup = track.support
    kp, kb = sup.pad.dynamic(om, track.damping), sup.ballast.dynamic(om, track.damping)
    T = kp / (kp + kb - sup.sleeper_mass * om**2)
    back = lambda H: np.fft.ifft(H * W, axis=-1)[..., :n].real  # noqa: E731
    return {"sleeper_displacement": back(T), "pad_force": back(kp * (1 - T)), "ballast_force": back(kb * T),
            "sleeper_velocity": back(1j * om * T), "sleeper_acceleration": back(-(om**2) * T)}


def _static_peaks(track: Track, result: Any, xj: np.ndarray, t: np.ndarray, margin_bays: float) -> np.ndarray:
    """Peak over `t` of the static (c -> 0) support force ``k_s sum_l W_l alpha(x_j, a_l + c t; 0)`` [N]."""
    from ..receptance.transfer import transfer_receptance

    L = track.sleeper_spacing
    # 64 points per bay where the line carries the peak (the first 8 bays), 8 beyond, where it has decayed
    near = min(float(margin_bays), 8.0)
    u = np.linspace(0.0, near * L, int(64 * near) + 1)
    if margin_bays > near:
        u = np.concatenate([u, np.linspace(near * L, margin_bays * L, int(8 * (margin_bays - near)) + 1)[1:]])
    g = transfer_receptance(track, [0.0], u, 0.0)[0].real  # alpha(u, 0; 0) = alpha(0, u; 0) (reciprocity), even in u
    ks = float(np.real(track.support_stiffness(np.array([0.0]))[0]))
    W = np.array([w.static_load for w in result.wheels]) if result.axle_load else np.zeros(len(result.wheels))
    s = np.abs(result.positions[None, :, None] + result.speed * t[None, None, :] - xj[:, None, None])
    line = np.where(s <= u[-1], np.interp(s, u, g), 0.0)
    return ks * np.einsum("l,jlt->jt", W, line).max(axis=-1)


