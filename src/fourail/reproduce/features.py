"""Features of computed spectra and receptances that the checks compare with the paper's statements.

Levels in dB re 1 N (or re 1 m/N for receptances) through `fourail.bands.level_db`.
"""

from __future__ import annotations

import math

import numpy as np

from ..bands import level_db

__all__ = ["db", "dynamic_spectrum", "peak_prominence", "dip_depth", "local_extrema", "receptance_features",
           "PAPER_FEATURES"]


def db(amplitude: np.ndarray, reference: float = 1.0) -> np.ndarray:
    """Level of an amplitude, ``20 log10(|amplitude| / reference)`` [dB], floored at -300 dB.

    Parameters
    ----------
    amplitude : array_like
        Amplitudes (e.g. ``2|P|`` [N]).
    reference : float
        Reference in the unit of `amplitude` (1 N for forces).

    Returns
    -------
    numpy.ndarray or float
        Level [dB re `reference`] (`fourail.bands.level_db` of the amplitude squared).
    """
    ratio = np.maximum(np.abs(amplitude) / reference, 1e-15)
    return level_db(ratio * ratio, 1.0)

def dynamic_spectrum(result, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Dynamic force spectrum of a solved case, zero components dropped.

    Parameters
    ----------
    result : InteractionResult
        A solved case.
    wheel : int
        Wheel index.

    Returns
    -------
    f : numpy.ndarray
        Frequencies [Hz] of the components above 1e-9 of the static load.
    level : numpy.ndarray
        Their levels [dB re 1 N] of the single-sided amplitude ``2|P|``.
    """
    f, a, _ = result.spectrum(wheel)
    keep = a > 1e-9 * result.wheels[wheel].static_load
    return f[keep], db(a[keep])

def peak_prominence(f: np.ndarray, lev: np.ndarray, band: tuple[float, float],
                    context: tuple[float, float]) -> tuple[float, float]:
    """Highest level in a band and how far it stands above the lowest level on each side.

    Parameters
    ----------
    f, lev : numpy.ndarray
        Frequencies [Hz] and levels [dB].
    band : (float, float)
        Band [Hz] searched for the peak.
    context : (float, float)
        Range [Hz] over which the minima on either side are taken.

    Returns
    -------
    frequency : float
        Of the highest level in `band` [Hz] (NaN if the band is empty).
    prominence : float
        The smaller of the two drops [dB]; a monotonic slope gives 0.
    """
    inb = (f >= band[0]) & (f <= band[1])
    if not np.any(inb):
        return math.nan, math.nan
    i = np.nonzero(inb)[0][np.argmax(lev[inb])]
    left = (f >= context[0]) & (f < f[i])
    right = (f > f[i]) & (f <= context[1])
    if not np.any(left) or not np.any(right):
        return float(f[i]), 0.0
    return float(f[i]), float(max(0.0, min(lev[i] - lev[left].min(), lev[i] - lev[right].min())))

def dip_depth(f: np.ndarray, lev: np.ndarray, band: tuple[float, float],
              context: tuple[float, float]) -> tuple[float, float]:
    """Lowest level in a band and how far [dB] it lies below the highest level on each side.

    Parameters
    ----------
    f, lev : numpy.ndarray
        Frequencies [Hz] and levels [dB].
    band : (float, float)
        Band [Hz] searched for the dip.
    context : (float, float)
        Range [Hz] over which the maxima on either side are taken.

    Returns
    -------
    frequency : float
    depth : float
        [dB].
    """
    return peak_prominence(f, -lev, band, context)

def local_extrema(f: np.ndarray, y: np.ndarray) -> list[tuple[float, str]]:
    """Interior local maxima/minima of ``|y|`` on the grid `f`: ``(frequency, "peak"|"dip")``.

    Each is refined by a parabola through the three points in ``(log f, log |y|)``.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz], increasing, > 0.
    y : numpy.ndarray
        Values on the grid (any unit; complex allowed: ``|y|`` is used).

    Returns
    -------
    list of (float, str)
    """
    a = np.log(np.abs(y))
    lf = np.log(f)
    out = []
    for i in range(1, len(f) - 1):
        kind = "peak" if a[i] > a[i - 1] and a[i] >= a[i + 1] else ("dip" if a[i] < a[i - 1] and a[i] <= a[i + 1] else None)
        if kind is None:
            continue
        x0, x1, x2 = lf[i - 1: i + 2]
        y0, y1, y2 = a[i - 1: i + 2]
        den = (x0 - x1) * (x0 - x2) * (x1 - x2)
        A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
        B = (x2 ** 2 * (y0 - y1) + x1 ** 2 * (y2 - y0) + x0 ** 2 * (y1 - y2)) / den
        xv = -B / (2 * A) if A != 0 else x1
        out.append((float(np.exp(np.clip(xv, x0, x2))), kind))
    return out

#: Features of Fig. 3 the paper's text names: letter -> (kind, stated frequency [Hz], text).
PAPER_FEATURES = {
    "B": ("dip", 266.0, "receptance minimum (peak stiffness) in 200-300 Hz, 266 Hz quoted"),
    "C": ("peak", 500.0, "low stiffness (high receptance) near 500 Hz"),
    "D": ("peak", 1070.0, "first pinned-pinned frequency, about 1070 Hz"),
    "F": ("peak", 2750.0, "second pinned-pinned frequency, 2500-3000 Hz"),
}

def receptance_features(f: np.ndarray, sleeper: np.ndarray, mid: np.ndarray) -> dict:
    """Extrema of the stationary receptances and the ones matching the paper's lettered features.

    Returns ``{"extrema": [(curve, frequency, kind)], "letters": {letter: (curve, frequency, kind)}}``;
    a letter is matched to the extremum of the stated kind nearest (in log frequency) to the stated
    frequency, D on the mid-span curve (the pinned-pinned mode has its antinode there).

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz].
    sleeper : numpy.ndarray
        Stationary point receptance above a sleeper [m/N] on the grid.
    mid : numpy.ndarray
        Stationary point receptance at mid-span [m/N] on the grid.

    Returns
    -------
    dict
    """
    ext = [("sleeper", fr, k) for fr, k in local_extrema(f, sleeper)] + \
          [("mid-span", fr, k) for fr, k in local_extrema(f, mid)]
    letters = {}
    for letter, (kind, f_paper, _) in PAPER_FEATURES.items():
        cand = [e for e in ext if e[2] == kind and (letter != "D" or e[0] == "mid-span")]
        if cand:
            letters[letter] = min(cand, key=lambda e: abs(math.log(e[1] / f_paper)))
    return {"extrema": sorted(ext, key=lambda e: e[1]), "letters": letters}
