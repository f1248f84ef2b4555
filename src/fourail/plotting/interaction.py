"""Plots of a solved interaction: force spectrum, force position-history, equivalent roughness.

Each takes any object with the reading methods of
`fourail.results.InteractionResult` (``spectrum``, ``position_history``,
``equivalent_roughness_levels``, ``wheels``, ``speed``, ``sleeper_spacing``).
Frequencies in Hz, forces in N (kN for histories), roughness in dB re 1 um
against wavelength, long to short.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._style import AMPLITUDE_FLOOR, mark_sleepers, new_axes

__all__ = ["plot_force_spectrum", "plot_position_history", "plot_equivalent_roughness"]


def _label(result: Any, labels: Sequence[str] | None, i: int, l: int, text: str) -> str | None:
    if labels:
        return labels[i]
    return text if len(result.wheels) > 1 else None


def plot_force_spectrum(result: Any, wheels: Sequence[int] | None = None, ax: Any = None,
                        labels: Sequence[str] | None = None, fmax: float | None = None) -> Any:
    """Single-sided amplitudes ``2|P|`` [N] of the dynamic force against frequency [Hz] (log-log).

    Parameters
    ----------
    result : InteractionResult
        The solved case.
    wheels : sequence of int, optional
        Wheel indices (0-based) to draw; default all.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    labels : sequence of str, optional
        Legend labels, one per wheel drawn (default: the wheel and its position).
    fmax : float, optional
        Highest frequency drawn [Hz].

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        f, a, _ = result.spectrum(l)
        if fmax is not None:
            f, a = f[f <= fmax], a[f <= fmax]
        lab = _label(result, labels, i, l, f"wheel {l + 1} (a = {result.wheels[l].position:g} m)")
        ax.loglog(f, np.maximum(a, AMPLITUDE_FLOOR), marker=".", ms=3, lw=1, label=lab)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Force amplitude 2|P| [N]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Wheel/rail force spectrum, {result.speed:g} m/s")
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    return ax


def plot_position_history(result: Any, bays: int = 1, wheels: Sequence[int] | None = None, ax: Any = None,
                          labels: Sequence[str] | None = None, samples_per_bay: int = 300,
                          dynamic_only: bool = False) -> Any:
    """Force [kN] of each wheel against its position along the track, sleepers marked.

    Parameters
    ----------
    result : InteractionResult
        The solved case.
    bays : int
        Number of sleeper bays drawn, from ``x = 0``.
    wheels : sequence of int, optional
        Wheel indices (0-based) to draw; default all.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    labels : sequence of str, optional
        Legend labels, one per wheel drawn.
    samples_per_bay : int
        Points per bay.
    dynamic_only : bool
        Subtract the static load.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    L = result.sleeper_spacing
    x = np.linspace(0.0, bays * L, bays * samples_per_bay + 1)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        p = result.position_history(x, l)
        if dynamic_only:
            p = p - result.wheels[l].static_load
        ax.plot(x, p / 1e3, lw=1.2, label=_label(result, labels, i, l, f"wheel {l + 1}"))
    mark_sleepers(ax, x[0], x[-1], L)
    ax.set_xlabel("Position of the wheel along the track x [m] (sleepers at x = jL)")
    ax.set_ylabel("Dynamic force [kN]" if dynamic_only else "Wheel/rail force [kN]")
    ax.set_title(f"Wheel/rail force position-history, {result.speed:g} m/s")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_equivalent_roughness(result: Any, wheels: Sequence[int] | None = None, ax: Any = None,
                              labels: Sequence[str] | None = None, min_wavelength: float = 0.01) -> Any:
    """Equivalent roughness levels (paper Eq. 33) [dB re 1 um] against wavelength, long to short.

    Parameters
    ----------
    result : InteractionResult
        The solved case.
    wheels : sequence of int, optional
        Wheel indices (0-based) to draw; default all.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    labels : sequence of str, optional
        Legend labels, one per wheel drawn.
    min_wavelength : float
        Shortest wavelength drawn [m].

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    for i, l in enumerate(wheels):
        lam, lev = result.equivalent_roughness_levels(l)
        sel = lam >= min_wavelength
        ax.semilogx(lam[sel], lev[sel], marker="o", ms=3, lw=1, label=_label(result, labels, i, l, f"wheel {l + 1}"))
    ax.invert_xaxis()
    ax.set_xlabel("Wavelength [m]")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"Roughness equivalent to the moving axle load, {result.speed:g} m/s")
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    return ax
