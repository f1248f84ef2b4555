"""Plots of roughness spectra: band levels [dB re 1 um] against wavelength, long to short.

Duck-typed: the functions take any object with ``wavelength_m`` and
``level_db`` (and optionally ``source``), so this module does not depend on
`fourail.roughness`. matplotlib is imported only when a figure is made; the
backend is never set here.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from ..validation import check_positive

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
    """Plot band levels [dB re 1 um] against wavelength, long to short.

    Parameters
    ----------
    spectrum : spectrum-like or iterable of them
        Spectra to draw, one line each: any object with ``wavelength_m``
        (band centres [m], long to short), ``level_db`` (band levels
        [dB re 1 um]) and optionally ``source`` (the line's label), e.g. a
        `fourail.roughness.RoughnessSpectrum`; or a pair of arrays
        ``(wavelength_m, level_db)``.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when omitted.
    speed : float, optional
        Running speed ``c`` [m/s]: adds a secondary axis of frequency
        ``f = c / lambda`` [Hz].
    **kwargs
        Passed to ``ax.plot``.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.

    Raises
    ------
    InputError
        For a non-positive ``speed``.
    """
    spectra = _spectra(spectrum)
    if speed is not None:
        c = check_positive("speed", speed, "m/s")
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots()
    for s in spectra:
        ax.plot(np.asarray(s.wavelength_m) * 100.0, s.level_db, marker="o", label=getattr(s, "source", "") or None, **kwargs)
    ax.set_xscale("log")
    lo, hi = ax.get_xlim()
    if lo < hi:
        ax.set_xlim(hi, lo)
    ax.set_xlabel("wavelength [cm]")
    ax.set_ylabel("roughness level [dB re 1 µm]")
    ax.grid(True, which="both", alpha=0.3)
    if any(getattr(s, "source", "") for s in spectra):
        ax.legend()
    if speed is not None:

        def reciprocal(v, scale):
            # wavelength [cm] <-> frequency [Hz]; matplotlib probes 0 and the
            # reciprocal is infinite there: no warning
            v = np.asarray(v, dtype=float)
            with np.errstate(divide="ignore"):
                return scale / v

        sec = ax.secondary_xaxis(
            "top",
            functions=(lambda lam_cm: reciprocal(lam_cm, 100.0 * c), lambda f: reciprocal(f, 100.0 * c)),
        )
        sec.set_xlabel(f"frequency at {c:g} m/s [Hz]")
    return ax
