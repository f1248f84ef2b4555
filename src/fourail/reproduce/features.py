"""Features of computed spectra and receptances that the checks compare with the paper's statements."""

from __future__ import annotations

import math

import numpy as np

from ..bands import level_db

__all__ = ["db", "dynamic_spectrum", "peak_prominence", "dip_depth", "local_extrema", "receptance_features",
           "PAPER_FEATURES"]


def db(amplitude: np.ndarray, reference: float = 1.0) -> np.ndarray:
    """Level ``20 log10(|amplitude| / reference)`` [dB] (`fourail.bands.level_db`), floored at -300 dB.

    Parameters
    ----------
    amplitude : array_like
        Amplitudes (e.g. ``2|P|`` [N]).
    reference : float
        Reference in the unit of ``amplitude``.

    Returns
    -------
    numpy.ndarray or float
    """
    ratio = np.maximum(np.abs(amplitude) / reference, 1e-15)
    return level_db(ratio * ratio, 1.0)

def dynamic_spectrum(result, wheel: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] and levels of ``2|P|`` [dB re 1 N] of the components above 1e-9 of the static load.

    Parameters
    ----------
    result : InteractionResult
    wheel : int
        Wheel index.

    Returns
    -------
    f, level : numpy.ndarray
    """
    f, a, _ = result.spectrum(wheel)
    keep = a > 1e-9 * result.wheels[wheel].static_load
    return f[keep], db(a[keep])

def peak_prominence(f: np.ndarray, lev: np.ndarray, band: tuple[float, float],
                    context: tuple[float, float]) -> tuple[float, float]:
    """Frequency [Hz] of the highest level in ``band`` and its prominence [dB], the smaller drop to either side.

    Parameters
    ----------
    f, lev : numpy.ndarray
        Frequencies [Hz] and levels [dB].
    band, context : (float, float)
        Band [Hz] searched, and range [Hz] of the minima on either side.

    Returns
    -------
    frequency, prominence : float
        NaN frequency for an empty band; a monotonic slope has prominence 0.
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
    """Frequency [Hz] of the lowest level in ``band`` and its depth [dB] below the highest level on either side.

    Parameters
    ----------
    f, lev, band, context : As `peak_prominence`.

    Returns
    -------
    frequency, depth : float
    """
    return peak_prominence(f, -lev, band, context)

def local_extrema(f: np.ndarray, y: np.ndarray) -> list[tuple[float, str]]:
    """Interior local maxima and minima of ``|y|``, refined by a parabola in ``(log f, log |y|)``.

    Parameters
    ----------
    f, y : numpy.ndarray
        Frequencies [Hz], increasing, > 0, and values on them (complex allowed).

    Returns
    -------
    list of (float, str)
        ``(frequency, "peak" | "dip")``.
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

    A letter takes the extremum of the stated kind nearest in log frequency to the stated one, D on the
    mid-span curve (the pinned-pinned mode has its antinode there).

    Parameters
    ----------
    f, sleeper, mid : numpy.ndarray
        Frequencies [Hz] and point receptances [m/N] above a sleeper and at mid-span.

    Returns
    -------
    dict
        ``{"extrema": [(curve, frequency, kind)], "letters": {letter: (curve, frequency, kind)}}``.
    """
    ext = [("sleeper", fr, k) for fr, k in local_extrema(f, sleeper)] + \
          [("mid-span", fr, k) for fr, k in local_extrema(f, mid)]
    letters = {}
    for letter, (kind, f_paper, _) in PAPER_FEATURES.items():
        cand = [e for e in ext if e[2] == kind and (letter != "D" or e[0] == "mid-span")]
        if cand:
            letters[letter] = min(cand, key=lambda e: abs(math.log(e[1] / f_paper)))
    return {"extrema": sorted(ext, key=lambda e: e[1]), "letters": letters}
