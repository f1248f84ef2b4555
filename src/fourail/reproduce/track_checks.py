"""Generated section of ``validation.md``: what the track feels (decay rates, pass-by equilibrium, time domain).

For the paper's track (Table 1): EN 15461 decay rates per 1/3-octave band with the propagating Floquet
wave and the ISO 3095 limits (`fourail.track_response.track_decay_rates`); the pass-by equilibrium
``int F_B dt = L W / c`` of one sleeper under one wheel at 40 m/s (`fourail.track_response.passby`); with
``--crosscheck``, the pass-by against the time-domain model (`passby_against_timedomain`). ``--quick``
uses 8 frequencies per band (24 otherwise) and only the first time-domain case at K = 20.
"""

from __future__ import annotations

import time
from typing import Any, Callable

import numpy as np

__all__ = ["track_response_lines", "passby_against_timedomain", "TIMEDOMAIN_CASES"]

#: (label, vehicle, speed [m/s]) of the time-domain comparison (the first only in --quick).
TIMEDOMAIN_CASES = (("one wheel, 40 m/s", "wheel", 40.0), ("one wheel, 80 m/s", "wheel", 80.0),
                    ("locomotive, 40 m/s", "locomotive", 40.0), ("locomotive, 80 m/s", "locomotive", 80.0))


def _influence(track: Any, x: float, u: np.ndarray) -> np.ndarray:
    """Static influence line alpha(x, u; 0) [m/N] by interpolation in a table of 256 points per bay (+-30 bays)."""
    from ..receptance.transfer import transfer_receptance

    L = track.sleeper_spacing
    grid = np.linspace(-30 * L, 30 * L, 60 * 256 + 1)
    table = transfer_receptance(track, [0.0], grid, x)[0].real  # reciprocity: one load position
    return np.interp(u, grid, table)


def _rail_samples(f: dict, x0: float, reach: int, L: float, c: float, every: int = 3) -> tuple:
    """Fixed-point history at `x0` from the recorded field: ``w(x0, tau + nL/c) = w(x0 - nL, tau)``."""
    ts, ws = [], []
    for i, tau in list(enumerate(f["time"][:-1]))[::every]:
        xn = f["rail_x0"] + f["shift"][i] * L
        for n in range(-reach, reach + 1):
            j = np.searchsorted(xn, x0 - n * L - 1e-9)
            if j < xn.size and abs(xn[j] - (x0 - n * L)) < 1e-9:
                ts.append(tau + n * L / c)
                ws.append(f["rail_w"][i, j])
    o = np.argsort(ts)
    return np.asarray(ts)[o], np.asarray(ws)[o]


def _ballast_samples(f: dict, track: Any, reach_m: float, c: float, kb: float = 1.0, cb: float = 0.0) -> tuple:
    """Ballast force history ``kb w + cb v`` of sleeper 0 from the field (``F_B(x_j, tau) = F_B(0, tau -
    x_j/c)``; ``kb = 1``, ``cb = 0``: the sleeper's displacement)."""
    L = track.sleeper_spacing
    ts, fb = [], []
    for i, tau in list(enumerate(f["time"][:-1]))[::3]:
        xs = f["sleeper_x0"] + f["shift"][i] * L
        sel = np.abs(xs) <= reach_m
        ts.append(tau - xs[sel] / c)
        fb.append(kb * f["sleeper_w"][i, sel] + cb * f["sleeper_v"][i, sel])
    ts, fb = np.concatenate(ts), np.concatenate(fb)
    o = np.argsort(ts)
    return ts[o], fb[o]


def passby_against_timedomain(wheels: Any, c: float, harmonics: int, *, reach_bays: int = 15,
                              extra_orders: int = 20, settings: Any = None, periods: int = 3,
                              damping: str = "viscous") -> tuple[float, float]:
    """Pass-by responses against the time-domain model: largest differences relative to the peak dynamic parts.

    Paper track with viscous (or causal) damping, smooth rail. The time domain records its last period ``L/c``
    of steady state, which holds the whole fixed-point history within ``reach_bays``; the Fourier side evaluates
    each wheel's field from the series at every instant. With causal damping the ballast force of the time
    domain holds its Maxwell arms' states, which the field does not record: the sleeper's displacement is
    compared instead (the ballast force is ``k_B(omega)`` times it on the Fourier side).

    Parameters
    ----------
    wheels : Wheel or sequence of Wheel
    c : float
        Speed [m/s].
    harmonics : int
        Truncation ``K`` of the Fourier series.
    reach_bays : int
        Bays compared on either side.
    extra_orders : int
        Response orders beyond ``+-K`` of the pass-by.
    settings : TimeDomainSettings, optional
        Time-domain settings (``record_field_from`` is set here; default a 2 s lead-in).
    periods : int
        Periods ``L/c`` of the time-domain window.
    damping : {"viscous", "causal"}
        The track's damping law (both models hold either exactly).

    Returns
    -------
    (float, float)
        ``max |FS - TD| / max |FS - static|`` of the rail displacement at mid-span and the ballast force (causal:
        the displacement) of sleeper 0.
    """
    from dataclasses import replace

    from ..components.presets import paper_track
    from ..solver.interaction import InteractionSolver
    from ..timedomain import TimeDomainSettings, simulate
    from ..track_response.fixed_points import fixed_point_displacement, passby

    track = paper_track(damping)
    L = track.sleeper_spacing
    wheels = tuple(np.atleast_1d(wheels))
    settings = TimeDomainSettings(lead_in_time=2.0) if settings is None else settings
    td = simulate(track, wheels, c, periods=periods,
                  settings=replace(settings, record_field_from=(periods - 1) * L / c))
    f = td.field
    res = InteractionSolver(track, wheels, speed=c, harmonics=harmonics).solve()
    W = np.array([w.static_load for w in wheels])
    a = res.positions
    x0 = 0.5 * L  # mid-span, a node of the mesh
    ts, w_td = _rail_samples(f, x0, reach_bays, L, c)
    w_fs = fixed_point_displacement(track, res, [x0], ts, extra_orders=extra_orders)[0]
    static = sum(Wl * _influence(track, x0, al + c * ts) for Wl, al in zip(W, a))
    rail = np.abs(w_fs - w_td).max() / np.abs(w_fs - static).max()
    pb = passby(track, res, [], [0], extra_orders=extra_orders)
    up = 16  # FFT-upsampled x16, then linear interpolation at the time-domain instants
    n = pb.time_s.size
    fine = np.fft.irfft(np.fft.rfft(pb.ballast_force[0], 2 * n), 2 * n * up)[: n * up] * up
    t_fine = pb.time_s[0] + np.arange(n * up) * (pb.time_s[1] - pb.time_s[0]) / up
    sup = track.support
    ks = float(track.support_stiffness(np.array([0.0]))[0].real)
    if damping == "causal":  # the sleeper's displacement, static part (k_s/k_B) w_R
        tb, fb_td = _ballast_samples(f, track, reach_bays * L, c)
        ks = ks / float(np.real(sup.ballast.dynamic(np.array([0.0]), track.damping)[0]))
        fine = np.fft.irfft(np.fft.rfft(pb.sleeper_displacement[0], 2 * n), 2 * n * up)[: n * up] * up
    else:
        kb = sup.ballast.stiffness
        tb, fb_td = _ballast_samples(f, track, reach_bays * L, c, kb,
                                     sup.ballast.loss_factor * kb / (2 * np.pi * track.damping.reference_frequency))
    keep = (tb > t_fine[0]) & (tb < t_fine[-1])
    tb, fb_td = tb[keep], fb_td[keep]
    fb_fs = np.interp(tb, t_fine, fine)
    fb_static = ks * sum(Wl * _influence(track, 0.0, al + c * tb) for Wl, al in zip(W, a))
    ballast = np.abs(fb_fs - fb_td).max() / np.abs(fb_fs - fb_static).max()
    return float(rail), float(ballast)


def _decay_lines(quick: bool) -> list[str]:
    from ..components.presets import paper_track
    from ..track_response.decay import track_decay_rates

    per_band = 8 if quick else 24
    r = track_decay_rates(paper_track(), frequencies_per_band=per_band)
    out = [f"Paper track (Table 1, hysteretic damping), accelerometer at mid-span, 29 force positions to 66 bays, "
           f"{per_band} frequencies per band; DR_min = {r.minimum_measurable_db_per_m:.3f} dB/m. ISO 3095 limits: "
           "ISO 3095:2013 Figure 3, vertical (data file `fourail/data/iso3095_decay_limits.csv`, source named there).",
           "", "| band [Hz] | EN 15461 DR [dB/m] | Floquet wave [dB/m] | ISO 3095 minimum [dB/m] | meets it |",
           "|---:|---:|---:|---:|:---:|"]
    for f, dr, fl, lim, ok in zip(r.nominal_hz, r.decay_rate_db_per_m, r.floquet_db_per_m, r.limits_db_per_m,
                                  r.meets_limits):
        out.append(f"| {f:g} | {dr:.2f} | {fl:.2f} | {'-' if lim is None else f'{lim:.2f}'} | "
                   f"{'-' if ok is None else ('yes' if ok else 'no')} |")
    return out + [""]


def _equilibrium_lines() -> list[str]:
    from ..components.presets import paper_track, paper_wheel
    from ..solver.interaction import InteractionSolver
    from ..track_response.fixed_points import passby

    track = paper_track("viscous")
    wheel = paper_wheel()
    res = InteractionSolver(track, [wheel], speed=40.0, harmonics=10).solve()
    ratios = []
    for margin in (30, 150):
        pb = passby(track, res, [], [0], margin_bays=margin)
        impulse = float(np.sum(pb.ballast_force[0]) * (pb.time_s[1] - pb.time_s[0]))
        ratios.append(impulse / (track.sleeper_spacing * wheel.static_load / 40.0) - 1.0)
    return [f"Pass-by equilibrium, one paper wheel at 40 m/s, smooth rail, viscous damping, K = 10, sleeper 0 "
            f"({track.rail.theory} rail): int F_B dt / (L W / c) - 1 = {ratios[1]:.2g} over a record of 150 bays "
            f"either side ({ratios[0]:.2g} over the default 30, which leaves out the waves still ringing beyond "
            "its ends; the mean support reaction carries the static load; docs/track_response.md).", ""]


def track_response_lines(*, quick: bool, crosscheck: bool, log: Callable[[str], None] = lambda m: None) -> list[str]:
    """The Markdown lines of the section (see the module notes).

    Parameters
    ----------
    quick : bool
        Reduced cost (8 frequencies per band; one time-domain case).
    crosscheck : bool
        Run the time-domain comparison.
    log : callable
        Receives progress lines.

    Returns
    -------
    list of str
    """
    from ..components.presets import paper_locomotive, paper_wheel

    lines = ["## What the track feels: decay rates and pass-by", ""]
    t0 = time.perf_counter()
    lines += _decay_lines(quick) + _equilibrium_lines()
    if not crosscheck:
        lines += ["Pass-by against the time-domain model: not run for this report (`fourail reproduce --crosscheck`).",
                  ""]
        return lines
    lines += ["Pass-by at a fixed mid-span point (rail displacement) and the ballast force of sleeper 0 against "
              "the time-domain model (every sleeper explicit, viscous damping both sides, smooth rail): largest "
              "difference relative to the peak dynamic part, within 15 bays.", "",
              "| case | K | rail at mid-span | ballast force, sleeper 0 |", "|---|---:|---:|---:|"]
    for label, vehicle, c in TIMEDOMAIN_CASES[:1] if quick else TIMEDOMAIN_CASES:
        K = 20 if quick else 30
        log(f"    pass-by against the time domain: {label}")
        wheels = paper_wheel() if vehicle == "wheel" else paper_locomotive()
        rail, ballast = passby_against_timedomain(wheels, c, K)
        lines.append(f"| {label} | {K} | {100 * rail:.2f} % | {100 * ballast:.2f} % |")
    lines += ["", f"({time.perf_counter() - t0:.0f} s.)", ""]
    return lines
