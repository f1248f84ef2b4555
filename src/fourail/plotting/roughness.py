"""Plots of roughness spectra: band levels [dB re 1 µm] against wavelength, long to short.

Duck-typed: the functions take any object with ``wavelength_m`` and
``level_db`` (and optionally ``source``), so this module does not depend on
`fourail.roughness`. matplotlib is imported only when a figure is made; the
backend is never set here.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from ..errors import InputError
from ._levels import wavelength_levels
from ._style import new_axes

__all__ = ["plot_spectrum"]


def _spectra(spectrum: Any) -> list[Any]:
    """The spectra to draw: one spectrum-like object, a ``(wavelength_m, level_db)`` pair, or an iterable of them."""
    if hasattr(spectrum, "wavelength_m") and hasattr(spectrum, "level_db"):
        return [spectrum]
    items = list(spectrum)
    if len(items) == 2 and not any(hasattr(v, "wavelength_m") for v in items) and np.ndim(items[0]) == 1:
        return [SimpleNamespace(wavelength_m=items[0], level_db=items[1], source="")]
    return [s if hasattr(s, "wavelength_m") else SimpleNamespace(wavelength_m=s[0], level_db=s[1], source="")
            for s in items]


def plot_spectrum(
    spectrum: Any,
    ax: Any = None,
    speed: float | None = None,
    **kwargs: Any,
) -> Any:
    """Plot band levels [dB re 1 µm] against wavelength, long to short.

    Parameters
    ----------
    spectrum : spectrum-like or iterable of them
        Spectra to draw, one line each: any object with ``wavelength_m``
        (band centres [m], long to short), ``level_db`` (band levels
        [dB re 1 µm]) and optionally ``source`` (the line's label), e.g. a
        `fourail.roughness.RoughnessSpectrum`; or a pair of arrays
        ``(wavelength_m, level_db)``.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    speed : float, optional
        Running speed ``c`` [m/s]: adds a secondary axis of frequency
        ``f = c / lambda`` [Hz].
    **kwargs
        Passed to ``ax.plot``; ``label`` (a string, or one per spectrum)
        replaces the spectra's ``source`` as the line labels.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.

    Raises
    ------
    InputError
        For a non-positive ``speed``, or a list of labels not one per spectrum.
    """
    spectra = _spectra(spectrum)
    if ax is None:
        ax = new_axes()
    label = kwargs.pop("label", None)
    labels = [label] * len(spectra) if isinstance(label, str) or label is None else list(label)
    if len(labels) != len(spectra):
        raise InputError(f"label: one label per spectrum ({len(spectra)}), got {len(labels)}")
    curves = [(s.wavelength_m, s.level_db, getattr(s, "source", "") if lab is None else lab)
              for s, lab in zip(spectra, labels)]
    return wavelength_levels(ax, curves, speed=speed, **kwargs)
