"""The result of a harmonic-roughness sweep: the force at the excitation frequency, frequency by frequency.

The compressive force coefficient ``P`` [N] of the roughness alone (single-sided amplitude ``2|P|``), the
moving-axle-load component at the same frequency kept apart; levels are dB of the rms re 1 N.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..bands import FORCE_LEVEL_CONVENTION, REFERENCE_FORCE, level_db
from ..errors import ContactLossWarning, FourailWarning, TruncationWarning, WarningMessage, warnings_json
from ..export import Column, csv_text, jsonable, write_csv
from ..lines import single_sided
from ..outputs import Inputs, Outputs, write_json

__all__ = ["HarmonicSweep", "SpeedSweep", "CHECK_DROP"]

#: Orders dropped in the truncation check of a sweep (it is also solved with ``K - 5``).
CHECK_DROP = 5

_ROW_COLUMNS = (
    ("speed_m_s", "m/s", "running speed c"),
    ("requested_hz", "Hz", "frequency asked for"),
    ("frequency_hz", "Hz", "excitation frequency solved, (k + n/N) c/L"),
    ("wavelength_m", "m", "roughness wavelength c/f"),
    ("order_k", "-", "k"),
    ("bays_N", "-", "N (n/N in lowest terms)"),
    ("block_n", "-", "n"),
    ("wheel", "-", "wheel index (0-based, order of [[wheels]])"),
    ("force_amplitude_n", "N", "single-sided amplitude 2|P| of the response to the roughness alone"),
    ("force_phase_rad", "rad", "phase angle(P)"),
    ("force_level_db_rms", "dB re 1 N", "rms level 20 log10(sqrt(2)|P| / 1 N) = 20 log10(2|P| / 1 N) - 3.01 dB"),
    ("total_amplitude_n", "N", "2|P + axle-load component| (linear total)"),
    ("truncation_change", "-", "|P_K - P_(K-5)| / |P_K| (worst wheel)"),
)


@dataclass(frozen=True, eq=False)
class HarmonicSweep:
    """Force at the excitation frequency for a set of harmonic roughnesses at one speed.

    Attributes
    ----------
    speed : float (running speed ``c`` [m/s])
    requested_hz, frequency_hz : numpy.ndarray
        Frequencies asked for, and solved: the nearest ``(k + n/N) c/L`` [Hz].
    order, bays, block : numpy.ndarray
        ``k``, ``N`` and ``n`` of each frequency (``n/N`` in lowest terms).
    force, axle_part : numpy.ndarray
        Complex ``(R, M)`` [N]: response to the roughness alone, and the moving-axle-load component.
    truncation_change : numpy.ndarray
        ``|P_K - P_{K-5}| / |P_K|`` per frequency (worst wheel).
    amplitude, phase : float (roughness amplitude [m] and phase at ``x = 0`` [rad])
    harmonics : int (truncation ``K``)
    static_load : numpy.ndarray (static wheel loads ``W`` [N])
    notes : tuple of WarningMessage
        Warnings issued while the sweep was computed (e.g. a receptance quadrature fallback).
    """

    speed: float
    requested_hz: np.ndarray
    frequency_hz: np.ndarray
    order: np.ndarray
    bays: np.ndarray
    block: np.ndarray
    force: np.ndarray
    axle_part: np.ndarray
    truncation_change: np.ndarray
    amplitude: float
    phase: float
    harmonics: int
    static_load: np.ndarray
    notes: tuple = ()

    def __repr__(self) -> str:
        f = self.frequency_hz
        return (f"HarmonicSweep({self.speed:g} m/s, {f.size} frequencies {f.min():.4g}-{f.max():.4g} Hz, "
                f"{self.force.shape[1]} wheel(s), K = {self.harmonics})")

    @property
    def wavelength_m(self) -> np.ndarray:
        """Roughness wavelengths ``c/f`` [m]."""
        return self.speed / self.frequency_hz

    def force_amplitude(self, *, total: bool = False) -> np.ndarray:
        """Single-sided amplitude ``2|P|`` [N], shape ``(R, M)``.

        Parameters
        ----------
        total : bool (add the moving-axle-load component)

        Returns
        -------
        numpy.ndarray
        """
        return single_sided(self.force + (self.axle_part if total else 0.0))

    def level_db_rms(self, wheel: int = 0, *, total: bool = False) -> np.ndarray:
        """Force level ``20 log10(F_rms / 1 N)`` [dB re 1 N] of one wheel, ``F_rms = 2|P| / sqrt(2)``.

        Parameters
        ----------
        wheel : int (wheel index, 0-based)
        total : bool (add the moving-axle-load component)

        Returns
        -------
        numpy.ndarray
            ``(R,)``; ``-inf`` for a zero amplitude.
        """
        return np.asarray(level_db(0.5 * self.force_amplitude(total=total)[:, wheel] ** 2, REFERENCE_FORCE))

    def level_db(self, wheel: int = 0, *, total: bool = False) -> np.ndarray:
        """Deprecated (warns): the peak level ``20 log10(2|P| / 1 N)``; use `level_db_rms` (3.01 dB lower).

        Parameters
        ----------
        wheel, total : As `level_db_rms`.

        Returns
        -------
        numpy.ndarray
            ``(R,)`` peak levels [dB re 1 N].
        """
        warnings.warn("HarmonicSweep.level_db is the peak level 20 log10(2|P|) and is deprecated: force levels "
                      "are dB of the rms (level_db_rms, 3.01 dB lower)", FourailWarning, stacklevel=2)
        return np.asarray(level_db(self.force_amplitude(total=total)[:, wheel] ** 2, REFERENCE_FORCE))

    def contact_loss(self) -> np.ndarray:
        """Where the total ``2|P|`` exceeds the static load, so the force turns tensile (``(R,)`` bool)."""
        return np.any(self.force_amplitude(total=True) >= self.static_load[None, :], axis=1)

    def warnings(self, tolerance: float = 1e-3) -> list[str]:
        """Where the linear model or the truncation is not to be trusted.

        Parameters
        ----------
        tolerance : float (largest `truncation_change` accepted)

        Returns
        -------
        list of str
        """
        out = []
        bad = np.nonzero(self.truncation_change > tolerance)[0]
        if bad.size:
            out.append(WarningMessage(
                f"{self.speed:g} m/s: truncation K = {self.harmonics} not converged at {bad.size} frequencies "
                f"(change up to {np.max(self.truncation_change[bad]):.1e} from K - {CHECK_DROP}, e.g. "
                f"{self.frequency_hz[bad[0]]:.1f} Hz); raise solver.harmonics", TruncationWarning))
        loss = np.nonzero(self.contact_loss())[0]
        if loss.size:
            out.append(WarningMessage(
                f"{self.speed:g} m/s: the force amplitude exceeds the static load at {loss.size} frequencies "
                f"(e.g. {self.frequency_hz[loss[0]]:.1f} Hz): loss of contact, the linear model does not hold",
                ContactLossWarning))
        out.extend(w for w in self.notes if w not in out)
        return out

    def to_rows(self) -> list[dict]:
        """One row per frequency and wheel (a dict keyed by the column names of `table`)."""
        rows = []
        amp = self.force_amplitude()
        tot = self.force_amplitude(total=True)
        lev = np.asarray(level_db(0.5 * amp**2, REFERENCE_FORCE)).reshape(amp.shape)  # rms: F_rms^2 = 2|P|^2
        for r in range(self.frequency_hz.size):
            for w in range(self.force.shape[1]):
                rows.append({
                    "speed_m_s": self.speed,
                    "requested_hz": float(self.requested_hz[r]),
                    "frequency_hz": float(self.frequency_hz[r]),
                    "wavelength_m": float(self.wavelength_m[r]),
                    "order_k": int(self.order[r]),
                    "bays_N": int(self.bays[r]),
                    "block_n": int(self.block[r]),
                    "wheel": w,
                    "force_amplitude_n": float(amp[r, w]),
                    "force_phase_rad": float(np.angle(self.force[r, w])),
                    "force_level_db_rms": float(lev[r, w]),
                    "total_amplitude_n": float(tot[r, w]),
                    "truncation_change": float(self.truncation_change[r]),
                })
        return rows

    def table(self) -> list[Column]:
        """The columns of `to_csv` (one row per frequency and wheel).

        Returns
        -------
        list of fourail.export.Column
        """
        rows = self.to_rows()
        return [Column(n, [r[n] for r in rows], u, d) for n, u, d in _ROW_COLUMNS]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: ``speed_m_s``, ``harmonics``, roughness, level convention, ``warnings``, ``rows``."""
        return jsonable({
            "speed_m_s": self.speed,
            "harmonics": self.harmonics,
            "roughness_amplitude_m": self.amplitude,
            "roughness_phase_rad": self.phase,
            "force_level_convention": FORCE_LEVEL_CONVENTION,
            "warnings": warnings_json(self.warnings()),
            "rows": self.to_rows(),
        })

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write `table` as CSV with the self-describing header of `fourail.export`.

        Parameters
        ----------
        path : path-like (the file to write)

        Returns
        -------
        Path
        """
        return write_csv(
            path, self.table(), title="force at the excitation frequency of harmonic roughnesses",
            source=f"fourail sweep_frequencies, {self.speed:g} m/s, K = {self.harmonics}, roughness amplitude "
                   f"{self.amplitude!r} m, phase {self.phase!r} rad",
            notes=["conventions: time factor exp(+i omega t); compressive force positive; roughness "
                   "z = A cos(2 pi x / lambda + phase), positive upwards, x = 0 on a sleeper",
                   FORCE_LEVEL_CONVENTION],
        )

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Draw the force level against frequency with `fourail.plotting.plot_sweep`.

        Parameters
        ----------
        ax : matplotlib Axes, optional (default: a new figure)
        **kwargs : Passed to the plot function (``wheel``, ``total``).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from .. import plotting

        return plotting.plot_sweep([self], ax=ax, **kwargs)


@dataclass(frozen=True, eq=False)
class SpeedSweep(Outputs):
    """Harmonic-roughness sweeps of one case at several speeds (``fourail sweep``).

    Attributes
    ----------
    sweeps : tuple of HarmonicSweep (one per speed, in the order of the speeds)
    seconds : float (wall time of the sweeps [s])
    inputs : Inputs or None
        The case (its ``[sweep]`` table gives the speeds, frequencies and amplitude).
    """

    sweeps: tuple
    seconds: float = 0.0
    inputs: Inputs | None = field(default=None, repr=False)

    FILES = {".json": "sweep.json", ".csv": "sweep.csv", ".png": "sweep.png"}
    COMMAND = "sweep"

    def __repr__(self) -> str:
        return (f"SpeedSweep({len(self.sweeps)} speed(s) {', '.join(f'{s.speed:g}' for s in self.sweeps)} m/s, "
                f"{self.sweeps[0].frequency_hz.size} frequencies)")

    def warnings(self) -> list:
        """The warnings of every sweep."""
        return [w for sw in self.sweeps for w in sw.warnings()]

    def to_dict(self) -> dict[str, Any]:
        """``title``, ``force_level_convention``, ``timing_s``, ``warnings`` and ``sweeps`` (`HarmonicSweep.to_dict`)."""
        return {"title": "" if self.inputs is None else self.inputs.title,
                "force_level_convention": FORCE_LEVEL_CONVENTION, "timing_s": {"total": self.seconds},
                "warnings": warnings_json(self.warnings()), "sweeps": [sw.to_dict() for sw in self.sweeps]}

    def table(self) -> list[Column]:
        """The rows of every sweep (`HarmonicSweep.table`), one table."""
        tables = [sw.table() for sw in self.sweeps]
        return [Column(c.name, [v for t in tables for v in t[i].values], c.unit, c.description)
                for i, c in enumerate(tables[0])]

    def text(self) -> str:
        """The summary ``fourail sweep`` prints."""
        first = self.sweeps[0]
        lines = [f"{first.frequency_hz.size} frequencies x {len(self.sweeps)} speed(s) in {self.seconds:.2f} s "
                 f"(max N = {int(first.bays.max())}, roughness amplitude {first.amplitude * 1e6:g} um)"]
        for sw in self.sweeps:
            lev = sw.level_db_rms(0)
            i = int(lev.argmax())
            lines.append(f"  {sw.speed:g} m/s, K = {sw.harmonics}: wheel 0 force {lev.min():.1f} to {lev.max():.1f} "
                         f"dB re 1 N rms (maximum {sw.force_amplitude()[i, 0]:.4g} N peak at "
                         f"{sw.frequency_hz[i]:.1f} Hz)")
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting

        speeds = ", ".join(f"{sw.speed:g}" for sw in self.sweeps)
        (folder / "sweep.csv").write_text(csv_text(
            self.table(), title="force at the excitation frequency of harmonic roughnesses",
            source=f"fourail sweep at {speeds} m/s, K = {self.sweeps[0].harmonics}", notes=[FORCE_LEVEL_CONVENTION]))
        write_json(folder / "sweep.json", self.to_dict())
        wheels = self.sweeps[0].force.shape[1]
        title = (self.inputs.title if self.inputs else "") or None
        names = ["sweep.png"] if wheels == 1 else [f"sweep_wheel{l}.png" for l in range(wheels)]
        if wheels > 1 and wanted("sweep.png") and not wanted(names[0]):
            names = ["sweep.png"]  # out = FILE.png: the figure of wheel 0
        for l, name in enumerate(names):
            if wanted(name):
                plotting.save(plotting.plot_sweep(list(self.sweeps), wheel=l, title=title), folder / name)
