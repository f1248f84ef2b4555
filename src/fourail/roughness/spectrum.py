"""Roughness spectra in 1/3-octave wavelength bands and random periodic profiles.

Conventions
-----------
* Wavelengths ``lambda`` in m, listed from long to short (EN 15610 practice).
* Band levels in dB re 1 um: ``L = 10 log10(z_rms^2 / z0^2)``, ``z0 = 1e-6`` m,
  where ``z_rms^2`` is the mean-square roughness carried by the band (a
  harmonic of amplitude 10 um has ``z_rms^2 = 50 um^2`` and ``L = 17`` dB).
* Bands follow the IEC 61260-1 base-10 series applied to wavelength: band
  ``n`` has the exact centre ``lambda_n = 10^(n/10)`` m and the edges
  ``lambda_n 10^(-1/20)`` (short) and ``lambda_n 10^(+1/20)`` (long); its
  nominal label is the R10 preferred number (40 cm is band ``n = -4``,
  0.315 cm is ``n = -25``). A wavelength ``lambda`` belongs to the band whose
  edges satisfy ``short < lambda <= long``.
* A profile periodic over ``P = N L`` is made of lines ``m = 1, 2, ...`` of
  wavelength ``P/m``; the mean square of line ``m`` is ``2 |Z_m|^2`` with
  ``Z_m`` the complex Fourier coefficient ``(1/n) sum_i z_i exp(-2 pi i m i/n)``.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any, Iterable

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
)
from ..validation import InputError, check_finite_array, check_positive

__all__ = [
    "REFERENCE_ROUGHNESS",
    "RoughnessSpectrum",
    "energy_sum",
    "load_spectrum_preset",
    "available_spectrum_presets",
    "realise_profile",
    "analyse_profile",
    "read_profile_csv",
    "write_profile_csv",
    "plot_spectrum",
]


# ---------------------------------------------------------------------------
# Spectrum object
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class RoughnessSpectrum:
    """A roughness spectrum: levels in 1/3-octave wavelength bands.

    Attributes
    ----------
    wavelength_m : tuple of float
        Band centre wavelengths [m], > 0, strictly decreasing (long to short).
    level_db : tuple of float
        Band levels [dB re 1 um], ``10 log10(z_rms^2 / (1 um)^2)``.
    source : str
        Where the numbers come from (free text).
    """

    wavelength_m: tuple
    level_db: tuple
    source: str = ""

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
        return float(10.0 * np.log10(self.total_mean_square() / REFERENCE_ROUGHNESS**2))

    def frequency(self, speed: float) -> np.ndarray:
        """Band centre frequencies ``f = c / lambda`` [Hz] at running speed ``c`` [m/s]."""
        c = check_positive("speed", speed, "m/s")
        return c / np.asarray(self.wavelength_m)

    def labels(self, unit: str = "cm") -> list[str]:
        """Nominal band labels (see `band_label`); non-standard centres print as ``%g``."""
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
        """``{"bands": [{"wavelength_m": ..., "level_db": ...}, ...], "source": ...}``."""
        return {
            "bands": [{"wavelength_m": w, "level_db": v} for w, v in zip(self.wavelength_m, self.level_db)],
            "source": self.source,
        }

    # -- operations ------------------------------------------------------------

    def energy_add(self, other: "RoughnessSpectrum", source: str | None = None) -> "RoughnessSpectrum":
        """Energy sum with ``other`` on their common bands (see `energy_sum`)."""
        return energy_sum(self, other, source=source)

    def interpolate(self, wavelength_m: ArrayLike | None = None) -> "RoughnessSpectrum":
        """Levels at other wavelengths, linear in dB against ``log10(lambda)``.

        Parameters
        ----------
        wavelength_m : array_like, optional
            Target wavelengths [m], within the range of the spectrum (no
            extrapolation). Default: the exact base-10 band centres within it.

        Returns
        -------
        RoughnessSpectrum
            Levels at the targets, sorted long to short. This interpolates a
            level density (dB per band); it does not redistribute energy
            between bands of different widths.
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
        return RoughnessSpectrum(tuple(target), tuple(levels), self.source)

    # -- CSV -------------------------------------------------------------------

    def to_csv(self, path: str | os.PathLike | None = None) -> str:
        """Write ``wavelength_m,level_db`` (long to short, full precision).

        The source, if any, is written first as a comment ``# source: ...``.
        Returns the text; writes it to ``path`` if given.
        """
        buf = io.StringIO()
        if self.source:
            for line in self.source.splitlines():
                buf.write(f"# source: {line}\n")
        buf.write("wavelength_m,level_db\n")
        for w, v in zip(self.wavelength_m, self.level_db):
            buf.write(f"{w!r},{v!r}\n")
        text = buf.getvalue()
        if path is not None:
            with open(path, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        return text

    @classmethod
    def from_csv(cls, path: str | os.PathLike, source: str | None = None) -> "RoughnessSpectrum":
        """Read a CSV with header ``wavelength_m,level_db``.

        Lines starting with ``#`` are comments; ``# source: ...`` lines give
        the source (unless ``source`` is passed). Rows may come in any order;
        they are sorted long to short.
        """
        try:
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
        except OSError as exc:
            raise InputError(f"cannot read spectrum file {os.fspath(path)!r}: {exc.strerror}") from None
        return cls._from_text(text, os.fspath(path), source)

    @classmethod
    def _from_text(cls, text: str, name: str, source: str | None) -> "RoughnessSpectrum":
        comments, rows = [], []
        for line in text.splitlines():
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                c = s[1:].strip()
                if c.lower().startswith("source:"):
                    comments.append(c[7:].strip())
                continue
            rows.append(s)
        if not rows:
            raise InputError(f"{name}: no header 'wavelength_m,level_db' found")
        reader = csv.reader(rows)
        header = [h.strip() for h in next(reader)]
        if header[:2] != ["wavelength_m", "level_db"]:
            raise InputError(f"{name}: header must be 'wavelength_m,level_db', got {','.join(header)!r}")
        lam, lev = [], []
        for i, rec in enumerate(reader, start=2):
            try:
                lam.append(float(rec[0]))
                lev.append(float(rec[1]))
            except (ValueError, IndexError):
                raise InputError(f"{name}: data row {i} is not two numbers: {','.join(rec)!r}") from None
        if not lam:
            raise InputError(f"{name}: no data rows")
        order = np.argsort(lam)[::-1]
        src = source if source is not None else "\n".join(comments)
        return cls(tuple(np.asarray(lam)[order]), tuple(np.asarray(lev)[order]), src)


def energy_sum(*spectra: RoughnessSpectrum, source: str | None = None) -> RoughnessSpectrum:
    """Energy sum of spectra band by band: ``10 log10(sum 10^(L_i/10))`` [dB].

    E.g. wheel + rail roughness gives the total roughness (incoherent
    addition). The result holds the bands common to all spectra; bands match
    when their centres agree within 3 % (1/3-octave centres are 26 % apart).

    Raises
    ------
    InputError
        If fewer than one spectrum is given or the spectra share no band.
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
    return RoughnessSpectrum(tuple(lam[keep]), tuple(10.0 * np.log10(energy[keep])), src)


# ---------------------------------------------------------------------------
# Presets
# ---------------------------------------------------------------------------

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

    Raises
    ------
    InputError
        If ``name`` is not one of `available_spectrum_presets`.
    """
    names = available_spectrum_presets()
    if name not in names:
        raise InputError(f"unknown roughness preset {name!r}; available: {', '.join(names)}")
    path = resources.files("fourail") / "data" / f"{_PRESET_PREFIX}{name}.csv"
    return RoughnessSpectrum._from_text(path.read_text(encoding="utf-8"), f"preset {name}", None)


# ---------------------------------------------------------------------------
# Random periodic profiles
# ---------------------------------------------------------------------------


def _line_bands(
    period_length: float, short: np.ndarray, long_: np.ndarray, n_lines: int | None
) -> list[np.ndarray]:
    """Line numbers ``m`` (1 <= m <= n_lines, or unbounded) whose wavelength P/m lies in each band."""
    out = []
    for lo, hi in zip(short, long_):
        m_min = max(1, math.ceil(period_length / hi - 1e-9))
        m_max = math.ceil(period_length / lo + 1e-9)
        if n_lines is not None:
            m_max = min(n_lines, m_max)
        m = np.arange(m_min, m_max + 1)
        lam = period_length / m
        out.append(m[(lam > lo) & (lam <= hi)])
    return out


def _default_samples(period_length: float, shortest_edge: float) -> int:
    # At least 4 samples per shortest wavelength in the spectrum (twice the
    # Nyquist rate), rounded up to a power of two for the FFT.
    return int(2 ** math.ceil(math.log2(4.0 * period_length / shortest_edge)))


def realise_profile(
    spectrum: RoughnessSpectrum,
    period_length: float,
    n_samples: int | None = None,
    seed: int | np.random.Generator | None = None,
    realisations: int = 1,
) -> tuple[np.ndarray, np.ndarray]:
    """Random-phase roughness profile, periodic over ``period_length``, with the given band levels.

    Parameters
    ----------
    spectrum : RoughnessSpectrum
        Target band levels [dB re 1 um].
    period_length : float
        Period ``P = N L`` [m] (N sleeper bays of spacing L).
    n_samples : int, optional
        Samples per period (even). Default: the power of two giving at least
        four samples per shortest band-edge wavelength.
    seed : int or numpy.random.Generator, optional
        Seed of the random phases (reproducible when given).
    realisations : int
        Number of independent profiles (phase sets).

    Returns
    -------
    x : ndarray, shape (n_samples,)
        Positions ``x_i = i P / n_samples`` [m] on ``[0, P)``.
    z : ndarray, shape (n_samples,) or (realisations, n_samples)
        Roughness [m], positive upwards; 1-D when ``realisations == 1``.

    Raises
    ------
    InputError
        If a band of the spectrum contains no line ``P/m`` (period too short:
        use more bays), or if the sampling cannot resolve the shortest band
        (``n_samples`` too small: its lines must lie below the Nyquist line).

    Notes
    -----
    Each band's mean square ``z0^2 10^(L/10)`` is shared equally between the
    lines ``m`` of wavelength ``P/m`` inside the band; line ``m`` gets
    amplitude ``A_m = sqrt(2 sigma_b^2 / M_b)`` and an independent phase
    uniform on ``[0, 2 pi)``: ``z(x) = sum_m A_m cos(2 pi m x / P + phi_m)``.
    The amplitudes are deterministic, so every realisation reproduces the band
    levels exactly (up to rounding) and only the phases are random.
    Wavelengths outside the spectrum's bands carry no energy; the mean is 0.
    """
    if not isinstance(spectrum, RoughnessSpectrum):
        raise InputError(f"spectrum must be a RoughnessSpectrum, got {type(spectrum).__name__}")
    p = check_positive("period_length", period_length, "m")
    if not isinstance(realisations, (int, np.integer)) or isinstance(realisations, bool) or realisations < 1:
        raise InputError(f"realisations must be an integer >= 1, got {realisations!r}")
    short, long_ = band_edges(np.asarray(spectrum.wavelength_m))
    short, long_ = np.atleast_1d(short), np.atleast_1d(long_)
    if np.any(short[:-1] < long_[1:] * (1.0 - 1e-12)):
        raise InputError(
            "spectrum bands overlap: centres closer than 1/3 octave cannot each own the lines of "
            "their band; interpolate the spectrum onto 1/3-octave bands first"
        )
    if n_samples is None:
        n = _default_samples(p, float(short.min()))
    else:
        if not isinstance(n_samples, (int, np.integer)) or isinstance(n_samples, bool) or n_samples < 4:
            raise InputError(f"n_samples must be an integer >= 4, got {n_samples!r}")
        n = int(n_samples)
        if n % 2:
            raise InputError(f"n_samples must be even, got {n}")
    n_lines = n // 2 - 1  # lines strictly below the Nyquist line
    all_lines = _line_bands(p, short, long_, None)
    bands = _line_bands(p, short, long_, n_lines)
    for lam, m_all in zip(spectrum.wavelength_m, all_lines):
        if m_all.size == 0:
            raise InputError(
                f"the {band_name(lam)} band contains no wavelength P/m of the period "
                f"P = {p:g} m: lengthen the period (more bays)"
            )
    m_needed = max(int(m_all.max()) for m_all in all_lines)
    if m_needed > n_lines:
        raise InputError(
            f"n_samples = {n} is too coarse for the {band_name(spectrum.wavelength_m[-1])} band "
            f"(Nyquist): its lines need n_samples >= {2 * (m_needed + 1)}"
        )
    amp = np.zeros(n // 2 + 1)
    for ms, m in zip(spectrum.mean_square, bands):
        amp[m] = np.sqrt(2.0 * ms / m.size)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=(int(realisations), n // 2 + 1))
    coef = 0.5 * n * amp * np.exp(1j * phase)
    coef[:, 0] = 0.0
    z = np.fft.irfft(coef, n=n, axis=-1)
    x = np.arange(n) * (p / n)
    return x, (z[0] if realisations == 1 else z)


def _line_mean_squares(z: np.ndarray) -> np.ndarray:
    """Mean square of lines m = 0 .. n//2 of a sampled periodic signal [m^2]."""
    n = z.size
    c = np.fft.rfft(z) / n
    ms = 2.0 * np.abs(c) ** 2
    ms[0] = np.abs(c[0]) ** 2
    if n % 2 == 0:
        ms[-1] = np.abs(c[-1]) ** 2  # the Nyquist line is its own conjugate
    return ms


def _check_samples(x: np.ndarray, z: np.ndarray, period_length: float) -> None:
    if x.ndim != 1 or z.ndim != 1 or x.size != z.size or x.size < 4:
        raise InputError(
            f"x and z must be 1-D arrays of equal length >= 4, got shapes {x.shape} and {z.shape}"
        )
    dx = period_length / x.size
    if np.max(np.abs(np.diff(x) - dx)) > 1e-6 * dx:
        raise InputError(
            f"x must be evenly spaced with x[i+1] - x[i] = period_length / n = {dx:g} m "
            "(one period, without the repeated end point)"
        )


def analyse_profile(
    x: ArrayLike,
    z: ArrayLike,
    period_length: float,
    *,
    band_wavelengths: ArrayLike | None = None,
    source: str = "",
) -> RoughnessSpectrum:
    """1/3-octave band levels of a sampled periodic profile, by FFT.

    Parameters
    ----------
    x : array_like
        Sample positions [m], evenly spaced by ``period_length / n``.
    z : array_like
        Roughness [m] at ``x`` (one period).
    period_length : float
        Period ``P`` [m] of the profile.
    band_wavelengths : array_like, optional
        Band centres [m] to report. Default: every base-10 band that holds at
        least one line ``P/m`` and lies wholly above the Nyquist wavelength
        ``2 P / n``, omitting bands whose energy is below ``1e-20`` of the
        profile's mean square (rounding noise of bands the profile does not
        excite).
    source : str
        Source text of the result.

    Returns
    -------
    RoughnessSpectrum
        Band levels ``10 log10(sum_m 2|Z_m|^2 / z0^2)`` [dB re 1 um] over the
        lines ``P/m`` in each band.

    Raises
    ------
    InputError
        For unevenly sampled input, or a requested band that holds no line or
        reaches beyond the Nyquist wavelength.
    """
    xx = check_finite_array("x", x)
    zz = check_finite_array("z", z)
    p = check_positive("period_length", period_length, "m")
    _check_samples(xx, zz, p)
    n = zz.size
    ms = _line_mean_squares(zz)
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
    lines = _line_bands(p, short, long_, n_lines)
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
        keep_l.append(10.0 * math.log10(e / REFERENCE_ROUGHNESS**2))
    if not keep_w:
        raise InputError("the profile carries no energy in any complete band")
    return RoughnessSpectrum(tuple(keep_w), tuple(keep_l), source)


def write_profile_csv(path: str | os.PathLike, x: ArrayLike, z: ArrayLike) -> None:
    """Write a profile as CSV with header ``x_m,z_m`` (full double precision)."""
    xx = check_finite_array("x", x)
    zz = check_finite_array("z", z)
    if xx.ndim != 1 or zz.shape != xx.shape:
        raise InputError(f"x and z must be 1-D of equal length, got shapes {xx.shape} and {zz.shape}")
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write("x_m,z_m\n")
        fh.writelines(f"{a!r},{b!r}\n" for a, b in zip(xx.tolist(), zz.tolist()))


def read_profile_csv(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a profile CSV with header ``x_m,z_m``; returns ``(x, z)`` [m]."""
    name = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as fh:
            lines = [ln for ln in fh.read().splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    except OSError as exc:
        raise InputError(f"cannot read profile file {name!r}: {exc.strerror}") from None
    if not lines or [h.strip() for h in lines[0].split(",")][:2] != ["x_m", "z_m"]:
        raise InputError(f"{name}: header must be 'x_m,z_m'")
    try:
        data = np.array([[float(v) for v in ln.split(",")[:2]] for ln in lines[1:]], dtype=float)
    except ValueError:
        raise InputError(f"{name}: every data row must be two numbers x_m,z_m") from None
    if data.ndim != 2 or data.shape[0] < 4 or data.shape[1] != 2:
        raise InputError(f"{name}: needs at least 4 rows of x_m,z_m")
    return data[:, 0].copy(), data[:, 1].copy()


# ---------------------------------------------------------------------------
# Plotting
# ---------------------------------------------------------------------------


def plot_spectrum(
    spectrum: RoughnessSpectrum | Iterable[RoughnessSpectrum],
    ax: Any = None,
    speed: float | None = None,
    **kwargs: Any,
) -> Any:
    """Plot band levels [dB re 1 um] against wavelength, long to short.

    Parameters
    ----------
    spectrum : RoughnessSpectrum or iterable of them
        Spectra to draw (one line each, labelled by their source).
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    speed : float, optional
        Running speed ``c`` [m/s]: adds a secondary axis of frequency
        ``f = c / lambda`` [Hz].
    **kwargs
        Passed to ``ax.plot``.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    import matplotlib.pyplot as plt

    spectra = [spectrum] if isinstance(spectrum, RoughnessSpectrum) else list(spectrum)
    if ax is None:
        _, ax = plt.subplots()
    for s in spectra:
        ax.plot(np.asarray(s.wavelength_m) * 100.0, s.level_db, marker="o", label=s.source or None, **kwargs)
    ax.set_xscale("log")
    lo, hi = ax.get_xlim()
    if lo < hi:
        ax.set_xlim(hi, lo)
    ax.set_xlabel("wavelength [cm]")
    ax.set_ylabel("roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    if any(s.source for s in spectra):
        ax.legend()
    if speed is not None:
        c = check_positive("speed", speed, "m/s")
        def reciprocal(v, scale):
            # wavelength [cm] <-> frequency [Hz]; matplotlib probes 0 and the
            # reciprocal is infinite there: no warning
            v = np.asarray(v, dtype=float)
            with np.errstate(divide="ignore"):
                return scale / v

        sec = ax.secondary_xaxis(
            "top",
            functions=(lambda lam_cm: reciprocal(lam_cm, 100.0 * c), lambda f: reciprocal(f, 100.0 * c)),
        )
        sec.set_xlabel(f"frequency at {c:g} m/s [Hz]")
    return ax
