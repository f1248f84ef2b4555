"""Plot of receptances: magnitude (log-log) and phase against frequency."""

from __future__ import annotations

from typing import Any

import numpy as np

from ._style import pyplot

__all__ = ["plot_receptance"]


def plot_receptance(frequency_hz: np.ndarray, curves: dict[str, np.ndarray], ax: Any = None,
                    title: str | None = None, marks: dict[str, float] | None = None) -> Any:
    """Receptance magnitude [m/N] (log-log) and phase [deg] against frequency [Hz].

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Frequencies [Hz].
    curves : dict of str to numpy.ndarray
        Label -> complex receptances [m/N] at `frequency_hz` (time factor
        ``exp(+i omega t)``, displacement and force positive downwards).
    ax : pair of matplotlib Axes, optional
        ``(magnitude_axes, phase_axes)`` to draw on; a new figure with two
        panels sharing the frequency axis is made when omitted.
    title : str, optional
        Title of the magnitude panel.
    marks : dict of str to float, optional
        Label -> frequency [Hz] drawn as a vertical line.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The two Axes ``(magnitude, phase)``.
    """
    if ax is None:
        _, (am, ap) = pyplot().subplots(2, 1, figsize=(7.0, 6.0), sharex=True, constrained_layout=True,
                                        gridspec_kw={"height_ratios": [2, 1]})
    else:
        am, ap = ax
    for lab, val in curves.items():
        am.loglog(frequency_hz, np.abs(val), lw=1.2, label=lab)
        ap.semilogx(frequency_hz, np.degrees(np.angle(val)), lw=1.0)
    for lab, f in (marks or {}).items():
        for a in (am, ap):
            a.axvline(f, color="0.4", lw=0.7, ls="--")
        am.annotate(lab, (f, am.get_ylim()[1]), textcoords="offset points", xytext=(2, -10), fontsize="small")
    am.set_ylabel("Receptance |α| [m/N]")
    ap.set_ylabel("Phase [°]")
    ap.set_xlabel("Frequency [Hz]")
    for a in (am, ap):
        a.grid(True, which="both", alpha=0.3)
    am.legend(fontsize="small")
    if title:
        am.set_title(title)
    return np.array([am, ap], dtype=object)
