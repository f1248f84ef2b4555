"""Numbers of the paper's Figs. 2-16 (no plotting here; see `fourail.reproduce.plots`).

Each ``figNN(cases)`` returns a `FigureData`: the curves to draw and a long table written as
``figNN.csv`` next to the PNG.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..arrays import sorted_unique
from ..receptance.moving import moving_receptance
from ..receptance.stationary import stationary_receptance
from ..solver.moving_roughness import moving_roughness_force
from .cases import Cases
from .features import db, local_extrema, receptance_features
from .figure_data import FigureData, Series, history_positions
from .figures_four import fig12, fig13, fig14, fig15, fig16
from .settings import MOVING_LOAD_SPEED, ROUGHNESS_AMPLITUDE, SINGLE_SPEEDS

__all__ = ["FIGURES", "fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11"]

#: Upper frequency [Hz] of the force-spectrum plots.
SPECTRUM_MAX_FREQUENCY = 3000.0
#: Orders m of the time-varying moving-load receptance sum (Fig. 3).
MOVING_ORDERS = np.arange(-20, 21)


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


def moving_load_curves(cases: Cases, speed: float = MOVING_LOAD_SPEED,
                       f_min: float = 10.0, f_max: float = 5000.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Displacement-to-force ratio [m/N] under a moving harmonic load as it passes a sleeper and mid-span.

    ``sum_m r_m`` at ``t = 0`` and ``sum_m (-1)^m r_m`` at ``t = L/2c``, ``m = -20..20``, on the grid
    ``(j + n/N) c/L`` within ``[f_min, f_max]``.

    Parameters
    ----------
    cases : As `fig02`.
    speed : float
        Load speed [m/s].
    f_min, f_max : float
        Frequency range [Hz].

    Returns
    -------
    f, sleeper, mid : numpy.ndarray
        Frequencies [Hz] and the complex ratios [m/N] at the two instants.
    """
    s = cases.settings
    f0 = speed / cases.sleeper_spacing
    N = s.receptance_bays
    j, n = np.meshgrid(np.arange(0, int(f_max / f0) + 2), np.arange(N), indexing="ij")
    f = ((j + n / N) * f0).ravel()
    f = np.sort(f[(f >= f_min) & (f <= f_max)])
    r = np.empty((f.size, MOVING_ORDERS.size), dtype=complex)
    sig = np.round((f / f0) % 1.0 * N).astype(int) % N
    for i, nn in enumerate(sorted_unique(sig)):
        sel = sig == nn
        r[sel] = moving_receptance(cases.track, speed, 2 * np.pi * f[sel], MOVING_ORDERS, settings=s.solver)
        cases.log(f"  moving-load receptance {speed:g} m/s, sigma = {nn}/{N} ({i + 1}/{N})")
    sign = (-1.0) ** MOVING_ORDERS
    return f, r.sum(axis=1), (r * sign[None, :]).sum(axis=1)


def fig03(cases: Cases) -> FigureData:
    """Fig. 3: stationary and moving-load (80 m/s) point receptances, contact spring and wheel.

    Parameters
    ----------
    cases : As `fig02`.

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


_SPECTRUM_HEADER = ["speed_m_s", "frequency_hz", "amplitude_n", "level_db_peak_re_1n", "percent_of_static_load", "phase_rad"]


def fig04(cases: Cases) -> FigureData:
    """Fig. 4: smooth-rail force spectra at 20, 40 and 80 m/s.

    Parameters
    ----------
    cases : As `fig02`.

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
    fd.meta["note"] = _skipped_note(cases, fd.meta["skipped"], frequency)
    for c in speeds:
        _spectrum_rows(fd, c, cases.harmonic(c, frequency), include_static=True)
    return fd


def _skipped_note(cases: Cases, skipped: list, frequency: float) -> str | None:
    """Why the speeds `skipped` are not drawn (None when none is)."""
    if not skipped:
        return None
    L, K = cases.sleeper_spacing, cases.settings.harmonics
    parts = [f"{c:g} m/s not drawn: its wavelength c/f = {100 * c / frequency:.3g} cm needs roughness orders "
             f"|k| > K = {K} (shorter than L/K = {100 * L / K:.3g} cm; Table 3's \"—\")" for c in skipped]
    return "; ".join(parts)


def _feasible(cases: Cases, speed: float, frequency: float) -> bool:
    """Whether the wavelength ``c/f`` is representable with ``|k| <= K`` (Table 3's "—")."""
    from ..roughness.periodic import decompose_wavelength

    k, N, n = decompose_wavelength(speed / frequency, cases.sleeper_spacing)
    return (k + (1 if n else 0)) <= cases.settings.harmonics


def fig06(cases: Cases) -> FigureData:
    """Fig. 6: force spectra, 10 um roughness at the wavelength of 500 Hz.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig06", 500.0)


def fig07(cases: Cases) -> FigureData:
    """Fig. 7: force spectra, 10 um roughness at the wavelength of 1000 Hz.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig07", 1000.0)


def fig08(cases: Cases) -> FigureData:
    """Fig. 8: force spectra, 10 um roughness at the wavelength of 2000 Hz (40, 80 m/s).

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    return _harmonic_spectrum(cases, "fig08", 2000.0)


# -- histories ---------------------------------------------------------------------
def fig05(cases: Cases) -> FigureData:
    """Fig. 5: smooth-rail force position-histories over one bay.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig05", "Wheel/rail force position-history over a sleeper bay, one wheel at 20, 40 and "
                    "80 m/s, smooth railhead (sleepers at x = 0 and 0.6 m).",
                    ["speed_m_s", "x_m", "force_n", "dynamic_force_n"])
    x = history_positions(cases)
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
    x = history_positions(cases)
    fd.meta["excitation_hz"] = frequency
    fd.meta["speeds"] = speeds
    fd.meta["skipped"] = [c for c in SINGLE_SPEEDS if c not in speeds]
    fd.meta["note"] = _skipped_note(cases, fd.meta["skipped"], frequency)
    for c in speeds:
        p = cases.harmonic(c, frequency, axle_load=False).position_history(x, 0)
        fd.rows.extend([c, float(xi), float(pi)] for xi, pi in zip(x, p))
        fd.series.append(Series(_speed_label(c), x, p / 1e3, f"{c:g}"))
    return fd


def fig10(cases: Cases) -> FigureData:
    """Fig. 10: roughness-only force position-histories, 1000 Hz.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    return _roughness_history(cases, "fig10", 1000.0)


def fig11(cases: Cases) -> FigureData:
    """Fig. 11: roughness-only force position-histories, 2000 Hz.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    return _roughness_history(cases, "fig11", 2000.0)


# -- Fig. 9: sweep with the moving-roughness model -------------------------------------
def fig09(cases: Cases) -> FigureData:
    """Fig. 9: component at the excitation frequency, 40 and 80 m/s, with the moving-roughness model.

    Parameters
    ----------
    cases : As `fig02`.

    Returns
    -------
    FigureData
    """
    fd = FigureData("fig09", "Force component at the excitation frequency, one wheel at 40 and 80 m/s, sinusoidal "
                    "railhead of amplitude 10 um, with the moving-roughness model (wheel standing above a sleeper "
                    "or at mid-span).",
                    ["model", "speed_m_s", "frequency_hz", "amplitude_n", "level_db_peak_re_1n",
                     "total_amplitude_n", "k", "n", "N"])
    bays = cases.settings.sweep_bays
    for c in (40.0, 80.0):
        sw = cases.sweep(c, "single")
        a = sw.force_amplitude()[:, 0]
        tot = sw.force_amplitude(total=True)[:, 0]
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




#: Figure builders by name.
FIGURES: dict[str, Callable[[Cases], FigureData]] = {
    "fig02": fig02, "fig03": fig03, "fig04": fig04, "fig05": fig05, "fig06": fig06, "fig07": fig07,
    "fig08": fig08, "fig09": fig09, "fig10": fig10, "fig11": fig11, "fig12": fig12, "fig13": fig13,
    "fig14": fig14, "fig15": fig15, "fig16": fig16,
}
