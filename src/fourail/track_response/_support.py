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


def _cusp_kernels(shape: tuple, dt: float, cusps: tuple | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``k``, ``k'`` and the regular part of ``k''`` at the samples: ``k = -(Delta/2 alpha) exp(-alpha |t - tau|)``
    has each wheel's slope jump ``Delta`` at its passage ``tau`` (and ``k'' = regular + Delta delta(t - tau)``)."""
    k, k1, k2 = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    if cusps is None or cusps[0].size == 0:
        return k, k1, k2
    rows, tau, delta, alpha = cusps
    tn = dt * np.arange(shape[-1])
    for r, ta, de in zip(rows, tau, delta):
        e = np.exp(-alpha * np.abs(tn - ta))
        k[r] -= de / (2 * alpha) * e
        k1[r] += 0.5 * de * np.sign(tn - ta) * e
        k2[r] -= 0.5 * alpha * de * e
    return k, k1, k2


def _spectra(w: np.ndarray, dt: float, cusps: tuple | None, nfft: int) -> tuple:
    """``(FFT(w - k), K, k', omega)``: the records without their cusp kernels (``C^1`` at the passages), the
    kernels' continuous transforms (``-Delta exp(-i omega tau) / (alpha^2 + omega^2) / dt``) and derivatives."""
    om = 2 * math.pi * np.fft.fftfreq(nfft, dt)
    k, k1, _ = _cusp_kernels(w.shape, dt, cusps)
    K = np.zeros(w.shape[:-1] + (nfft,), dtype=complex)
    if cusps is not None and cusps[0].size:
        rows, tau, delta, alpha = cusps
        for r, ta, de in zip(rows, tau, delta):
            K[r] -= de * np.exp(-1j * om * ta) / (alpha**2 + om**2) / dt
    return np.fft.fft(w - k, nfft, axis=-1), K, k1, om


def _spectrum(w: np.ndarray, dt: float, cusps: tuple | None, nfft: int) -> tuple[np.ndarray, np.ndarray]:
    """FFT over ``nfft`` points of the records without the aliasing of their cusps, and the angular frequencies."""
    smooth, K, _, om = _spectra(w, dt, cusps, nfft)
    return smooth + K, om


def _filtered(H: np.ndarray, smooth: np.ndarray, K: np.ndarray, k1: np.ndarray, om: np.ndarray, n: int,
              slope: complex) -> np.ndarray:
    """The records through the filter ``H(omega)``: its part ``slope i omega`` acts on the cusp kernels in closed
    form (a filter growing like ``omega`` turns the slope jump into a jump, which a series would ring at), the rest
    by FFT."""
    rest = np.fft.ifft(H * smooth + (H - slope * 1j * om) * K, axis=-1)[..., :n].real
    return rest + (slope * k1).real if slope else rest


def _growth(H: Any, omega: float = 1e9) -> complex:
    """``lim H(omega) / (i omega)``: the part of a filter that grows like ``omega`` (a dashpot), 0 if none."""
    value = complex(H(np.array([omega]))[0] / (1j * omega))
    return value if abs(value) > 1e-9 * abs(complex(H(np.array([omega]))[0])) / omega else 0.0


def _rail_derivatives(w: np.ndarray, dt: float, cusps: tuple | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Velocity and acceleration of rail displacement records, the cusps under the wheels in closed form.

    The velocity jumps by ``Delta`` at each passage and the acceleration carries ``Delta delta(t - tau)``
    there: the samples hold the jump exactly and the acceleration's regular part (the impulse has no sample).
    """
    n = w.shape[-1]
    smooth, _, _, om = _spectra(w, dt, cusps, 2 * n)
    _, k1, k2 = _cusp_kernels(w.shape, dt, cusps)
    v = np.fft.ifft(1j * om * smooth, axis=-1)[..., :n].real + k1
    a = np.fft.ifft(-(om**2) * smooth, axis=-1)[..., :n].real + k2
    return v, a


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
    """Sleeper displacement, velocity, acceleration, pad and ballast forces of rail displacement records ``w``.

    A dashpot (viscous damping) passes the rail velocity's jump at a passage to the pad force and the sleeper
    acceleration: those filters act on the cusp kernels in closed form (`_filtered`).
    """
    n = w.shape[-1]
    smooth, K, k1, om = _spectra(w, dt, cusps, 2 * n)
    sup, damping = track.support, track.damping
    filters = {
        "sleeper_displacement": lambda o: _T(sup, damping, o),
        "pad_force": lambda o: sup.pad.dynamic(o, damping) * (1 - _T(sup, damping, o)),
        "ballast_force": lambda o: sup.ballast.dynamic(o, damping) * _T(sup, damping, o),
        "sleeper_velocity": lambda o: 1j * o * _T(sup, damping, o),
        "sleeper_acceleration": lambda o: -(o**2) * _T(sup, damping, o),
    }
    return {name: _filtered(H(om), smooth, K, k1, om, n, _growth(H)) for name, H in filters.items()}


def _T(sup: Any, damping: Any, om: np.ndarray) -> np.ndarray:
    """Sleeper over rail displacement ``k_p / (k_p + k_b - m omega^2)``."""
    kp, kb = sup.pad.dynamic(om, damping), sup.ballast.dynamic(om, damping)
    return kp / (kp + kb - sup.sleeper_mass * om**2)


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


