"""Plots of a solved interaction: force spectrum, force position-history, equivalent roughness.

Each takes any object with the reading methods of `fourail.results.InteractionResult` (``spectrum``,
``position_history``, ``equivalent_roughness_levels``, ``wheels``, ``speed``, ``sleeper_spacing``).
The force spectrum is discrete: its components are drawn as stems, never joined by lines.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._style import (CURVE_GID, CURVE_STYLES, FLOOR_DB, curve_style, legend_outside, mark_sleepers, new_axes, next_curve, panel_axes,
                     set_title, stems, wavelength_ticks)

__all__ = ["plot_force_spectrum", "plot_position_history", "plot_equivalent_roughness"]


def _label(result: Any, labels: Sequence[str] | None, i: int, l: int, text: str, label: str | None = None) -> str | None:
    """Legend entry of wheel `l` (the `i`-th drawn): ``labels[i]``, else `label` (and the wheel), else `text`."""
    if labels:
        return labels[i]
    if label:
        return f"{label}, {text}" if len(result.wheels) > 1 else label
    return text if len(result.wheels) > 1 else None


def plot_force_spectrum(result: Any, wheels: Sequence[int] | None = None, ax: Any = None,
                        labels: Sequence[str] | None = None, fmax: float | None = None,
                        title: str | None = None, label: str | None = None) -> Any:
    """Single-sided amplitudes ``2|P|`` [N] of the dynamic force against frequency [Hz] (log-log stems).

    Components more than `fourail.plotting._style.FLOOR_DB` below the largest are not drawn (numerical noise).

    Parameters
    ----------
    result : InteractionResult
    wheels : sequence of int, optional
        Wheel indices (0-based) to draw; default all.
    ax : matplotlib Axes, optional
        Axes to draw on; default a new figure.
    labels : sequence of str, optional
        Legend labels, one per wheel drawn (default: the wheel and its position).
    fmax : float, optional
        Highest frequency drawn [Hz].
    title, label : str, optional
        The case's title, drawn above the panel's own, and the result's name in the legend (with several
        wheels ``"<label>, wheel l ..."``), to tell results drawn on one Axes apart.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    wheels = list(range(len(result.wheels)) if wheels is None else wheels)
    spectra = []
    for l in wheels:
        f, a, _ = result.spectrum(l)
        sel = (f > 0) & (f <= (np.inf if fmax is None else fmax))
        spectra.append((f[sel], a[sel]))
    top = max((float(a.max()) for _, a in spectra if a.size), default=0.0)
    floor = top * 10.0 ** (-FLOOR_DB / 20.0) if top > 0 else 1e-6
    i0 = next_curve(ax)
    for i, (l, (f, a)) in enumerate(zip(wheels, spectra)):
        keep = a >= floor
        lab = _label(result, labels, i, l, f"wheel {l} (a = {result.wheels[l].position:g} m)", label)
        stems(ax, f[keep], a[keep], floor, curve_style(i0 + i), label=lab)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(bottom=min(floor, ax.get_ylim()[0]) if i0 else floor)  # a second result keeps the first's stems
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Force amplitude 2|P| [N]")
    set_title(ax, f"Wheel/rail force spectrum (discrete components), {result.speed:g} m/s", title)
    legend_outside(ax, case=None if label or labels else title)
    return ax


def plot_position_history(result: Any, bays: int = 1, wheels: Sequence[int] | None = None, ax: Any = None,
                          labels: Sequence[str] | None = None, samples_per_bay: int = 300,
                          dynamic_only: bool = False, title: str | None = None, label: str | None = None,
                          panels: bool = False) -> Any:
    """Force [kN] of each wheel against its position along the track, sleepers marked.

    Parameters
    ----------
    result, wheels, ax, labels, title, label : As `plot_force_spectrum`.
    bays : int
        Number of sleeper bays drawn, from ``x = 0``.
    samples_per_bay : int
        Points per bay.
    dynamic_only : bool
        Subtract the static load.
    panels : bool
        One panel per wheel (a new figure, ``ax`` not used), sharing both axes, each wheel a plain line:
        wheels whose histories nearly coincide (a bogie) stay readable.

    Returns
    -------
    matplotlib.axes.Axes or numpy.ndarray of them
        The Axes; with ``panels`` the panels, top to bottom.
    """
    wheels = list(range(len(result.wheels)) if wheels is None else wheels)
    if panels:
        axes = panel_axes(len(wheels))
        for i, (a, l) in enumerate(zip(axes, wheels)):
            name = labels[i] if labels else f"{label + ', ' if label else ''}wheel {l} (a = {result.wheels[l].position:g} m)"
            plot_position_history(result, bays, [l], ax=a, labels=[name], samples_per_bay=samples_per_bay,
                                  dynamic_only=dynamic_only, title=title if i == 0 else None, label=label)
            curve = [ln for ln in a.get_lines() if ln.get_gid() == CURVE_GID][-1]
            curve.set(marker="None", color=CURVE_STYLES[i % len(CURVE_STYLES)]["color"], ls="-")  # a plain line
            if a.get_legend() is not None:
                a.get_legend().remove()
            legend_outside(a, case=title if i == 0 and not label else None)
            a.set_title("")
            if i < len(wheels) - 1:
                a.set_xlabel("")
        set_title(axes[0], f"Wheel/rail force position-history, {result.speed:g} m/s, "
                           f"{len(wheels)} wheels, one panel each", title)
        return axes
    ax = new_axes(ax)
    L = result.sleeper_spacing
    x = np.linspace(0.0, bays * L, bays * samples_per_bay + 1)
    every = max(1, samples_per_bay // 5)
    i0 = next_curve(ax)
    for i, l in enumerate(wheels):
        p = result.position_history(x, l)
        if dynamic_only:
            p = p - result.wheels[l].static_load
        # coinciding histories stay visible: colour, dashes and (staggered) markers differ
        j = i0 + i
        ax.plot(x, p / 1e3, markevery=(j * every // 4 % every, every),
                label=_label(result, labels, i, l, f"wheel {l}", label), **curve_style(j))
    mark_sleepers(ax, x[0], x[-1], L)
    ax.set_xlabel(f"Position of the wheel along the track x [m] (sleepers at x = jL, L = {L:g} m)")
    ax.set_ylabel("Dynamic force [kN]" if dynamic_only else "Wheel/rail force [kN]")
    set_title(ax, f"Wheel/rail force position-history, {result.speed:g} m/s", title)
    legend_outside(ax, case=None if label or labels else title)
    return ax


def plot_equivalent_roughness(result: Any, wheels: Sequence[int] | None = None, ax: Any = None,
                              labels: Sequence[str] | None = None, min_wavelength: float = 0.01,
                              title: str | None = None, label: str | None = None) -> Any:
    """Equivalent roughness levels (paper Eq. 33) [dB re 1 µm] at the wavelengths ``L/k``, long to short.

    Markers on thin lines; the wavelength ticks are ``L/k`` for k = 1, 2, 3, 5, 10, ... whatever ``L``.

    Parameters
    ----------
    result, wheels, ax, labels, title, label : As `plot_force_spectrum`.
    min_wavelength : float
        Shortest wavelength drawn [m] (the axis ends at the shortest there is, ``L/K`` or longer).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    wheels = range(len(result.wheels)) if wheels is None else wheels
    L = result.sleeper_spacing
    i0 = next_curve(ax)
    shortest = L
    for i, l in enumerate(wheels):
        lam, lev = result.equivalent_roughness_levels(l)
        sel = lam >= min_wavelength
        drawn = lam[sel & np.isfinite(lev)]
        shortest = min(shortest, float(drawn.min())) if drawn.size else shortest
        ax.plot(lam[sel], lev[sel], label=_label(result, labels, i, l, f"wheel {l}", label),
                **{**curve_style(i0 + i), "lw": 0.9})
    if i0:  # a second result keeps the first's range
        shortest = min(shortest, ax.get_xlim()[1] * 1.15)
    ax.set_xscale("log")
    ax.set_xlim(L * 1.15, shortest / 1.15)  # to the shortest wavelength drawn (L/K), not beyond
    wavelength_ticks(ax.xaxis, L, shortest)
    ax.set_xlabel(f"Wavelength L/k [m] (L = {L:g} m), long to short")
    ax.set_ylabel("Equivalent roughness level [dB re 1 µm]")
    set_title(ax, f"Roughness equivalent to the moving axle load, {result.speed:g} m/s", title)
    legend_outside(ax, case=None if label or labels else title)
    return ax
