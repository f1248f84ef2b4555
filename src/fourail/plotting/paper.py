"""Plots of the reference paper's figures (used by `fourail.reproduce`; matplotlib imported on use).

Curves come as *series*: objects with ``label``, ``x``, ``y`` (arrays) and ``style`` (a key of `STYLES`),
as the reproduction's figure data hold them. Each function draws on ``ax`` (default: a new figure of
`FIGSIZE`) and returns it, except `plot_spectrum_panels`, which returns a Figure of one panel per series.
"""

from __future__ import annotations

import textwrap
from typing import Any, Sequence

import numpy as np

__all__ = [
    "STYLES",
    "FIGSIZE",
    "paper_axes",
    "plot_equivalent_roughness_levels",
    "plot_receptances",
    "plot_spectra",
    "plot_spectrum_panels",
    "plot_histories",
    "plot_excitation_sweep",
    "plot_four_wheel_sweep",
]

#: Line styles: the paper's captions use 20 m/s —, 40 m/s ---, 80 m/s ·····; the first to fourth
#: wheels —, ---, -·-, ·····.
STYLES: dict[str, dict] = {
    "20": dict(color="C0", ls="-", lw=1.6),
    "40": dict(color="C1", ls="--", lw=1.6),
    "60": dict(color="C4", ls="-.", lw=1.4),
    "80": dict(color="C2", ls=":", lw=2.2),
    "stat_mid": dict(color="black", ls="-", lw=1.5),
    "stat_sleeper": dict(color="black", ls="--", lw=1.5),
    "mov_mid": dict(color="C3", ls=(0, (9, 3)), lw=1.5),
    "mov_sleeper": dict(color="C0", ls=(0, (3, 2)), lw=1.5),
    "contact": dict(color="C2", ls=":", lw=2.0),
    "wheel": dict(color="C4", ls="-.", lw=1.4),
    "mr_sleeper": dict(color="0.45", ls="-", lw=1.1),
    "mr_mid": dict(color="0.45", ls="-.", lw=1.1),
    "wheel1": dict(color="C0", ls="-", lw=1.6),
    "wheel2": dict(color="C1", ls="--", lw=1.6),
    "wheel3": dict(color="C3", ls="-.", lw=1.6),
    "wheel4": dict(color="C2", ls=":", lw=2.2),
    "reference": dict(color="0.6", ls="-", lw=3.0, alpha=0.55, zorder=1),
}

from ._style import FIGSIZE, TITLE_SIZE, legend_outside, wavelength_ticks


def _plt():
    from ._style import pyplot

    return pyplot()


def paper_axes(title: str | None = None, figsize: tuple[float, float] = FIGSIZE) -> Any:
    """A new figure with one gridded panel, titled like the reproduced figures.

    Parameters
    ----------
    title : str, optional
    figsize : (float, float)
        Figure size [inch].

    Returns
    -------
    matplotlib.axes.Axes
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=figsize, constrained_layout=True)
    if title is not None:
        ax.set_title(title, fontsize=TITLE_SIZE)
    ax.grid(True, which="both", alpha=0.3)
    return ax


def _lines(ax, series: Sequence[Any], marker: str | None = None, semilog: str | None = None) -> None:
    for s in series:
        st = dict(STYLES.get(s.style, {}))
        plot = {"x": ax.semilogx, "xy": ax.loglog}.get(semilog or "", ax.plot)
        plot(s.x, s.y, label=s.label, marker=marker, ms=2.5 if marker else None, **st)


def _freq_axis(ax, fmax: float) -> None:
    ax.set_xlim(0.0, fmax)
    ax.set_xlabel("Frequency [Hz]")


def _sleepers(ax, L: float, x1: float) -> None:
    from ._style import mark_sleepers

    mark_sleepers(ax, 0.0, x1, L)
    pad = 0.015 * x1  # keeps the sleeper lines at the ends visible
    ax.set_xlim(-pad, x1 + pad)
    ax.set_xlabel(f"Wheel position x along the track [m] (sleepers at x = 0 and {L:g} m)")


def _mark(ax, f: float, label: str | None) -> None:
    """A vertical line at frequency `f` [Hz], named in the legend (never written over the curves)."""
    ax.axvline(f, color="0.4", lw=0.8, ls=(0, (1, 2)), zorder=0, label=label)


def plot_equivalent_roughness_levels(series: Sequence[Any], ax: Any = None) -> Any:
    """Equivalent roughness levels [dB re 1 um] against wavelength [m], long to short (paper Fig. 2).

    Parameters
    ----------
    series : sequence
        One curve per speed (``x`` wavelength [m], ``y`` level [dB]).
    ax : matplotlib Axes, optional
        Axes to draw on (default: `paper_axes`).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker="o", semilog="x")
    longest = max(float(np.max(s.x)) for s in series)  # k = 1: the sleeper spacing
    shortest = min(float(np.min(s.x)) for s in series)
    ax.set_xlim(longest * 1.1, shortest / 1.1)
    wavelength_ticks(ax.xaxis, longest, shortest)
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("Wavelength [m] (L/k, long to short)")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    legend_outside(ax, title="wheel speed")
    return ax


def plot_receptances(series: Sequence[Any], letters: dict | None = None, ax: Any = None) -> Any:
    """Receptance magnitudes [m/N] against frequency [Hz], log-log, with lettered features (paper Fig. 3).

    Parameters
    ----------
    series : sequence
        Curves (``x`` frequency [Hz], ``y`` magnitude [m/N]).
    letters : dict, optional
        ``{letter: (curve, frequency [Hz], kind)}`` marked by a vertical line.
    ax : As `plot_equivalent_roughness_levels`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, semilog="xy")
    ax.set_xlim(10, 5000)
    ax.set_ylim(1e-12, 1e-6)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Displacement / force [m/N]")
    for letter, (curve, f, kind) in (letters or {}).items():
        ax.axvline(f, color="0.35", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.text(f, 1.4e-12, f" {letter}\n {f:.0f} Hz", fontsize=8, va="bottom", ha="left", color="0.2")
    legend_outside(ax, where="below", fontsize=7.5, bbox_to_anchor=(0.5, -0.14))
    return ax


def plot_spectra(series: Sequence[Any], excitation_hz: float | None = None, ax: Any = None) -> Any:
    """Force spectra [dB re 1 N, peak 2|P|] against frequency [Hz], 0-3000 Hz (paper Fig. 4).

    Parameters
    ----------
    series : sequence
        One spectrum per speed (``x`` frequency [Hz], ``y`` level of ``2|P|`` [dB re 1 N]).
    excitation_hz : float, optional
        Roughness excitation frequency [Hz], marked.
    ax : As `plot_equivalent_roughness_levels`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker=".")
    _freq_axis(ax, 3000.0)
    ax.set_ylabel("Force amplitude 2|P| [dB re 1 N, peak]")
    if excitation_hz:
        _mark(ax, excitation_hz, f"excitation {excitation_hz:g} Hz")
    lo = min(np.min(s.y[s.x > 0]) for s in series)
    hi = max(np.max(s.y) for s in series)
    ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    legend_outside(ax, title="wheel speed")
    return ax


def plot_spectrum_panels(series: Sequence[Any], excitation_hz: float, title: str, note: str | None = None) -> Any:
    """Force spectra, one panel per speed (paper Figs. 6-8): the blocks ``n/N`` of three speeds interleave.

    Parameters
    ----------
    series, excitation_hz : As `plot_spectra` (``excitation_hz`` required, marked in every panel).
    title : str
    note : str, optional
        Why a case is not drawn (below the title).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _plt()
    n = len(series)
    fig, axes = plt.subplots(n, 1, figsize=(7.2, 1.0 + 2.1 * n), sharex=True, sharey=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    lo = min(np.min(s.y[s.x > 0]) for s in series)
    hi = max(np.max(s.y) for s in series)
    for ax, s in zip(axes, series):
        ax.plot(s.x, s.y, label=s.label, marker=".", ms=3, **STYLES.get(s.style, {}))
        _mark(ax, excitation_hz, f"excitation {excitation_hz:g} Hz")
        ax.grid(True, alpha=0.3)
        legend_outside(ax, fontsize=8.5)
        ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    axes[-1].set_xlim(0.0, 3000.0)
    axes[-1].set_xlabel("Frequency [Hz]")
    fig.supylabel("Force amplitude 2|P| [dB re 1 N, peak]", fontsize=10)
    note = textwrap.fill(note, 110) if note else None
    fig.suptitle(title + (f"\n{note}" if note else ""), fontsize=TITLE_SIZE if not note else 9.0)
    return fig


def plot_histories(series: Sequence[Any], sleeper_spacing: float, dynamic: bool = False, ax: Any = None,
                   note: str | None = None) -> Any:
    """Force position-histories [kN] over one sleeper bay, sleepers and mid-span marked (paper Figs. 5, 10-12).

    Parameters
    ----------
    series : sequence
        One history per case (``x`` position [m] in ``[0, L]``, ``y`` force [kN]).
    sleeper_spacing : float
        ``L`` [m].
    dynamic : bool
        The histories are dynamic forces (static load subtracted).
    ax : As `plot_equivalent_roughness_levels`.
    note : str, optional
        Why a case is not drawn (the legend's title).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    L = sleeper_spacing
    _lines(ax, series)
    _sleepers(ax, L, L)
    ax.axvline(0.5 * L, color="0.75", lw=0.8, ls="--", label=f"mid-span x = {0.5 * L:g} m")
    ax.set_ylabel("Dynamic wheel/rail force [kN]" if dynamic else "Wheel/rail force [kN]")
    # below the axes: the histories fill the whole frame (Figs. 10-11 oscillate over the full height)
    entries = len(ax.get_legend_handles_labels()[0])
    legend_outside(ax, where="below", fontsize=8, bbox_to_anchor=(0.5, -0.16), ncol=4 if entries <= 4 else 3,
                   title=textwrap.fill(note, 120) if note else None, title_fontsize=8)
    return ax


def plot_excitation_sweep(series: Sequence[Any], ax: Any = None) -> Any:
    """Force component at the excitation frequency [dB re 1 N, peak 2|P|] against frequency [Hz] (paper Fig. 9).

    Parameters
    ----------
    series : sequence
        Curves (``x`` frequency [Hz], ``y`` level [dB re 1 N]).
    ax : As `plot_equivalent_roughness_levels`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series)
    _freq_axis(ax, max(s.x.max() for s in series))
    ax.set_ylabel("Excitation component 2|P| [dB re 1 N, peak]")
    legend_outside(ax, where="below", fontsize=8, ncol=2)
    return ax


def plot_four_wheel_sweep(series: Sequence[Any], ax: Any = None) -> Any:
    """Component at the excitation frequency of one wheel of four, 600 Hz marked (paper Figs. 13-16).

    Parameters
    ----------
    series, ax : As `plot_excitation_sweep`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker=".")
    _freq_axis(ax, max(s.x.max() for s in series))
    _mark(ax, 600.0, "600 Hz")
    ax.set_ylabel("Excitation component 2|P| [dB re 1 N, peak]")
    legend_outside(ax, where="below", fontsize=8, ncol=3)
    return ax
