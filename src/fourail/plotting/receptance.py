"""Plot of receptances: magnitude (log-log) and unwrapped phase against frequency."""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from ._style import FIGSIZE, curve_style, legend_outside, next_curve, pyplot, set_title

__all__ = ["plot_receptance", "math_label"]


def math_label(label: str) -> str:
    """``"r_-2"`` -> ``"$r_{-2}$"``: a subscripted name as matplotlib math text; other labels unchanged.

    Parameters
    ----------
    label : str

    Returns
    -------
    str
    """
    m = re.fullmatch(r"([A-Za-z]+)_\{?([+-]?\w+)\}?", label)
    return f"${m.group(1)}_{{{m.group(2)}}}$" if m else label


def plot_receptance(frequency_hz: np.ndarray, curves: dict[str, np.ndarray], ax: Any = None,
                    title: str | None = None, marks: dict[str, float] | None = None,
                    ylabel: str = "Receptance |α| [m/N]", case_title: str | None = None) -> Any:
    """Receptance magnitude [m/N] (log-log) and unwrapped phase [deg] against frequency [Hz].

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        Frequencies [Hz].
    curves : dict of str to numpy.ndarray
        Label -> complex receptances [m/N] (time factor ``exp(+i omega t)``, displacement and force
        positive downwards); labels such as ``"r_-2"`` are drawn as math text.
    ax : pair of matplotlib Axes, optional
        ``(magnitude, phase)`` Axes; default a new figure of two panels sharing the frequency axis.
    title, case_title : str, optional
        Title of the magnitude panel, and the case's title above it.
    marks : dict of str to float, optional
        Label -> frequency [Hz] drawn as a vertical line, named in the legend.
    ylabel : str
        Label of the magnitude axis.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The two Axes ``(magnitude, phase)``.
    """
    if ax is None:
        _, (am, ap) = pyplot().subplots(2, 1, figsize=(FIGSIZE[0], 6.0), sharex=True, constrained_layout=True,
                                        gridspec_kw={"height_ratios": [2, 1]})
    else:
        am, ap = ax
    i0 = next_curve(am)
    for i, (lab, val) in enumerate(curves.items()):
        st = curve_style(i0 + i)
        every = max(1, np.size(frequency_hz) // 10)
        val = np.asarray(val)
        am.loglog(frequency_hz, np.abs(val), label=math_label(lab), markevery=(i * every // 6, every), **st)
        ap.semilogx(frequency_hz, np.degrees(np.unwrap(np.angle(val))), markevery=(i * every // 6, every), **st)
    for j, (lab, f) in enumerate((marks or {}).items()):
        for a in (am, ap):
            a.axvline(f, color="0.4", lw=0.7, ls=(0, (1 + j, 2)), label=f"{lab} ({f:g} Hz)" if a is am else None)
    am.set_ylabel(ylabel)
    ap.set_ylabel("Phase, unwrapped [°]")
    ap.set_xlabel("Frequency [Hz]")
    for a in (am, ap):
        a.grid(True, which="both", alpha=0.3)
    legend_outside(am, case=case_title)
    if title or case_title:
        set_title(am, title or "", case_title)
    return np.array([am, ap], dtype=object)
