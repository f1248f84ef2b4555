"""The Fourier-series solution against the independent time-domain model, on the same case.

Both methods run the track with ``viscous`` damping (``k(1 + i eta
omega/omega_ref)``, the only convention the time domain represents exactly,
with dashpots) and a linear contact spring; the complex harmonics of the
steady-state wheel/rail force are compared (time factor ``exp(+i omega t)``,
time origin at each wheel's position, single-sided amplitude ``2|P|``).
`crosscheck` is used by ``fourail crosscheck`` and by ``fourail reproduce
--crosscheck``.
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from .components.track import Track
from .components.wheel import Wheel
from .errors import DampingConversionWarning, WarningMessage, issue, warnings_json
from .validation import InputError

__all__ = ["CrossCheck", "crosscheck", "default_harmonics"]


@dataclass(frozen=True, eq=False)
class CrossCheck:
    """Force harmonics of one case by both methods.

    Attributes
    ----------
    speed : float
        ``c`` [m/s].
    fundamental_frequency : float
        ``f1`` [Hz]; harmonic ``m`` is at ``m f1``.
    reference_frequency : float
        ``omega_ref / 2 pi`` [Hz] of the viscous damping.
    positions : tuple of float
        Wheel positions ``a_l`` [m] at ``t = 0``.
    fourier : numpy.ndarray, shape (M, n)
        Complex force coefficients ``P`` [N] of the Fourier-series solution
        at ``f1, 2 f1, ..., n f1`` (NaN where the truncation has no such component).
    timedomain : numpy.ndarray, shape (M, n)
        The same harmonics of the time-domain force history [N].
    fourier_largest : tuple of float
        Largest single-sided amplitude ``2|P|`` [N] among all solved
        components of each wheel (the scale of the comparison threshold).
    seconds_fourier, seconds_timedomain : float
        Wall-clock times [s] of the two solutions.
    elements_per_bay : int
        Rail elements per sleeper bay of the time-domain model.
    warnings : tuple of str
        Warnings: the damping conversion (`DampingConversionWarning`, when
        the track's damping was not viscous) and those of the time-domain run.
    damping : str
        The damping both methods used (``"viscous"``, or e.g. ``"viscous
        (converted from hysteretic)"``).
    """

    speed: float
    fundamental_frequency: float
    reference_frequency: float
    positions: tuple
    fourier: np.ndarray
    timedomain: np.ndarray
    fourier_largest: tuple
    seconds_fourier: float
    seconds_timedomain: float
    elements_per_bay: int
    warnings: tuple = field(default_factory=tuple)
    damping: str = "viscous"

    @property
    def frequency_hz(self) -> np.ndarray:
        """Frequencies ``m f1`` [Hz] of the compared harmonics, ``m = 1 .. n``."""
        return self.fundamental_frequency * np.arange(1, self.fourier.shape[1] + 1)

    def relative_difference(self) -> np.ndarray:
        """``|P_td - P_fs| / |P_fs|`` of every harmonic, shape ``(M, n)`` (NaN where ``P_fs`` is 0 or missing)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            out = np.abs(self.timedomain - self.fourier) / np.abs(self.fourier)
        return np.where(np.isfinite(out), out, np.nan)

    def max_relative_difference(self) -> float:
        """Largest ``|P_td - P_fs|`` relative to the largest ``|P_fs|`` of the same wheel, over all wheels."""
        worst = 0.0
        for p_fs, p_td in zip(self.fourier, self.timedomain):
            scale = float(np.abs(p_fs).max())
            worst = max(worst, float(np.abs(p_td - p_fs).max()) / scale)
        return worst

    def components(self, wheel: int, threshold: float = 1e-3) -> list[dict[str, float]]:
        """The compared components of one wheel above a threshold, ascending in frequency.

        Parameters
        ----------
        wheel : int
            Wheel index (0-based).
        threshold : float
            Only components whose Fourier amplitude is at least this fraction
            of the wheel's largest component, in (0, 1).

        Returns
        -------
        list of dict
            ``frequency_hz``, ``fourier_amplitude_n``, ``timedomain_amplitude_n``
            (single-sided ``2|P|`` [N]), ``fourier_phase_rad``,
            ``timedomain_phase_rad`` and ``relative_difference``.
        """
        if not (0 < threshold < 1):
            raise InputError(f"threshold must be in (0, 1), got {threshold!r}")
        if not isinstance(wheel, (int, np.integer)) or not 0 <= wheel < len(self.positions):
            raise InputError(f"wheel must be an index in 0..{len(self.positions) - 1}, got {wheel!r}")
        rows = []
        f = self.frequency_hz
        for m, (p_fs, p_td) in enumerate(zip(self.fourier[wheel], self.timedomain[wheel])):
            amp = 2.0 * abs(p_fs)
            if not math.isfinite(amp) or amp < threshold * self.fourier_largest[wheel]:
                continue
            rows.append({
                "frequency_hz": float(f[m]),
                "fourier_amplitude_n": float(amp),
                "timedomain_amplitude_n": float(2.0 * abs(p_td)),
                "fourier_phase_rad": float(np.angle(p_fs)),
                "timedomain_phase_rad": float(np.angle(p_td)),
                "relative_difference": float(abs(p_td - p_fs) / abs(p_fs)),
            })
        return rows

    def __repr__(self) -> str:
        return (
            f"CrossCheck({len(self.positions)} wheel(s), {self.speed:g} m/s, {self.fourier.shape[1]} harmonics of "
            f"{self.fundamental_frequency:.6g} Hz, largest difference {100 * self.max_relative_difference():.3g} % "
            f"of the largest harmonic)"
        )

    def to_dict(self, threshold: float = 1e-3) -> dict[str, Any]:
        """JSON-ready comparison (the ``fourail crosscheck --json`` format).

        Parameters
        ----------
        threshold : float
            Components below this fraction of the wheel's largest are left out.

        Returns
        -------
        dict
            ``speed_m_s``, ``damping``, ``reference_frequency_hz``,
            ``fundamental_frequency_hz``, ``timing_s`` (``fourier``,
            ``timedomain``), ``wheels`` (``position_m`` and ``components``, see
            `components`) and ``warnings``.
        """
        return {
            "speed_m_s": self.speed,
            "damping": self.damping,
            "reference_frequency_hz": self.reference_frequency,
            "fundamental_frequency_hz": self.fundamental_frequency,
            "timing_s": {"fourier": self.seconds_fourier, "timedomain": self.seconds_timedomain},
            "wheels": [{"wheel": l, "position_m": a, "components": self.components(l, threshold)}
                       for l, a in enumerate(self.positions)],
            "warnings": warnings_json(self.warnings),
        }

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write every compared harmonic of every wheel as a CSV table (`fourail.export.write_csv`).

        Parameters
        ----------
        path : path-like
            File to write.

        Returns
        -------
        Path
            The path written.
        """
        from .export import Column, write_csv

        M, n = self.fourier.shape
        wheel = np.repeat(np.arange(M), n)
        pos = np.repeat(np.asarray(self.positions, dtype=float), n)
        f = np.tile(self.frequency_hz, M)
        fs, td = self.fourier.ravel(), self.timedomain.ravel()
        columns = [
            Column("wheel", wheel.tolist(), "-", "wheel index (0-based, order of [[wheels]])"),
            Column("position_m", pos.tolist(), "m", "wheel position a at t = 0"),
            Column("frequency_hz", f.tolist(), "Hz", "harmonic m f1 of the fundamental frequency"),
            Column("fourier_amplitude_n", (2 * np.abs(fs)).tolist(), "N", "Fourier series, single-sided amplitude 2|P|"),
            Column("fourier_phase_rad", np.angle(fs).tolist(), "rad", "Fourier series, phase of P"),
            Column("timedomain_amplitude_n", (2 * np.abs(td)).tolist(), "N", "time domain, single-sided amplitude 2|P|"),
            Column("timedomain_phase_rad", np.angle(td).tolist(), "rad", "time domain, phase of P"),
            Column("relative_difference", self.relative_difference().ravel().tolist(), "-",
                   "|P_td - P_fs| / |P_fs| of the complex amplitudes"),
        ]
        notes = [f"{self.damping} damping k(1 + i eta omega/omega_ref), f_ref = {self.reference_frequency:g} Hz, "
                 "linear contact; time origin at each wheel's position"]
        return write_csv(path, columns, title="Cross-check: Fourier series vs time domain (fourail.crosscheck)",
                         source=repr(self), notes=notes + [f"warning: {w}" for w in self.warnings])


def viscous_track(track: Track) -> tuple[Track, WarningMessage | None]:
    """`track` with ``viscous`` damping, and the warning saying so when its damping was another one.

    The time-domain model represents only viscous damping
    ``k(1 + i eta omega/omega_ref)`` (exact dashpots), equal to the
    hysteretic ``k(1 + i eta sgn omega)`` at the reference frequency
    ``f_ref`` only: below it the damping is smaller, above it larger.

    Parameters
    ----------
    track : Track
        The case's track.

    Returns
    -------
    track : Track
        With ``viscous`` damping (the same reference frequency).
    warning : WarningMessage or None
        A `DampingConversionWarning` naming the reference frequency and how
        to change it; None when the damping was already viscous. Not issued.
    """
    kind = track.damping.kind
    if kind == "viscous":
        return track, None
    f_ref = track.damping.reference_frequency
    message = (f"damping converted: the case's '{kind}' damping is replaced by 'viscous' k(1 + i eta f/f_ref) "
               f"with f_ref = {f_ref:g} Hz (equal to '{kind}' only at f_ref; lower below, higher above), as the "
               "time-domain model has exact dashpots only; set [track] damping_reference_frequency to the "
               "frequency of interest, or damping = \"viscous\" to solve both ways with the same damping")
    return track.with_damping("viscous"), WarningMessage(message, DampingConversionWarning)


def default_harmonics(result: Any, speed: float, sleeper_spacing: float, fundamental_frequency: float) -> int:
    """Harmonics compared by default: up to ``max(8 c/L, 1.2 x the highest roughness frequency)``.

    Parameters
    ----------
    result : InteractionResult
        The Fourier-series solution (its ``roughness_coefficients``).
    speed : float
        ``c`` [m/s].
    sleeper_spacing : float
        ``L`` [m].
    fundamental_frequency : float
        ``f1`` [Hz].

    Returns
    -------
    int
        ``floor(f_max / f1)``.
    """
    fmax = 8 * speed / sleeper_spacing
    Z = np.asarray(result.roughness_coefficients)
    if np.any(Z):
        N, cols = Z.shape
        K = (cols - 1) // 2
        kk = np.arange(-K, K + 1)
        fz = (kk[None, :] + np.arange(N)[:, None] / N) * speed / sleeper_spacing
        fmax = max(fmax, 1.2 * float(np.max(np.abs(fz[Z != 0]))))
    return int(math.floor(fmax / fundamental_frequency + 1e-9))


def _fourier_harmonics(result: Any, speed: float, L: float, f1: float, n: int) -> tuple[np.ndarray, tuple]:
    """Coefficients at ``m f1``, ``m = 1..n`` (NaN where not solved), and the largest ``2|P|`` per wheel."""
    P = np.asarray(result.coefficients)  # (N, M, 2K+1)
    N, M, cols = P.shape
    K = (cols - 1) // 2
    f = (np.arange(-K, K + 1)[None, :] + np.arange(N)[:, None] / N) * speed / L
    out = np.full((M, n), np.nan, dtype=complex)
    positive = f > 0
    m = np.rint(f / f1).astype(int)
    for nn, kk in zip(*np.nonzero(positive & (m >= 1) & (m <= n))):
        out[:, m[nn, kk] - 1] = P[nn, :, kk]
    largest = tuple(float(2.0 * np.abs(P[:, l][positive]).max()) if np.any(positive) else 0.0 for l in range(M))
    return out, largest


def crosscheck(
    track: Track,
    wheels: Wheel | Sequence[Wheel],
    speed: float,
    roughness: Any = None,
    *,
    harmonics: int = 50,
    n_harmonics: int | None = None,
    fundamental_frequency: float | None = None,
    periods: int | None = None,
    settings: Any = None,
    rtol: float | None = None,
    extra_segments: int | None = None,
    log: Callable[[str], None] | None = None,
    progress: bool | Callable[[float], None] | None = None,
) -> CrossCheck:
    """Solve one case by the Fourier-series method and by time stepping, and compare the force harmonics.

    Parameters
    ----------
    track : Track
        The track; damping other than ``viscous`` is replaced by ``viscous``
        with the same reference frequency (both methods use it).
    wheels : Wheel or sequence of Wheel
        Rigid wheels (no tabulated receptance).
    speed : float
        ``c`` [m/s], > 0.
    roughness : fourail roughness, optional
        Railhead roughness (None or `Smooth` for a smooth rail).
    harmonics : int
        Truncation ``K`` of the Fourier series.
    n_harmonics : int, optional
        Harmonics ``f1 .. n f1`` compared; default `default_harmonics`.
    fundamental_frequency : float, optional
        ``f1`` [Hz]; default ``c / (N L)`` with ``N`` the roughness period.
    periods : int, optional
        Periods of ``1/f1`` in the time-domain analysis window (default: `fourail.timedomain.simulate`'s).
    settings : TimeDomainSettings, optional
        Time-domain discretisation (default: 20 elements per bay, ...).
    rtol, extra_segments : optional
        Quadrature tolerance and extra Brillouin-zone segments of the
        Fourier-series receptances (the solver's defaults when None).
    log : callable, optional
        Receives a one-line message between the two solutions.
    progress : bool or callable, optional
        Progress of the time-domain run (as for `fourail.timedomain.simulate`).

    Returns
    -------
    CrossCheck

    Raises
    ------
    InputError
        For invalid input.
    SimulationError
        If the time-domain run stops (instability, reflections).
    """
    from .solver.interaction import InteractionSolver
    from .timedomain import TimeDomainSettings, simulate

    original = track.damping.kind
    track, converted = viscous_track(track)
    if converted is not None:
        issue(converted)
    wheels = [wheels] if isinstance(wheels, Wheel) else list(wheels)
    L = track.sleeper_spacing
    options = {k: v for k, v in (("rtol", rtol), ("extra_segments", extra_segments)) if v is not None}
    t0 = time.perf_counter()
    fs = InteractionSolver(track, wheels, speed, harmonics, **options).solve(roughness)
    t_fs = time.perf_counter() - t0
    f1 = speed / (fs.period_bays * L) if fundamental_frequency is None else float(fundamental_frequency)
    n = default_harmonics(fs, speed, L, f1) if n_harmonics is None else int(n_harmonics)
    if log is not None:
        log(f"Fourier series: {t_fs:.2f} s; time-domain model up to {n} x {f1:.4g} Hz ...")
    settings = TimeDomainSettings() if settings is None else settings
    smooth = roughness is None or (hasattr(roughness, "is_smooth") and roughness.is_smooth())
    t1 = time.perf_counter()
    td = simulate(track, wheels, speed, roughness=None if smooth else roughness, contact="linear",
                  fundamental_frequency=f1, settings=settings, periods=periods, progress=progress)
    t_td = time.perf_counter() - t1
    p_td = np.array([[c.amplitude for c in comps] for comps in td.harmonics(f1, n)], dtype=complex)
    p_fs, largest = _fourier_harmonics(fs, speed, L, f1, n)
    return CrossCheck(
        speed=float(speed), fundamental_frequency=f1, reference_frequency=track.damping.reference_frequency,
        positions=tuple(w.position for w in wheels), fourier=p_fs, timedomain=p_td, fourier_largest=largest,
        seconds_fourier=t_fs, seconds_timedomain=t_td, elements_per_bay=settings.elements_per_bay,
        warnings=((converted,) if converted is not None else ()) + tuple(td.warnings),
        damping="viscous" if converted is None else f"viscous (converted from {original})",
    )
