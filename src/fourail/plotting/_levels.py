"""Axes of 1/3-octave band levels against wavelength (long to short) or frequency; missing bands leave a gap."""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from ..bands import band_label, band_number, nominal
from ..errors import InputError
from ..validation import check_positive
from ._style import band_ticks, curve_style, legend_outside, level_floor, mark_at, mark_omitted, next_curve

__all__ = ["with_gaps", "band_numbers_or_none", "wavelength_levels",
           "frequency_band_axis"]


def with_gaps(x: Any, y: Any, numbers: Any) -> tuple[np.ndarray, np.ndarray]:
    """``x, y`` with a NaN point between bands whose numbers are not consecutive (a gap in the line)."""
    x, y, n = (np.asarray(v, dtype=float) for v in (x, y, numbers))
    if x.size < 2:
        return x, y
    cut = np.nonzero(np.abs(np.diff(n)) > 1.5)[0] + 1
    return np.insert(x, cut, np.nan), np.insert(y, cut, np.nan)


def band_number(frequency_hz: Any) -> np.ndarray:
    """Band numbers ``round(10 log10 f)`` of 1/3-octave band centres [Hz] (exact or nominal)."""
    return np.rint(10.0 * np.log10(np.asarray(frequency_hz, dtype=float))).astype(int)


def band_numbers_or_none(wavelength_m: Any) -> np.ndarray | None:
    """Band numbers of 1/3-octave wavelength band centres [m], or None when they are not band centres."""
    lam = np.atleast_1d(np.asarray(wavelength_m, dtype=float))
    if lam.size == 0:
        return None
    try:
        return np.atleast_1d(band_number(lam)).astype(int)
    except InputError:
        return None


def _floored(lev: np.ndarray, floor: float) -> np.ndarray:
    return np.where(np.isfinite(lev) & (lev >= floor), lev, np.nan)


#: Ratio of a 1/3-octave band's upper edge to its centre.
HALF_BAND = 10.0 ** 0.05


def wavelength_levels(ax: Any, curves: Iterable[tuple[np.ndarray, np.ndarray, str]], speed: float | None = None,
                      styles: Iterable[dict] | None = None, legend: str = "right", *, case: str | None = None,
                      omitted: Iterable[float] = (), omitted_text: str = "band without a level",
                      marks: dict[str, float] | None = None, **kwargs: Any) -> Any:
    """Curves ``(wavelength_m, level_db, label)`` [dB re 1 µm] against wavelength [cm] (``speed``: frequency axis).

    ``omitted``: band centres [m] shaded as bands without a level (``omitted_text`` in the legend); ``marks``:
    legend text -> wavelength [m] drawn as a dotted line; ``case`` heads the legend.
    """
    from matplotlib.ticker import FuncFormatter, NullFormatter

    curves = [(np.asarray(lam, dtype=float), np.asarray(lev, dtype=float), label) for lam, lev, label in curves]
    i0 = next_curve(ax)
    styles = list(styles) if styles is not None else [curve_style(i0 + i) for i in range(len(curves))]
    floor = level_floor(np.concatenate([lev for _, lev, _ in curves]) if curves else [])
    ticks: dict[int, float] = {}
    drawn = []
    for (lam, lev, label), st in zip(curves, styles):
        numbers = band_numbers_or_none(lam)
        x, y = lam * 100.0, _floored(lev, floor)
        drawn.append(x[np.isfinite(y)])
        if numbers is not None:
            ticks.update((n, w) for n, w, v in zip(numbers.tolist(), lam.tolist(), y.tolist()) if np.isfinite(v))
            x, y = with_gaps(x, y, numbers)
        ax.plot(x, y, label=label or None, **{**st, **kwargs})
    omitted = np.asarray(list(omitted), dtype=float)
    if omitted.size:
        mark_omitted(ax, [(w * 100.0 / HALF_BAND, w * 100.0 * HALF_BAND) for w in omitted], omitted_text)
    mark_at(ax, {k: 100.0 * v for k, v in (marks or {}).items()})
    ax.set_xscale("log")
    xs = np.concatenate(drawn + [omitted * 100.0, 100.0 * np.asarray(list((marks or {}).values()), dtype=float)])
    xs = xs if drawn else np.array([])
    xs = xs[np.isfinite(xs)]
    if xs.size:
        old = ax.get_xlim() if i0 else None  # a second result keeps the first's range
        hi, lo = xs.max() * 1.15, xs.min() / 1.15
        if old is not None:
            hi, lo = max(hi, *old), min(lo, *old)
        ax.set_xlim(hi, lo)
    if ticks:
        n = sorted(ticks, reverse=True)
        band_ticks(ax.xaxis, [ticks[k] * 100.0 for k in n], [band_label(ticks[k], "cm") for k in n], n)
    ax.set_xlabel("Wavelength [cm] (1/3-octave band centres)" if ticks else "Wavelength [cm]")
    ax.set_ylabel("Roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(ax, where=legend, case=case)
    if speed is not None:
        c = check_positive("speed", speed, "m/s")

        def reciprocal(v: Any, scale: float) -> np.ndarray:
            # wavelength [cm] <-> frequency [Hz]; matplotlib probes 0, where it is infinite
            with np.errstate(divide="ignore"):
                return scale / np.asarray(v, dtype=float)

        sec = ax.secondary_xaxis(
            "top", functions=(lambda lam_cm: reciprocal(lam_cm, 100.0 * c), lambda f: reciprocal(f, 100.0 * c)),
        )
        sec.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        sec.xaxis.set_minor_formatter(NullFormatter())
        sec.set_xlabel(f"Frequency at {c:g} m/s [Hz]")
    return ax


def frequency_band_axis(ax: Any, frequency_hz: Any) -> Any:
    """Log frequency axis with ticks at the band centres [Hz], labelled with their nominal values."""
    f = np.asarray(frequency_hz, dtype=float)
    ax.set_xscale("log")
    if f.size:
        numbers = band_number(f)
        labels = np.atleast_1d(nominal(f))
        band_ticks(ax.xaxis, f, [f"{v:g}" for v in labels], numbers)
        ax.set_xlim(f.min() / 1.15, f.max() * 1.15)
    ax.set_xlabel("1/3-octave band centre frequency [Hz]")
    return ax
