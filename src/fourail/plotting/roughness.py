"""Plots of roughness spectra: band levels [dB re 1 µm] against wavelength, long to short.

Duck-typed: any object with ``wavelength_m`` and ``level_db`` (optionally ``name``, ``source``) will do.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from ..errors import InputError
from ._levels import wavelength_levels
from ._style import new_axes, set_title

__all__ = ["plot_spectrum", "legend_name"]


def _spectra(spectrum: Any) -> list[Any]:
    """The spectra to draw: one spectrum-like object, a ``(wavelength_m, level_db)`` pair, or an iterable of them."""
    if hasattr(spectrum, "wavelength_m") and hasattr(spectrum, "level_db"):
        return [spectrum]
    items = list(spectrum)
    if len(items) == 2 and not any(hasattr(v, "wavelength_m") for v in items) and np.ndim(items[0]) == 1:
        return [SimpleNamespace(wavelength_m=items[0], level_db=items[1], source="")]
    return [s if hasattr(s, "wavelength_m") else SimpleNamespace(wavelength_m=s[0], level_db=s[1], source="")
            for s in items]


#: Longest legend label taken from a spectrum's ``source`` [characters] (a long label squeezes the axes away).
LABEL_WIDTH = 40


def legend_name(spectrum: Any) -> str:
    """Legend label of a spectrum: its ``name``, else the first line of its ``source`` cut to `LABEL_WIDTH`.

    Parameters
    ----------
    spectrum : spectrum-like
        Any object with optional ``name`` and ``source`` strings.

    Returns
    -------
    str
        Possibly empty.
    """
    name = str(getattr(spectrum, "name", "") or "").strip()
    if name:
        return name
    lines = str(getattr(spectrum, "source", "") or "").strip().splitlines()
    first = lines[0].strip() if lines else ""
    if len(first) <= LABEL_WIDTH:
        return first
    cut = first[:LABEL_WIDTH].rsplit(" ", 1)[0].rstrip(" ,;:(")
    return cut + "…"


def plot_spectrum(
    spectrum: Any,
    ax: Any = None,
    speed: float | None = None,
    *,
    title: str | None = None,
    **kwargs: Any,
) -> Any:
    """Plot band levels [dB re 1 µm] against wavelength, long to short.

    Parameters
    ----------
    spectrum : spectrum-like or iterable of them
        One line each: an object with ``wavelength_m`` (band centres [m], long to short), ``level_db``
        [dB re 1 µm] and optionally ``name`` or ``source`` (see `legend_name`), e.g. a
        `fourail.roughness.RoughnessSpectrum`; or a pair of arrays ``(wavelength_m, level_db)``.
    ax : As `plot_force_spectrum`.
    speed : float, optional
        Running speed ``c`` [m/s], > 0: adds a secondary axis of frequency ``c / lambda`` [Hz].
    title : str, optional
        The case's title, above the panel's own (``"Roughness in 1/3-octave bands"``).
    **kwargs
        Passed to ``ax.plot``; ``label`` (a string, or one per spectrum) replaces the spectra's names.

    Returns
    -------
    matplotlib.axes.Axes
    """
    spectra = _spectra(spectrum)
    if ax is None:
        ax = new_axes()
    label = kwargs.pop("label", None)
    labels = [label] * len(spectra) if isinstance(label, str) or label is None else list(label)
    if len(labels) != len(spectra):
        raise InputError(f"label: one label per spectrum ({len(spectra)}), got {len(labels)}")
    curves = [(s.wavelength_m, s.level_db, legend_name(s) if lab is None else lab)
              for s, lab in zip(spectra, labels)]
    wavelength_levels(ax, curves, speed=speed, **kwargs)
    set_title(ax, "Roughness in 1/3-octave bands" + (f", frequency at {speed:g} m/s" if speed else ""), title)
    return ax
