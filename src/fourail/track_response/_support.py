"""The support at a sleeper seen from the rail displacement there (sleeper, pad, ballast), the Timoshenko
rail's shear kink at a sleeper and cusp under each wheel, and the static peak force; ``docs/theory.md``
Section 8 (displacements positive downwards, forces total and positive in compression).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..components.track import DiscreteSupport, Track

__all__: list[str] = []


def _support_kink_tail(track: Track, orders: int) -> float:
    """``T_M`` [m]: the truncated orders' share of a unit slope jump at a sleeper (0 for Euler-Bernoulli)."""
    if track.rail.theory != "timoshenko":
        return 0.0
    from scipy.special import polygamma

    L = track.sleeper_spacing
    b0 = 2 * math.pi / L
    return -2.0 / (L * b0**2) * float(polygamma(1, orders + 1))


def _load_point_cusps(track: Track, result: Any, x: np.ndarray, t: np.ndarray) -> tuple:
    """``(rows, tau [s] from t[0], Delta [m/s], alpha [1/s])`` of the shear cusps under the wheels."""
    c = float(result.speed)
    alpha = 2 * math.pi * c / track.sleeper_spacing  # the subtracted cusp decays within L/(2 pi)
    tp = (x[:, None] - result.positions[None, :]) / c  # (X, l)
    inside = (tp > t[0]) & (tp < t[-1])
    if track.rail.theory != "timoshenko" or not inside.any():
        return np.zeros(0, dtype=int), np.zeros(0), np.zeros(0), alpha
    rail = track.rail
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    rows, wheels = np.nonzero(inside)
    P = np.array([result.force_history(tp[r, l], wheel=int(l)) for r, l in zip(rows, wheels)], dtype=float)
    return rows, tp[rows, wheels] - t[0], -c * P / kga, alpha


def _spectrum(w: np.ndarray, dt: float, cusps: tuple | None, nfft: int) -> tuple[np.ndarray, np.ndarray]:
    """FFT over ``nfft`` points of the records without the aliasing of their cusps, and the angular frequencies."""
    om = 2 * math.pi * np.fft.fftfreq(nfft, dt)
    if cusps is None or cusps[0].size == 0:
        return np.fft.fft(w, nfft, axis=-1), om
    rows, tau, delta, alpha = cusps
    tn = dt * np.arange(w.shape[-1])
    k = np.zeros(w.shape)
    K = np.zeros(w.shape[:-1] + (nfft,), dtype=complex)
    for r, ta, de in zip(rows, tau, delta):
        k[r] -= de / (2 * alpha) * np.exp(-alpha * np.abs(tn - ta))
        K[r] -= de * np.exp(-1j * om * ta) / (alpha**2 + om**2) / dt
    return np.fft.fft(w - k, nfft, axis=-1) + K, om


def _sleeper_point_correction(track: Track, w: np.ndarray, dt: float, orders: int,
                              cusps: tuple | None = None) -> np.ndarray:
    """Rail displacement at sleepers with the truncated orders' share of the shear kink restored."""
    tail = _support_kink_tail(track, orders)
    if tail == 0.0 or w.size == 0:
        return w
    n = w.shape[-1]
    W, om = _spectrum(w, dt, cusps, 2 * n)
    sup, rail = track.support, track.rail
    kp, kb = sup.pad.dynamic(om, track.damping), sup.ballast.dynamic(om, track.damping)
    ks = kp * (kb - sup.sleeper_mass * om**2) / (kp + kb - sup.sleeper_mass * om**2)
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    return w + np.fft.ifft(W * (tail * ks / (kga - tail * ks)), axis=-1)[..., :n].real


def _support_responses(track: Track, w: np.ndarray, dt: float, cusps: tuple | None = None) -> dict[str, np.ndarray]:
    """Sleeper displacement, velocity, acceleration, pad and ballast forces of rail displacement records ``w``."""
    n = w.shape[-1]
    W, om = _spectrum(w, dt, cusps, 2 * n)
    sup = track.support
    kp, kb = sup.pad.dynamic(om, track.damping), sup.ballast.dynamic(om, track.damping)
    T = kp / (kp + kb - sup.sleeper_mass * om**2)
    back = lambda H: np.fft.ifft(H * W, axis=-1)[..., :n].real  # noqa: E731
    return {"sleeper_displacement": back(T), "pad_force": back(kp * (1 - T)), "ballast_force": back(kb * T),
            "sleeper_velocity": back(1j * om * T), "sleeper_acceleration": back(-(om**2) * T)}


def _filter_lead(track: Track, dt: float, limit: float, bay: float) -> tuple[int, int]:
    """Samples ``(before, after)`` that extend the records until the sleeper's own transient has decayed."""
    sup = track.support
    tail = int(math.ceil(2 * bay / dt))
    if not isinstance(sup, DiscreteSupport):
        return tail, tail
    kp, kb = float(np.real(sup.pad.stiffness)), float(np.real(sup.ballast.stiffness))
    wn = math.sqrt((kp + kb) / sup.sleeper_mass)
    k = complex(sup.pad.dynamic(np.array([wn]), track.damping)[0] + sup.ballast.dynamic(np.array([wn]),
                                                                                        track.damping)[0])
    gamma = 0.5 * wn * abs(k.imag) / k.real
    lead = limit if gamma <= 0 else min(limit, math.log(1e6) / gamma)
    n = int(math.ceil(lead / dt))
    return max(n, tail), (tail if track.damping.kind == "viscous" else max(n, tail))


def _static_peaks(track: Track, result: Any, xj: np.ndarray, t: np.ndarray, margin_bays: float) -> np.ndarray:
    """Peak over ``t`` of the static (c -> 0) support force ``k_s sum_l W_l alpha(x_j, a_l + c t; 0)`` [N]."""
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


