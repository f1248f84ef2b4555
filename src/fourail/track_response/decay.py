"""Track decay rate by the procedure of EN 15461, and the decay of the propagating Floquet wave.

The accelerometer is at the middle of bay 0, the force at the 29 distances ``x_n`` of the standard's
Figure 2 (`EN15461_POSITIONS_BAYS`); per 1/3-octave band, ``|A(x_n)|`` is the RMS of the transfer
mobility over ``frequencies_per_band`` frequencies at the midpoints of equal sub-intervals, and
``DR = 4.343 / sum_n (|A(x_n)|^2/|A(x_0)|^2) Delta x_n`` [dB/m] (`decay_intervals`). A response that does
not decay gives ``DR_min = 4.343/x_max``; a band is *suitable* when ``DR >= 2 DR_min`` and in the far
field when the level at ``x_max`` is 10 dB below that at ``x_0``. Beside it, ``-20 log10 |lambda| / L``
[dB/m] of the least-decaying Floquet multiplier, band mean (``docs/theory.md`` Section 8).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike

from ..bands import band_centre, band_edges, band_numbers, nominal
from ..components.track import Track
from ..export import Column, jsonable, write_csv
from ..outputs import Inputs, Outputs, write_json
from ..components.supercell import SupercellTrack
from ..receptance.stationary import floquet_multipliers
from ..receptance.supercell import supercell_floquet_multipliers, supercell_transfer_receptance
from ..receptance.transfer import transfer_mobility
from ..errors import InputError
from ..resources import check_memory, estimate_decay
from .limits import iso3095_decay_limits

__all__ = ["EN15461_POSITIONS_BAYS", "DB_PER_NEPER_POWER", "MAX_FREQUENCIES_PER_BAND", "decay_intervals",
           "decay_rate", "shear_cut_on_frequency", "DecayRates", "track_decay_rates"]

#: The force positions of EN 15461 (Figure 2), in sleeper bays from the accelerometer.
EN15461_POSITIONS_BAYS = (0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0, 5.0,
                          6.0, 7.0, 8.0, 10.0, 12.0, 16.0, 20.0, 24.0, 30.0, 36.0, 42.0, 48.0, 54.0, 66.0)

#: ``10 log10(e)``: the constant 4.343 of the EN 15461 formula [dB].
DB_PER_NEPER_POWER = 10.0 / math.log(10.0)
#: Most narrow-band frequencies per band: 24 (the default) changes no rate of the paper track by more than
#: 0.3 % against 96.
MAX_FREQUENCIES_PER_BAND = 1000
#: Number of the lowest decay band (10 Hz, as the force bands): below it the track's response is quasi-static
#: (the rates of 10 Hz and 1e-6 Hz agree within 0.5 %), and ``fmin`` far below asked for thousands of bands
#: whose mobilities underflow.
LOWEST_BAND = 10


def shear_cut_on_frequency(track: Track) -> float:
    """The rail's shear cut-on ``sqrt(kappa G A / (rho I)) / (2 pi)`` [Hz], the upper limit of the beam model.

    At this frequency the second (shear-rotation) wave of the Timoshenko beam cuts on (5.1 kHz for the
    paper's UIC60 rail); above it the rail's cross-section deforms (web bending, foot flapping) and neither
    beam theory represents its vertical vibration.

    Parameters
    ----------
    track : Track

    Returns
    -------
    float
    """
    rail = track.rail
    return math.sqrt(rail.shear_stiffness / (rail.density * rail.second_moment)) / (2.0 * math.pi)


def decay_intervals(x: ArrayLike) -> np.ndarray:
    """The EN 15461 intervals ``Delta x_n`` [m], half the distance to each neighbour (sum ``x[-1] - x[0]``).

    Parameters
    ----------
    x : array_like
        At least two strictly increasing distances from the accelerometer [m], ``x[0] = 0``.

    Returns
    -------
    numpy.ndarray
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 2 or not np.all(np.isfinite(x)) or np.any(np.diff(x) <= 0):
        raise InputError("decay positions must be at least two strictly increasing finite distances in m")
    gaps = np.diff(x)
    out = np.zeros(x.size)
    out[:-1] += gaps / 2
    out[1:] += gaps / 2
    return out


def decay_rate(x: ArrayLike, ratio: ArrayLike) -> np.ndarray:
    """``DR = 4.343 / sum_n ratio_n Delta x_n`` [dB/m] (EN 15461).

    Parameters
    ----------
    x : As `decay_intervals`.
    ratio : array_like
        ``|A(x_n)|^2 / |A(x_0)|^2``, shape ``(..., len(x))``.

    Returns
    -------
    numpy.ndarray
        Shape ``ratio.shape[:-1]``.
    """
    dx = decay_intervals(x)
    return DB_PER_NEPER_POWER / (np.asarray(ratio, dtype=float) @ dx)


@dataclass(frozen=True, eq=False)
class DecayRates(Outputs):
    """Track decay rates per 1/3-octave band (EN 15461), with the Floquet-wave decay.

    Attributes
    ----------
    band_numbers, nominal_hz : numpy.ndarray
        Band numbers ``n`` (centre ``10^(n/10)`` Hz) and nominal band centres [Hz].
    positions_m : numpy.ndarray
        Force positions ``x_n`` [m] from the accelerometer.
    band_levels_db : numpy.ndarray
        ``10 log10(|A(x_n)|^2/|A(x_0)|^2)`` [dB], shape ``(bands, positions)``.
    decay_rate_db_per_m, floquet_db_per_m : numpy.ndarray
        EN 15461 decay rate and band-mean decay of the propagating Floquet wave [dB/m] per band.
    minimum_measurable_db_per_m : float
        ``DR_min = 4.343 / x_max`` [dB/m].
    frequencies_per_band : int
        Narrow-band frequencies averaged per band.
    limits_db_per_m : tuple
        ISO 3095 vertical limit [dB/m] per band, None where unknown.
    title, inputs : str, Inputs or None
        What was computed (track description), and the case (`fourail.compute_decay_rates`).
    accelerometer_m : float
        The accelerometer's position ``x_a`` [m] (mid-span of the chosen bay; NaN: not recorded).
    """

    FILES = {".json": "decay_rates.json", ".csv": "decay_rates.csv", ".png": "decay_rates.png"}
    COMMAND = "decay"

    band_numbers: np.ndarray
    nominal_hz: np.ndarray
    positions_m: np.ndarray
    band_levels_db: np.ndarray
    decay_rate_db_per_m: np.ndarray
    floquet_db_per_m: np.ndarray
    minimum_measurable_db_per_m: float
    frequencies_per_band: int
    limits_db_per_m: tuple
    title: str = "track decay rate"
    inputs: Inputs | None = field(default=None, repr=False)
    accelerometer_m: float = float("nan")

    def __repr__(self) -> str:
        return (f"DecayRates({len(self.nominal_hz)} bands {self.nominal_hz[0]:g}-{self.nominal_hz[-1]:g} Hz, "
                f"{len(self.positions_m)} positions, DR_min = {self.minimum_measurable_db_per_m:.3f} dB/m)")

    @property
    def suitable(self) -> np.ndarray:
        """``DR >= 2 DR_min`` per band (the rate is not set by the length measured)."""
        return self.decay_rate_db_per_m >= 2.0 * self.minimum_measurable_db_per_m

    @property
    def meets_limits(self) -> tuple:
        """Per band: the rate is at least the ISO 3095 vertical limit (True/False), None without a limit."""
        return tuple(None if lim is None else bool(dr >= lim)
                     for dr, lim in zip(self.decay_rate_db_per_m, self.limits_db_per_m))

    @property
    def far_field(self) -> np.ndarray:
        """Level at ``x_max`` at least 10 dB below that at ``x_0``, per band."""
        return self.band_levels_db[:, -1] <= -10.0

    def to_dict(self) -> dict[str, Any]:
        """The JSON form of ``fourail decay --json``.

        Returns
        -------
        dict
            ``bands`` (``frequency_hz``, ``decay_rate_db_per_m``, ``suitable``, ``far_field``,
            ``floquet_decay_db_per_m``, ``iso3095_limit_db_per_m``, ``meets_iso3095_limit``: null without a
            limit), ``positions_m``, ``accelerometer_m``, ``minimum_measurable_db_per_m``, ``frequencies_per_band``;
            a value that is not finite (a wave that decays beyond the floating-point range) is null.
        """
        bands = [{"frequency_hz": float(f), "decay_rate_db_per_m": float(dr), "suitable": bool(s),
                  "far_field": bool(ff), "floquet_decay_db_per_m": float(fl), "iso3095_limit_db_per_m": lim,
                  "meets_iso3095_limit": ok}
                 for f, dr, s, ff, fl, lim, ok in zip(self.nominal_hz, self.decay_rate_db_per_m, self.suitable,
                                                      self.far_field, self.floquet_db_per_m, self.limits_db_per_m,
                                                      self.meets_limits)]
        return jsonable({"bands": bands, "positions_m": [float(x) for x in self.positions_m],
                         "accelerometer_m": float(self.accelerometer_m),
                         "minimum_measurable_db_per_m": float(self.minimum_measurable_db_per_m),
                         "frequencies_per_band": int(self.frequencies_per_band)})

    def warnings(self) -> list:
        """None of its own (the case's are listed with its files)."""
        return []

    def text(self) -> str:
        """The table ``fourail decay`` prints: rate per band against the ISO 3095 minimum."""
        lines = [repr(self)]
        if "super-cell" in self.title and math.isfinite(self.accelerometer_m):
            lines.append(f"{self.title.split(', ', 1)[1]} (mid-span, x = {self.accelerometer_m:g} m)")
        lines.append(f"{'band [Hz]':>10} {'DR [dB/m]':>10} {'Floquet':>9} {'suitable':>9} "
                     f"{'far field':>10} {'ISO 3095':>9}  {'meets':>5}")
        below = []
        for b in self.to_dict()["bands"]:
            lim = "-" if b["iso3095_limit_db_per_m"] is None else f"{b['iso3095_limit_db_per_m']:.2f}"
            meets = b.get("meets_iso3095_limit")
            mark = "-" if meets is None else ("yes" if meets else "NO")
            if meets is False:
                below.append(f"{b['frequency_hz']:g}")
            dr, fl = ("-" if b[k] is None else f"{b[k]:.3f}" for k in ("decay_rate_db_per_m", "floquet_decay_db_per_m"))
            lines.append(f"{b['frequency_hz']:10g} {dr:>10} {fl:>9} "
                         f"{str(b['suitable']):>9} {str(b['far_field']):>10} {lim:>9}  {mark:>5}")
        lines.append(f"below the ISO 3095 minimum vertical decay rate in {len(below)} band(s): {', '.join(below)} Hz"
                     if below else "at or above the ISO 3095 minimum vertical decay rate in every band that has a limit")
        return "\n".join(lines)

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        write_json(folder / "decay_rates.json", self.to_dict())
        self.to_csv(folder / "decay_rates.csv")
        if wanted("decay_rates.png"):
            from .. import plotting

            plotting.save(self.plot(), folder / "decay_rates.png")

    def table(self) -> list[Column]:
        """The per-band table as CSV columns.

        Returns
        -------
        list of Column
        """
        return [
            Column("frequency_hz", [float(f) for f in self.nominal_hz], "Hz", "nominal one-third-octave centre"),
            Column("decay_rate_db_per_m", [float(v) for v in self.decay_rate_db_per_m], "dB/m", "EN 15461"),
            Column("floquet_decay_db_per_m", [float(v) for v in self.floquet_db_per_m], "dB/m",
                   "-20 log10|lambda|/L of the propagating wave, band mean"),
            Column("suitable", [bool(v) for v in self.suitable], "-", "DR >= 2 DR_min"),
            Column("far_field", [bool(v) for v in self.far_field], "-", "level at x_max <= level at x_0 - 10 dB"),
            Column("iso3095_limit_db_per_m", list(self.limits_db_per_m), "dB/m",
                   "ISO 3095 vertical minimum (empty: unknown)"),
        ]

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the per-band table with the fourail CSV header.

        Parameters
        ----------
        path : path-like

        Returns
        -------
        Path
        """
        notes = [f"accelerometer at mid-span of bay 0; {len(self.positions_m)} force positions, "
                 f"x_max = {self.positions_m[-1]:g} m; DR_min = {self.minimum_measurable_db_per_m:.4f} dB/m",
                 f"band magnitude: RMS of the transfer mobility over {self.frequencies_per_band} frequencies"]
        return write_csv(path, self.table(), title=self.title, source="fourail.track_response.track_decay_rates",
                         notes=notes)

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Decay rates against band in the standard's form (`fourail.plotting.plot_decay_rates`).

        Parameters
        ----------
        ax, **kwargs : As `fourail.plotting.plot_decay_rates` (``title`` defaults to the case's title).

        Returns
        -------
        matplotlib.axes.Axes
        """
        from ..plotting.track_response import plot_decay_rates

        if "title" not in kwargs and "label" not in kwargs and self.inputs is not None and self.inputs.title:
            kwargs["title"] = self.inputs.title
        return plot_decay_rates(self, ax=ax, **kwargs)


def _check_bands(track: Track, fmin: float, fmax: float, per_band: int) -> np.ndarray:
    if not (math.isfinite(fmin) and math.isfinite(fmax) and 0 < fmin <= fmax):
        raise InputError(f"decay bands need 0 < fmin <= fmax [Hz], got fmin={fmin!r}, fmax={fmax!r}")
    if isinstance(per_band, bool) or not isinstance(per_band, (int, np.integer)) \
            or not 1 <= per_band <= MAX_FREQUENCIES_PER_BAND:
        raise InputError(f"frequencies_per_band (--per-band) must be an integer in 1..{MAX_FREQUENCIES_PER_BAND}, "
                         f"got {per_band!r}")
    n = band_numbers(fmin, fmax)
    if n.size and n[0] < LOWEST_BAND:
        raise InputError(f"decay bands start at the {nominal(10.0 ** (LOWEST_BAND / 10.0)):g} Hz band (below it "
                         f"the track responds quasi-statically): fmin (--fmin) must be at least "
                         f"{nominal(10.0 ** (LOWEST_BAND / 10.0)):g} Hz, got {fmin:g}")
    cut_on = shear_cut_on_frequency(track)
    highest = int(math.floor(10.0 * math.log10(cut_on) + 0.5))  # the band holding the cut-on
    if n.size and n[-1] > highest:
        raise InputError(
            f"decay bands end at the band holding the rail's shear cut-on sqrt(kappa G A/(rho I))/(2 pi) = "
            f"{cut_on:.0f} Hz, above which the beam model does not apply: fmax (--fmax) must be at most "
            f"{nominal(10.0 ** (highest / 10.0)):g} Hz, got {fmax:g}")
    if n.size == 0:
        raise InputError(f"no one-third-octave band between {fmin:g} and {fmax:g} Hz")
    return n


def track_decay_rates(
    track: Track | SupercellTrack,
    *,
    bay: int = 0,
    fmin: float = 50.0,
    fmax: float = 5000.0,
    frequencies_per_band: int = 24,
    positions_bays: ArrayLike = EN15461_POSITIONS_BAYS,
    progress: Callable[[float], None] | None = None,
) -> DecayRates:
    """EN 15461 decay rates of ``track`` per 1/3-octave band, and the Floquet-wave decay.

    Parameters
    ----------
    track : Track or SupercellTrack
        The periodic track, or one whose supports and dampers repeat every ``S`` bays (its damping convention
        applies).
    bay : int
        The bay of the super-cell whose mid-span holds the accelerometer, ``0 .. S-1`` (0 on a `Track`).
    fmin, fmax : float
        Bands whose centres lie in ``[fmin, fmax]`` [Hz] (nominal centres accepted, e.g. 50 and 5000), up to
        the band holding the rail's `shear_cut_on_frequency` (5000 Hz for the paper track).
    frequencies_per_band : int
        Narrow-band frequencies per band, ``1..MAX_FREQUENCIES_PER_BAND``; the default 24 changes no rate of
        the paper track by more than 0.3 % against 96 (``docs/track_response.md``).
    positions_bays : array_like
        Force distances from the accelerometer [sleeper bays], increasing from 0 (default: EN 15461's 29).
    progress : callable, optional
        Called with the fraction done (0..1) after each band.

    Returns
    -------
    DecayRates
    """
    cell = track if isinstance(track, SupercellTrack) else None
    base = track if cell is None else cell.track
    S = 1 if cell is None else cell.cell.bays
    if isinstance(bay, bool) or not isinstance(bay, (int, np.integer)) or not 0 <= bay < S:
        raise InputError(f"bay (--bay) must be an integer in 0..{S - 1} (the bays of the super-cell), got {bay!r}")
    n = _check_bands(base, float(fmin), float(fmax), frequencies_per_band)
    pos = np.asarray(positions_bays, dtype=float)
    if pos.ndim != 1 or pos.size < 2 or pos[0] != 0.0:
        raise InputError("positions_bays must start at 0 and hold at least two positions [bays]")
    check_memory(f"the decay rates ({frequencies_per_band} frequencies per band at {pos.size} positions)",
                 estimate_decay(frequencies_per_band, pos.size),
                 "use fewer frequencies per band (--per-band, frequencies_per_band)")
    L = base.sleeper_spacing
    x = pos * L
    decay_intervals(x)  # checks the order
    if cell is None:
        x_a, period = 0.5 * L, L
    else:  # mid-span of the chosen bay of the super-cell; the Floquet wave over the super-cell
        x_a, period = float(cell.sleeper_positions[bay] + 0.5 * cell.spacings[bay]), cell.length
    lo, hi = band_edges(band_centre(n))
    frac = (np.arange(frequencies_per_band) + 0.5) / frequencies_per_band
    levels = np.empty((n.size, x.size))
    floquet = np.empty(n.size)
    for i in range(n.size):
        f = lo[i] + (hi[i] - lo[i]) * frac
        w = 2 * math.pi * f
        if cell is None:
            y = transfer_mobility(track, w, x_a, x_a + x)
            lam = np.abs(floquet_multipliers(track, w)[:, -1])
        else:
            y = 1j * w[:, None] * supercell_transfer_receptance(cell, w, x_a, x_a + x)
            lam = np.abs(supercell_floquet_multipliers(cell, w)[:, -1])
        ms = np.mean(np.abs(y) ** 2, axis=0)
        levels[i] = 10 * np.log10(ms / ms[0])
        floquet[i] = float(np.mean(-20 * np.log10(lam) / period))
        if progress is not None:
            progress((i + 1) / n.size)
    rates = decay_rate(x, 10 ** (levels / 10))
    nominal_hz = np.asarray(nominal(10.0 ** (n / 10.0)), dtype=float)
    table = iso3095_decay_limits()
    limits = tuple(table.get(float(f)) for f in nominal_hz)
    return DecayRates(n, nominal_hz, x, levels, rates, floquet, DB_PER_NEPER_POWER / x[-1], int(frequencies_per_band),
                      limits, title=f"EN 15461 track decay rate, sleeper spacing {L:g} m"
                      + ("" if cell is None else f", super-cell of {S} bays, accelerometer in bay {bay}"),
                      accelerometer_m=x_a)
