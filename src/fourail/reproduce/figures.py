"""Numbers of the paper's Figs. 2-16 (no plotting here; see `fourail.reproduce.plots`).

Each ``figNN(cases)`` returns a `FigureData`: the curves to draw and a long
table written as ``figNN.csv`` next to the PNG.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..bands import level_db
from ..receptance.moving import moving_receptance
from ..receptance.stationary import stationary_receptance
from ..solver.moving_roughness import moving_roughness_force
from .cases import Cases
from .settings import FOUR_WHEEL_SPEED, MOVING_LOAD_SPEED, ROUGHNESS_AMPLITUDE, SINGLE_SPEEDS

__all__ = ["Series", "FigureData", "FIGURES", "local_extrema", "receptance_features", "db", "dynamic_spectrum",
           "peak_prominence", "dip_depth"]

#: Upper frequency [Hz] of the force-spectrum plots.
SPECTRUM_MAX_FREQUENCY = 3000.0
#: Samples per bay of the position histories.
HISTORY_SAMPLES = 600
#: Orders m of the time-varying moving-load receptance sum (Fig. 3).
MOVING_ORDERS = np.arange(-20, 21)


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


@dataclass
class Series:
    """One curve: `x`, `y` and the key of its line style (``"20"``, ``"wheel1"``, ...)."""

    label: str
    x: np.ndarray
    y: np.ndarray
    style: str


@dataclass
class FigureData:
    """The numbers of one figure.

    Attributes
    ----------
    name : str
        ``"fig02"`` ... ``"fig16"``.
    caption : str
        The paper's caption (what is drawn).
    header : list of str
        Columns of the CSV (SI units in the names).
    rows : list of list
        CSV rows.
    series : list of Series
        Curves of the plot.
    meta : dict
        Figure-specific extras (marked frequencies, notes).
    """

    name: str
    caption: str
    header: list
    rows: list = field(default_factory=list)
    series: list = field(default_factory=list)
    meta: dict = field(default_factory=dict)

    def write_csv(self, folder: Path) -> Path:
        """Write the figure's table as ``<folder>/<name>.csv`` (header line, then rows; floats to 10 digits).

        Parameters
        ----------
        folder : Path
            Output folder.

        Returns
        -------
        Path
            The file written.
        """
        path = Path(folder) / f"{self.name}.csv"
        with path.open("w", newline="") as fh:
            wr = csv.writer(fh, lineterminator="\n")
            wr.writerow(self.header)
            for row in self.rows:
                wr.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in row])
        return path


def _speed_label(c: float) -> str:
    return f"{c:g} m/s"


# -- Fig. 2 ------------------------------------------------------------------------
def fig02(cases: Cases) -> FigureData:
    """Fig. 2: equivalent roughness levels (Eq. 33) at 20, 40 and 80 m/s.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig02", "Roughness levels equivalent to the moving axle load excitation (Eq. 33), "
                    "one wheel at 20, 40 and 80 m/s.",
                    ["speed_m_s", "order_k", "wavelength_m", "level_db_re_1um"])
    for c in SINGLE_SPEEDS:
        res = cases.smooth(c)
        lam, lev = res.equivalent_roughness_levels(0)
        for k, (l, v) in enumerate(zip(lam, lev), start=1):
            fd.rows.append([c, k, float(l), float(v)])
        fd.series.append(Series(_speed_label(c), lam, lev, f"{c:g}"))
    return fd


# -- Fig. 3 ------------------------------------------------------------------------
def local_extrema(f: np.ndarray, y: np.ndarray) -> list[tuple[float, str]]:
    """Interior local maxima/minima of ``|y|`` on the grid `f`: ``(frequency, "peak"|"dip")``,
    refined by a parabola through the three points in ``(log f, log |y|)``."""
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
    """
    ext = [("sleeper", fr, k) for fr, k in local_extrema(f, sleeper)] + \
          [("mid-span", fr, k) for fr, k in local_extrema(f, mid)]
    letters = {}
    for letter, (kind, f_paper, _) in PAPER_FEATURES.items():
        cand = [e for e in ext if e[2] == kind and (letter != "D" or e[0] == "mid-span")]
        if cand:
            letters[letter] = min(cand, key=lambda e: abs(math.log(e[1] / f_paper)))
    return {"extrema": sorted(ext, key=lambda e: e[1]), "letters": letters}


def moving_load_curves(cases: Cases, speed: float = MOVING_LOAD_SPEED,
                       f_min: float = 10.0, f_max: float = 5000.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Displacement-to-force ratio at a moving harmonic load [m/N] at the instant it passes
    a sleeper (``t = 0``: ``sum_m r_m``) and mid-span (``t = L/2c``: ``sum_m (-1)^m r_m``),
    orders ``m = -20..20``, on the grid ``(j + n/N) c/L`` within ``[f_min, f_max]``."""
    s = cases.settings
    f0 = speed / cases.sleeper_spacing
    N = s.receptance_bays
    j, n = np.meshgrid(np.arange(0, int(f_max / f0) + 2), np.arange(N), indexing="ij")
    f = ((j + n / N) * f0).ravel()
    f = np.sort(f[(f >= f_min) & (f <= f_max)])
    r = np.empty((f.size, MOVING_ORDERS.size), dtype=complex)
    sig = np.round((f / f0) % 1.0 * N).astype(int) % N
    for i, nn in enumerate(np.unique(sig)):
        sel = sig == nn
        r[sel] = moving_receptance(cases.track, speed, 2 * np.pi * f[sel], MOVING_ORDERS,
                                   rtol=s.rtol, extra_segments=s.extra_segments)
        cases.log(f"  moving-load receptance {speed:g} m/s, sigma = {nn}/{N} ({i + 1}/{N})")
    sign = (-1.0) ** MOVING_ORDERS
    return f, r.sum(axis=1), (r * sign[None, :]).sum(axis=1)


def fig03(cases: Cases) -> FigureData:
    """Fig. 3: stationary and moving-load (80 m/s) point receptances, contact spring and wheel.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig03", "Displacement-to-force ratio at the loading point for a stationary load and a load "
                    f"moving at {MOVING_LOAD_SPEED:g} m/s, with the contact-spring and wheel receptances.",
                    ["curve", "frequency_hz", "magnitude_m_per_n", "real_m_per_n", "imag_m_per_n"])
    f = np.geomspace(10.0, 5000.0, 1601)
    L = cases.sleeper_spacing
    st = stationary_receptance(cases.track, 2 * np.pi * f, [0.0, 0.5 * L])
    fm, mov_sleeper, mov_mid = moving_load_curves(cases)
    wheel = cases.wheels("single")[0]
    g = wheel.wheel_receptance(2 * np.pi * f)
    kh = np.full(f.shape, wheel.contact_receptance(), dtype=complex)
    curves = [
        ("stationary load at mid-span", f, st[:, 1], "stat_mid"),
        ("stationary load above a sleeper", f, st[:, 0], "stat_sleeper"),
        (f"load moving at {MOVING_LOAD_SPEED:g} m/s, at mid-span", fm, mov_mid, "mov_mid"),
        (f"load moving at {MOVING_LOAD_SPEED:g} m/s, above a sleeper", fm, mov_sleeper, "mov_sleeper"),
        ("contact spring 1/k_H", f, kh, "contact"),
        ("wheel (rigid mass)", f, g, "wheel"),
    ]
    for label, x, y, style in curves:
        fd.series.append(Series(label, x, np.abs(y), style))
        for xi, yi in zip(x, y):
            fd.rows.append([label, float(xi), float(abs(yi)), float(yi.real), float(yi.imag)])
    fd.meta["features"] = receptance_features(f, st[:, 0], st[:, 1])
    fd.meta["moving_features"] = {
        "sleeper": local_extrema(fm, mov_sleeper), "mid-span": local_extrema(fm, mov_mid)}
    fd.meta["grid"] = (f, st[:, 0], st[:, 1])
    fd.meta["moving"] = (fm, mov_sleeper, mov_mid)
    return fd


# -- spectra -----------------------------------------------------------------------
def _spectrum_rows(fd: FigureData, label_key: float, res, include_static: bool) -> None:
    f, a, ph = res.spectrum(0)
    W = res.wheels[0].static_load
    if include_static and res.axle_load:
        f, a = np.r_[0.0, f], np.r_[W, a]
        ph = np.r_[0.0, ph]
    for fi, ai, pi in zip(f, a, ph):
        fd.rows.append([label_key, float(fi), float(ai), float(db(ai)), float(100 * ai / W), float(pi)])
    # components of blocks without excitation are exactly zero: not drawn (the spectrum is discrete)
    sel = (f <= SPECTRUM_MAX_FREQUENCY) & (a > 1e-9 * W)
    fd.series.append(Series(_speed_label(label_key), f[sel], db(a[sel]), f"{label_key:g}"))


_SPECTRUM_HEADER = ["speed_m_s", "frequency_hz", "amplitude_n", "level_db_re_1n", "percent_of_static_load", "phase_rad"]


def fig04(cases: Cases) -> FigureData:
    """Fig. 4: smooth-rail force spectra at 20, 40 and 80 m/s.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig04", "Wheel/rail force spectrum, one wheel at 20, 40 and 80 m/s, smooth railhead.",
                    list(_SPECTRUM_HEADER))
    for c in SINGLE_SPEEDS:
        _spectrum_rows(fd, c, cases.smooth(c), include_static=False)
    return fd


def _harmonic_spectrum(cases: Cases, name: str, frequency: float) -> FigureData:
    speeds = [c for c in SINGLE_SPEEDS if _feasible(cases, c, frequency)]
    fd = FigureData(name, f"Wheel/rail force spectrum, one wheel, sinusoidal railhead of amplitude 10 um at the "
                    f"wavelength of {frequency:g} Hz (c/lambda), total force (roughness and moving axle load).",
                    list(_SPECTRUM_HEADER))
    fd.meta["excitation_hz"] = frequency
    fd.meta["speeds"] = speeds
    fd.meta["skipped"] = [c for c in SINGLE_SPEEDS if c not in speeds]
    for c in speeds:
        _spectrum_rows(fd, c, cases.harmonic(c, frequency), include_static=True)
    return fd


def _feasible(cases: Cases, speed: float, frequency: float) -> bool:
    """Whether the wavelength ``c/f`` is representable with ``|k| <= K`` (Table 3's "—")."""
    from ..roughness.periodic import decompose_wavelength

    k, N, n = decompose_wavelength(speed / frequency, cases.sleeper_spacing)
    return (k + (1 if n else 0)) <= cases.settings.harmonics


def fig06(cases: Cases) -> FigureData:
    """Fig. 6: force spectra, 10 um roughness at the wavelength of 500 Hz.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig06", 500.0)


def fig07(cases: Cases) -> FigureData:
    """Fig. 7: force spectra, 10 um roughness at the wavelength of 1000 Hz.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig07", 1000.0)


def fig08(cases: Cases) -> FigureData:
    """Fig. 8: force spectra, 10 um roughness at the wavelength of 2000 Hz (40, 80 m/s).

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig08", 2000.0)


# -- histories ---------------------------------------------------------------------
def _history_x(cases: Cases, bays: int = 1) -> np.ndarray:
    L = cases.sleeper_spacing
    return np.linspace(0.0, bays * L, bays * HISTORY_SAMPLES + 1)


def fig05(cases: Cases) -> FigureData:
    """Fig. 5: smooth-rail force position-histories over one bay.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig05", "Wheel/rail force position-history over a sleeper bay, one wheel at 20, 40 and "
                    "80 m/s, smooth railhead (sleepers at x = 0 and 0.6 m).",
                    ["speed_m_s", "x_m", "force_n", "dynamic_force_n"])
    x = _history_x(cases)
    for c in SINGLE_SPEEDS:
        res = cases.smooth(c)
        p = res.position_history(x, 0)
        W = res.wheels[0].static_load
        fd.rows.extend([c, float(xi), float(pi), float(pi - W)] for xi, pi in zip(x, p))
        fd.series.append(Series(_speed_label(c), x, p / 1e3, f"{c:g}"))
    return fd


def _roughness_history(cases: Cases, name: str, frequency: float) -> FigureData:
    speeds = [c for c in SINGLE_SPEEDS if _feasible(cases, c, frequency)]
    fd = FigureData(name, f"Dynamic wheel/rail force position-history due to a sinusoidal railhead of amplitude "
                    f"10 um at the wavelength of {frequency:g} Hz (moving-axle-load part subtracted).",
                    ["speed_m_s", "x_m", "dynamic_force_n"])
    x = _history_x(cases)
    fd.meta["excitation_hz"] = frequency
    fd.meta["speeds"] = speeds
    for c in speeds:
        p = cases.harmonic(c, frequency, axle_load=False).position_history(x, 0)
        fd.rows.extend([c, float(xi), float(pi)] for xi, pi in zip(x, p))
        fd.series.append(Series(_speed_label(c), x, p / 1e3, f"{c:g}"))
    return fd


def fig10(cases: Cases) -> FigureData:
    """Fig. 10: roughness-only force position-histories, 1000 Hz.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _roughness_history(cases, "fig10", 1000.0)


def fig11(cases: Cases) -> FigureData:
    """Fig. 11: roughness-only force position-histories, 2000 Hz.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _roughness_history(cases, "fig11", 2000.0)


# -- Fig. 9: sweep with the moving-roughness model -------------------------------------
def fig09(cases: Cases) -> FigureData:
    """Fig. 9: component at the excitation frequency vs frequency, 40 and 80 m/s, with the moving-roughness model.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig09", "Force component at the excitation frequency, one wheel at 40 and 80 m/s, sinusoidal "
                    "railhead of amplitude 10 um, with the moving-roughness model (wheel standing above a sleeper "
                    "or at mid-span).",
                    ["model", "speed_m_s", "frequency_hz", "amplitude_n", "level_db_re_1n",
                     "total_amplitude_n", "k", "n", "N"])
    bays = cases.settings.sweep_bays
    for c in (40.0, 80.0):
        sw = cases.sweep(c, "single")
        a = 2 * np.abs(sw.force[:, 0])
        tot = 2 * np.abs(sw.force[:, 0] + sw.axle_part[:, 0])
        for fi, ai, ti, k, n in zip(sw.frequency_hz, a, tot, sw.order, cases.grid_block(sw, bays)):
            fd.rows.append(["moving wheel", c, float(fi), float(ai), float(db(ai)), float(ti), int(k), int(n), bays])
        fd.series.append(Series(f"moving wheel, {_speed_label(c)}", sw.frequency_hz, db(a), f"{c:g}"))
    L = cases.sleeper_spacing
    f = np.linspace(5.0, cases.settings.sweep_max_frequency, 1200)
    wheel = cases.wheels("single")[0]
    for pos, label, style in ((0.0, "moving roughness, wheel above a sleeper", "mr_sleeper"),
                              (0.5 * L, "moving roughness, wheel at mid-span", "mr_mid")):
        P = moving_roughness_force(cases.track, wheel, f, ROUGHNESS_AMPLITUDE, pos)
        for fi, pi in zip(f, P):
            fd.rows.append([label, "", float(fi), float(abs(pi)), float(db(abs(pi))), "", "", "", ""])
        fd.series.append(Series(label, f, db(np.abs(P)), style))
    return fd


# -- four wheels --------------------------------------------------------------------------
WHEEL_NAMES = ("first", "second", "third", "fourth")


def fig12(cases: Cases) -> FigureData:
    """Fig. 12: four wheels at 40 m/s, smooth rail, position-histories over the observation bay.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    c = FOUR_WHEEL_SPEED
    fd = FigureData("fig12", f"Wheel/rail force position-histories of the locomotive's four wheels at {c:g} m/s over "
                    "the same (observation) sleeper bay, smooth railhead; the single wheel of Fig. 5 for reference.",
                    ["wheel", "position_a_m", "x_m", "force_n"])
    x = _history_x(cases)
    res = cases.smooth(c, "locomotive")
    for l, w in enumerate(res.wheels):
        p = res.position_history(x, l)
        fd.rows.extend([l + 1, w.position, float(xi), float(pi)] for xi, pi in zip(x, p))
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
                    ["case", "frequency_hz", "amplitude_n", "level_db_re_1n", "total_amplitude_n"])
    for label, s, l in (("four wheels", sw, wheel), ("single wheel", ref, 0)):
        a = 2 * np.abs(s.force[:, l])
        tot = 2 * np.abs(s.force[:, l] + s.axle_part[:, l])
        fd.rows.extend([label, float(fi), float(ai), float(db(ai)), float(ti)]
                       for fi, ai, ti in zip(s.frequency_hz, a, tot))
    fd.series.append(Series(f"{WHEEL_NAMES[wheel]} wheel of four", sw.frequency_hz,
                            db(2 * np.abs(sw.force[:, wheel])), f"wheel{wheel + 1}"))
    fd.series.append(Series("single wheel (Fig. 9)", ref.frequency_hz, db(2 * np.abs(ref.force[:, 0])),
                            "reference"))
    fd.meta["wheel"] = wheel
    return fd


def fig13(cases: Cases) -> FigureData:
    """Fig. 13: first wheel of four, component at the excitation frequency.

    Parameters
    ----------
    cases : Cases
        The solved cases of the reproduction (shared solvers and sweeps).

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
        The solved cases of the reproduction (shared solvers and sweeps).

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
        The solved cases of the reproduction (shared solvers and sweeps).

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
        The solved cases of the reproduction (shared solvers and sweeps).

    Returns
    -------
    FigureData
    """
    return _four_wheel_sweep(cases, "fig16", 3)


#: Figure builders by name.
FIGURES: dict[str, Callable[[Cases], FigureData]] = {
    "fig02": fig02, "fig03": fig03, "fig04": fig04, "fig05": fig05, "fig06": fig06, "fig07": fig07,
    "fig08": fig08, "fig09": fig09, "fig10": fig10, "fig11": fig11, "fig12": fig12, "fig13": fig13,
    "fig14": fig14, "fig15": fig15, "fig16": fig16,
}
