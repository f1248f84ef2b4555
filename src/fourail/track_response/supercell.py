"""Pass-by on a super-cell track: every sleeper's own pad, sleeper and ballast, from the fixed-frame spectra.

On a super-cell track (`fourail.components.SupercellTrack`) the responses at fixed points are synthesised from
the fixed-frame spectrum of the solved series (``docs/theory.md`` Sections 10 and 11): every coefficient
``P[sigma, m, l]`` reaches the fixed-frame frequency ``omega`` at ``beta_m = (m + sigma) b_S - omega/c``, the
super-cell's Floquet response gives the rail's waves ``X_k`` and the elements' displacements ``u_e``
(`fourail.receptance.passage`), and

    w(x, omega) = (1/c) sum_sigma sum_k X_k e^{i beta_k x},    w(x_j, omega) = (1/c) sum_sigma u_e e^{i q i S_L}

for sleeper ``j`` = element ``e`` of super-cell ``i`` (``q = sigma b_S - omega/c``). The histories are the inverse
transform on a grid of ``2 pi / T`` over a window ``T`` twice the record (what lies beyond it folds back, as the
record's own length leaves out the far approach). Sleeper ``j`` moves with ``T_e = k_P/(k_P + k_B - m_S omega^2)``
times the rail above it; the pad's force is ``k_P (1 - T_e)``, the ballast's ``k_B T_e`` times it (total, elastic
and damping, compression positive). SI units, displacements downwards.
"""

from __future__ import annotations

import math
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from ..components.supercell import SupercellTrack
from ..errors import InputError
from ..resources import check_memory

__all__ = ["supercell_passby"]

_CHUNK = 512  # frequencies evaluated at once


def _sleeper_positions(track: SupercellTrack, j: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions [m] of sleepers ``j``, their element ``e = j mod S`` and super-cell ``i = j // S``."""
    S = track.cell.bays
    e, i = np.mod(j, S), np.floor_divide(j, S)
    return i * track.length + track.sleeper_positions[e], e, i


def supercell_passby(track: SupercellTrack, result: Any, positions: ArrayLike = (), sleepers: ArrayLike = (), *,
                     samples_per_bay: int | None = None, margin_bays: float = 30.0, extra_orders: int = 8,
                     fmin: float = 20.0, fmax: float = 5000.0, progress: Callable[[float], None] | None = None,
                     vehicle_length: float | None = None) -> Any:
    """Rail, pad, sleeper and ballast responses at fixed points of a super-cell track over a whole pass-by.

    Parameters
    ----------
    track : SupercellTrack
        The track the interaction was solved on.
    result : InteractionResult
        A solved interaction on it (any wheels, roughness, speed).
    positions, sleepers : array_like
        Rail points [m] and sleeper indices ``j`` (sleeper ``j mod S`` of super-cell ``j // S``), within 1000
        bays of the wheels.
    samples_per_bay : int, optional
        Time samples per ``L/c`` (``L`` the mean bay); default ``4 (K/S + extra_orders) + 4``.
    margin_bays : float
        The record starts when the first wheel is this many bays ahead of the first point and ends when the
        last is as far past the last point.
    extra_orders : int
        Rail wavenumber orders of ``2 pi/L`` kept beyond the loads' (``S`` times as many of ``2 pi/S_L``), 0..100.
    fmin, fmax : float
        Range [Hz] of the 1/3-octave band levels.
    progress : callable, optional (called with the fraction done)
    vehicle_length : float, optional
        As `fourail.track_response.passby`.

    Returns
    -------
    PassBy
    """
    from ..bands import band_centre, band_edges
    from ..components.track import Track
    from ..receptance.passage import pass_energies, supercell_spectra
    from ..results.band_roughness import shortest_roughness_wavelength
    from .fixed_points import DENSITY_BANDS, PassBy, check_points, _record_bands_and_notes

    if not isinstance(track, SupercellTrack):
        raise InputError(f"track must be a SupercellTrack, got {type(track).__name__}")
    if abs(track.period - result.sleeper_spacing) > 1e-12 * track.period:
        raise InputError(f"track period {track.period:g} m differs from the result's {result.sleeper_spacing:g} m")
    if (isinstance(extra_orders, bool) or not isinstance(extra_orders, (int, np.integer))
            or not 0 <= extra_orders <= 100):
        raise InputError(f"extra_orders (--extra-orders) must be an integer in 0..100, got {extra_orders!r}")
    base: Track = track.track
    S, Lam = track.cell.bays, track.length
    Lm = Lam / S  # the mean bay
    c, K = result.speed, result.harmonics
    a = result.positions
    mean = base.with_sleeper_spacing(Lm) if abs(Lm - base.sleeper_spacing) > 1e-12 else base
    x, j = check_points(mean, a, positions, sleepers, float(margin_bays))
    if x.size + j.size == 0:
        raise InputError("passby needs at least one --positions point or --sleepers index")
    spb = int(samples_per_bay) if samples_per_bay is not None else 4 * (-(-K // S) + extra_orders) + 4
    if spb < 8:
        raise InputError(f"samples_per_bay must be >= 8, got {samples_per_bay!r}")
    xj, e, _ = _sleeper_positions(track, j)
    pts = np.concatenate([x, xj])
    dt = Lm / (c * spb)
    t0 = (pts.min() - margin_bays * Lm - a.max()) / c
    t1 = (pts.max() + margin_bays * Lm - a.min()) / c
    n = int(math.ceil((t1 - t0) / dt)) + 1
    nfft = 1 << int(math.ceil(math.log2(2 * n)))
    P = S + len(track.cell.dampers)
    orders = 2 * (K + int(extra_orders) * S) + 1
    # the spectra and histories (complex, a few copies) and one chunk's waves, elements and point fields
    check_memory(f"the pass-by spectra ({nfft // 2 + 1} frequencies at {pts.size} points)",
                 16.0 * 6 * (nfft // 2 + 1) * (pts.size + 4 * j.size)
                 + 16.0 * 4 * _CHUNK * (orders * (P + x.size) + x.size * P),
                 "give fewer --positions/--sleepers, points closer to the wheels or fewer samples per bay")
    T = nfft * dt
    om = 2 * math.pi * np.arange(nfft // 2 + 1) / T
    om[0] = 1e-6 * om[1]  # the mean: the limit omega -> 0+ (its real part)
    Wx, We = supercell_spectra(track, result, om, x, j, extra_orders=int(extra_orders), chunk=_CHUNK,
                               progress=progress)
    shift = np.exp(1j * om * t0)  # the record's first sample at t0
    iw = 1j * om

    def history(W):
        return np.fft.irfft(W * shift[:, None], nfft, axis=0)[:n].T / dt

    t = t0 + dt * np.arange(n)
    # the shear cusp under each wheel (Timoshenko: the rail's velocity at x jumps by Delta = -c P/(kappa G A) as
    # a wheel passes, tau): h(s) = -(Delta/2 alpha) e^{-alpha |s|}, transform -Delta e^{-i omega tau}/(alpha^2 +
    # omega^2), is taken out of the spectrum and added back exactly, with its derivatives (the velocity's jump,
    # the acceleration without its impulse at tau); the rest has no jump to ring at the Nyquist frequency
    alpha = 2 * math.pi * c / Lm
    Ws, (hx, gx, dgx) = _without_cusps(base, result, Wx, x, om, t, alpha)
    disp = history(Ws) + hx
    vel = history(iw[:, None] * Ws) + gx
    acc = history(iw[:, None] ** 2 * Ws) + dgx
    names = ("sleeper_displacement", "pad_force", "ballast_force", "sleeper_velocity", "sleeper_acceleration")
    sup: dict[str, np.ndarray] = {k: np.zeros((j.size, n)) for k in names}
    static = np.zeros(j.size)
    if j.size:
        Ts, kp_e, kb_e = (np.zeros((om.size, j.size), dtype=complex) for _ in range(3))
        for col, ee in enumerate(e):
            s_ = track.support(int(ee))
            kp, kb = s_.pad.dynamic(om, base.damping), s_.ballast.dynamic(om, base.damping)
            Ts[:, col] = kp / (kp + kb - s_.sleeper_mass * om**2)
            kp_e[:, col], kb_e[:, col] = kp, kb
        Wsl = Ts * We  # the sleeper: smooth (its mass filters the rail's cusp)
        # the pad sees the rail's cusp as the wheel passes the sleeper: with viscous damping k_P h + c_P dh/dt
        # exactly, the rest by the transform; otherwise the whole by the transform (rounded at Nyquist)
        pad = history(kp_e * (We - Wsl))
        if base.damping.kind == "viscous":
            Wes, (he, ge, _) = _without_cusps(base, result, We, xj, om, t, alpha)
            kpr = np.array([track.support(int(ee)).pad.stiffness for ee in e])
            cpr = np.array([base.damping.dashpot(track.support(int(ee)).pad.stiffness,
                                                 track.support(int(ee)).pad.loss_factor) for ee in e])
            pad = history(kp_e * (Wes - Wsl)) + kpr[:, None] * he + cpr[:, None] * ge
        sup = {"sleeper_displacement": history(Wsl), "pad_force": pad,
               "ballast_force": history(kb_e * Wsl), "sleeper_velocity": history(iw[:, None] * Wsl),
               "sleeper_acceleration": history(iw[:, None] ** 2 * Wsl)}
        static = _static_peaks(track, result, xj, e, t)
    bands, notes, lv = _record_bands_and_notes(base.damping, fmin, fmax, dt, a, vehicle_length)
    which = f"super-cell track ({S} bays, {Lam:g} m)" if S > 1 or track.cell.dampers else "periodic track"
    notes.append(f"{which}: histories from the fixed-frame spectra of the series, "
                 f"{nfft // 2 + 1} frequencies to the Nyquist frequency {0.5 / dt:.4g} Hz")
    limit = K * c / Lam
    hi = np.atleast_1d(band_edges(np.atleast_1d(band_centre(DENSITY_BANDS)))[1])
    dbands = DENSITY_BANDS[hi <= limit]
    energy = pass_energies(track, result, dbands).ballast_force / Lm if dbands.size else np.zeros(0)
    return PassBy(t, c, a, np.array([wh.static_load for wh in result.wheels]), x, disp, vel, acc, j, xj,
                  sup["pad_force"], sup["ballast_force"], sup["sleeper_displacement"], sup["sleeper_velocity"],
                  sup["sleeper_acceleration"], static, static, bands, tuple(notes),
                  shortest_wavelength_m=shortest_roughness_wavelength(result), density_band_numbers=dbands,
                  ballast_force_energy=energy, vehicle_length_m=lv, damping=base.damping.describe())


def _without_cusps(base: Any, result: Any, W: np.ndarray, x: np.ndarray, om: np.ndarray, t: np.ndarray,
                   alpha: float) -> tuple[np.ndarray, tuple]:
    """The spectra ``W`` ``(omega, points)`` less the wheels' shear cusps, and the cusps' histories.

    Timoshenko rail: as a wheel passes ``x`` (at ``tau``) the rail's velocity there jumps by ``Delta = -c P/(kappa G
    A)``. The cusp ``h(s) = -(Delta/2 alpha) e^{-alpha |s|}``, ``s = t - tau``, transform ``-Delta e^{-i omega
    tau}/(alpha^2 + omega^2)``, is taken out of the spectrum and returned with its velocity ``(Delta/2) sgn(s)
    e^{-alpha|s|}`` (the left limit at ``s = 0``) and its acceleration without the impulse at ``tau``, ``-(alpha
    Delta/2) e^{-alpha|s|}``: what remains has no jump to ring at the record's Nyquist frequency.
    """
    rail = base.rail
    h, g, dg = (np.zeros((x.size, t.size)) for _ in range(3))
    if rail.theory != "timoshenko" or x.size == 0:
        return W, (h, g, dg)
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    c = result.speed
    tp = (x[:, None] - result.positions[None, :]) / c
    K = np.zeros_like(W)
    for r, l in zip(*np.nonzero((tp > t[0]) & (tp < t[-1]))):
        tau = float(tp[r, l])
        delta = -c * float(result.force_history(tau, wheel=int(l))) / kga
        K[:, r] += -delta * np.exp(-1j * om * tau) / (alpha**2 + om**2)
        s = t - tau
        decay = np.exp(-alpha * np.abs(s))
        h[r] += -delta / (2 * alpha) * decay
        g[r] += 0.5 * delta * np.where(s > 1e-9 * (t[1] - t[0]), 1.0, -1.0) * decay  # left limit at tau
        dg[r] += -0.5 * alpha * delta * decay
    return W - K, (h, g, dg)


def _static_peaks(track: SupercellTrack, result: Any, xj: np.ndarray, e: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Peak static support force [N] of each sleeper over the record, ``k_s,e(0) sum_l W_l alpha(x_j, a_l + c t; 0)``:
    the influence line of a load at the sleeper (reciprocity) tabulated every 2 cm over +-15 m (it decays as
    ``e^{-beta |x|}``, ``beta ~ 1/m``), a cubic spline between, at every sample of the record."""
    from scipy.interpolate import CubicSpline

    from ..receptance.supercell import supercell_transfer_receptance

    W = np.array([w.static_load for w in result.wheels])
    a = result.positions
    reach = 15.0
    xi = np.linspace(-reach, reach, 1501)
    out = np.zeros(xj.size)
    for col, (x0, ee) in enumerate(zip(xj, e)):
        ks = float(track.support_stiffness(int(ee), np.array([0.0]))[0].real)
        line = CubicSpline(xi, supercell_transfer_receptance(track, [0.0], x0 + xi, x0)[0].real)
        d = a[:, None] + result.speed * t[None, :] - x0
        alpha = np.where(np.abs(d) <= reach, line(np.clip(d, -reach, reach)), 0.0)
        out[col] = ks * np.max(W @ alpha)
    return out
