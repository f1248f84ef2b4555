"""Plots of the 1/3-octave band outputs: force band levels and the total effective roughness.

They take `fourail.results.ForceBands`, `ForceBandStatistics` and `EffectiveRoughness` (or alike).
Force levels are dB of the rms re 1 N; bands without a level (empty, or more than `FLOOR_DB` below the
largest: numerical noise) are left out, and no line is drawn across them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..bands import band_number
from ._levels import HALF_BAND, frequency_band_axis, wavelength_levels, with_gaps
from ._style import FLOOR_DB, curve_style, legend_outside, level_floor, mark_at, mark_omitted, new_axes, next_curve, set_title

__all__ = ["plot_force_bands", "plot_effective_roughness"]

_PARTS = {"total": ("level_db", "total effective roughness"),
          "actual": ("actual_db", "actual roughness"),
          "equivalent": ("equivalent_db", "equivalent roughness of the moving axle load")}


def plot_effective_roughness(effective: Any, ax: Any = None, *, parts: bool = True, title: str | None = None,
                             label: str | None = None, shortest_wavelength: float | None = None) -> Any:
    """Total effective roughness (and its parts) [dB re 1 µm] against wavelength, long to short.

    A secondary axis gives the frequency ``c / lambda`` [Hz]; the equivalent roughness is drawn as markers
    only, since it exists only in the bands holding a wavelength ``L/k``. Bands without a level (``omitted``:
    no roughness line in the band) are shaded.

    Parameters
    ----------
    effective : EffectiveRoughness
        ``wavelength_m``, ``level_db``, ``actual_db``, ``equivalent_db``, ``speed``, ``wheel``,
        ``wheel_position`` and optionally ``omitted`` (centres [m] of the empty bands).
    parts : bool
        Also draw the actual and the equivalent roughness.
    ax, title, label : As `plot_force_spectrum`.
    shortest_wavelength : float, optional
        Shortest roughness wavelength solved for [m] (the roughness's limit), marked as a cut-off.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    i0 = next_curve(ax)
    lam = np.asarray(effective.wavelength_m, dtype=float)
    curves, styles = [], []
    for i, part in enumerate(("total", "actual", "equivalent") if parts else ("total",)):
        attr, name = _PARTS[part]
        lev = np.asarray(getattr(effective, attr), dtype=float)
        ok = np.isfinite(lev)
        if part != "total" and not ok.any():
            continue
        curves.append((lam[ok], lev[ok], f"{label}: {name}" if label else name))
        styles.append(curve_style(i0 + len(styles), line=part != "equivalent"))
    set_title(ax, f"Total effective roughness, {effective.speed:g} m/s, wheel {effective.wheel} "
                  f"(a = {effective.wheel_position:g} m)", title)
    marks = cutoff_marks(effective.speed, shortest_wavelength, axis="wavelength")
    wavelength_levels(ax, curves, speed=effective.speed, styles=styles, legend="auto",
                      case=None if label else title, omitted=getattr(effective, "omitted", ()),
                      omitted_text="band without a roughness line", marks=marks)
    return ax


def cutoff_marks(speed: float, shortest_wavelength: float | None, axis: str = "frequency") -> dict[str, float]:
    """The mark of the roughness's cut-off: legend text -> ``c / lambda_min`` [Hz] (or ``lambda_min`` [m]).

    Parameters
    ----------
    speed : float
        Running speed ``c`` [m/s].
    shortest_wavelength : float or None
        Shortest roughness wavelength ``lambda_min`` solved for [m]; None or not finite: no mark.
    axis : {"frequency", "wavelength"}
        What the mark's value is.

    Returns
    -------
    dict of str to float
    """
    if shortest_wavelength is None or not np.isfinite(shortest_wavelength) or shortest_wavelength <= 0:
        return {}
    lam, f = float(shortest_wavelength), float(speed) / float(shortest_wavelength)
    text = f"cut-off c/λ_min = {f:.4g} Hz (λ_min {100.0 * lam:.3g} cm)"
    return {text: f if axis == "frequency" else lam}


def _omitted_spans(omitted: Any) -> dict[str, list[tuple[float, float]]]:
    """Band edges [Hz] of a band result's ``omitted`` bands (``(centre_hz, reason, level)``), by legend text."""
    texts = {"empty": "no component in the band", "below floor": f"band > {FLOOR_DB:g} dB below the largest",
             "not in every realisation": "band not in every realisation"}
    spans: dict[str, list[tuple[float, float]]] = {}
    for item in omitted or ():
        centre, reason = float(item[0]), str(item[1])
        spans.setdefault(texts.get(reason, f"band omitted: {reason}"), []).append(
            (centre / HALF_BAND, centre * HALF_BAND))
    return spans


def plot_force_bands(bands: Any, ax: Any = None, title: str | None = None, *,
                     shortest_wavelength: float | None = None, **kwargs: Any) -> Any:
    """Force band levels [dB re 1 N, rms] against band centre frequency [Hz] (log axis, band-centre ticks).

    Bands without a level (``omitted``: empty, below the floor) are shaded.

    Parameters
    ----------
    bands : ForceBands or ForceBandStatistics
        Band levels of one case; statistics are drawn as the mean with error bars of one standard deviation.
    ax, title : As `plot_force_spectrum`.
    shortest_wavelength : float, optional
        Shortest roughness wavelength solved for [m]: its frequency ``c / lambda_min`` is marked as the
        roughness's cut-off.
    **kwargs
        Passed to ``ax.plot`` (``ax.errorbar`` for statistics); ``label`` names the case in the legend
        (default ``"dynamic force"``).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    f = np.asarray(bands.frequency_hz, dtype=float)
    many = hasattr(bands, "levels_db")
    lev = np.asarray(bands.mean_db if many else bands.level_db, dtype=float)
    floor = level_floor(lev)
    keep = np.isfinite(lev) & (lev >= floor)
    numbers = band_number(f[keep]) if f.size else np.array([], dtype=int)
    x, y = with_gaps(f[keep], lev[keep], numbers)
    label = kwargs.pop("label", None)
    st = {**curve_style(next_curve(ax)), **kwargs}
    if many:
        _, yerr = with_gaps(f[keep], np.asarray(bands.std_db, dtype=float)[keep], numbers)
        what = f"mean ± 1 s.d. of {bands.realisations} realisations"
        gid = st.pop("gid", None)  # the data line only, not its caps (`next_curve` counts results)
        bars = ax.errorbar(x, y, yerr=yerr, capsize=3, label=f"{label}: {what}" if label else what, **st)
        bars.lines[0].set_gid(gid)
    else:
        ax.plot(x, y, label=label or "dynamic force", **st)
    for text, spans in _omitted_spans(getattr(bands, "omitted", ())).items():
        mark_omitted(ax, spans, text)
    marks = cutoff_marks(bands.speed, shortest_wavelength)
    mark_at(ax, marks)
    shown = np.concatenate([f[keep], [c for item in getattr(bands, "omitted", ()) or () for c in item[:1]],
                            list(marks.values())])
    frequency_band_axis(ax, f[keep])
    if shown.size:
        ax.set_xlim(min(ax.get_xlim()[0], shown.min() / 1.15), max(ax.get_xlim()[1], shown.max() * 1.15))
    if keep.any():
        ax.set_ylim(bottom=max(floor, float(np.min(lev[keep]))) - 5.0)
    ax.set_ylabel("Force level [dB re 1 N, rms]")
    dropped = int(np.count_nonzero(~keep))
    what = f"Dynamic wheel/rail force in 1/3-octave bands, {bands.speed:g} m/s, wheel {bands.wheel}"
    set_title(ax, what, title)
    legend_outside(ax, "auto", case=None if label else title,
                   title=f"{dropped} band(s) below the floor not drawn" if dropped else None)
    return ax
