"""The band levels of a case (``fourail bands``): force levels and total effective roughness over realisations.

`BandLevels` holds the force bands (`fourail.results.band_forces`) and the effective roughness
(`fourail.results.band_roughness`) of every realisation, with their statistics.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..bands import FORCE_LEVEL_CONVENTION, band_label
from ..errors import warnings_json
from ..outputs import Inputs, Outputs, write_json
from .band_forces import (LEVEL_FLOOR_DB, ForceBands, ForceBandStatistics, force_band_statistics, force_bands,
                          force_lines)
from .band_roughness import (EffectiveRoughness, effective_roughness, equivalent_roughness_lines,
                             mean_effective_roughness, roughness_lines, shortest_roughness_wavelength)

__all__ = [
    "BandLevels",
    "ForceBands",
    "force_lines",
    "force_bands",
    "ForceBandStatistics",
    "force_band_statistics",
    "roughness_lines",
    "equivalent_roughness_lines",
    "EffectiveRoughness",
    "effective_roughness",
    "mean_effective_roughness",
]


@dataclass(frozen=True, eq=False)
class BandLevels(Outputs):
    """Force levels and total effective roughness of one wheel in 1/3-octave bands (`fourail.compute_bands`).

    Attributes
    ----------
    speed : float (running speed [m/s])
    wheel : int (wheel index, 0-based)
    position : float (its initial position [m])
    harmonics, period_bays : int (``K`` and ``N`` of the solutions)
    forces : tuple of ForceBands (the dynamic force in bands, one per realisation)
    statistics : ForceBandStatistics (their statistics over the realisations)
    effective_roughness : EffectiveRoughness
        The total effective roughness (actual part averaged in energy over the realisations).
    contact_filter : ContactFilter or None (the filter applied to the roughness)
    shortest_wavelength_m : float
        Shortest roughness wavelength solved for [m] (NaN: smooth rail), the cut-off marked in the figures.
    notes : tuple of WarningMessage
        Loss of contact in any realisation, the truncation check of the first.
    inputs : Inputs or None (the case)
    """

    speed: float
    wheel: int
    position: float
    harmonics: int
    period_bays: int
    forces: tuple
    statistics: ForceBandStatistics
    effective_roughness: EffectiveRoughness
    contact_filter: Any = None
    notes: tuple = ()
    inputs: Inputs | None = field(default=None, repr=False)
    shortest_wavelength_m: float = float("nan")

    FILES = {".json": "bands.json", ".csv": "force_bands.csv", ".png": "force_bands.png"}
    COMMAND = "bands"

    @property
    def realisations(self) -> int:
        """Number of roughness realisations."""
        return len(self.forces)

    @property
    def listed(self) -> ForceBands | ForceBandStatistics:
        """The force bands of the one realisation, or the statistics of several."""
        return self.forces[0] if self.realisations == 1 else self.statistics

    def warnings(self) -> list:
        """The warnings of the case and of its solutions."""
        inputs = [] if self.inputs is None else list(self.inputs.notes)
        return inputs + [n for n in self.notes if n not in inputs]

    def __repr__(self) -> str:
        return (f"BandLevels(wheel {self.wheel}, {self.speed:g} m/s, {self.realisations} realisation(s), "
                f"{len(self.listed.to_dict()['bands'])} force bands)")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (``fourail bands --json``): force bands, effective roughness, omitted bands, warnings."""
        filt = self.contact_filter
        eff = self.effective_roughness.to_dict()
        return {
            "title": "" if self.inputs is None else self.inputs.title,
            "speed_m_s": self.speed,
            "wheel": self.wheel,
            "position_m": self.position,
            "harmonics": self.harmonics,
            "period_bays": self.period_bays,
            "realisations": self.realisations,
            "contact_filter": None if filt is None else {
                "model": filt.model, "half_length_m": filt.half_length, "weighting": filt.weighting,
                "half_width_m": filt.half_width, "alpha": filt.alpha, "source": filt.source,
            },
            "force_level_convention": FORCE_LEVEL_CONVENTION,
            "force_bands": self.listed.to_dict()["bands"],
            "omitted_force_bands": self.listed.omitted_dicts(),
            "omitted_force_bands_note": self.listed.omitted_note(),
            "effective_roughness": eff["bands"],
            "omitted_effective_roughness_bands": eff["omitted_bands"],
            "warnings": warnings_json(self.warnings()),
        }

    def text(self) -> str:
        """The table ``fourail bands`` prints."""
        s = self.to_dict()
        filt = self.contact_filter
        lines = [s["title"]] if s["title"] else []
        lines.append(
            f"speed {s['speed_m_s']:g} m/s, wheel {s['wheel']} (a = {s['position_m']:g} m), K = {s['harmonics']}, "
            f"roughness period N = {s['period_bays']} bays, {s['realisations']} realisation"
            f"{'s' if s['realisations'] > 1 else ''}")
        lines.append(f"contact filter: {'none' if filt is None else f'{filt.model}, {filt.source}'}")
        lines += ["", "dynamic wheel/rail force, 1/3-octave band levels of the rms [dB re 1 N]"]
        many = s["realisations"] > 1
        head = f"{'band [Hz]':>10} {'mean' if many else 'level':>8}"
        lines.append(head + (f" {'s.d.':>6} {'min':>8} {'max':>8}" if many else ""))
        rows = [(b["nominal_hz"], b) for b in s["force_bands"]]
        rows += [(b["nominal_hz"], None) for b in s["omitted_force_bands"]]
        reasons = {b["nominal_hz"]: b for b in s["omitted_force_bands"]}
        for nominal, b in sorted(rows, key=lambda r: r[0]):
            if b is None:
                o = reasons[nominal]
                why = o["reason"] + (f", {o['level_db']:.1f} dB" if o["level_db"] is not None else "")
                lines.append(f"{nominal:>10g} {'-':>8}  ({why}: no level)")
                continue
            row = f"{nominal:>10g} {_fmt(b['mean_db'] if many else b['level_db'])}"
            if many:
                row += f" {_fmt(b['std_db'], 6)} {_fmt(b['min_db'])} {_fmt(b['max_db'])}"
            lines.append(row)
        if s["omitted_force_bands"]:
            lines.append(f"  (-: empty = no solved component in the band; below floor = more than "
                         f"{LEVEL_FLOOR_DB:g} dB below the largest band, numerical noise)")
        lines += ["", "total effective roughness = actual (+) equivalent to the moving axle load [dB re 1 um]",
                  f"{'band [cm]':>10} {'f [Hz]':>8} {'total':>8} {'actual':>8} {'equiv.':>8}"]
        rows = [(b["wavelength_m"], b) for b in s["effective_roughness"]]
        rows += [(b["wavelength_m"], None) for b in s["omitted_effective_roughness_bands"]]
        for lam, b in sorted(rows, key=lambda r: -r[0]):
            head = f"{band_label(lam):>10} {s['speed_m_s'] / lam:8.1f}"
            if b is None:
                lines.append(f"{head} {'-':>8}  (empty: no roughness line in the band)")
                continue
            lines.append(f"{head} {_fmt(b['level_db'])} {_fmt(b['actual_db'])} {_fmt(b['equivalent_db'])}")
        if s["warnings"]:
            n = len(s["warnings"])
            lines += ["", f"{n} warning{'s' if n > 1 else ''} (printed on standard error)"]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting

        title = (self.inputs.title if self.inputs else "") or None
        write_json(folder / "bands.json", self.to_dict())
        self.listed.to_csv(folder / "force_bands.csv")
        cut = self.shortest_wavelength_m
        if wanted("force_bands.png"):
            plotting.save(self.listed.plot(title=title, shortest_wavelength=cut), folder / "force_bands.png")
        self.effective_roughness.to_csv(folder / "effective_roughness.csv")
        if wanted("effective_roughness.png"):
            plotting.save(self.effective_roughness.plot(title=title, shortest_wavelength=cut),
                          folder / "effective_roughness.png")


def _fmt(v: float | None, width: int = 8) -> str:
    return f"{'-':>{width}}" if v is None else f"{v:{width}.2f}"


def band_levels(results: list, wheel: int = 0, *, complete: bool = True, contact_filter: Any = None,
                notes: tuple = (), inputs: Inputs | None = None) -> BandLevels:
    """The `BandLevels` of solved realisations (`fourail.solver.solve_realisations`).

    Parameters
    ----------
    results : list of InteractionResult (one per roughness realisation)
    wheel, complete : As `force_bands`.
    contact_filter : ContactFilter, optional
        The filter the roughness went through (reported).
    notes : tuple of WarningMessage (the warnings of the solutions)
    inputs : Inputs, optional (the case)

    Returns
    -------
    BandLevels
    """
    force = tuple(force_bands(r, wheel, complete=complete) for r in results)
    # realisations of one spectrum share their band levels (only the phases are random), so the
    # actual roughness is averaged in energy for generality
    effs = [effective_roughness(r, wheel, complete=complete) for r in results]
    first = results[0]
    return BandLevels(speed=first.speed, wheel=wheel, position=first.wheels[wheel].position,
                      harmonics=first.harmonics, period_bays=first.period_bays, forces=force,
                      statistics=force_band_statistics(list(force)),
                      effective_roughness=effs[0] if len(effs) == 1 else mean_effective_roughness(effs),
                      contact_filter=contact_filter, notes=tuple(notes), inputs=inputs,
                      shortest_wavelength_m=_shortest(shortest_roughness_wavelength(r) for r in results))


def _shortest(values: Any) -> float:
    """The smallest finite value (NaN when there is none)."""
    finite = [float(v) for v in values if np.isfinite(v)]
    return min(finite) if finite else float("nan")
