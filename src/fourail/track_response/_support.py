"""The support at a sleeper seen from the rail displacement there (sleeper, pad, ballast), the Timoshenko
rail's shear kink at a sleeper and cusp under each wheel, and the static peak force; ``docs/theory.md``
Section 8 (displacements positive downwards, forces total and positive in compression).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ..arrays import run_phases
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


@dataclass(frozen=True)
class _Passages:
    """The wheels' passages over the record rows: ``rows``, ``tau`` [s] from the record's first sample, the shear
    cusp's velocity jump ``Delta = -c P / (kappa G A)`` [m/s] (0 for Euler-Bernoulli), ``alpha`` and ``gamma`` [1/s].

    A viscous rail (Kelvin-Voigt shear) relaxes the jump over ``1/gamma = eta_R / omega_ref`` after the passage
    (``gamma = inf``: no layer); ``alpha = 2 pi c / L`` sets the width of the subtracted kernels.
    """

    rows: np.ndarray
    tau: np.ndarray
    delta: np.ndarray
    alpha: float
    gamma: float

    def kernels(self, row: int, t: np.ndarray, elastic: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``k``, ``k'`` and the regular part of ``k''`` of the row's passages at times ``t`` from the first sample
        (``elastic``: as if ``gamma = inf``, the sample-scale view of a layer shorter than a sample).

        Elastic shear: ``k = -(Delta/2 alpha) exp(-alpha |s|)``, ``s = t - tau``, has the slope jump ``Delta``
        (``k'' = regular + Delta delta(s)``). Viscous shear relaxes the jump after the passage,
        ``w' = w'_elastic - Delta exp(-gamma s)`` for ``s > 0``: the kernel adds the layer
        ``g = (Delta/gamma) H(s) (exp(-gamma s) - exp(-alpha s))`` and the cusp's jump becomes
        ``Delta (1 - alpha/gamma)``, so that ``k + g`` is ``C^1`` like the record and ``k''`` has no impulse.
        """
        alpha, gamma = self.alpha, math.inf if elastic else self.gamma
        k, k1, k2 = np.zeros(t.shape), np.zeros(t.shape), np.zeros(t.shape)
        for ta, de in zip(self.tau[self.rows == row], self.delta[self.rows == row]):
            if de == 0.0:
                continue
            s = t - ta
            e = np.exp(-alpha * np.abs(s))
            dc = de * (1 - alpha / gamma)
            sgn = np.sign(s) if math.isinf(gamma) else np.where(s >= 0, 1.0, -1.0)  # the layer starts at s = 0
            k -= dc / (2 * alpha) * e
            k1 += 0.5 * dc * sgn * e
            k2 -= 0.5 * alpha * dc * e
            if math.isfinite(gamma):
                after = s >= 0
                ea, eg = e[after], np.exp(-gamma * s[after])
                k[after] += de / gamma * (eg - ea)
                k1[after] += de * (alpha / gamma * ea - eg)
                k2[after] += de * (gamma * eg - alpha**2 / gamma * ea)
        return k, k1, k2

    def unit(self, om: np.ndarray, elastic: bool = False) -> np.ndarray:
        """The continuous transform ``int k exp(-i omega s) ds`` of the kernel of ``Delta = 1`` at ``tau = 0``."""
        alpha, gamma = self.alpha, math.inf if elastic else self.gamma
        kappa = -(1 - alpha / gamma) / (alpha**2 + om**2) + 0j
        if math.isfinite(gamma):
            kappa += (1 / (gamma + 1j * om) - 1 / (alpha + 1j * om)) / gamma
        return kappa

    def transform(self, row: int, om: np.ndarray, dt: float, elastic: bool = False) -> np.ndarray:
        """The continuous transform of the row's kernels over ``dt`` (the record FFT's scale)."""
        sel = (self.rows == row) & (self.delta != 0.0)
        if not sel.any():
            return np.zeros(om.shape, dtype=complex)
        phase = np.exp(-1j * np.multiply.outer(om, self.tau[sel])) @ self.delta[sel]
        return phase * self.unit(om, elastic) / dt

    def instants(self, row: int, dt: float) -> np.ndarray:
        """Times just before and just after each of the row's passages (where a record can jump or peak)."""
        tau = self.tau[self.rows == row]
        eps = 1e-9 * dt
        return np.concatenate([tau - eps, tau + eps])


def _load_point_cusps(track: Track, result: Any, x: np.ndarray, t: np.ndarray) -> _Passages:
    """The wheels' passages over the points ``x`` within the record times ``t``, with their shear cusps."""
    c = float(result.speed)
    alpha = 2 * math.pi * c / track.sleeper_spacing  # the subtracted cusp decays within L/(2 pi)
    rail = track.rail
    gamma = math.inf
    if track.damping.kind == "viscous" and rail.loss_factor > 0:
        gamma = track.damping.reference_omega / rail.loss_factor
    tp = (x[:, None] - result.positions[None, :]) / c  # (X, l)
    rows, wheels = np.nonzero((tp > t[0]) & (tp < t[-1]))
    if rail.theory != "timoshenko" or rows.size == 0:
        return _Passages(rows, tp[rows, wheels] - t[0], np.zeros(rows.size), alpha, gamma)
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    P = np.array([result.force_history(tp[r, l], wheel=int(l)) for r, l in zip(rows, wheels)], dtype=float)
    return _Passages(rows, tp[rows, wheels] - t[0], -c * P / kga, alpha, gamma)


class _Records:
    """Records sampled at ``dt``, split into a smooth part and the passages' kernels, to be filtered.

    ``k`` is a row's kernel, ``k_e`` its elastic view (``gamma = inf``: the velocity jumps by ``Delta``) and ``K``,
    ``K_e`` their transforms. A filter ``H`` acts on ``k_e`` as ``p(d/dt) k_e`` in closed form (``p = c1 i omega +
    c2 (i omega)^2``, real, fitted to ``H`` above the record's Nyquist frequency) plus ``(H - p) K_e`` by the record
    FFT (it decays beyond the Nyquist frequency: no ringing), and on the layer ``k - k_e`` of a viscous rail's shear
    (it relaxes within ``eta_R/omega_ref``, often shorter than a sample) as ``q(d/dt)(k - k_e)`` (``q`` fitted at
    ``omega -> inf``), ``(H - q)(K - K_e) W`` by the record FFT (``W = exp(-(omega/omega_c)^8)``, ``omega_c`` half
    the Nyquist frequency) and ``(H - q)(K - K_e)(1 - W)``, the layer's content above the record's band, once per
    filter on a grid fine enough to hold it, local to the passage.

    The samples and the values at the passage instants (where a history jumps or peaks between samples) are the
    exact values of the filtered history there. ``pre`` multiplies every filter (the sleeper kink's truncated
    orders at a point on a sleeper).
    """

    _WINDOW = 64  # half width [samples] of the high-frequency response of a layer
    _RESOLVE = 1000.0  # the fine grid's Nyquist frequency over gamma
    _FINE_MAX = 2**19  # points of the fine grid at most

    def __init__(self, w: np.ndarray, dt: float, passages: _Passages | None, pre: Callable | None = None):
        self.n, self.dt, self.passages, self.pre, self.w = w.shape[-1], dt, passages, pre, w
        nfft = 2 * self.n
        self.om = 2 * math.pi * np.fft.fftfreq(nfft, dt)
        tn = dt * np.arange(self.n)
        rows = range(len(w))
        none, zero = (np.zeros(self.n),) * 3, np.zeros(nfft, dtype=complex)
        kern = [passages.kernels(r, tn) if passages is not None else none for r in rows]
        kel = [passages.kernels(r, tn, elastic=True) if passages is not None else none for r in rows]
        self.k = np.array([q[0] for q in kern]).reshape(w.shape)
        self.ke = tuple(np.array([q[i] for q in kel]).reshape(w.shape) for i in range(3))
        spectrum = w.shape[:-1] + (nfft,)
        self.K = np.array([passages.transform(r, self.om, dt) if passages is not None else zero
                           for r in rows]).reshape(spectrum)
        self.Ke = np.array([passages.transform(r, self.om, dt, elastic=True) if passages is not None else zero
                            for r in rows]).reshape(spectrum)
        self.layered = passages is not None and math.isfinite(passages.gamma) and bool(np.any(passages.delta))
        self.smooth = np.fft.fft(w - self.k, nfft, axis=-1)
        self.omega_c = math.pi / dt / 2
        self.band = self._band(self.om)

    def _band(self, om: np.ndarray) -> np.ndarray:
        """``W = exp(-(omega/omega_c)^8)``: 0.85 at ``0.8 omega_c``, ``e^-256`` at the Nyquist frequency."""
        return np.exp(-((om / self.omega_c) ** 8))

    def filtered(self, H: Callable | None = None, layer: bool = True) -> tuple[np.ndarray, list]:
        """The records through the filter ``H(omega)`` (None: 1) times ``pre``: the samples, and per row the exact
        values at the passage instants (`_Passages.instants`). ``layer=False``: the viscous layer band-limited to
        the record (an acceleration: its microsecond relaxation, like an elastic shear's impulse, left out)."""
        identity = H is None and self.pre is None  # the record's samples are the displacement's
        if H is None:
            H = lambda o: np.ones(np.shape(o), dtype=complex)  # noqa: E731
        Hp = H if self.pre is None else (lambda o: H(o) * self.pre(o))
        h = Hp(self.om)
        cf = _lead(Hp) if layer else (0.0, 0.0, 0.0)
        # the mass term of omega -> inf (an impulse that has no sample) and the dashpot fitted at 2 and 4 times the
        # Nyquist frequency; the constant stays with the FFT, whose sums are the kernel's integral
        cb = (0.0,) + _lead(Hp, 2 * math.pi / self.dt, cf[2])[1:]
        F = (h * self.smooth + (h - _poly(cb, self.om)) * self.Ke
             + (h - _poly(cf, self.om)) * (self.K - self.Ke) * self.band)
        table = self._fine(Hp, cf) if layer else None
        samples = np.fft.ifft(F, axis=-1)[..., : self.n].real
        tn = self.dt * np.arange(self.n)
        for r in range(samples.shape[0]):
            samples[r] += self._closed(r, tn, cb, cf, table)
        return (self.w.copy() if identity else samples), self._at(F, cb, cf, table)

    def _fine(self, H: Callable, c: tuple) -> tuple | None:
        """``(s, r)``: the response ``(H - q)(K - K_e)(1 - W)`` to the unit layer on the fine grid, or None."""
        p = self.passages
        if not self.layered:
            return None
        m = 2 * self._WINDOW
        q = min(max(1, math.ceil(self._RESOLVE * p.gamma * self.dt / math.pi)), self._FINE_MAX // m)
        dtf = self.dt / q
        om = 2 * math.pi * np.fft.fftfreq(m * q, dtf)
        layer = p.unit(om) - p.unit(om, elastic=True)
        R = (H(om) - _poly(c, om)) * layer * (1 - self._band(om))
        r = np.fft.fftshift(np.fft.ifft(R).real) / dtf
        return dtf * (np.arange(m * q) - m * q // 2), r

    def _local(self, table: tuple | None, row: int, t: np.ndarray) -> np.ndarray:
        """The row's passages' high-frequency layer responses at times ``t`` from the first sample."""
        out = np.zeros(t.shape)
        if table is None:
            return out
        s, r = table
        p = self.passages
        for ta, de in zip(p.tau[p.rows == row], p.delta[p.rows == row]):
            near = np.abs(t - ta) < s[-1]
            out[near] += de * np.interp(t[near] - ta, s, r)
        return out

    def derivatives(self) -> tuple[np.ndarray, np.ndarray, list, list]:
        """Velocity and acceleration at the samples and at the passage instants (an elastic shear's impulse
        ``Delta delta(t - tau)`` in the acceleration has no sample)."""
        v, at_v = self.filtered(lambda o: 1j * o)
        acc, at_a = self.filtered(lambda o: -(o**2) + 0j, layer=False)
        return v, acc, at_v, at_a

    def _closed(self, row: int, t: np.ndarray, cb: tuple, cf: tuple, table: tuple | None) -> np.ndarray:
        """The closed-form parts at times ``t``: ``p(d/dt) k_e``, ``q(d/dt)(k - k_e)`` and the fine layer response."""
        value = np.zeros(t.shape)
        if self.passages is None:
            return value
        k = self.passages.kernels(row, t)
        ke = self.passages.kernels(row, t, elastic=True)
        for i in range(3):
            value += cb[i] * ke[i] + cf[i] * (k[i] - ke[i])
        return value + self._local(table, row, t)

    def _at(self, F: np.ndarray, cb: tuple, cf: tuple, table: tuple | None) -> list:
        """Per row: the filtered record at the row's passage instants."""
        out = []
        for r in range(F.shape[0]):
            if self.passages is None:
                out.append(np.zeros(0))
                continue
            t = self.passages.instants(r, self.dt)
            value = (_grid_phases(t, self.om) @ F[r]).real / F.shape[-1]
            out.append(value + self._closed(r, t, cb, cf, table))
        return out


def _grid_phases(t: np.ndarray, om: np.ndarray) -> np.ndarray:
    """``exp(i t omega)`` ``(len(t), len(om))`` for the FFT's frequencies (whole multiples of ``om[1]``), by
    `fourail.arrays.run_phases` over the multiples."""
    dw = float(om[1])
    k = np.rint(om / dw).astype(int)
    k0 = int(k.min())
    return run_phases(dw * k0, dw, int(k.max()) - k0 + 1, t).T[:, k - k0]


def _poly(c: tuple, om: np.ndarray) -> np.ndarray:
    """``c0 + c1 i omega + c2 (i omega)^2``."""
    z = 1j * om
    return c[0] + c[1] * z + c[2] * z * z


def _lead(H: Callable, omega: float = 1e9, c2: float | None = None) -> tuple[float, float, float]:
    """Real ``(c0, c1, c2)`` of ``c0 + c1 i omega + c2 (i omega)^2`` through ``H`` at ``omega``, 2 and 4 ``omega``
    (or at ``omega`` and ``2 omega`` with ``c2`` given). The real parts: a filter's dashpot and mass terms act on the
    kernels in closed form; any real polynomial keeps the split exact, a good one makes the rest decay."""
    if c2 is not None:
        om = omega * np.array([1.0, 2.0])
        z = 1j * om / omega
        c = np.linalg.solve(np.stack([np.ones(2), z], axis=1), H(om) - c2 * (1j * om) ** 2)
        return float(c[0].real), float(c[1].real / omega), float(c2)
    om = omega * np.array([1.0, 2.0, 4.0])
    z = 1j * om / omega
    c = np.linalg.solve(np.stack([np.ones(3), z, z * z], axis=1), H(om))
    return float(c[0].real), float(c[1].real / omega), float(c[2].real / omega**2)


def _sleeper_kink(track: Track, orders: int) -> Callable | None:
    """The filter ``1 + T_M k_S / (kappa G A - T_M k_S)`` restoring the truncated orders' share of the shear kink
    at a sleeper (``k_S`` the support's dynamic stiffness, ``kappa G A`` with the rail's damping); None if none."""
    tail = _support_kink_tail(track, orders)
    if tail == 0.0:
        return None
    sup, rail = track.support, track.rail

    def kink(om: np.ndarray) -> np.ndarray:
        kp, kb = sup.pad.dynamic(om, track.damping), sup.ballast.dynamic(om, track.damping)
        ks = kp * (kb - sup.sleeper_mass * om**2) / (kp + kb - sup.sleeper_mass * om**2)
        kga = rail.shear_coefficient * rail.shear_modulus * rail.area * track.damping.factor(rail.loss_factor, om)
        return 1 + tail * ks / (kga - tail * ks)

    return kink


def _support_responses(track: Track, w: np.ndarray, dt: float, passages: _Passages | None = None,
                       pre: Callable | None = None) -> dict[str, tuple[np.ndarray, list]]:
    """Sleeper displacement, velocity, acceleration, pad and ballast forces of rail displacement records ``w``.

    Each as ``(samples, values at the passage instants per row)``. A dashpot (viscous damping) passes the rail
    velocity's jump (or fast relaxation) at a passage to the pad force and the sleeper acceleration: the filters'
    leading parts act on the kernels in closed form (`_Records.filtered`).
    """
    rec = _Records(w, dt, passages, pre)
    sup, damping = track.support, track.damping
    filters = {
        "sleeper_displacement": lambda o: _T(sup, damping, o),
        "pad_force": lambda o: sup.pad.dynamic(o, damping) * (1 - _T(sup, damping, o)),
        "ballast_force": lambda o: sup.ballast.dynamic(o, damping) * _T(sup, damping, o),
        "sleeper_velocity": lambda o: 1j * o * _T(sup, damping, o),
        "sleeper_acceleration": lambda o: -(o**2) * _T(sup, damping, o),
    }
    return {name: rec.filtered(H) for name, H in filters.items()}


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


