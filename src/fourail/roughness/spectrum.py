"""Roughness spectra in 1/3-octave wavelength bands: the spectrum object, presets, profile analysis.

Wavelengths [m] are listed long to short (EN 15610 practice); band levels are in dB re 1 um,
``10 log10(z_rms^2 / z0^2)``, ``z0 = 1e-6`` m, with ``z_rms^2`` the band's mean square (a harmonic of
amplitude 10 um: 50 um^2, 17 dB). Bands are the IEC 61260-1 base-10 series on wavelength (`fourail.bands`;
band ``n`` is centred on ``10^(n/10)`` m and holds ``short < lambda <= long``). A profile of period ``P``
has lines ``m`` of wavelength ``P/m``, mean square ``2 |Z_m|^2``, ``Z_m = (1/n) sum_i z_i exp(-2 pi i m i/n)``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..bands import (
    HALF_BAND,
    REFERENCE_ROUGHNESS,
    SNAP_RTOL,
    band_edges,
    band_label,
    band_name,
    check_wavelengths,
    level_db,
)
from ..errors import InputError
from ..validation import check_finite_array, check_positive
from ._lines import check_samples, line_bands, line_mean_squares
from ._spectrum_text import parse_spectrum_text

__all__ = [
    "REFERENCE_ROUGHNESS",
    "RoughnessSpectrum",
    "energy_sum",
    "load_spectrum_preset",
    "available_spectrum_presets",
    "analyse_profile",
]


@dataclass(frozen=True)
class RoughnessSpectrum:
    """A roughness spectrum: levels in 1/3-octave wavelength bands.

    Parameters
    ----------
    wavelength_m : tuple of float
        Band centre wavelengths [m], > 0, strictly decreasing (long to short).
    level_db : tuple of float
        Band levels [dB re 1 um].
    source, name : str
        Where the numbers come from (free text, kept in full in the outputs), and a short one-line
        name, the legend label in plots (e.g. ``"ISO 3095:2013 limit"``; default: the start of `source`).
    """

    wavelength_m: tuple
    level_db: tuple
    source: str = ""
    name: str = ""

    def __post_init__(self) -> None:
        lam = np.atleast_1d(check_finite_array("spectrum.wavelength_m", self.wavelength_m))
        lev = np.atleast_1d(check_finite_array("spectrum.level_db", self.level_db))
        if lam.ndim != 1 or lam.size < 1 or lev.shape != lam.shape:
            raise InputError(
                "spectrum: wavelength_m and level_db must be 1-D sequences of equal length >= 1, "
                f"got {lam.size} wavelengths and {lev.size} levels"
            )
        if np.any(lam <= 0):
            raise InputError("spectrum.wavelength_m must be > 0 m")
        if np.any(np.diff(lam) >= 0):
            raise InputError("spectrum.wavelength_m must be strictly decreasing (long to short)")
        if not isinstance(self.source, str):
            raise InputError(f"spectrum.source must be a string, got {self.source!r}")
        if not isinstance(self.name, str) or "\n" in self.name:
            raise InputError(f"spectrum.name must be a one-line string, got {self.name!r}")
        object.__setattr__(self, "wavelength_m", tuple(float(v) for v in lam))
        object.__setattr__(self, "level_db", tuple(float(v) for v in lev))

    # -- derived quantities --------------------------------------------------

    def __len__(self) -> int:
        return len(self.wavelength_m)

    @property
    def mean_square(self) -> np.ndarray:
        """Mean-square roughness of each band [m^2]."""
        return REFERENCE_ROUGHNESS**2 * 10.0 ** (np.asarray(self.level_db) / 10.0)

    def total_mean_square(self) -> float:
        """Mean-square roughness summed over the bands [m^2]."""
        return float(self.mean_square.sum())

    def total_level_db(self) -> float:
        """Overall level of all bands [dB re 1 um] (energy sum)."""
        return level_db(self.total_mean_square(), REFERENCE_ROUGHNESS)

    def frequency(self, speed: float) -> np.ndarray:
        """Band centre frequencies ``f = c / lambda`` [Hz], one per band.

        Parameters
        ----------
        speed : float
            Running speed ``c`` [m/s], > 0.

        Returns
        -------
        ndarray
        """
        c = check_positive("speed", speed, "m/s")
        return c / np.asarray(self.wavelength_m)

    def labels(self, unit: str = "cm") -> list[str]:
        """Nominal band labels (see `fourail.bands.band_label`), long to short; other centres print as ``%g``.

        Parameters
        ----------
        unit : {"m", "cm", "mm"}
            Unit of the labels.

        Returns
        -------
        list of str
        """
        scales = {"m": 1.0, "cm": 100.0, "mm": 1000.0}
        if unit not in scales:
            raise InputError(f"unit must be one of 'm', 'cm', 'mm', got {unit!r}")
        scale = scales[unit]
        out = []
        for lam in self.wavelength_m:
            try:
                out.append(band_label(lam, unit))
            except InputError:
                out.append(f"{lam * scale:g}")
        return out

    def to_dict(self) -> dict[str, Any]:
        """The spectrum as JSON-ready values.

        Returns
        -------
        dict
            ``{"bands": [{"wavelength_m": ..., "level_db": ...}, ...], "source": ...}``, long to short, and
            ``"name"`` when the spectrum has one.
        """
        out = {
            "bands": [{"wavelength_m": w, "level_db": v} for w, v in zip(self.wavelength_m, self.level_db)],
            "source": self.source,
        }
        return out | ({"name": self.name} if self.name else {})

    # -- operations ------------------------------------------------------------

    def energy_add(self, other: "RoughnessSpectrum", source: str | None = None) -> "RoughnessSpectrum":
        """Energy sum with ``other`` on their common bands (see `energy_sum`).

        Parameters
        ----------
        other : RoughnessSpectrum
            The spectrum to add (e.g. the wheel roughness to the rail's).
        source : As `energy_sum`.

        Returns
        -------
        RoughnessSpectrum
        """
        return energy_sum(self, other, source=source)

    def interpolate(self, wavelength_m: ArrayLike | None = None) -> "RoughnessSpectrum":
        """Levels at other wavelengths, linear in dB against ``log10(lambda)`` (no energy redistribution).

        Parameters
        ----------
        wavelength_m : array_like, optional
            Target wavelengths [m] within the spectrum's range (no extrapolation); default the exact
            base-10 band centres within it.

        Returns
        -------
        RoughnessSpectrum
            Sorted long to short.
        """
        lam = np.asarray(self.wavelength_m)
        if wavelength_m is None:
            n_hi = math.floor(10.0 * math.log10(lam[0]) + 1e-9)
            n_lo = math.ceil(10.0 * math.log10(lam[-1]) - 1e-9)
            target = 10.0 ** (np.arange(n_hi, n_lo - 1, -1) / 10.0)
            if target.size == 0:
                raise InputError("spectrum spans no exact band centre; give wavelength_m")
        else:
            target = np.sort(np.atleast_1d(check_wavelengths("wavelength_m", wavelength_m)))[::-1]
        tol = 1e-9
        if target[0] > lam[0] * (1 + tol) or target[-1] < lam[-1] * (1 - tol):
            raise InputError(
                f"wavelength_m must lie within the spectrum's range {lam[-1]:g} ... {lam[0]:g} m"
            )
        if lam.size == 1:
            levels = np.full(target.shape, self.level_db[0])
        else:
            # np.interp needs increasing abscissae: use -log10(lambda).
            levels = np.interp(-np.log10(target), -np.log10(lam), np.asarray(self.level_db))
        return RoughnessSpectrum(tuple(target), tuple(levels), self.source, self.name)

    # -- export and plot -------------------------------------------------------

    def __repr__(self) -> str:
        first = self.source.splitlines()[0] if self.source else ""
        src = f", source={(first[:40] + '...') if len(first) > 43 else first!r}" if first else ""
        if self.name:
            src = f", {self.name!r}"
        return (f"RoughnessSpectrum({len(self)} bands, {self.wavelength_m[0]:g} .. {self.wavelength_m[-1]:g} m, "
                f"total {self.total_level_db():.1f} dB re 1 um{src})")

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the spectrum as CSV ``wavelength_m,level_db``, with the header of `fourail.export.write_csv`.

        Long to short, at full precision: `from_csv` reads the file back exactly.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        from ..export import Column, write_csv

        lines = self.source.splitlines()
        columns = [
            Column("wavelength_m", self.wavelength_m, "m", "band centre wavelength, long to short"),
            Column("level_db", self.level_db, "dB re 1 um", "band level 10 log10(z_rms^2 / (1 um)^2)"),
        ]
        notes = [f"source: {ln}" for ln in lines[1:]] + ([f"name: {self.name}"] if self.name else [])
        return write_csv(path, columns, title="roughness spectrum in 1/3-octave wavelength bands",
                         source=lines[0] if lines else "", notes=notes)

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Plot the band levels against wavelength (see `fourail.plotting.roughness.plot_spectrum`).

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Axes to draw on (default: a new figure).
        **kwargs
            Passed to `plot_spectrum` (``speed`` [m/s] adds a frequency axis, ``title`` names the case; the rest
            goes to ``ax.plot``).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from ..plotting.roughness import plot_spectrum

        return plot_spectrum(self, ax=ax, **kwargs)

    @classmethod
    def from_csv(cls, path: str | os.PathLike, source: str | None = None) -> "RoughnessSpectrum":
        """Read a CSV with header ``wavelength_m,level_db``; rows in any order are sorted long to short.

        Parameters
        ----------
        path : path-like
            The file; ``#`` lines are comments, ``# source: ...`` lines give the source.
        source : str, optional
            Source text of the result, replacing the file's ``# source:`` lines.

        Returns
        -------
        RoughnessSpectrum
        """
        from ..export import read_text

        return cls._from_text(read_text(path, "spectrum file"), os.fspath(path), source)

    @classmethod
    def _from_text(cls, text: str, name: str, source: str | None) -> "RoughnessSpectrum":
        lam, lev, comments, names = parse_spectrum_text(text, name)
        order = np.argsort(lam)[::-1]
        src = source if source is not None else "\n".join(comments)
        return cls(tuple(np.asarray(lam)[order]), tuple(np.asarray(lev)[order]), src, names[0] if names else "")


def energy_sum(*spectra: RoughnessSpectrum, source: str | None = None) -> RoughnessSpectrum:
    """Energy sum of spectra band by band, ``10 log10(sum 10^(L_i/10))`` [dB] (e.g. wheel + rail roughness).

    The result holds the bands common to all: centres within 3 % (1/3-octave centres are 26 % apart).

    Parameters
    ----------
    *spectra : RoughnessSpectrum
        The spectra to add, at least one.
    source : str, optional
        Source text of the result (default: the sources joined by ``+``).

    Returns
    -------
    RoughnessSpectrum
    """
    if not spectra:
        raise InputError("energy_sum needs at least one spectrum")
    for s in spectra:
        if not isinstance(s, RoughnessSpectrum):
            raise InputError(f"energy_sum takes RoughnessSpectrum objects, got {type(s).__name__}")
    lam = np.asarray(spectra[0].wavelength_m)
    energy = 10.0 ** (np.asarray(spectra[0].level_db) / 10.0)
    keep = np.ones(lam.size, dtype=bool)
    for s in spectra[1:]:
        other = np.asarray(s.wavelength_m)
        rel = np.abs(lam[:, None] / other[None, :] - 1.0)
        j = np.argmin(rel, axis=1)
        match = rel[np.arange(lam.size), j] <= SNAP_RTOL
        keep &= match
        energy = energy + np.where(match, 10.0 ** (np.asarray(s.level_db)[j] / 10.0), 0.0)
    if not keep.any():
        raise InputError("the spectra have no band in common")
    src = source if source is not None else " + ".join(s.source or "unnamed" for s in spectra)
    name = " + ".join(s.name for s in spectra) if all(s.name for s in spectra) else ""
    return RoughnessSpectrum(tuple(lam[keep]), tuple(level_db(energy[keep], 1.0)), src, name)


_PRESET_PREFIX = "roughness_"


def available_spectrum_presets() -> list[str]:
    """Names of the shipped roughness spectra (``data/roughness_<name>.csv``)."""
    folder = resources.files("fourail") / "data"
    if not folder.is_dir():
        return []
    return sorted(
        p.name[len(_PRESET_PREFIX) : -4]
        for p in folder.iterdir()
        if p.name.startswith(_PRESET_PREFIX) and p.name.endswith(".csv")
    )


@lru_cache(maxsize=None)
def load_spectrum_preset(name: str) -> RoughnessSpectrum:
    """A shipped reference spectrum, e.g. ``"iso3095"`` (the ISO 3095:2013 limit curve).

    Parameters
    ----------
    name : str
        One of `available_spectrum_presets`.

    Returns
    -------
    RoughnessSpectrum
    """
    names = available_spectrum_presets()
    if name not in names:
        raise InputError(f"unknown roughness preset {name!r}; available: {', '.join(names)}")
    path = resources.files("fourail") / "data" / f"{_PRESET_PREFIX}{name}.csv"
    return RoughnessSpectrum._from_text(path.read_text(encoding="utf-8"), f"preset {name}", None)


def analyse_profile(
    x: ArrayLike,
    z: ArrayLike,
    period_length: float,
    *,
    band_wavelengths: ArrayLike | None = None,
    source: str = "",
) -> RoughnessSpectrum:
    """1/3-octave band levels ``10 log10(sum_m 2|Z_m|^2 / z0^2)`` [dB re 1 um] of a sampled periodic profile.

    Parameters
    ----------
    x, z : array_like
        Positions [m], evenly spaced by ``period_length / n``, and roughness [m] over one period.
    period_length : float
        Period ``P`` [m] of the profile.
    band_wavelengths : array_like, optional
        Band centres [m] to report; each must hold a line ``P/m`` and lie above the Nyquist wavelength
        ``2 P / n``. Default: every such base-10 band, omitting those below ``1e-20`` of the profile's
        mean square (rounding noise).
    source : str
        Source text of the result.

    Returns
    -------
    RoughnessSpectrum
    """
    xx = check_finite_array("x", x)
    zz = check_finite_array("z", z)
    p = check_positive("period_length", period_length, "m")
    check_samples(xx, zz, p)
    n = zz.size
    ms = line_mean_squares(zz)
    n_lines = n // 2 - (1 if n % 2 == 0 else 0)
    nyquist = p / (n / 2.0)
    if band_wavelengths is None:
        n_hi = math.floor(10.0 * math.log10(p * HALF_BAND) + 1e-9)
        n_lo = math.ceil(10.0 * math.log10(nyquist * HALF_BAND) - 1e-9)
        centres = 10.0 ** (np.arange(n_hi, n_lo - 1, -1) / 10.0)
        explicit = False
    else:
        centres = np.sort(np.atleast_1d(check_wavelengths("band_wavelengths", band_wavelengths)))[::-1]
        explicit = True
    if centres.size == 0:
        raise InputError(f"the profile (P = {p:g} m, {n} samples) resolves no complete 1/3-octave band")
    short, long_ = band_edges(centres)
    short, long_ = np.atleast_1d(short), np.atleast_1d(long_)
    lines = line_bands(p, short, long_, n_lines)
    total = float(ms[1:].sum())
    keep_w, keep_l = [], []
    for c, lo, m in zip(centres, short, lines):
        if m.size == 0:
            if explicit:
                raise InputError(f"the {band_name(c)} band holds no line P/m of the period P = {p:g} m")
            continue
        if explicit and lo < nyquist * (1 - 1e-12):
            raise InputError(f"the {band_name(c)} band reaches beyond the Nyquist wavelength {nyquist:g} m")
        e = float(ms[m].sum())
        if not explicit and e <= 1e-20 * total:
            continue
        if e <= 0.0:
            raise InputError(f"the {band_name(c)} band carries no energy (level -inf dB)")
        keep_w.append(float(c))
        keep_l.append(level_db(e, REFERENCE_ROUGHNESS))
    if not keep_w:
        raise InputError("the profile carries no energy in any complete band")
    return RoughnessSpectrum(tuple(keep_w), tuple(keep_l), source)

