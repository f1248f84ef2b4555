"""Numbers of the paper's Figs. 12-16: the locomotive's four wheels at 40 m/s."""

from __future__ import annotations

import numpy as np

from .cases import Cases
from .features import db
from .figure_data import FigureData, Series, history_positions
from .settings import FOUR_WHEEL_SPEED

__all__ = ["fig12", "fig13", "fig14", "fig15", "fig16", "WHEEL_NAMES"]


WHEEL_NAMES = ("first", "second", "third", "fourth")

def fig12(cases: Cases) -> FigureData:
    """Fig. 12: four wheels at 40 m/s, smooth rail, position-histories over the observation bay.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    FigureData
    """
    c = FOUR_WHEEL_SPEED
    fd = FigureData("fig12", f"Wheel/rail force position-histories of the locomotive's four wheels at {c:g} m/s over "
                    "the same (observation) sleeper bay, smooth railhead; the single wheel of Fig. 5 for reference.",
                    ["wheel", "position_a_m", "x_m", "force_n"])
    x = history_positions(cases)
    res = cases.smooth(c, "locomotive")
    for l, w in enumerate(res.wheels):
        p = res.position_history(x, l)
        fd.rows.extend([l, w.position, float(xi), float(pi)] for xi, pi in zip(x, p))  # wheels from 0
        fd.series.append(Series(f"{WHEEL_NAMES[l]} wheel (a = {w.position:g} m)", x, p / 1e3, f"wheel{l + 1}"))
    single = cases.smooth(c).position_history(x, 0)
    fd.rows.extend(["single", 0.0, float(xi), float(pi)] for xi, pi in zip(x, single))
    fd.series.append(Series("single wheel (Fig. 5)", x, single / 1e3, "reference"))
    return fd

def _four_wheel_sweep(cases: Cases, name: str, wheel: int) -> FigureData:
    c = FOUR_WHEEL_SPEED
    bays = cases.settings.four_wheel_bays
    sw = cases.sweep(c, "locomotive", bays)
    ref = cases.sweep(c, "single", bays)
    fd = FigureData(name, f"Force component at the excitation frequency of the {WHEEL_NAMES[wheel]} wheel of four "
                    f"moving at {c:g} m/s, sinusoidal railhead of amplitude 10 um (roughness part); the single wheel "
                    "at the same frequencies for reference.",
                    ["case", "frequency_hz", "amplitude_n", "level_db_peak_re_1n", "total_amplitude_n"])
    for label, s, l in (("four wheels", sw, wheel), ("single wheel", ref, 0)):
        a = s.force_amplitude()[:, l]
        tot = s.force_amplitude(total=True)[:, l]
        fd.rows.extend([label, float(fi), float(ai), float(db(ai)), float(ti)]
                       for fi, ai, ti in zip(s.frequency_hz, a, tot))
    fd.series.append(Series(f"{WHEEL_NAMES[wheel]} wheel of four", sw.frequency_hz,
                            db(sw.force_amplitude()[:, wheel]), f"wheel{wheel + 1}"))
    fd.series.append(Series("single wheel (Fig. 9)", ref.frequency_hz, db(ref.force_amplitude()[:, 0]),
                            "reference"))
    fd.meta["wheel"] = wheel
    return fd

def fig13(cases: Cases) -> FigureData:
    """Fig. 13: first wheel of four, component at the excitation frequency.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    FigureData
    """
    return _four_wheel_sweep(cases, "fig13", 0)

def fig14(cases: Cases) -> FigureData:
    """Fig. 14: second wheel of four, component at the excitation frequency.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    FigureData
    """
    return _four_wheel_sweep(cases, "fig14", 1)

def fig15(cases: Cases) -> FigureData:
    """Fig. 15: third wheel of four, component at the excitation frequency.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    FigureData
    """
    return _four_wheel_sweep(cases, "fig15", 2)

def fig16(cases: Cases) -> FigureData:
    """Fig. 16: fourth wheel of four, component at the excitation frequency.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    FigureData
    """
    return _four_wheel_sweep(cases, "fig16", 3)
