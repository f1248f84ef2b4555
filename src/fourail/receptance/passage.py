"""Moving loads seen from the fixed track: band energies of the rail's and sleepers' vibration over a pass.

A load ``P e^{i Omega t}`` at ``a_l + c t`` is, in the fixed frame, the travelling loads ``(P/c) e^{-i beta a_l}
e^{i beta x + i omega t}`` with ``omega = Omega - beta c``. Every solved coefficient ``P[sigma, m, l]`` at
``Omega = (m + sigma) Omega0`` so reaches the fixed-frame frequency ``omega`` at ``beta_m = (m + sigma) beta0 -
omega/c``, and by Floquet's theorem (``docs/theory.md`` Section 3) the rail's fixed-frame spectrum is

    w(x, omega) = (1/c) sum_sigma sum_p X_p e^{i beta_p x},
    X_p = H_p [Pi_p - kappa G / (1 + kappa S)],   G = sum_m H_m Pi_m,   Pi_m = sum_l P[sigma, m, l] e^{-i beta_m a_l},

``H_p = H(beta_p, omega)`` the free rail, ``S`` its lattice sum at ``q = sigma beta0 - omega/c``,
``kappa = k_s(omega)/L``. The wavenumbers ``beta_p`` of different ``(sigma, p)`` differ by multiples of
``2 pi/(N L)``: averaged over the roughness period (every point of the rail), the cross terms vanish and

    <integral of v(x, t)^2 dt>_x = (1/pi) int_0^inf omega^2 (1/c^2) sum_sigma sum_p |X_p|^2 d omega,

the time-integrated mean square velocity of the rail over the whole pass, exact in the Doppler shifts and the
sleeper-passing side bands, with no offsets, poles or tails to truncate. At the sleepers ``x_j = jL`` every
``p`` adds in phase, ``w(x_j, omega) = (1/c) sum_sigma e^{2 pi i sigma j} e^{-i omega j L/c} G/(1 + kappa S)``,
and the sleeper follows with ``T = k_P/(k_P + k_B - m_S omega^2)``, the ballast's force with ``k_B T``. Band integrals by adaptive Gauss-Kronrod
quadrature in ``omega``. Displacements positive downwards, forces compressive, SI units.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from ..bands import band_centre, band_edges
from ..components.track import DiscreteSupport, Track
from ..errors import InputError
from ._beam import BeamProperties, dynamic_stiffness, lattice_sum, receptance
from ._gauss_kronrod import KRONROD_WEIGHTS, adaptive_gauss_kronrod

__all__ = ["PassEnergies", "pass_energies", "supercell_spectra", "EXTRA_ORDERS"]

#: Rail wavenumber orders kept beyond the loads' ``-K..K`` (the coupled term falls as ``|p|^-4``).
EXTRA_ORDERS = 24
_ENTRIES_PER_ROUND = 2_000_000  # nodes x orders evaluated at once (about 10 arrays of 16 B: 320 MB at most)


@dataclass(frozen=True)
class PassEnergies:
    """Time integrals of the squared vibration velocity over one pass of the wheels, per 1/3-octave band.

    Attributes
    ----------
    band_numbers : numpy.ndarray (the bands, ``10^(n/10)`` Hz centres)
    rail : numpy.ndarray
        ``<int v_R(x, t)^2 dt>`` over the rail's points [m^2/s] (rail vertical velocity, every point of the
        roughness period equally).
    sleeper : numpy.ndarray or None
        ``<int v_S(x_j, t)^2 dt>`` over the sleepers [m^2/s]; None for a support without sleepers.
    ballast_force : numpy.ndarray or None
        ``<int F_B(x_j, t)^2 dt>`` over the sleepers [N^2 s]: the ballast's total (elastic and damping) force
        ``k_B s_j``; None for a support without sleepers.
    converged : bool (every band integral met its tolerance)
    sleeper_by_index, ballast_force_by_index : numpy.ndarray or None
        A super-cell track's sleepers one by one, ``(S, bands)``: row ``j`` is sleeper ``j`` of every
        super-cell (``sleeper`` and ``ballast_force`` are their means); None on a periodic track.
    damper_velocity, damper_force : numpy.ndarray or None
        A super-cell track's rail dampers, ``(dampers, bands)``: ``<int v_d^2 dt>`` of each damper's mass
        [m^2/s] and ``<int F_d^2 dt>`` of the force its spring puts on the rail [N^2 s] (``Z w``); None without
        dampers.
    """

    band_numbers: np.ndarray
    rail: np.ndarray
    sleeper: np.ndarray | None
    ballast_force: np.ndarray | None
    converged: bool
    sleeper_by_index: np.ndarray | None = None
    ballast_force_by_index: np.ndarray | None = None
    damper_velocity: np.ndarray | None = None
    damper_force: np.ndarray | None = None


def _phased_loads(result):
    """Per block ``sigma = n/N``: the loads ``P e^{-i (m + sigma) beta0 a_l}`` ``(M, 2K+1)`` and the wheel positions."""
    N, K = result.period_bays, result.harmonics
    b0 = 2.0 * math.pi / result.sleeper_spacing
    m = np.arange(-K, K + 1)
    sig = np.arange(N) / N
    a = result.positions
    P = np.asarray(result.coefficients)  # (N, M, 2K+1)
    B = P * np.exp(-1j * (m[None, None, :] + sig[:, None, None]) * b0 * a[None, :, None])
    live = [n for n in range(N) if np.any(P[n] != 0)]
    return B, sig, a, live


def _patch(beta: np.ndarray, a: float | None, weighting: str) -> np.ndarray | float:
    """Wavenumber transform of a contact force spread over ``|x| <= a``: ``sin(beta a)/(beta a)`` uniformly,
    ``2 J1(beta a)/(beta a)`` with the elliptical (Hertz) pressure."""
    if a is None:
        return 1.0
    if weighting == "uniform":
        return np.sinc(beta * (a / math.pi))
    from scipy.special import j1

    x = np.abs(beta) * a
    out = np.ones_like(x)
    nz = x > 1e-8
    out[nz] = 2.0 * j1(x[nz]) / x[nz]
    return out


class _Integrand:
    """The rail and sleeper integrands of the module at fixed-frame frequencies ``omega`` > 0."""

    def __init__(self, track: Track, result, patch_half_length: float | None, weighting: str, extra_orders: int):
        self.track, self.c = track, result.speed
        self.L = track.period
        self.b0 = 2.0 * math.pi / self.L
        self.K = result.harmonics
        self.B, self.sig, self.a, self.live = _phased_loads(result)
        self.patch, self.weighting = patch_half_length, weighting
        self.p = np.arange(-self.K - extra_orders, self.K + extra_orders + 1)
        self.loaded = slice(extra_orders, extra_orders + 2 * self.K + 1)  # the columns of p in -K..K
        self.sleepers = isinstance(track, Track) and isinstance(track.support, DiscreteSupport)
        self.rail = True  # False: the sleepers' outputs only (the rail's stays 0)

    def _spread(self, beta: np.ndarray, sigma: float, om: np.ndarray) -> np.ndarray:
        """`_patch` at ``beta = (m + sigma) beta0 - omega/c``; the uniform one as ``sin(A - B)`` of outer products."""
        if self.weighting != "uniform":
            return _patch(beta, self.patch, self.weighting)
        a = self.patch
        A = (np.arange(-self.K, self.K + 1) + sigma) * self.b0 * a
        B = om * (a / self.c)
        s = np.multiply.outer(np.cos(B), np.sin(A)) - np.multiply.outer(np.sin(B), np.cos(A))
        x = beta * a
        small = np.abs(x) < 1e-6
        return np.where(small, 1.0, s / np.where(small, 1.0, x))

    def __call__(self, om: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``omega^2 sum |X_p|^2``, ``omega^2 |T W|^2`` and ``|k_B T W|^2`` (``W = G/(1 + kappa S)``) summed over the
        blocks, times ``c^2 pi`` of the band integrands."""
        tr, c, b0 = self.track, self.c, self.b0
        bp = BeamProperties(tr, om)
        bp2 = bp.with_arrays(om[:, None], bp.EI[:, None], bp.GA[:, None])
        kappa = tr.support_stiffness(om) / self.L
        phase = np.exp(1j * np.multiply.outer(om / c, self.a))  # e^{-i beta_m a_l} = e^{-i (m+sigma) b0 a} e^{i om a/c}
        rail = np.zeros(om.shape)
        sleeper = np.zeros(om.shape)
        p = self.p if self.rail else self.p[self.loaded]  # the sleepers need the loaded orders alone
        loaded = self.loaded if self.rail else slice(None)
        for n in self.live:
            sg = self.sig[n]
            q = sg * b0 - om / c
            beta = q[:, None] + p[None, :] * b0
            H = receptance(bp2, beta)
            Pi = phase @ self.B[n]  # (nodes, 2K+1)
            if self.patch is not None:
                Pi = Pi * self._spread(beta[:, loaded], sg, om)
            G = np.einsum("ij,ij->i", H[:, loaded], Pi)
            qz = q - np.round(q / b0) * b0
            S = lattice_sum(bp, qz)
            Ws = G / (1.0 + kappa * S)
            if self.rail:
                X = -H * (kappa * Ws)[:, None]
                X[:, loaded] += H[:, loaded] * Pi
                rail += np.einsum("ij,ij->i", X.real, X.real) + np.einsum("ij,ij->i", X.imag, X.imag)
            sleeper += np.abs(Ws) ** 2
        w2 = om**2
        ballast = np.zeros(om.shape)
        if self.sleepers:
            sup = tr.support
            kp, kb = sup.pad.dynamic(om, tr.damping), sup.ballast.dynamic(om, tr.damping)
            T = kp / (kp + kb - sup.sleeper_mass * om**2)
            sleeper = sleeper * np.abs(T) ** 2
            ballast = sleeper * np.abs(kb) ** 2
        return np.stack([w2 * rail, w2 * sleeper, ballast], axis=1)


class _SupercellIntegrand(_Integrand):
    """The integrands of a super-cell track: the module's Floquet response with the super-cell's ``P`` point
    elements (``docs/theory.md`` Section 11), ``[rail, sleeper mean, ballast mean, sleeper j..., ballast j...]``.

    A load set ``Pi_m`` at ``beta_m = q + m b_S`` gives the free rail's displacement ``h_p = sum_m H_m Pi_m
    e^{i beta_m x_p}`` at the elements, their displacements ``u = (I + G D_k)^-1 h`` (``G`` the phased lattice
    sum with its home wave, at the zone wavenumber of ``q``), their forces ``D_k u``, and the rail's waves
    ``X_k = H_k Pi_k - (1/S_L) H_k sum_p e^{-i beta_k x_p} k_p u_p``; sleeper ``j`` moves with ``T_j u_j``,
    damper ``d``'s mass with ``k_d* u_d / (k_d* - m_d omega^2)`` and its spring's force on the rail is ``Z_d u_d``.
    Outputs ``[rail, sleeper mean, ballast mean, sleeper j..., ballast j..., damper mass d..., damper force d...]``.
    """

    def __init__(self, track, result, patch_half_length, weighting, extra_orders):
        from ..components.supercell import SupercellTrack

        if not isinstance(track, SupercellTrack):
            raise InputError(f"track must be a SupercellTrack, got {type(track).__name__}")
        super().__init__(track, result, patch_half_length, weighting, extra_orders)
        self.sleepers = True
        self.S = track.cell.bays
        self.x = track.element_positions

    def _solved(self, n: int, om: np.ndarray, bp, bp2, kd: np.ndarray, phase: np.ndarray) -> dict:
        """Block `n` at ``omega > 0`` (see `response`): the waves, loads, element displacements and home wave."""
        from ._phased_lattice import phased_lattice_sum

        b0, Lam, x = self.b0, self.L, self.x
        P = x.size
        sg = self.sig[n]
        q = sg * b0 - om / self.c
        j = np.round(q / b0)
        qz = q - j * b0
        beta = q[:, None] + self.p[None, :] * b0
        home = self.p[None, :] == -j[:, None]  # beta_p = qz
        with np.errstate(divide="ignore", invalid="ignore"):
            H = np.where(home, 0.0, receptance(bp2, beta))
        Pi = phase @ self.B[n]
        if self.patch is not None:
            Pi = Pi * self._spread(beta[:, self.loaded], sg, om)
        Pi_h = np.sum(np.where(home[:, self.loaded], Pi, 0.0), axis=1)
        e = np.exp(1j * np.multiply.outer(beta, x))  # (nodes, orders, P): e^{i beta_p x_e}
        h = np.einsum("nm,nme->ne", H[:, self.loaded] * Pi, e[:, self.loaded])
        delta = (x[:, None] - x[None, :]).ravel()
        G = phased_lattice_sum(bp, qz, delta, Lam).reshape(om.size, P, P) / Lam
        A = np.eye(P)[None] + G * kd[:, None, :]
        gh = np.exp(1j * np.multiply.outer(qz, x))
        sol = np.linalg.solve(A, np.stack([h, gh], axis=-1))
        w, v = sol[..., 0], sol[..., 1]
        Dh = dynamic_stiffness(bp, qz)
        gamma = np.einsum("ne,ne->n", np.conj(gh) * kd, v)
        Xh = (Lam * Pi_h - np.einsum("ne,ne->n", np.conj(gh) * kd, w)) / (Lam * Dh + gamma)
        u = w + Xh[:, None] * v
        return {"q": q, "qz": qz, "beta": beta, "home": home, "H": H, "Pi": Pi, "e": e, "u": u, "Xh": Xh,
                "f": kd * u}

    def response(self, n: int, om: np.ndarray, bp, bp2, kd: np.ndarray, phase: np.ndarray):
        """Block `n` at ``omega > 0``: the elements' displacements ``u`` ``(nodes, P)`` and the rail's wave
        amplitudes ``X`` ``(nodes, len(p))`` (at ``beta_p = q + p b_S``, ``q = sigma b_S - omega/c``), per unit
        ``1/c`` of the fixed-frame spectrum.

        The home wave (``beta = qz``, the zone wavenumber of ``q``; singular where the free rail resonates, and
        as ``q, omega -> 0``) is split off by Sherman-Morrison: with ``A' = I + G' D_k`` (``G'`` without it),
        ``w' = A'^-1 h'`` (``h'`` the other loads' free-rail displacement at the elements), ``v = A'^-1 g^_h``,
        ``gamma = g_h^T D_k v`` and ``den = S_L D(qz) + gamma``: ``X_h = (S_L Pi_h - g_h^T D_k w') / den`` and
        ``u = w' + X_h v``, finite everywhere.
        """
        r = self._solved(n, om, bp, bp2, kd, phase)
        H = r["H"]
        X = -(H / self.L) * np.einsum("ne,npe->np", r["f"], np.conj(r["e"]))
        X[:, self.loaded] += H[:, self.loaded] * r["Pi"]
        X = np.where(r["home"], r["Xh"][:, None], X)
        return r["u"], X

    def at_points(self, n: int, om: np.ndarray, bp, bp2, kd: np.ndarray, phase: np.ndarray, x: np.ndarray):
        """Block `n`: the elements' displacements ``u`` and the rail's at the points `x` ``(nodes, len(x))``, per
        unit ``1/c``, with every wave: the loads' free-rail response ``sum_m H_m Pi_m e^{i beta_m x}`` and the
        elements' ``-sum_e f_e G'(qz, x - x_e)`` (the phased lattice sum without the home wave, in closed form),
        plus the home wave ``X_h e^{i qz x}``: no truncation in wavenumber."""
        from ._phased_lattice import phased_lattice_sum

        r = self._solved(n, om, bp, bp2, kd, phase)
        free = np.einsum("nm,nmx->nx", r["H"][:, self.loaded] * r["Pi"],
                         np.exp(1j * r["beta"][:, self.loaded, None] * x[None, None, :]))
        sep = (x[:, None] - self.x[None, :]).ravel()  # (points, P)
        G = phased_lattice_sum(bp, r["qz"], sep, self.L).reshape(om.size, x.size, self.x.size) / self.L
        coupled = -np.einsum("ne,nxe->nx", r["f"], G)
        return r["u"], free + coupled + r["Xh"][:, None] * np.exp(1j * np.multiply.outer(r["qz"], x))

    def __call__(self, om: np.ndarray) -> np.ndarray:
        tr, S, P = self.track, self.S, self.x.size
        base = tr.track
        bp = BeamProperties(base, om)
        bp2 = bp.with_arrays(om[:, None], bp.EI[:, None], bp.GA[:, None])
        kd = tr.element_stiffness(om)  # (nodes, P)
        phase = np.exp(1j * np.multiply.outer(om / self.c, self.a))
        rail = np.zeros(om.shape)
        u2 = np.zeros((om.size, P))
        for n in self.live:
            u, X = self.response(n, om, bp, bp2, kd, phase)
            rail += np.einsum("ij,ij->i", X.real, X.real) + np.einsum("ij,ij->i", X.imag, X.imag)
            u2 += np.abs(u) ** 2
        w2 = om**2
        sl = np.empty((om.size, S))
        bf = np.empty((om.size, S))
        for j in range(S):
            sup = tr.support(j)
            kp, kb = sup.pad.dynamic(om, base.damping), sup.ballast.dynamic(om, base.damping)
            T = kp / (kp + kb - sup.sleeper_mass * om**2)
            sl[:, j] = w2 * u2[:, j] * np.abs(T) ** 2
            bf[:, j] = u2[:, j] * np.abs(T * kb) ** 2
        D = P - S
        dv = np.empty((om.size, D))
        dfc = np.empty((om.size, D))
        for i, d in enumerate(tr.cell.dampers):
            k = d.stiffness * base.damping.factor(d.loss_factor, om)
            dv[:, i] = w2 * u2[:, S + i] * np.abs(k / (k - d.mass * om**2)) ** 2
            dfc[:, i] = u2[:, S + i] * np.abs(kd[:, S + i]) ** 2
        return np.concatenate([(w2 * rail)[:, None], sl.mean(axis=1, keepdims=True),
                               bf.mean(axis=1, keepdims=True), sl, bf, dv, dfc], axis=1)


def _integrand(track, result, patch_half_length, weighting, extra_orders, rail: bool = True) -> _Integrand:
    from ..components.supercell import SupercellTrack

    if isinstance(track, SupercellTrack):  # extra orders of 2 pi/L: S times as many of 2 pi/S_L
        return _SupercellIntegrand(track, result, patch_half_length, weighting, extra_orders * track.cell.bays)
    f = _Integrand(track, result, patch_half_length, weighting, extra_orders)
    f.rail = rail
    return f


def supercell_spectra(track, result, omega: ArrayLike, points: ArrayLike, sleepers: ArrayLike, *,
                      extra_orders: int = 8, chunk: int = 512,
                      progress: Callable[[float], None] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Fixed-frame spectra of a super-cell track under the solved series: the rail at points, the rail over sleepers.

    Parameters
    ----------
    track : SupercellTrack
    result : InteractionResult (solved on `track`)
    omega : array_like
        Fixed-frame frequencies ``omega > 0`` [rad/s].
    points : array_like
        Rail positions ``x`` [m].
    sleepers : array_like of int
        Sleepers ``j`` (sleeper ``j mod S`` of super-cell ``j // S``).
    extra_orders : int
        Wave orders of ``2 pi/L`` beyond the loads' kept in the elements' coupling (``S`` times as many of
        ``2 pi/S_L``); the rail at the points has every wave (`_SupercellIntegrand.at_points`).
    chunk : int
        Frequencies evaluated at once.
    progress : callable, optional (called with the fraction done)

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Complex ``(len(omega), len(points))`` and ``(len(omega), len(sleepers))`` [m s]: ``w(x, omega)`` of the
        module's transform pair (the rail's displacement over time is ``(1/2 pi) int w e^{i omega t} d omega``).
    """
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    x = np.atleast_1d(np.asarray(points, dtype=float))
    j = np.atleast_1d(np.asarray(sleepers, dtype=int))
    f = _integrand(track, result, None, "uniform", int(extra_orders))
    c, S, Lam = f.c, track.cell.bays, track.length
    e, icell = np.mod(j, S), np.floor_divide(j, S)
    Wx = np.zeros((om.size, x.size), dtype=complex)
    Wj = np.zeros((om.size, j.size), dtype=complex)
    base = track.track
    for lo in range(0, om.size, chunk):
        sl = slice(lo, lo + chunk)
        o = om[sl]
        bp = BeamProperties(base, o)
        bp2 = bp.with_arrays(o[:, None], bp.EI[:, None], bp.GA[:, None])
        kd = track.element_stiffness(o)
        phase = np.exp(1j * np.multiply.outer(o / c, f.a))
        for blk in f.live:
            u, wx = f.at_points(blk, o, bp, bp2, kd, phase, x)
            Wx[sl] += wx
            if j.size:
                q = f.sig[blk] * f.b0 - o / c
                Wj[sl] += u[:, e] * np.exp(1j * np.multiply.outer(q, icell * Lam))
        if progress is not None:
            progress(min(0.99, (lo + o.size) / om.size))
    return Wx / c, Wj / c


def _packed(bands: np.ndarray, f: _Integrand, values: np.ndarray, converged: bool) -> PassEnergies:
    """`PassEnergies` of the band integrals ``values`` ``(Q, bands)`` of `f`'s outputs."""
    if isinstance(f, _SupercellIntegrand):
        S, D = f.S, f.x.size - f.S
        dampers = (values[3 + 2 * S:3 + 2 * S + D], values[3 + 2 * S + D:]) if D else (None, None)
        return PassEnergies(bands, values[0], values[1], values[2], converged, values[3:3 + S],
                            values[3 + S:3 + 2 * S], *dampers)
    rail = values[0] if f.rail else np.full(bands.size, np.nan)
    return PassEnergies(bands, rail, values[1] if f.sleepers else None, values[2] if f.sleepers else None,
                        converged)


def pass_energies(track: Track, result, band_numbers: ArrayLike, *, patch_half_length: float | None = None,
                  patch_weighting: str = "uniform", rtol: float = 1e-2, extra_orders: int = EXTRA_ORDERS,
                  max_panels: int = 400_000, progress: Callable[[float], None] | None = None,
                  jobs: int = 1, rail: bool = True) -> PassEnergies:
    """Time integrals of the rail's and the sleepers' squared velocity over a pass, per band (see the module).

    Parameters
    ----------
    track : Track or SupercellTrack
        The track the interaction was solved on (a super-cell track: its sleepers also one by one).
    result : InteractionResult
        The solved interaction (any wheels, roughness, speed).
    band_numbers : array_like of int
        1/3-octave bands (``10^(n/10)`` Hz centres, IEC 61260-1 base-10 edges).
    patch_half_length : float, optional
        Half-length ``a`` [m] of the contact patch each force is spread over (None: point forces, whose shear
        kink under the wheel reaches every band).
    patch_weighting : {"uniform", "pressure"}
        The force spread uniformly (``sin(beta a)/(beta a)``, as the 1-D contact filter's patch average) or
        with the elliptical Hertz pressure (``2 J1(beta a)/(beta a)``).
    rtol : float
        Relative tolerance of each band integral.
    extra_orders : int
        Rail wavenumber orders beyond ``-K..K`` (of ``2 pi/L``; a super-cell track keeps ``S`` times as many of
        ``2 pi/S_L``).
    max_panels : int
        Most quadrature panels over all bands (per group of blocks).
    progress : callable, optional
        Called with the fraction done (the nodes evaluated over about twice the first panels' nodes, below 1).
    jobs : int
        Worker processes (`fourail.pool.local_pool`, one BLAS thread each), >= 0 (0: one per CPU): the blocks
        ``sigma`` are shared out in as many groups, each integrated on its own (the blocks add: the groups'
        integrals sum to the whole within `rtol`); 1: every block at the same nodes, in this process.

    rail : bool
        False: the sleepers' and the ballast's energies only, on a track of identical bays (the rail's
        integrand, over all orders, is about half the cost; `PassEnergies.rail` is then NaN).

    Returns
    -------
    PassEnergies
    """
    from ..pool import check_jobs, local_pool, run_tasks

    bands = np.atleast_1d(np.asarray(band_numbers, dtype=int))
    if bands.size == 0:
        raise InputError("pass_energies needs at least one band")
    if not 0 < rtol < 0.1:
        raise InputError(f"rtol must be in (0, 0.1), got {rtol}")
    if patch_weighting not in ("uniform", "pressure"):
        raise InputError(f"patch_weighting must be 'uniform' or 'pressure', got {patch_weighting!r}")
    jobs = check_jobs("jobs", jobs)
    f = _integrand(track, result, patch_half_length, patch_weighting, int(extra_orders), bool(rail))
    live = list(f.live)
    groups = max(1, min(len(live), jobs if jobs > 0 else (os.cpu_count() or 1)))
    if groups == 1:
        return _packed(bands, f, *_energies(f, bands, rtol, max_panels, progress))
    tasks = [(track, result, bands, patch_half_length, patch_weighting, int(extra_orders), rtol, max_panels,
              tuple(live[g::groups]), bool(rail)) for g in range(groups)]
    parts: list = [None] * groups

    def done(i, part):
        parts[i] = part
        if progress is not None:
            progress(min(0.99, sum(p is not None for p in parts) / groups))

    with local_pool(groups, groups) as pool:
        run_tasks(_group_energies, tasks, pool, on_result=done)
    return _packed(bands, f, sum(p[0] for p in parts), all(p[1] for p in parts))


def _group_energies(task: tuple) -> tuple:
    """`pass_energies` of some blocks only, ``(values, converged)`` (a pool's task)."""
    track, result, bands, patch, weighting, extra, rtol, max_panels, blocks, rail = task
    f = _integrand(track, result, patch, weighting, extra, rail)
    f.live = list(blocks)
    return _energies(f, bands, rtol, max_panels, None)


def _energies(f: _Integrand, bands: np.ndarray, rtol: float, max_panels: int,
              progress: Callable[[float], None] | None) -> tuple[np.ndarray, bool]:
    """The band integrals ``(Q, bands)`` of `f`'s outputs by adaptive Gauss-Kronrod quadrature in ``omega``."""
    lo_hz, hi_hz = band_edges(np.atleast_1d(band_centre(bands)))
    lo, hi = 2 * math.pi * np.asarray(lo_hz, float), 2 * math.pi * np.asarray(hi_hz, float)
    # first panels: half the interference period of the farthest wheels, 2 pi c / span (15 Kronrod nodes
    # integrate e^{i omega span/c} over it to about 1e-12), and an eighth of the sleeper-passing frequency, over
    # which the Floquet resonances of each block recur (twice)
    span = float(np.ptp(f.a)) if f.a.size > 1 else 0.0
    width = min(2 * math.pi * f.c / span / 2 if span > 0 else np.inf, f.b0 * f.c / 8)
    pieces = np.maximum(2, np.ceil((hi - lo) / width)).astype(int)
    edges_lo = np.concatenate([lo[i] + (hi[i] - lo[i]) * np.arange(k) / k for i, k in enumerate(pieces)])
    edges_hi = np.concatenate([lo[i] + (hi[i] - lo[i]) * np.arange(1, k + 1) / k for i, k in enumerate(pieces)])
    tag = np.repeat(np.arange(bands.size), pieces)
    band_width = hi - lo
    state: dict = {"done": 0}
    expected = 2.0 * KRONROD_WEIGHTS.size * edges_lo.size  # refinement about doubles the first panels

    def evaluate(x, tags):
        chunk = max(64, _ENTRIES_PER_ROUND // f.p.size)
        parts = []
        for s in range(0, x.size, chunk):
            parts.append(f(x[s:s + chunk]))
            state["done"] += parts[-1].shape[0]
            if progress is not None:
                progress(min(0.99, state["done"] / expected))
        out = np.concatenate(parts, axis=0).T  # (Q, nodes)
        b = tags[0]
        if "scale" not in state:  # the first round: the first panels, in order; each band's integrals from them
            w = (0.5 * (edges_hi - edges_lo))[:, None] * KRONROD_WEIGHTS[None, :]
            state["scale"] = np.maximum(np.stack(
                [np.bincount(b, weights=w.ravel() * v, minlength=bands.size) for v in out], axis=1), 1e-300)
        scale = state["scale"]
        ind = np.stack([v / scale[b, i] * band_width[b] for i, v in enumerate(out)], axis=1)
        return tuple(out), ind

    res = adaptive_gauss_kronrod(edges_lo, edges_hi, (tag,), evaluate, lambda half: rtol * 2.0 * half,
                                 max_panels=max_panels)
    b = res.tags[0]
    c2pi = f.c**2 * math.pi
    values = np.stack([np.bincount(b, weights=res.weights * v, minlength=bands.size) for v in res.values]) / c2pi
    return values, res.converged
