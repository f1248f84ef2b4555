"""Results of the Fourier-series solver: spectra, histories, equivalent roughness, validity.

Conventions: compressive force positive; ``P_l(t) = sum_n sum_k P[n, l, k]
exp(i (k + n/N) Omega0 t)`` with ``t = 0`` when wheel ``l`` is at its
initial position ``a_l``. A harmonic component at ``f > 0`` is reported as
its single-sided amplitude ``2 |P|`` and phase ``angle(P)`` (so that
``P(t) = W + sum_f A_f cos(2 pi f t + phase_f)``). Roughness levels are
``L = 20 log10(z_rms / 1 um)``; a harmonic pair ``Z, conj(Z)`` has
``z_rms = sqrt(2) |Z|``.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from ..validation import InputError

if TYPE_CHECKING:  # pragma: no cover
    from ..roughness.periodic import Roughness
    from ..solver.interaction import InteractionSolver

__all__ = ["InteractionResult", "Component"]


@dataclass(frozen=True)
class Component:
    """One harmonic component of a wheel/rail force.

    Attributes
    ----------
    frequency_hz : float
        Frequency ``(k + n/N) c/L`` [Hz] (> 0).
    amplitude_n : float
        Single-sided amplitude ``2|P|`` [N].
    phase_rad : float
        Phase ``angle(P)`` [rad], time origin at the wheel's initial position.
    block : int
        ``n``.
    order : int
        ``k``.
    """

    frequency_hz: float
    amplitude_n: float
    phase_rad: float
    block: int
    order: int

    def to_dict(self) -> dict[str, float]:
        return {"frequency_hz": self.frequency_hz, "amplitude_n": self.amplitude_n, "phase_rad": self.phase_rad}


@dataclass
class InteractionResult:
    """Solved Fourier coefficients of the wheel/rail forces and what follows from them.

    Attributes
    ----------
    solver : InteractionSolver
        The factorised solver (track, wheels, speed, K).
    roughness : Roughness
    period_bays : int
        ``N``.
    coefficients : numpy.ndarray
        Complex ``P[n, l, k + K]`` [N]; ``P[0, l, K] = W_l`` when the axle
        load is included.
    roughness_coefficients : numpy.ndarray
        ``Z[n, k + K]`` [m].
    axle_load : bool
        Whether the moving-axle-load excitation is included.
    """

    solver: "InteractionSolver"
    roughness: "Roughness"
    period_bays: int
    coefficients: np.ndarray
    roughness_coefficients: np.ndarray
    axle_load: bool = True
    _cache: dict = field(default_factory=dict, repr=False)

    # -- basic properties ---------------------------------------------------
    @property
    def speed(self) -> float:
        return self.solver.speed

    @property
    def harmonics(self) -> int:
        return self.solver.harmonics

    @property
    def wheels(self):
        return self.solver.wheels

    @property
    def sleeper_passing_frequency(self) -> float:
        """``c/L`` [Hz]."""
        return self.speed / self.solver.track.sleeper_spacing

    def frequencies(self) -> np.ndarray:
        """``f[n, k + K] = (k + n/N) c/L`` [Hz]."""
        N, K = self.period_bays, self.harmonics
        k = np.arange(-K, K + 1)
        n = np.arange(N)
        return (k[None, :] + n[:, None] / N) * self.sleeper_passing_frequency

    def _wheel_index(self, wheel: int) -> int:
        M = len(self.wheels)
        if not isinstance(wheel, (int, np.integer)) or not (0 <= wheel < M):
            raise InputError(f"wheel index must be in 0..{M - 1}, got {wheel!r}")
        return int(wheel)

    # -- spectra --------------------------------------------------------------
    def spectrum(self, wheel: int = 0, *, positive_only: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Force spectrum of `wheel`: ``(frequency_hz, amplitude_n, phase_rad)``, sorted.

        ``amplitude_n`` is ``2|P|`` for ``f > 0`` (single-sided). With
        ``positive_only=False`` every solved component is returned with ``|P|``
        and the ``f = 0`` static term ``W`` first.
        """
        l = self._wheel_index(wheel)
        f = self.frequencies().ravel()
        P = self.coefficients[:, l, :].ravel()
        order = np.argsort(f, kind="stable")
        f, P = f[order], P[order]
        if positive_only:
            sel = f > 0
            return f[sel], 2.0 * np.abs(P[sel]), np.angle(P[sel])
        return f, np.abs(P), np.angle(P)

    def components(self, wheel: int = 0) -> list[Component]:
        """Every solved non-zero-frequency component of `wheel`, ascending in frequency."""
        l = self._wheel_index(wheel)
        N, K = self.period_bays, self.harmonics
        f = self.frequencies()
        out = []
        for n in range(N):
            for i, k in enumerate(range(-K, K + 1)):
                if f[n, i] > 0:
                    P = self.coefficients[n, l, i]
                    out.append(Component(float(f[n, i]), float(2 * abs(P)), float(np.angle(P)), n, k))
        out.sort(key=lambda c: c.frequency_hz)
        return out

    def component_at(self, frequency_hz: float, wheel: int = 0) -> Component:
        """The solved component nearest to `frequency_hz` [Hz]."""
        comps = self.components(wheel)
        i = int(np.argmin([abs(c.frequency_hz - frequency_hz) for c in comps]))
        return comps[i]

    # -- time/position histories ---------------------------------------------
    def force_history(self, t: ArrayLike, wheel: int = 0) -> np.ndarray:
        """Force ``P_l(t)`` [N] at times `t` [s] (Eq. 9), ``t = 0`` at ``x = a_l``."""
        l = self._wheel_index(wheel)
        t = np.asarray(t, dtype=float)
        w = 2 * math.pi * self.frequencies().ravel()
        P = self.coefficients[:, l, :].ravel()
        nz = P != 0
        return np.real(np.exp(1j * np.multiply.outer(t, w[nz])) @ P[nz])

    def position_history(self, x: ArrayLike, wheel: int = 0) -> np.ndarray:
        """Force [N] of `wheel` when it is at track positions `x` [m] (``t = (x - a_l)/c``)."""
        l = self._wheel_index(wheel)
        x = np.asarray(x, dtype=float)
        return self.force_history((x - self.solver.positions[l]) / self.speed, l)

    def force_extremes(self, wheel: int = 0, samples_per_bay: int = 400) -> tuple[float, float]:
        """Minimum and maximum force [N] over one period (``N`` bays)."""
        key = ("ext", wheel, samples_per_bay)
        if key not in self._cache:
            N = self.period_bays
            L = self.solver.track.sleeper_spacing
            nsamp = max(samples_per_bay * N, 8 * (2 * self.harmonics + 1) * N)
            t = np.arange(nsamp) * (N * L / self.speed) / nsamp
            p = self.force_history(t, wheel)
            self._cache[key] = (float(p.min()), float(p.max()))
        return self._cache[key]

    # -- displacements -------------------------------------------------------
    def wheel_displacement(self) -> np.ndarray:
        """Upward wheel displacement coefficients ``g P`` [m], zero for the static term."""
        out = np.zeros_like(self.coefficients)
        om = 2 * math.pi * self.frequencies()
        for l, w in enumerate(self.wheels):
            nz = om != 0
            out[:, l][nz] = w.wheel_receptance(om[nz]) * self.coefficients[:, l][nz]
        return out

    def rail_displacement(self) -> np.ndarray:
        """Downward rail displacement coefficients at the contact points [m].

        From the contact condition (Eq. 14) for every non-static component:
        ``w_R = Z e^{i(k+n/N) beta0 a_l} - g P - P/k_H``; the mean (``n = k = 0``)
        from Eq. (19): ``sum_m sum_j r^{lj}_m(m Omega0) P^j_{0m}``.
        """
        s = self.solver
        K = self.harmonics
        b0 = s.track.beta0
        kk = np.arange(-K, K + 1)
        N = self.period_bays
        out = np.zeros_like(self.coefficients)
        g = self.wheel_displacement()
        for l, w in enumerate(self.wheels):
            for n in range(N):
                z = self.roughness_coefficients[n] * np.exp(1j * (kk + n / N) * b0 * s.positions[l])
                out[n, l] = z - g[n, l] - self.coefficients[n, l] / w.contact_stiffness
        blk = s.block(0.0)
        mean = np.einsum("ljm,jm->l", blk.row0, self.coefficients[0])
        out[0, :, K] = mean
        return out

    # -- equivalent roughness (Eqs. 33-34) ------------------------------------
    def equivalent_roughness(self, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Roughness equivalent to the moving-axle-load excitation at `wheel` (Eq. 33).

        Returns
        -------
        orders : numpy.ndarray
            ``k = 1..K`` (wavelength ``L/k``).
        Z : numpy.ndarray
            Complex ``Z^l_{0k}`` [m] (the ``-k`` component is its conjugate).
        """
        l = self._wheel_index(wheel)
        s = self.solver
        keep, rhs = s.axle_load_excitation()
        z = rhs[l] * np.exp(-1j * keep * s.track.beta0 * s.positions[l])
        pos = keep > 0
        return keep[pos], z[pos]

    def equivalent_roughness_levels(self, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """``(wavelength_m, level_db)`` of the equivalent roughness, ``L = 20 log10(sqrt(2)|Z|/1 um)``."""
        k, z = self.equivalent_roughness(wheel)
        lam = self.solver.track.sleeper_spacing / k
        with np.errstate(divide="ignore"):
            lev = 20 * np.log10(math.sqrt(2) * np.abs(z) / 1e-6)
        return lam, lev

    # -- validity -------------------------------------------------------------
    def convergence(self, reduced: int | None = None) -> dict[str, Any]:
        """Truncation check: change of the dynamic force when ``K`` is reduced.

        Solves again with the sub-blocks ``|k| <= reduced`` (default
        ``floor(0.8 K)``; the receptances are reused) and reports, per wheel,
        the RMS of the change of the common components relative to the RMS
        of the dynamic force, and the worst over the wheels.
        """
        K = self.harmonics
        Kr = int(reduced if reduced is not None else max(1, math.floor(0.8 * K)))
        small = self.solver.reduced(Kr)
        cut = slice(K - Kr, K + Kr + 1)
        # the roughness lines with |k| <= Kr (lines beyond the reduced truncation are dropped)
        Zr = self.roughness_coefficients[:, cut]
        res = small.solve(_FixedRoughness(Zr, self.period_bays), axle_load=self.axle_load)
        fz = self.frequencies()
        dyn = fz != 0
        changes = []
        for l in range(len(self.wheels)):
            full = self.coefficients[:, l, :]
            ref = math.sqrt(float(np.sum(np.abs(full[dyn]) ** 2)))
            diff = res.coefficients[:, l, :] - full[:, cut]
            d = math.sqrt(float(np.sum(np.abs(diff[dyn[:, cut]]) ** 2)))
            changes.append(d / ref if ref > 0 else 0.0)
        return {"reduced_harmonics": Kr, "relative_change": changes, "max_relative_change": max(changes)}

    def warnings(self, *, convergence_tol: float = 0.01, check_existence: bool = False,
                 existence_points: int = 4) -> list[str]:
        """Where the linear periodic model is not valid or not converged."""
        out = []
        for l, w in enumerate(self.wheels):
            pmin, _ = self.force_extremes(l)
            if pmin <= 0:
                out.append(
                    f"wheel {l + 1} (a = {w.position:g} m): minimum contact force {pmin:.4g} N <= 0: "
                    "loss of contact, the linear model is not valid"
                )
        if self.harmonics >= 5:
            conv = self.convergence()
            if conv["max_relative_change"] > convergence_tol:
                out.append(
                    f"not converged in K: the dynamic force changes by "
                    f"{100 * conv['max_relative_change']:.2g}% (RMS) from K = {conv['reduced_harmonics']} "
                    f"to K = {self.harmonics}; raise solver.harmonics"
                )
        if check_existence:
            ex = self.solver.existence_check(existence_points)
            if ex["worst_condition_number"] > 1e10:
                out.append(
                    f"existence/uniqueness check (Eq. 32): coefficient matrix ill-conditioned "
                    f"(condition number {ex['worst_condition_number']:.3g}); the periodic solution may not be unique"
                )
        return out

    # -- export -----------------------------------------------------------------
    def to_dict(self, *, warnings: list[str] | None = None) -> dict[str, Any]:
        """JSON-ready summary (the schema of ``fourail run --json``)."""
        wheels = []
        for l, w in enumerate(self.wheels):
            pmin, pmax = self.force_extremes(l)
            wheels.append({
                "position_m": w.position,
                "static_load_n": w.static_load,
                "min_force_n": pmin,
                "max_force_n": pmax,
                "components": [c.to_dict() for c in self.components(l)],
            })
        return {
            "speed_m_s": self.speed,
            "period_bays": self.period_bays,
            "harmonics": self.harmonics,
            "wheels": wheels,
            "warnings": list(self.warnings() if warnings is None else warnings),
        }

    def to_json(self, **kwargs) -> str:
        return json.dumps(self.to_dict(**kwargs), indent=2)

    def spectrum_csv(self) -> str:
        """CSV of every wheel's spectrum: ``wheel,position_m,frequency_hz,amplitude_n,phase_rad,real_n,imag_n``."""
        buf = io.StringIO()
        wr = csv.writer(buf, lineterminator="\n")
        wr.writerow(["wheel", "position_m", "frequency_hz", "amplitude_n", "phase_rad", "real_n", "imag_n"])
        for l, w in enumerate(self.wheels):
            f = self.frequencies().ravel()
            P = self.coefficients[:, l, :].ravel()
            o = np.argsort(f, kind="stable")
            for fi, Pi in zip(f[o], P[o]):
                if fi < 0:
                    continue
                amp = abs(Pi) if fi == 0 else 2 * abs(Pi)
                wr.writerow([l + 1, repr(w.position), repr(float(fi)), repr(float(amp)),
                             repr(float(np.angle(Pi))), repr(float(Pi.real)), repr(float(Pi.imag))])
        return buf.getvalue()

    def history_csv(self, bays: int = 1, samples_per_bay: int = 200) -> str:
        """CSV of the force position-histories: ``x_m`` and one column per wheel [N]."""
        L = self.solver.track.sleeper_spacing
        x = np.arange(bays * samples_per_bay + 1) * L / samples_per_bay
        cols = [self.position_history(x, l) for l in range(len(self.wheels))]
        buf = io.StringIO()
        wr = csv.writer(buf, lineterminator="\n")
        wr.writerow(["x_m"] + [f"force_wheel{l + 1}_n" for l in range(len(self.wheels))])
        for i, xi in enumerate(x):
            wr.writerow([repr(float(xi))] + [repr(float(c[i])) for c in cols])
        return buf.getvalue()

    def equivalent_roughness_csv(self) -> str:
        """CSV ``wheel,order,wavelength_m,level_db,real_m,imag_m`` of Eq. (33)."""
        buf = io.StringIO()
        wr = csv.writer(buf, lineterminator="\n")
        wr.writerow(["wheel", "order", "wavelength_m", "level_db", "real_m", "imag_m"])
        for l in range(len(self.wheels)):
            k, z = self.equivalent_roughness(l)
            lam, lev = self.equivalent_roughness_levels(l)
            for ki, zi, li, vi in zip(k, z, lam, lev):
                wr.writerow([l + 1, int(ki), repr(float(li)), repr(float(vi)), repr(float(zi.real)), repr(float(zi.imag))])
        return buf.getvalue()


class _FixedRoughness:
    """Roughness given directly by its coefficient array (internal)."""

    def __init__(self, Z: np.ndarray, N: int) -> None:
        self._Z, self._N = Z, N

    def period_bays(self, sleeper_spacing: float) -> int:
        return self._N

    def coefficients(self, sleeper_spacing: float, harmonics: int) -> np.ndarray:
        return self._Z
