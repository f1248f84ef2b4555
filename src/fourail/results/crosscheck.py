"""The Fourier-series solution against the independent time-domain model: the force harmonics of both.

Both use ``viscous`` damping ``k(1 + i eta omega/omega_ref)`` or the case's ``causal`` law (the two the time
domain represents exactly: dashpots, Maxwell arms) and a linear contact spring; harmonics have time origin at
each wheel's position. Made by `fourail.cross_check`.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..errors import warnings_json
from ..lines import single_sided
from ..outputs import Inputs, Outputs, write_json
from ..errors import InputError

__all__ = ["CrossCheck"]


@dataclass(frozen=True, eq=False)
class CrossCheck(Outputs):
    """Force harmonics of one case by both methods.

    Attributes
    ----------
    speed, fundamental_frequency, reference_frequency : float
        ``c`` [m/s]; ``f1`` [Hz] (harmonic ``m`` at ``m f1``); ``omega_ref / 2 pi`` [Hz] of the damping.
    positions : tuple of float (wheel positions ``a_l`` [m] at ``t = 0``)
    fourier, timedomain : numpy.ndarray, shape (M, n)
        Complex force coefficients ``P`` [N] at ``f1 ... n f1`` by each method (NaN: not in the truncation).
    fourier_largest : tuple of float
        Largest ``2|P|`` [N] of all solved components of each wheel (the scale of `threshold`).
    seconds_fourier, seconds_timedomain : float (wall-clock times [s] of the two solutions)
    elements_per_bay : int (rail elements per sleeper bay of the time-domain model)
    notes : tuple of str
        Warnings: the damping conversion (`DampingConversionWarning`) and those of the time-domain run.
    damping : str
        The damping both used (``"viscous"``, ``"causal"``, or e.g. ``"viscous (converted from hysteretic)"``).
    threshold : float
        Components below this fraction of a wheel's largest are not listed (`to_dict`, `text`).
    inputs : Inputs or None
        The case (`fourail.cross_check`).
    """

    FILES = {".json": "crosscheck.json", ".csv": "crosscheck.csv"}
    COMMAND = "crosscheck"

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
    notes: tuple = field(default_factory=tuple)
    damping: str = "viscous"
    threshold: float = 1e-3
    inputs: Inputs | None = field(default=None, repr=False)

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
        wheel : int (wheel index, 0-based)
        threshold : float
            In (0, 1): only components of at least this fraction of the wheel's largest Fourier amplitude.

        Returns
        -------
        list of dict
            ``frequency_hz``, the amplitudes ``2|P|`` [N] and phases of both methods, ``relative_difference``.
        """
        if not (0 < threshold < 1):
            raise InputError(f"threshold must be in (0, 1), got {threshold!r}")
        if not isinstance(wheel, (int, np.integer)) or not 0 <= wheel < len(self.positions):
            raise InputError(f"wheel must be an index in 0..{len(self.positions) - 1}, got {wheel!r}")
        rows = []
        f = self.frequency_hz
        for m, (p_fs, p_td) in enumerate(zip(self.fourier[wheel], self.timedomain[wheel])):
            amp = float(single_sided(p_fs))
            if not math.isfinite(amp) or amp < threshold * self.fourier_largest[wheel]:
                continue
            rows.append({
                "frequency_hz": float(f[m]),
                "fourier_amplitude_n": float(amp),
                "timedomain_amplitude_n": float(single_sided(p_td)),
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

    def warnings(self) -> list:
        """The damping conversion and the warnings of the time-domain run."""
        return list(self.notes)

    def to_dict(self, threshold: float | None = None) -> dict[str, Any]:
        """JSON-ready comparison (the ``fourail crosscheck --json`` format).

        Parameters
        ----------
        threshold : float, optional
            As in `components` (default `threshold`).

        Returns
        -------
        dict
            The case's speed, damping and frequencies, ``timing_s``, ``wheels`` (`components` each), ``warnings``.
        """
        threshold = self.threshold if threshold is None else threshold
        return {
            "speed_m_s": self.speed,
            "damping": self.damping,
            "reference_frequency_hz": self.reference_frequency,
            "fundamental_frequency_hz": self.fundamental_frequency,
            "timing_s": {"fourier": self.seconds_fourier, "timedomain": self.seconds_timedomain},
            "wheels": [{"wheel": l, "position_m": a, "components": self.components(l, threshold)}
                       for l, a in enumerate(self.positions)],
            "warnings": warnings_json(self.notes),
        }

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write every compared harmonic of every wheel as CSV (`fourail.export.write_csv`).

        Parameters
        ----------
        path : path-like (the file to write)

        Returns
        -------
        Path
        """
        from ..export import Column, write_csv

        M, n = self.fourier.shape
        wheel = np.repeat(np.arange(M), n)
        pos = np.repeat(np.asarray(self.positions, dtype=float), n)
        f = np.tile(self.frequency_hz, M)
        fs, td = self.fourier.ravel(), self.timedomain.ravel()
        columns = [
            Column("wheel", wheel.tolist(), "-", "wheel index (0-based, order of [[wheels]])"),
            Column("position_m", pos.tolist(), "m", "wheel position a at t = 0"),
            Column("frequency_hz", f.tolist(), "Hz", "harmonic m f1 of the fundamental frequency"),
            Column("fourier_amplitude_n", single_sided(fs).tolist(), "N", "Fourier series, single-sided amplitude 2|P|"),
            Column("fourier_phase_rad", np.angle(fs).tolist(), "rad", "Fourier series, phase of P"),
            Column("timedomain_amplitude_n", single_sided(td).tolist(), "N", "time domain, single-sided amplitude 2|P|"),
            Column("timedomain_phase_rad", np.angle(td).tolist(), "rad", "time domain, phase of P"),
            Column("relative_difference", self.relative_difference().ravel().tolist(), "-",
                   "|P_td - P_fs| / |P_fs| of the complex amplitudes"),
        ]
        law = (f"{self.damping} damping k(1 + i eta omega/omega_ref), f_ref = {self.reference_frequency:g} Hz"
               if self.damping.startswith("viscous") else f"{self.damping} damping (the case's, both methods)")
        notes = [f"{law}, linear contact; time origin at each wheel's position"]
        return write_csv(path, columns, title="Cross-check: Fourier series vs time domain (fourail.crosscheck)",
                         source=repr(self), notes=notes + [f"warning: {w}" for w in self.notes])

    def text(self) -> str:
        """The comparison table ``fourail crosscheck`` prints."""
        out = self.to_dict()
        law = (f"{out['damping']} damping (f_ref = {out['reference_frequency_hz']:g} Hz)"
               if out["damping"].startswith("viscous") else f"{out['damping']} damping")
        lines = [f"speed {out['speed_m_s']:g} m/s, {law}, linear contact; Fourier {out['timing_s']['fourier']:.2f} s, "
                 f"time domain {out['timing_s']['timedomain']:.2f} s"]
        lines += [f"NOTE: {w['message']}" for w in out["warnings"] if w["category"] == "DampingConversionWarning"]
        for w in out["wheels"]:
            lines += ["", f"wheel {w['wheel']} at a = {w['position_m']:g} m",
                      f"  {'f [Hz]':>10} {'Fourier [N]':>12} {'time dom. [N]':>14} {'phase FS':>9} {'phase TD':>9} "
                      f"{'rel. diff':>10}"]
            lines += [f"  {c['frequency_hz']:10.3f} {c['fourier_amplitude_n']:12.2f} {c['timedomain_amplitude_n']:14.2f} "
                      f"{c['fourier_phase_rad']:9.4f} {c['timedomain_phase_rad']:9.4f} {c['relative_difference']:10.2e}"
                      for c in w["components"]]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        write_json(folder / "crosscheck.json", self.to_dict())
        self.to_csv(folder / "crosscheck.csv")

