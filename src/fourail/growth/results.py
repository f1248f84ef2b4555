"""Result containers of the growth computations: rates (linearised) and evolution (nonlinear)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..bands import REFERENCE_FORCE, level_db
from ..errors import warnings_json
from ..export import Column, jsonable, write_csv
from ..outputs import Inputs, Outputs, write_json

__all__ = ["GrowthRates", "GrowthEvolution"]

_RATE_NOTE = ("rate: 20 log10 of the amplitude growth per 10^6 axle passes (positive: grows); "
              "roughness positive upwards, wear z <- z - h")


@dataclass(frozen=True, eq=False)
class GrowthRates(Outputs):
    """Growth (positive) or decay rate of every roughness pattern of the period, from the linearised wear map.

    Attributes
    ----------
    wavelength_m, frequency_hz : numpy.ndarray
        Wavelength [m] of each pattern's largest line and its frequency [Hz] at `speed` (ascending wavenumber).
    rate_db_per_million_passes : numpy.ndarray
        ``20 log10(e) Re(lambda) 10^6 / A`` [dB per 10^6 axle passes].
    eigenvalues : numpy.ndarray
        Complex ``lambda`` [1 per traffic cycle].
    block, order : numpy.ndarray
        Block ``n`` and order ``k`` of the largest line (wavenumber ``(k + n/N) 2 pi/L``).
    moving_roughness : dict
        ``"sleeper"``, ``"midspan"``: moving-roughness rates at the same wavenumbers [dB per 10^6 wheel passes].
    speed, sleeper_spacing : float
        Speed [m/s] of the frequencies (the first traffic entry) and ``L`` [m].
    period_bays, harmonics : int
        ``N`` and ``K``.
    smooth_rail_wavelength_m, smooth_rail_depth_m_per_million : numpy.ndarray
        The sleeper-periodic pattern a smooth rail wears into: wavelengths ``L/k`` [m] and single-sided depth
        amplitudes [m per 10^6 axle passes].
    mean_wear_mm_per_million_passes, axles_per_cycle : float
        Uniform wear [mm per 10^6 axle passes], and axle passes of one traffic cycle.
    linearisation : str
        ``"smooth"`` or ``"static"``.
    eigenvectors : tuple
        ``(n, orders, vector)`` per pattern when asked for.
    fastest_pattern : tuple
        ``(wavelength [m], signed wavenumber [rad/m], relative amplitude)`` of the largest lines of the
        fastest-growing pattern (the moving axle load mixes a wavelength with its sleeper sidebands).
    timing_s : dict
        Wall-clock seconds (``rates``, ``solves``, ``factorise``).
    inputs : Inputs or None
        The case (`fourail.compute_growth_rates`).
    traffic : tuple of Traffic
        The traffic of one cycle (named in the figures).
    """

    wavelength_m: np.ndarray
    frequency_hz: np.ndarray
    rate_db_per_million_passes: np.ndarray
    eigenvalues: np.ndarray
    block: np.ndarray
    order: np.ndarray
    moving_roughness: dict
    speed: float
    period_bays: int
    sleeper_spacing: float
    harmonics: int
    smooth_rail_wavelength_m: np.ndarray
    smooth_rail_depth_m_per_million: np.ndarray
    mean_wear_mm_per_million_passes: float
    axles_per_cycle: float = 1.0
    linearisation: str = "smooth"
    eigenvectors: tuple = ()
    fastest_pattern: tuple = ()
    timing_s: dict = field(default_factory=dict)
    inputs: Inputs | None = field(default=None, repr=False)
    traffic: tuple = field(default=(), repr=False)

    FILES = {".json": "growth.json", ".csv": "growth_rates.csv", ".png": "growth_rates.png"}
    COMMAND = "growth"

    def warnings(self) -> list:
        """None of their own (the case's are listed with their files)."""
        return []

    def text(self) -> str:
        """The summary ``fourail growth --rates`` prints."""
        f = self.fastest()
        return "\n".join([
            repr(self),
            f"fastest growth: {f['rate_db_per_million_passes']:.3g} dB per 10^6 axle passes at "
            f"{f['wavelength_m'] * 1e3:.4g} mm ({f['frequency_hz']:.4g} Hz at {self.speed:g} m/s)",
            f"mean wear: {self.mean_wear_mm_per_million_passes:.4g} mm per 10^6 axle passes"])

    def document_dict(self) -> dict[str, Any]:
        """``growth.json`` of the rates alone: the case's ``title``, `to_dict` and ``warnings``."""
        return {"title": "" if self.inputs is None else self.inputs.title, **self.to_dict(),
                "warnings": warnings_json(self.warnings())}

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        self.to_csv(folder / "growth_rates.csv")
        if wanted("growth_rates.png"):
            from .. import plotting

            plotting.save(self.plot(), folder / "growth_rates.png")
        write_json(folder / "growth.json", self.document_dict())

    def fastest(self, shortest: float = 0.0) -> dict[str, float]:
        """The fastest-growing pattern with a wavelength >= ``shortest`` [m].

        Parameters
        ----------
        shortest : float
            Shortest wavelength considered [m].

        Returns
        -------
        dict
            ``wavelength_m``, ``frequency_hz``, ``rate_db_per_million_passes``, ``block``, ``order``.
        """
        ok = np.nonzero(self.wavelength_m >= shortest)[0]
        i = ok[np.argmax(self.rate_db_per_million_passes[ok])]
        return {"wavelength_m": float(self.wavelength_m[i]), "frequency_hz": float(self.frequency_hz[i]),
                "rate_db_per_million_passes": float(self.rate_db_per_million_passes[i]),
                "block": int(self.block[i]), "order": int(self.order[i])}

    def __repr__(self) -> str:
        f = self.fastest()
        return (f"GrowthRates({self.wavelength_m.size} patterns, N = {self.period_bays}, fastest "
                f"{f['rate_db_per_million_passes']:.3g} dB/1e6 passes at {f['wavelength_m'] * 1e3:.4g} mm "
                f"({f['frequency_hz']:.4g} Hz at {self.speed:g} m/s))")

    def rows(self) -> list[dict[str, float]]:
        """One dict per pattern, with the keys of `fastest`.

        Returns
        -------
        list of dict
        """
        return [{"wavelength_m": float(w), "frequency_hz": float(f), "rate_db_per_million_passes": float(r),
                 "block": int(n), "order": int(k)}
                for w, f, r, n, k in zip(self.wavelength_m, self.frequency_hz, self.rate_db_per_million_passes,
                                         self.block, self.order)]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``growth_rates``, ``fastest``, ``moving_roughness``, ``mean_wear_mm_per_million_passes``, ...

        Returns
        -------
        dict
        """
        return jsonable({
            "growth_rates": self.rows(), "fastest": self.fastest(), "speed_m_s": self.speed,
            "period_bays": self.period_bays, "harmonics": self.harmonics, "linearisation": self.linearisation,
            "moving_roughness": {k: [float(v) for v in r] for k, r in self.moving_roughness.items()},
            "smooth_rail_pattern": [{"wavelength_m": float(w), "depth_m_per_million_passes": float(d)}
                                    for w, d in zip(self.smooth_rail_wavelength_m,
                                                    self.smooth_rail_depth_m_per_million)],
            "fastest_pattern": [{"wavelength_m": w, "wavenumber_rad_per_m": k, "relative_amplitude": a}
                                for w, k, a in self.fastest_pattern],
            "mean_wear_mm_per_million_passes": self.mean_wear_mm_per_million_passes,
            "timing_s": dict(self.timing_s),
        })

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the rates (and the moving-roughness rates) with the self-describing header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        cols = [
            Column("wavelength_m", [float(v) for v in self.wavelength_m], "m", "wavelength of the largest line"),
            Column("frequency_hz", [float(v) for v in self.frequency_hz], "Hz", f"c/wavelength at {self.speed:g} m/s"),
            Column("rate_db_per_million_passes", [float(v) for v in self.rate_db_per_million_passes],
                   "dB/1e6 axle passes", "moving wheels, linearised wear map"),
            Column("block_n", [int(v) for v in self.block], "-", "block n (sigma = n/N)"),
            Column("order_k", [int(v) for v in self.order], "-", "order k"),
        ]
        for key, r in self.moving_roughness.items():
            cols.append(Column(f"moving_roughness_{key}_db_per_million", [float(v) for v in r],
                               "dB/1e6 wheel passes", f"classical moving roughness, wheel at {key}"))
        return write_csv(path, cols, title="roughness growth rates", notes=(_RATE_NOTE,))

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Rate against wavelength with `fourail.plotting.plot_growth_rates`.

        Parameters
        ----------
        ax, **kwargs : As `fourail.plotting.plot_growth_rates` (``title``, default the case's title; ``label``).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from ..plotting.growth import plot_growth_rates

        if "title" not in kwargs and "label" not in kwargs and self.inputs is not None and self.inputs.title:
            kwargs["title"] = self.inputs.title
        return plot_growth_rates(self, ax=ax, **kwargs)


@dataclass(frozen=True, eq=False)
class GrowthEvolution(Outputs):
    """Roughness after given numbers of traffic cycles, by the full wear law pass group by pass group.

    Attributes
    ----------
    cycles, axle_passes : tuple of float
        Traffic cycles and axle passes done at each output (the first is 0).
    coefficients : tuple of numpy.ndarray
        Roughness coefficients ``Z[n, k + K]`` [m] at each output.
    spectra : tuple of RoughnessSpectrum
        1/3-octave levels [dB re 1 um] at each output (None where the profile is smooth).
    force_range : tuple of numpy.ndarray
        ``(min, max)`` of ``N/W`` over the wheels at each output, then the largest rms of ``N - W`` [N].
    mean_wear_m : tuple of float
        Uniform depth removed [m] at each output.
    period_length : float
        ``N L`` [m].
    updates : int
        Pass groups of the whole run.
    warnings_list : tuple of WarningMessage
        Loss of contact, roughness beyond the linear contact range.
    timing_s : dict
        Wall-clock seconds (``total``, ``solves``, ``wear``).
    positions : numpy.ndarray
        Sample points ``x`` [m] of one period (sleepers at ``x = jL``).
    profiles : tuple of numpy.ndarray
        Roughness [m], positive upwards, at `positions` at each output.
    rates, inputs : GrowthRates or None, Inputs or None
        The growth rates of the same model (`fourail.evolve_roughness`), and the case.
    traffic : tuple of Traffic
        The traffic of one cycle (named in the figures).
    """

    FILES = {".json": "growth.json", ".csv": "growth_rates.csv", ".png": "growth_rates.png"}
    COMMAND = "growth"

    cycles: tuple
    axle_passes: tuple
    coefficients: tuple
    spectra: tuple
    force_range: tuple
    mean_wear_m: tuple
    period_length: float
    updates: int
    warnings_list: tuple = ()
    timing_s: dict = field(default_factory=dict)
    positions: np.ndarray = field(default_factory=lambda: np.zeros(0))
    profiles: tuple = ()
    rates: GrowthRates | None = None
    inputs: Inputs | None = field(default=None, repr=False)
    traffic: tuple = field(default=(), repr=False)

    def document_dict(self) -> dict[str, Any]:
        """``growth.json``: the case's ``title``, the rates (`GrowthRates.to_dict`) and the evolution."""
        d = self.to_dict()
        rates = {} if self.rates is None else self.rates.to_dict()
        timing = {**rates.get("timing_s", {}), "evolution": d["timing_s"]}
        return {"title": "" if self.inputs is None else self.inputs.title, **rates, "evolution": d["evolution"],
                "mean_wear_mm_per_million_passes": d["mean_wear_mm_per_million_passes"], "warnings": d["warnings"],
                "timing_s": timing}

    def text(self) -> str:
        """The summary ``fourail growth`` prints: the rates, then the evolution and its warnings."""
        lines = [] if self.rates is None else [self.rates.text()]
        lines.append(repr(self))
        lines += [f"warning: {w}" for w in self.warnings()]
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        from .. import plotting

        if self.rates is not None:
            self.rates._write_files(folder, wanted)
        self.to_csv(folder / "growth_spectra.csv")
        self.profiles_to_csv(folder / "growth_profiles.csv")
        if wanted("growth_spectra.png"):
            plotting.save(self.plot(), folder / "growth_spectra.png")
        write_json(folder / "growth.json", self.document_dict())

    def __repr__(self) -> str:
        return (f"GrowthEvolution({len(self.cycles)} outputs up to {self.axle_passes[-1]:.3g} axle passes, "
                f"{self.updates} updates, {len(self.warnings_list)} warning(s))")

    def warnings(self) -> list[str]:
        """The warnings noted during the evolution.

        Returns
        -------
        list of WarningMessage
        """
        return list(self.warnings_list)

    @property
    def mean_wear_mm_per_million_passes(self) -> float:
        """Uniform wear rate over the run [mm per 10^6 axle passes] (NaN for a run of no passes)."""
        p = self.axle_passes[-1]
        return float(self.mean_wear_m[-1] / p * 1e9) if p > 0 else float("nan")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``evolution`` (passes, bands, force range, dynamic force level [dB re 1 N]), mean wear, timing, warnings.

        Returns
        -------
        dict
        """
        ev = []
        for c, p, s, fr in zip(self.cycles, self.axle_passes, self.spectra, self.force_range):
            bands = [] if s is None else [{"wavelength_m": float(w), "level_db": float(v)}
                                          for w, v in zip(s.wavelength_m, s.level_db)]
            ev.append({"cycles": float(c), "passes": float(p), "bands": bands,
                       "force_min_over_static": float(fr[0]), "force_max_over_static": float(fr[1]),
                       "dynamic_force_level_db": float(level_db(fr[2] ** 2, REFERENCE_FORCE)) if fr[2] > 0 else None})
        return jsonable({"evolution": ev, "mean_wear_mm_per_million_passes": self.mean_wear_mm_per_million_passes,
                         "updates": self.updates, "timing_s": dict(self.timing_s),
                         "warnings": warnings_json(self.warnings_list)})

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the band levels after each output (one column per output) with the self-describing header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        bands = sorted({float(w) for s in self.spectra if s is not None for w in s.wavelength_m}, reverse=True)
        cols = [Column("wavelength_m", bands, "m", "1/3-octave band centre")]
        for p, s in zip(self.axle_passes, self.spectra):
            lev = {} if s is None else dict(zip((float(w) for w in s.wavelength_m), s.level_db))
            cols.append(Column(f"level_db_after_{p:.6g}_passes", [float(lev.get(b, float("nan"))) for b in bands],
                               "dB re 1 um", f"roughness level after {p:.6g} axle passes"))
        return write_csv(path, cols, title="roughness spectra during growth",
                         notes=("levels 20 log10(z_rms / 1 um) per band; NaN: no line in the band",))

    def profiles_to_csv(self, path: str | os.PathLike, every: int = 1) -> Path:
        """Write the roughness profile at each output (one column per output) with the self-describing header.

        Parameters
        ----------
        path : path-like
        every : int
            Keep every ``every``-th sample point (>= 1).

        Returns
        -------
        Path
        """
        step = max(1, int(every))
        cols = [Column("x_m", [float(v) for v in self.positions[::step]], "m", "position along the rail")]
        for p, z in zip(self.axle_passes, self.profiles):
            cols.append(Column(f"z_m_after_{p:.6g}_passes", [float(v) for v in z[::step]], "m",
                               f"roughness after {p:.6g} axle passes (positive upwards, mean wear removed)"))
        return write_csv(path, cols, title="roughness profiles during growth",
                         notes=("sleepers at x = jL, x = 0 on a sleeper",))

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Spectra after each output with `fourail.plotting.plot_growth_spectra`.

        Parameters
        ----------
        ax, **kwargs : As `fourail.plotting.plot_growth_spectra` (``title``, default the case's title; ``label``).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from ..plotting.growth import plot_growth_spectra

        if "title" not in kwargs and "label" not in kwargs and self.inputs is not None and self.inputs.title:
            kwargs["title"] = self.inputs.title
        return plot_growth_spectra(self, ax=ax, **kwargs)
