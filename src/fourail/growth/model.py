"""Wear of one traffic cycle from the Fourier-series forces, with the factorised blocks kept.

The roughness is periodic over ``N`` bays, ``Z[n, k]`` on the line ``q = k N + n`` (wavelength
``N L / |q|``); wheel ``l``'s force by contact position has the lines
``P[n, l, k] exp(-i (k + n/N) beta0 a_l)``. One cycle removes the depth ``H`` summed over the traffic
entries (times their passes) and wheels, ``Z <- Z - H``; the uniform line ``q = 0`` is mean wear
(``docs/theory.md`` Section 9, "Lines and wheels").
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..arrays import sorted_unique
from ..components.track import Track
from ..components.wheel import Wheel
from ..settings import SolverSettings
from ..solver.interaction import InteractionSolver
from ..errors import InputError
from ..resources import check_memory, estimate_growth
from ..validation import check_positive
from .wear import WearLaw

__all__ = ["Traffic", "GrowthModel", "LINEAR_CONTACT_RANGE"]

#: Largest ``|N - W| / W`` for which the linearised contact spring is trusted
#: (the Hertz stiffness grows as ``N^(1/3)``: 6 % at 1.2 W).
LINEAR_CONTACT_RANGE = 0.2


@dataclass(frozen=True)
class Traffic:
    """One entry of the traffic that wears the rail: a wheel set at a speed, so many passes per cycle.

    Parameters
    ----------
    wheels : tuple of Wheel
        The wheels on the rail (one per axle) with their positions [m].
    speed, passes : float
        Running speed [m/s] and passes of this wheel set per traffic cycle, > 0.
    label : str
        Name reported with the results.
    """

    wheels: tuple
    speed: float
    passes: float = 1.0
    label: str = ""

    def __post_init__(self) -> None:
        if isinstance(self.wheels, Wheel):
            object.__setattr__(self, "wheels", (self.wheels,))
        object.__setattr__(self, "wheels", tuple(self.wheels))
        if not self.wheels or not all(isinstance(w, Wheel) for w in self.wheels):
            raise InputError("traffic.wheels must be a non-empty sequence of Wheel")
        check_positive("traffic.speed", self.speed, "m/s")
        check_positive("traffic.passes", self.passes, "per cycle")

    @property
    def axles(self) -> int:
        """Wheels (axles) on the rail per pass."""
        return len(self.wheels)


class GrowthModel:
    """Factorised interaction systems of every traffic entry and the wear law, on one roughness period.

    The blocks of all ``N`` values of ``sigma = n/N`` are factorised once and kept: every later solve is a
    pair of triangular solves.

    Parameters
    ----------
    track : Track or SupercellTrack (a super-cell track: ``period_bays`` counts super-cells, ``K`` harmonics of ``c/S_L``)
    traffic : Traffic or sequence of Traffic
        The passes of one traffic cycle.
    wear : WearLaw
    period_bays : int
        Roughness period ``N`` [bays], 1..400.
    harmonics : int
        Truncation ``K`` of every solver.
    settings : SolverSettings, optional
        Receptance method and tolerances (its ``harmonics`` is replaced by ``harmonics``).
    """

    def __init__(self, track: Track, traffic: Traffic | Sequence[Traffic], wear: WearLaw, period_bays: int,
                 harmonics: int = 50, *, settings: SolverSettings | None = None) -> None:
        traffic = (traffic,) if isinstance(traffic, Traffic) else tuple(traffic)
        if not traffic:
            raise InputError("traffic: at least one [[traffic]] entry with passes > 0 is needed")
        if not all(isinstance(t, Traffic) for t in traffic):
            raise InputError("traffic must be a Traffic or a sequence of Traffic")
        if not isinstance(wear, WearLaw):
            raise InputError("wear must be a WearLaw")
        if not isinstance(period_bays, (int, np.integer)) or isinstance(period_bays, bool) \
                or not (1 <= period_bays <= 400):
            raise InputError(f"growth period_bays must be a whole number of bays in 1..400, got {period_bays!r}")
        self.track, self.traffic, self.wear = track, traffic, wear
        self.period_bays, self.harmonics = int(period_bays), int(harmonics)
        N, K = self.period_bays, self.harmonics
        samples = 1 << max(4, math.ceil(math.log2(4 * N * (K + 1))))
        check_memory(f"the growth model (N = {N} bays, K = {K}, {len(traffic)} traffic entries)",
                     estimate_growth(N, K, [t.axles for t in traffic], samples),
                     "lower solver.harmonics (--harmonics) or wear.period_bays, or use fewer wheels per "
                     "traffic entry")
        t0 = time.perf_counter()
        self.solvers = tuple(InteractionSolver(track, t.wheels, t.speed, harmonics, settings=settings)
                             for t in traffic)
        N = self.period_bays
        for s in self.solvers:
            s.prepare([n / N for n in range(N)])
        self.timing = {"factorise": time.perf_counter() - t0, "solve": 0.0, "wear": 0.0}
        K = self.harmonics
        self.q = np.arange(-K, K + 1)[None, :] * N + np.arange(N)[:, None]  # (N, 2K+1) global line index
        self.samples = samples
        self._idx = self.q % self.samples
        self.paired = np.abs(self.q) <= K * N  # lines with their conjugate partner in the array
        self.kept = self.paired.copy()
        self.kept[0, K] = False  # the uniform line: mean wear
        self._wavenumber = self.q * self.track.beta0 / N
        self._kernel_cache: dict = {}
        self._raw_cache: dict = {}
        self._operators: dict = {}
        self._axles: dict = {}
        self._load_cache: dict = {}

    # -- geometry ---------------------------------------------------------
    @property
    def period_length(self) -> float:
        """``N L`` [m] (``L`` the track's period: a super-cell's length ``S_L``)."""
        return self.period_bays * self.track.period

    @property
    def wavenumbers(self) -> np.ndarray:
        """``(k + n/N) beta0`` [rad/m] of ``Z[n, k + K]``, shape ``(N, 2K+1)``."""
        return self._wavenumber.copy()

    @property
    def axles_per_cycle(self) -> float:
        """Axle (wheel) passes of one traffic cycle."""
        return float(sum(t.passes * t.axles for t in self.traffic))

    def positions(self) -> np.ndarray:
        """Sample points ``x_j = j N L / J`` [m] of one period."""
        return np.arange(self.samples) * self.period_length / self.samples

    def to_samples(self, C: np.ndarray) -> np.ndarray:
        """Real samples at `positions` of the series with line coefficients ``C[..., n, k + K]``.

        Lines without their conjugate partner (``|q| > K N``) are left out, so the series of a real signal is real.

        Parameters
        ----------
        C : numpy.ndarray
            Complex ``(..., N, 2K+1)``.

        Returns
        -------
        numpy.ndarray
            Real ``(..., J)``.
        """
        F = np.zeros(C.shape[:-2] + (self.samples,), dtype=complex)
        F[..., self._idx] = np.where(self.paired, C, 0.0)
        return np.real(np.fft.ifft(F, axis=-1)) * self.samples

    def to_lines(self, h: np.ndarray) -> tuple[np.ndarray, float]:
        """Line coefficients ``H[n, k + K]`` of the samples ``h`` and their mean.

        Parameters
        ----------
        h : numpy.ndarray
            ``(J,)`` real samples at `positions`.

        Returns
        -------
        H : numpy.ndarray
            Complex ``(N, 2K+1)``, zero on the uniform line and on lines without their conjugate partner.
        mean : float
            The uniform part.
        """
        F = np.fft.fft(h) / self.samples
        return np.where(self.kept, F[self._idx], 0.0), float(F[0].real)

    # -- forces and wear --------------------------------------------------
    def force_lines(self, i: int, Z: np.ndarray) -> np.ndarray:
        """Force [N] of every wheel of traffic entry ``i`` by contact position, as line coefficients ``[l, n, k]``.

        Parameters
        ----------
        i : int
            Traffic entry.
        Z : numpy.ndarray
            Roughness coefficients ``(N, 2K+1)`` [m].

        Returns
        -------
        numpy.ndarray
            ``P[n, l, k] exp(-i (k + n/N) beta0 a_l)``, shape ``(M, N, 2K+1)``.
        """
        s = self.solvers[i]
        t0 = time.perf_counter()
        X = self._operator(i)
        P = np.matmul(np.asarray(Z, dtype=complex)[:, None, :], X.reshape(X.shape[0], X.shape[1], -1))
        P = P.reshape(X.shape[0], X.shape[2], X.shape[3])
        P[0] += self._axle(i)
        self.timing["solve"] += time.perf_counter() - t0
        ph = np.exp(-1j * self._wavenumber[None] * s.positions[:, None, None])
        return P.transpose(1, 0, 2) * ph

    def _operator(self, i: int) -> np.ndarray:
        """Force coefficients per unit roughness line of entry ``i``, ``X[n, k_in, l, k_out]`` [N/m], made once."""
        if i not in self._operators:
            s, N, K = self.solvers[i], self.period_bays, self.harmonics
            t0 = time.perf_counter()
            self._operators[i] = np.stack([s.solve_block(n / N, np.eye(2 * K + 1)) for n in range(N)])
            self._axles[i] = s.solve_block(0.0, np.zeros((1, 2 * K + 1)), axle_load=True)[0]
            self.timing["solve"] += time.perf_counter() - t0
        return self._operators[i]

    def _axle(self, i: int) -> np.ndarray:
        """Block-0 force coefficients of entry ``i`` on a smooth rail (static load included), ``(M, 2K+1)`` [N]."""
        self._operator(i)
        return self._axles[i]

    def cycle_wear(self, Z: np.ndarray) -> tuple[np.ndarray, float, np.ndarray]:
        """Depth one traffic cycle removes, by the full (nonlinear) wear law.

        Parameters
        ----------
        Z : numpy.ndarray
            Roughness coefficients ``(N, 2K+1)`` [m], positive upwards.

        Returns
        -------
        H : numpy.ndarray
            Depth coefficients ``(N, 2K+1)`` [m] (positive: removed); the new roughness is ``Z - H``.
        mean : float
            Uniform depth of the cycle [m] (not in ``H``).
        force_range : numpy.ndarray
            ``(min, max)`` of ``N / W`` over every wheel and the period, then the largest rms of ``N - W`` [N].
        """
        spectrum = np.zeros(self.samples, dtype=complex)
        lo, hi, rms = np.inf, -np.inf, 0.0
        for i, t in enumerate(self.traffic):
            forces = self.to_samples(self.force_lines(i, Z))  # (M, J)
            t0 = time.perf_counter()
            loads, groups = self._loads(i)
            lo = min(lo, float((forces.min(axis=1) / loads).min()))
            hi = max(hi, float((forces.max(axis=1) / loads).max()))
            rms = max(rms, float(np.sqrt(np.mean((forces - loads[:, None]) ** 2, axis=1)).max()))
            if self.wear.scale != 0.0:
                for W, same, patch in groups:  # wheels of one load together: one patch filter
                    h = self.wear.depth(forces[same], self.period_length, W, smooth=False).sum(axis=0)
                    spectrum += t.passes * np.fft.fft(h) * patch
            self.timing["wear"] += time.perf_counter() - t0
        spectrum /= self.samples
        H = np.where(self.kept, spectrum[self._idx], 0.0)
        mean = float(spectrum[0].real)
        return H, mean, np.array([lo, hi, rms])

    def _loads(self, i: int) -> tuple[np.ndarray, list]:
        """Static loads [N] of entry `i`'s wheels and, per distinct load, ``(W, wheels, patch)``: the wear law's
        contact-patch factor on the samples' wavenumbers (made once: every update of an evolution asks for it)."""
        if i not in self._load_cache:
            loads = np.array([w.static_load for w in self.traffic[i].wheels])
            k = 2.0 * math.pi * np.fft.fftfreq(self.samples, d=self.period_length / self.samples)
            groups = [(float(W), loads == W, self.wear.filter_transfer(k, float(W))) for W in sorted_unique(loads)]
            self._load_cache[i] = (loads, groups)
        return self._load_cache[i]

    # -- the linear map -----------------------------------------------------
    def _kernels(self, i: int, about: str) -> list[tuple[np.ndarray, np.ndarray]]:
        """Sleeper-periodic depth sensitivities of each wheel of entry `i`: lines ``j = -2K..2K`` of ``s_T``, ``s_N``."""
        key = (i, about)
        if key not in self._kernel_cache:
            t = self.traffic[i]
            K, N = self.harmonics, self.period_bays
            if about == "static":
                ref = np.array([np.full(self.samples, w.static_load) for w in t.wheels])
            else:
                ref = self.to_samples(self.force_lines(i, np.zeros((N, 2 * K + 1), dtype=complex)))
            j = (np.arange(-2 * K, 2 * K + 1) * N) % self.samples
            out = []
            for w, f in zip(t.wheels, ref):
                sT, sN = self.wear.sensitivities(f, self.period_length, w.static_load)
                out.append((np.fft.fft(sT)[j] / self.samples, np.fft.fft(sN)[j] / self.samples))
            self._kernel_cache[key] = out
        return self._kernel_cache[key]

    def _raw_block(self, n: int, about: str) -> tuple[np.ndarray, np.ndarray]:
        """``B`` and ``c`` of block `n` on all orders ``-K..K``, before the conjugate symmetrisation."""
        key = (n, about)
        if key in self._raw_cache:
            return self._raw_cache[key]
        K = self.harmonics
        orders = np.arange(-K, K + 1)
        beta = self._wavenumber[n]
        toe = orders[:, None] - orders[None, :] + 2 * K  # Toeplitz index k - m
        B = np.zeros((2 * K + 1, 2 * K + 1), dtype=complex)
        c = np.zeros(2 * K + 1, dtype=complex)
        for i, (t, s) in enumerate(zip(self.traffic, self.solvers)):
            X = self._operator(i)[n]  # X[k_in, l, k_out]: force per unit roughness line
            ax = self._axle(i) if n == 0 else None
            for l, (w, (sT, sN)) in enumerate(zip(s.wheels, self._kernels(i, about))):
                D = sT[toe] * self.wear.tangential_factor(beta, w.static_load)[None, :] + sN[toe]
                D *= self.wear.filter_transfer(beta, w.static_load)[:, None]
                D *= np.exp(-1j * beta * s.positions[l])[None, :]  # force by contact position
                B -= t.passes * (D @ np.where(self.paired[n][:, None], X[:, l, :].T, 0.0))
                if ax is not None:
                    dyn = ax[l].copy()
                    dyn[K] = 0.0
                    c -= t.passes * (D @ dyn)
        self._raw_cache[key] = (B, c)
        return B, c

    def linear_block(self, n: int, *, about: str = "smooth") -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """The linearised map of block ``n`` over one traffic cycle, ``dZ_n = B Z_n + c`` (``docs/theory.md`` Section 9).

        Parameters
        ----------
        n : int
            Block ``0 <= n < N`` (``sigma = n/N``).
        about : {"smooth", "static"}
            Linearise about the force of the smooth rail (sleeper-periodic, moving axle load included: exact to
            first order in the roughness) or about the static load ``W``.

        Returns
        -------
        orders : numpy.ndarray
            The orders ``k`` of the block's lines (``k = 0`` removed for ``n = 0``).
        B : numpy.ndarray
            Complex square matrix: change of the roughness lines per cycle per roughness line.
        c : numpy.ndarray or None
            The change per cycle of a smooth rail (moving-axle-load part), block 0 only.
        """
        if not (isinstance(n, (int, np.integer)) and 0 <= n < self.period_bays):
            raise InputError(f"block n must be an integer in 0..{self.period_bays - 1}, got {n!r}")
        if about not in ("smooth", "static"):
            raise InputError(f"growth linearisation must be 'smooth' or 'static', got {about!r}")
        K, N = self.harmonics, self.period_bays
        orders = np.arange(-K, K + 1)
        B, c = self._raw_block(n, about)
        # the rail's roughness is real: block n and its mirror N - n (lines -q) are one real pattern;
        # its wear is the mean of the two blocks' maps (the truncation at +-K differs between them)
        m = (N - n) % N
        Bm, cm = self._raw_block(m, about)
        mirror = (-orders - (1 if n else 0)) + K  # line -q of block m for each order of block n
        ok = (mirror >= 0) & (mirror <= 2 * K)
        Bs, cs = B.copy(), c.copy()
        sel = np.nonzero(ok)[0]
        Bs[np.ix_(sel, sel)] = 0.5 * (B[np.ix_(sel, sel)] + np.conj(Bm[np.ix_(mirror[sel], mirror[sel])]))
        cs[sel] = 0.5 * (c[sel] + np.conj(cm[mirror[sel]]))
        keep = np.abs(self.q[n]) <= K * N
        if n == 0:
            keep &= orders != 0
        return orders[keep], Bs[np.ix_(keep, keep)], (cs[keep] if n == 0 else None)

    def mean_depth_per_cycle(self) -> float:
        """Uniform depth [m] one cycle removes from a smooth rail, linearised (``sum_t p_t sum_l h0(W_l)``)."""
        return float(sum(t.passes * sum(self.wear.mean_depth(w.static_load) for w in t.wheels)
                         for t in self.traffic))

    def __repr__(self) -> str:
        return (f"GrowthModel({len(self.traffic)} traffic entr{'y' if len(self.traffic) == 1 else 'ies'}, "
                f"N = {self.period_bays} bays, K = {self.harmonics}, {self.wear!r})")
