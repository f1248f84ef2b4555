"""Plots of the reference paper's figures (used by `fourail.reproduce`; matplotlib imported on use).

The functions draw curves given as *series*: objects with ``label``, ``x``,
``y`` (arrays) and ``style`` (a key of `STYLES`), as the reproduction's
figure data hold them. Each takes ``ax=None`` (a new figure of `FIGSIZE` is
made when none is given) and returns the Axes it drew on, except
`plot_spectrum_panels`, which draws one panel per series and returns the
Figure.
"""

from __future__ import annotations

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

FIGSIZE = (7.2, 4.4)



def _plt():
    from ._style import pyplot

    return pyplot()


def paper_axes(title: str | None = None, figsize: tuple[float, float] = FIGSIZE) -> Any:
    """A new figure with one gridded panel, titled like the reproduced figures.

    Parameters
    ----------
    title : str, optional
        Panel title.
    figsize : (float, float)
        Figure size [inch].

    Returns
    -------
    matplotlib Axes
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=figsize, constrained_layout=True)
    if title is not None:
        ax.set_title(title, fontsize=10.5)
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
    ax.set_xlabel("Wheel position x along the track [m] (sleepers at x = 0 and 0.6 m)")


def plot_equivalent_roughness_levels(series: Sequence[Any], ax: Any = None) -> Any:
    """Equivalent roughness levels [dB re 1 um] against wavelength [m], long to short (paper Fig. 2).

    Parameters
    ----------
    series : sequence
        One curve per speed (``x`` wavelength [m], ``y`` level [dB]).
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker="o", semilog="x")
    ax.invert_xaxis()
    ticks = [0.6, 0.3, 0.2, 0.1, 0.05, 0.03, 0.02, 0.012]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("Wavelength [m] (L/k, long to short)")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    ax.legend(title="wheel speed")
    return ax


def plot_receptances(series: Sequence[Any], letters: dict | None = None, ax: Any = None) -> Any:
    """Receptance magnitudes [m/N] against frequency [Hz], log-log, with lettered features (paper Fig. 3).

    Parameters
    ----------
    series : sequence
        Curves (``x`` frequency [Hz], ``y`` magnitude [m/N]).
    letters : dict, optional
        ``{letter: (curve, frequency [Hz], kind)}`` marked by a vertical line.
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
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
    ax.legend(fontsize=7.5, loc="upper right", ncol=2)
    return ax


def plot_spectra(series: Sequence[Any], excitation_hz: float | None = None, ax: Any = None) -> Any:
    """Force spectra [dB re 1 N] against frequency [Hz], 0-3000 Hz (paper Fig. 4).

    Parameters
    ----------
    series : sequence
        One spectrum per speed (``x`` frequency [Hz], ``y`` level of ``2|P|`` [dB re 1 N]).
    excitation_hz : float, optional
        Roughness excitation frequency [Hz], marked.
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker=".")
    _freq_axis(ax, 3000.0)
    ax.set_ylabel("Force amplitude 2|P| [dB re 1 N]")
    if excitation_hz:
        ax.axvline(excitation_hz, color="0.4", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.annotate(f"excitation {excitation_hz:g} Hz", (excitation_hz, 0.03), xycoords=("data", "axes fraction"),
                    xytext=(4, 0), textcoords="offset points", fontsize=8, color="0.3")
    lo = min(np.min(s.y[s.x > 0]) for s in series)
    hi = max(np.max(s.y) for s in series)
    ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    ax.legend(title="wheel speed")
    return ax


def plot_spectrum_panels(series: Sequence[Any], excitation_hz: float, title: str) -> Any:
    """Force spectra, one panel per speed (paper Figs. 6-8).

    The discrete spectra of a harmonic railhead interleave the blocks
    ``n/N``, which a single panel of three speeds makes hard to read.

    Parameters
    ----------
    series : sequence
        One spectrum per speed (``x`` frequency [Hz], ``y`` level [dB re 1 N]).
    excitation_hz : float
        Roughness excitation frequency [Hz], marked in every panel.
    title : str
        Figure title.

    Returns
    -------
    matplotlib Figure
    """
    plt = _plt()
    n = len(series)
    fig, axes = plt.subplots(n, 1, figsize=(7.2, 1.0 + 2.1 * n), sharex=True, sharey=True, constrained_layout=True)
    axes = np.atleast_1d(axes)
    lo = min(np.min(s.y[s.x > 0]) for s in series)
    hi = max(np.max(s.y) for s in series)
    for ax, s in zip(axes, series):
        ax.plot(s.x, s.y, label=s.label, marker=".", ms=3, **STYLES.get(s.style, {}))
        ax.axvline(excitation_hz, color="0.4", lw=0.8, ls=(0, (1, 2)), zorder=0)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8.5)
        ax.set_ylim(max(lo - 5, -20.0), hi + 6)
    axes[0].annotate(f"excitation {excitation_hz:g} Hz", (excitation_hz, 0.06), xycoords=("data", "axes fraction"),
                     xytext=(4, 0), textcoords="offset points", fontsize=8, color="0.3")
    axes[-1].set_xlim(0.0, 3000.0)
    axes[-1].set_xlabel("Frequency [Hz]")
    fig.supylabel("Force amplitude 2|P| [dB re 1 N]", fontsize=10)
    fig.suptitle(title, fontsize=10.5)
    return fig


def plot_histories(series: Sequence[Any], sleeper_spacing: float, dynamic: bool = False, ax: Any = None) -> Any:
    """Force position-histories [kN] over one sleeper bay, sleepers and mid-span marked (paper Figs. 5, 10-12).

    Parameters
    ----------
    series : sequence
        One history per case (``x`` position [m] in ``[0, L]``, ``y`` force [kN]).
    sleeper_spacing : float
        ``L`` [m].
    dynamic : bool
        The histories are dynamic forces (static load subtracted).
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
    """
    ax = paper_axes() if ax is None else ax
    L = sleeper_spacing
    _lines(ax, series)
    _sleepers(ax, L, L)
    ax.axvline(0.5 * L, color="0.75", lw=0.8, ls="--")
    ax.annotate("mid-span", (0.5 * L, 0.02), xycoords=("data", "axes fraction"), xytext=(3, 0),
                textcoords="offset points", fontsize=8, color="0.4")
    ax.set_ylabel("Dynamic wheel/rail force [kN]" if dynamic else "Wheel/rail force [kN]")
    # below the axes: the histories fill the whole frame (Figs. 10-11 oscillate over the full height)
    entries = len(ax.get_legend_handles_labels()[0])
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4 if entries <= 4 else 3,
              frameon=False)
    return ax


def plot_excitation_sweep(series: Sequence[Any], ax: Any = None) -> Any:
    """Force component at the excitation frequency [dB re 1 N] against frequency [Hz] (paper Fig. 9).

    Parameters
    ----------
    series : sequence
        Curves (``x`` frequency [Hz], ``y`` level [dB re 1 N]).
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series)
    _freq_axis(ax, max(s.x.max() for s in series))
    ax.set_ylabel("Component at the excitation frequency [dB re 1 N]")
    ax.legend(fontsize=8, loc="lower right")
    return ax


def plot_four_wheel_sweep(series: Sequence[Any], ax: Any = None) -> Any:
    """Component at the excitation frequency of one wheel of four, 600 Hz marked (paper Figs. 13-16).

    Parameters
    ----------
    series : sequence
        Curves (``x`` frequency [Hz], ``y`` level [dB re 1 N]).
    ax : matplotlib Axes, optional
        Axes to draw on.

    Returns
    -------
    matplotlib Axes
    """
    ax = paper_axes() if ax is None else ax
    _lines(ax, series, marker=".")
    _freq_axis(ax, max(s.x.max() for s in series))
    ax.axvline(600.0, color="0.4", lw=0.8, ls=(0, (1, 2)))
    ax.annotate("600 Hz", (600.0, 0.03), xycoords=("data", "axes fraction"), xytext=(3, 0),
                textcoords="offset points", fontsize=8, color="0.3")
    ax.set_ylabel("Component at the excitation frequency [dB re 1 N]")
    ax.legend(fontsize=8, loc="lower right")
    return ax
