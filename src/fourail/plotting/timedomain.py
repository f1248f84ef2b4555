"""Plots of time-domain histories (matplotlib imported when a plot is made)."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ._style import curve_style, legend_outside, mark_sleepers, new_axes, next_curve, set_title

__all__ = ["plot_contact_force"]


def plot_contact_force(
    positions: Sequence[np.ndarray],
    forces: Sequence[np.ndarray],
    labels: Sequence[str] | None = None,
    ax: Any = None,
    *,
    sleeper_spacing: float | None = None,
    speed: float | None = None,
    title: str | None = None,
    what: str | None = None,
) -> Any:
    """Contact force [kN] against wheel position [m], one line per wheel, sleepers marked.

    Histories of any model can share an Axes (e.g. the time-domain model's and the Fourier-series method's).

    Parameters
    ----------
    positions, forces : sequence of numpy.ndarray
        Wheel positions ``x`` [m] and compressive contact force ``P`` [N] there, one array per wheel.
    labels : sequence of str, optional
        Legend entry of each wheel.
    ax, title : As `plot_force_spectrum`.
    sleeper_spacing : float, optional
        ``L`` [m]: sleepers ``x = jL`` are marked.
    speed : float, optional
        Running speed [m/s], named in the panel title.
    what : str, optional
        The panel's own title (default ``"Wheel/rail contact force"`` and the speed), e.g. naming the model.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    labels = list(labels) if labels is not None else [f"wheel {l + 1}" for l in range(len(positions))]
    lo, hi = np.inf, -np.inf
    i0 = next_curve(ax)
    for i, (x, p, label) in enumerate(zip(positions, forces, labels)):
        x = np.asarray(x, dtype=float)
        every = max(1, x.size // 8)
        j = i0 + i
        ax.plot(x, np.asarray(p) / 1e3, label=label, markevery=(j * every // 4 % every, every), **curve_style(j))
        if x.size:
            lo, hi = min(lo, float(x.min())), max(hi, float(x.max()))
    if sleeper_spacing is not None and np.isfinite(lo) and hi > lo:
        mark_sleepers(ax, lo, hi, sleeper_spacing)
    ax.set_xlabel("Wheel position x [m]" + (f" (sleepers at x = jL, L = {sleeper_spacing:g} m)"
                                            if sleeper_spacing is not None else ""))
    ax.set_ylabel("Contact force P [kN]")
    if what is None:
        what = "Wheel/rail contact force" + (f", {speed:g} m/s" if speed is not None else "")
    set_title(ax, what, title)
    legend_outside(ax, case=title)
    return ax
