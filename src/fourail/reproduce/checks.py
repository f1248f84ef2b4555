"""The paper's stated results, each computed and compared (the content of ``validation.md``).

Every check states the paper's claim, the paper's number (if any), ours, and a verdict from a criterion
fixed in the code before comparing and written into the check: nothing is tuned to the paper. A note
gives the cause of a difference only if it was tested (e.g. by `fourail.reproduce.alternative`). The
smooth-rail figures are checked in `checks_smooth`, the tables in `tables`; `run_checks` runs them all.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Callable

import numpy as np

from ..bands import level_db
from ..receptance.stationary import floquet_multipliers, stationary_receptance
from ..solver.moving_roughness import moving_roughness_force
from .alternative import alternative_checks
from .cases import Cases
from .crosscheck import crosscheck_checks
from .checks_smooth import checks_fig02, checks_fig03, checks_fig04, checks_fig05
from .features import db, dynamic_spectrum, local_extrema
from .settings import ROUGHNESS_AMPLITUDE, SINGLE_SPEEDS
from .tables import checks_table2, table3_check
from .verdicts import AGREES, DIFFERS, PARTLY, Check, join_values as _fmt

__all__ = ["run_checks"]


def _exc_component(result, f):
    c = result.component_at(f, 0)
    return c.amplitude_n


def checks_fig06_08(cases: Cases, figures: dict) -> list[Check]:
    """The paper's statements on the spectra with harmonic roughness (Figs. 6-8, Sec. 4.2.2).

    Parameters
    ----------
    cases, figures : As `run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    worst = 0.0
    widths, peak_ok, amp, failed = {}, [], {}, []
    for name in ("fig06", "fig07", "fig08"):
        fd = figures[name]
        fe = fd.meta["excitation_hz"]
        for c in fd.meta["speeds"]:
            tot = cases.harmonic(c, fe)
            rough = cases.harmonic(c, fe, axle_load=False)
            a_t, a_r = _exc_component(tot, fe), _exc_component(rough, fe)
            worst = max(worst, abs(db(a_t / a_r)))
            amp.setdefault(fe, []).append((c, a_r))
            f, lev = dynamic_spectrum(tot)
            i = int(np.argmin(np.abs(f - fe)))
            sm_f, sm_l = dynamic_spectrum(cases.smooth(c))
            above_smooth = lev[i] - np.interp(fe, sm_f, sm_l)
            peak_ok.append(bool(lev[i] >= lev[max(i - 1, 0)] and lev[i] >= lev[min(i + 1, f.size - 1)]
                                and above_smooth > 20))
            if not peak_ok[-1]:
                failed.append(f"{int(fe)} Hz at {c:g} m/s: {lev[i]:.1f} dB between {lev[max(i - 1, 0)]:.1f} and "
                              f"{lev[min(i + 1, f.size - 1)]:.1f} dB, {above_smooth:.0f} dB above the smooth rail")
            fr, lr = dynamic_spectrum(rough)
            within = np.count_nonzero(lr >= lr[np.argmin(np.abs(fr - fe))] - 10.0)
            widths.setdefault(c, {})[fe] = int(within)
    out.append(Check("Figs. 6-8", "The spectra have a peak at the roughness excitation frequency (besides 0 Hz and "
                     "the pinned-pinned frequency)", "", f"{sum(peak_ok)} of {len(peak_ok)} cases"
                     + (f"; not: {'; '.join(failed)}" if failed else ""),
                     AGREES if all(peak_ok) else PARTLY,
                     "the excitation component is a local maximum of the spectrum and > 20 dB above the "
                     "smooth-rail spectrum there"))
    out.append(Check("Sec. 4.2.2", "With 10 µm roughness the contribution of the moving axle load is negligible "
                     "(at the excitation frequency)", "negligible",
                     f"total vs roughness-only component at the excitation frequency: at most {worst:.2f} dB apart "
                     "(Figs. 6-8 cases)", AGREES if worst < 0.5 else DIFFERS, "< 0.5 dB"))
    txt = []
    broad = []
    for c, d in widths.items():
        txt.append(f"{c:g} m/s: " + ", ".join(f"{int(fe)} Hz: {n}" for fe, n in sorted(d.items())))
        if 1000.0 in d:
            others = [n for fe, n in d.items() if fe != 1000.0]
            broad.append(all(d[1000.0] > n for n in others))
    out.append(Check("Figs. 6-8", "The peak at the excitation frequency becomes broad when the excitation is near "
                     "the first pinned-pinned frequency (1000 Hz)", "",
                     "components within 10 dB of the excitation component (roughness part): " + "; ".join(txt),
                     AGREES if broad and all(broad) else (PARTLY if any(broad) else DIFFERS),
                     "more such components at 1000 Hz than at 500 and 2000 Hz, at every speed"))
    txt, spread_ok = [], []
    for fe, lst in sorted(amp.items()):
        lv = [db(a) for _, a in lst]
        spread = max(lv) - min(lv)
        spread_ok.append(spread < 2.0)
        txt.append(f"{int(fe)} Hz: " + _fmt([a / 1e3 for _, a in lst], "{:.2f}") + " kN at "
                   + _fmt([c for c, _ in lst], "{:g}") + " m/s (spread {:.1f} dB)".format(spread))
    out.append(Check("Figs. 6-8", "The component at the roughness excitation frequency is almost independent of "
                     "the wheel speed", "", "; ".join(txt),
                     AGREES if all(spread_ok) else (PARTLY if any(spread_ok) else DIFFERS),
                     "spread over the speeds < 2 dB"))
    txt, inc_ok = [], []
    for name in ("fig06", "fig07", "fig08"):
        fd = figures[name]
        fe = fd.meta["excitation_hz"]
        rms = []
        for c in fd.meta["speeds"]:
            res = cases.harmonic(c, fe)
            f, a, _ = res.spectrum(0)
            other = np.abs(f - fe) > 1e-6 * fe
            rms.append(float(np.sqrt(np.sum(a[other] ** 2) / 2)))
        inc_ok.append(all(np.diff(rms) > 0))
        txt.append(f"{int(fe)} Hz: " + _fmt([r / 1e3 for r in rms], "{:.2f}") + " kN")
    out.append(Check("Figs. 6-8", "The other harmonic components increase with the wheel speed", "",
                     "RMS of all components other than the excitation one, increasing speed: " + "; ".join(txt),
                     AGREES if all(inc_ok) else (PARTLY if any(inc_ok) else DIFFERS),
                     "RMS increases with speed in every figure"))
    return out


def checks_fig09(cases: Cases, figures: dict) -> list[Check]:
    """The paper's statements on the component at the excitation frequency (Fig. 9), moving roughness included.

    Parameters
    ----------
    cases, figures : As `run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    sw40, sw80 = cases.sweep(40.0), cases.sweep(80.0)
    f40, l40 = sw40.frequency_hz, sw40.level_db_rms(0)
    f80, l80 = sw80.frequency_hz, sw80.level_db_rms(0)
    # receptance correspondence below pinned-pinned
    fd3 = figures["fig03"]
    ext_rec = fd3.meta["features"]["extrema"]
    sel = (f40 >= 100) & (f40 <= 1000)
    ext = [(fr, k) for fr, k in local_extrema(f40[sel], 10 ** (l40[sel] / 20))]
    pairs, ok = [], []
    for fr, kind in ext:
        opposite = "dip" if kind == "peak" else "peak"
        cand = [e for e in ext_rec if e[2] == opposite and e[1] < 1000]
        if not cand:
            continue
        best = min(cand, key=lambda e: abs(math.log(e[1] / fr)))
        pairs.append(f"force {kind} {fr:.0f} Hz <-> receptance {opposite} {best[1]:.0f} Hz ({best[0]})")
        ok.append(abs(math.log(best[1] / fr)) < math.log(1.15))
    out.append(Check("Fig. 9", "Below the first pinned-pinned frequency the peaks (dips) of the component at the "
                     "excitation frequency correspond to dips (peaks) of the receptance (Fig. 3)", "",
                     "; ".join(pairs) + " (40 m/s, 100-1000 Hz)",
                     AGREES if ok and all(ok) else (PARTLY if any(ok) else DIFFERS),
                     "every local extremum of the force has an opposite extremum of a stationary receptance "
                     "within 15 %"))
    common = np.isin(np.round(f40, 6), np.round(f80, 6))
    d = np.abs(l40[common] - np.interp(f40[common], f80, l80))
    fc = f40[common]
    bands = {"1000-1300 Hz": (fc >= 1000) & (fc <= 1300), "2500-3000 Hz": (fc >= 2500) & (fc <= 3000)}
    rest = (fc >= 50) & ~bands["1000-1300 Hz"] & ~bands["2500-3000 Hz"]
    bmax = {k: float(d[v].max()) if np.any(v) else math.nan for k, v in bands.items()}
    covered = {k: bool(np.any(v)) for k, v in bands.items()}
    rmax = float(d[rest].max())
    above = fc[(d > 1.0) & (fc >= 50)]
    ok1 = rmax < 1.0 and bmax["1000-1300 Hz"] > 1.0
    ok2 = covered["2500-3000 Hz"] and bmax["2500-3000 Hz"] > 1.0
    out.append(Check("Fig. 9", "The effect of the wheel speed (40 vs 80 m/s) is negligible except within "
                     "1000-1300 Hz and 2500-3000 Hz (first and second pinned-pinned frequencies), particularly "
                     "the second", "1000-1300 and 2500-3000 Hz",
                     f"|L80 - L40| up to {bmax['1000-1300 Hz']:.1f} dB in 1000-1300 Hz, "
                     + (f"{bmax['2500-3000 Hz']:.1f} dB in 2500-3000 Hz" if covered["2500-3000 Hz"]
                        else "2500-3000 Hz outside the sweep range")
                     + f", {rmax:.1f} dB elsewhere (50-{fc.max():.0f} Hz); "
                     f"> 1 dB at " + (f"{above.min():.0f}-{above.max():.0f} Hz ({above.size} frequencies)"
                                      if above.size else "no frequency"),
                     AGREES if ok1 and ok2 and bmax["2500-3000 Hz"] >= bmax["1000-1300 Hz"]
                     else (PARTLY if ok1 or ok2 else DIFFERS),
                     "negligible: < 1 dB; strong: > 1 dB; 'particularly the second': larger in 2500-3000 Hz",
                     "" if ok2 or not covered["2500-3000 Hz"] else
                     "Near the second pinned-pinned frequency our two speeds differ little."))
    # moving roughness model
    L = cases.sleeper_spacing
    wheel = cases.wheels("single")[0]
    f = np.linspace(900.0, 1300.0, 801)
    ps = np.abs(moving_roughness_force(cases.track, wheel, f, ROUGHNESS_AMPLITUDE, 0.0))
    pm = np.abs(moving_roughness_force(cases.track, wheel, f, ROUGHNESS_AMPLITUDE, 0.5 * L))
    es = [fr for fr, k in local_extrema(f, ps) if k == "peak"]
    em = [fr for fr, k in local_extrema(f, pm) if k == "dip"]
    ok = bool(es) and bool(em) and any(1000 <= v <= 1150 for v in es) and any(1000 <= v <= 1150 for v in em)
    out.append(Check("Fig. 9", "Moving-roughness model: a peak at the first pinned-pinned frequency with the wheel "
                     "above a sleeper, a dip with the wheel at mid-span", "",
                     "above a sleeper: peak at " + (_fmt(es, "{:.0f}", ", ") or "none") + " Hz; mid-span: dip at "
                     + (_fmt(em, "{:.0f}", ", ") or "none") + " Hz (900-1300 Hz)",
                     AGREES if ok else DIFFERS, "peak / dip within 1000-1150 Hz"))
    f = np.linspace(2500.0, 3000.0, 501)
    rng, pvals = [], []
    for pos in (0.0, 0.5 * L):
        p = db(np.abs(moving_roughness_force(cases.track, wheel, f, ROUGHNESS_AMPLITUDE, pos)))
        pvals.append(p)
        rng.append(float(p.max() - p.min()))
    om = 2 * np.pi * f
    a_tr = np.abs(stationary_receptance(cases.track, om, [0.0, 0.5 * L])).max()
    a_w = np.abs(wheel.wheel_receptance(om)).max()
    kh = wheel.contact_receptance()
    out.append(Check("Fig. 9", "Moving-roughness model above 2500 Hz: force close to a constant, since the "
                     "contact-spring receptance is much higher than those of the track and the wheel", "",
                     f"range over 2500-3000 Hz {rng[0]:.1f} dB (sleeper), {rng[1]:.1f} dB (mid-span); "
                     f"1/k_H = {kh:.2e} m/N vs track <= {a_tr:.2e}, wheel <= {a_w:.2e} m/N",
                     AGREES if max(rng) < 3 and kh > 2 * a_tr else PARTLY,
                     "range < 3 dB and 1/k_H > 2 x track receptance",
                     f"The variation is a dip at {f[np.argmin(pvals[0])]:.0f} Hz (sleeper) and "
                     f"{f[np.argmin(pvals[1])]:.0f} Hz (mid-span)."))
    return out


def checks_fig10_11(cases: Cases) -> list[Check]:
    """The paper's statements on the roughness-induced position-histories (Figs. 10-11).

    Parameters
    ----------
    cases : As `run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    L = cases.sleeper_spacing
    x = np.linspace(0.0, L, 2401)
    share, posmax = {}, {}
    for fe, speeds in ((1000.0, [c for c in SINGLE_SPEEDS]), (2000.0, [40.0, 80.0])):
        for c in speeds:
            res = cases.harmonic(c, fe, axle_load=False)
            p = res.position_history(x, 0)
            a = res.component_at(fe, 0).amplitude_n
            share[(fe, c)] = float((a ** 2 / 2) / np.mean(p ** 2))
            posmax[(fe, c)] = float(x[np.argmax(p)])
    s1 = [share[(1000.0, c)] for c in SINGLE_SPEEDS]
    s2 = [share[(2000.0, c)] for c in (40.0, 80.0)]
    out.append(Check("Figs. 10-11", "At 1 kHz (near pinned-pinned) the roughness-induced force history is complex "
                     "(components of similar magnitude modulate each other); at 2 kHz it is basically harmonic",
                     "", "share of the mean-square dynamic force in the excitation component: 1000 Hz "
                     + _fmt(s1, "{:.2f}") + " (20 / 40 / 80 m/s); 2000 Hz " + _fmt(s2, "{:.2f}") + " (40 / 80 m/s)",
                     AGREES if max(s1) < min(s2) and min(s2) > 0.8 else PARTLY,
                     "every 1 kHz share below every 2 kHz share, and the 2 kHz shares > 0.8"))
    d = [min(posmax[(1000.0, c)], L - posmax[(1000.0, c)]) for c in SINGLE_SPEEDS]
    out.append(Check("Fig. 10", "The maximum force is shifted by the wheel speed from the sleeper towards mid-span",
                     "", "maximum at x = " + _fmt([posmax[(1000.0, c)] for c in SINGLE_SPEEDS], "{:.3f}")
                     + " m (20 / 40 / 80 m/s); distance from the nearest sleeper " + _fmt(d, "{:.3f}") + " m",
                     AGREES if d[0] < d[1] < d[2] else (PARTLY if d[0] < d[2] else DIFFERS),
                     "distance from the nearest sleeper increases with speed"))
    a40 = cases.harmonic(40.0, 2000.0, axle_load=False).component_at(2000.0).amplitude_n
    a80 = cases.harmonic(80.0, 2000.0, axle_load=False).component_at(2000.0).amplitude_n
    out.append(Check("Fig. 11", "At 2 kHz the wheel speed does not have a significant effect", "",
                     f"{a40 / 1e3:.2f} kN (40 m/s) vs {a80 / 1e3:.2f} kN (80 m/s), {db(a80 / a40):+.2f} dB",
                     AGREES if abs(db(a80 / a40)) < 1 else DIFFERS, "< 1 dB"))
    return out


def checks_four(cases: Cases, figures: dict) -> list[Check]:
    """The paper's statements on the four wheels (Figs. 12-16) and the stop band (Sec. 4.3.2).

    Parameters
    ----------
    cases, figures : As `run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    from .settings import FOUR_WHEEL_SPEED as c

    L = cases.sleeper_spacing
    x = np.linspace(0.0, L, 1201)
    four = cases.smooth(c, "locomotive")
    single = cases.smooth(c).position_history(x, 0)
    W = four.wheels[0].static_load
    h = [four.position_history(x, l) - W for l in range(4)]
    s = single - W
    ref = math.sqrt(float(np.mean(s ** 2)))

    def rel(a, b):
        return math.sqrt(float(np.mean((a - b) ** 2))) / ref

    within = (rel(h[0], h[1]), rel(h[2], h[3]))
    bogie = cases.smooth(c, "bogie").position_history(x, 1) - W
    bogie_vs_four, bogie_vs_single = rel(bogie, h[1]), rel(bogie, s)
    between = (rel(h[0], h[2]), rel(h[1], h[3]))
    out.append(Check("Fig. 12", "The forces within a bogie are indistinguishable; the two bogies differ", "",
                     f"RMS difference / RMS dynamic force of the single wheel: within bogies 1-2 {within[0]:.3f}, "
                     f"3-4 {within[1]:.3f}; between bogies 1-3 {between[0]:.3f}, 2-4 {between[1]:.3f}",
                     AGREES if max(within) < min(between) else DIFFERS,
                     "within-bogie differences smaller than between-bogie ones",
                     ("Ours: the leading wheels of the two bogies (1, 3) are alike, and so are the trailing wheels "
                      "(2, 4). " if between[0] < within[0] and between[1] < within[1] else "")
                     + f"Cause tested with the front bogie alone (wheels at 0 and -3.3 m): its trailing wheel "
                     f"differs from the four-wheel wheel 2 by {bogie_vs_four:.3f} and from the single wheel by "
                     f"{bogie_vs_single:.3f}, so the leading wheel 3.3 m ahead "
                     + ("causes" if bogie_vs_four < 0.25 * bogie_vs_single else "does not alone cause")
                     + " the difference. Listed in the errata as possibly not reproducible."))
    d1, d2 = rel(h[0], s), rel(h[1], s)
    out.append(Check("Fig. 12", "The forces of the first bogie are almost identical to that of the single wheel "
                     "(effect of the last two wheels on the first two negligible)", "",
                     f"RMS difference from the single wheel / its RMS: wheel 1 {d1:.3f}, wheel 2 {d2:.3f}; "
                     f"wheels 3, 4: {rel(h[2], s):.3f}, {rel(h[3], s):.3f}",
                     AGREES if d1 < 0.05 and d2 < 0.1 else (PARTLY if d1 < 0.05 else DIFFERS),
                     "wheel 1 within 5 % and wheel 2 within 10 %"))
    bays = cases.settings.four_wheel_bays
    sw, sr = cases.sweep(c, "locomotive", bays), cases.sweep(c, "single", bays)
    f = sw.frequency_hz
    lows, peaks, highs = [], [], []
    for l in range(4):
        d = sw.level_db_rms(l) - sr.level_db_rms(0)
        lows.append(float(np.abs(d[f < 600]).max()))
        highs.append(float(np.abs(d[f > 600]).max()))
        lev = 10 ** (sw.level_db_rms(l) / 20)
        ex = [fr for fr, k in local_extrema(f, lev) if k == "peak" and fr > 600]
        peaks.append(sum(1 for fr in ex if np.interp(fr, f, d) >= 3.0))
    holds = [lo < 2.0 and n >= 3 for lo, n in zip(lows, peaks)]
    out.append(Check("Figs. 13-16", "Below 600 Hz the component at the excitation frequency differs little from "
                     "the single wheel; above, many strong peaks appear (interaction of the four wheels)",
                     "small below 600 Hz; strong peaks above",
                     "largest |four - single| below 600 Hz: " + _fmt(lows) + " dB; above: " + _fmt(highs)
                     + " dB; peaks > 600 Hz at least 3 dB above the single wheel: "
                     + _fmt(peaks, "{:d}") + " (wheels 1-4); both parts hold for wheel(s) "
                     + (", ".join(str(i + 1) for i, h in enumerate(holds) if h) or "none"),
                     AGREES if all(holds) else (PARTLY if any(holds) else DIFFERS),
                     "per wheel: below 600 Hz within 2 dB and at least 3 such peaks above 600 Hz",
                     f"Grid: multiples of c/L = {c / L:.1f} Hz (N = {bays}), as in the paper."))
    # stop band
    t = cases.track
    sup = t.support
    light = replace(t, rail=replace(t.rail, loss_factor=1e-4),
                    support=replace(sup, pad=replace(sup.pad, loss_factor=1e-4),
                                    ballast=replace(sup.ballast, loss_factor=1e-4)))
    fq = np.linspace(100.0, 1000.0, 1801)
    lam = floquet_multipliers(light, 2 * np.pi * fq)
    decay = -level_db(np.abs(lam).max(axis=1) ** 2, 1.0)  # dB per bay of the least-decaying wave
    stop = decay > 0.1
    edges = np.nonzero(np.diff(stop.astype(int)))[0]
    bands = []
    start = fq[0] if stop[0] else None
    for e in edges:
        if stop[e + 1]:
            start = fq[e + 1]
        elif start is not None:
            bands.append((start, fq[e]))
            start = None
    if start is not None:
        bands.append((start, fq[-1]))
    main = max(bands, key=lambda b: b[1] - b[0]) if bands else None
    out.append(Check("Sec. 4.3.2", "230 to 520 Hz is a stop band of the track (Fig. 2 of the paper's Ref. [11])",
                     "230-520 Hz",
                     (f"stop band {main[0]:.0f}-{main[1]:.0f} Hz" if main else "no stop band") +
                     " (least-decaying Floquet wave attenuated by > 0.1 dB per bay, loss factors set to 1e-4)",
                     AGREES if main and abs(main[0] - 230) < 30 and abs(main[1] - 520) < 50 else DIFFERS,
                     "band edges within 30 / 50 Hz"))
    return out


def checks_existence(cases: Cases) -> list[Check]:
    """The existence and uniqueness condition (Eq. 32) for every solved case.

    Parameters
    ----------
    cases : As `run_checks`.

    Returns
    -------
    list of Check
    """
    rows, worst = [], 0.0
    for speed, ws in cases.solved_keys():
        ex = cases.existence(speed, ws)
        worst = max(worst, ex.worst_condition_number)
        rows.append(f"{speed:g} m/s {ws}: {len(ex.sigma)} sigma, cond <= {ex.worst_condition_number:.2g}")
    return [Check("Sec. 2.7", "The existence and uniqueness condition (Eq. 32) holds for all cases studied", "holds",
                  "; ".join(rows), AGREES if worst < 1e10 else DIFFERS,
                  "coefficient matrices (rows scaled by their diagonal) regular: condition number < 1e10")]


def checks_numerics(cases: Cases) -> list[Check]:
    """The truncation check of the smooth-rail cases (K against 0.8 K).

    Parameters
    ----------
    cases : As `run_checks`.

    Returns
    -------
    list of Check
    """
    rows = []
    worst = 0.0
    for speed, ws in cases.solved_keys():
        res = cases.smooth(speed, ws)
        conv = res.convergence()
        worst = max(worst, conv["max_relative_change"])
        rows.append(f"{speed:g} m/s {ws}: {100 * conv['max_relative_change']:.2g} %")
    K = cases.settings.harmonics
    return [Check("Numerics", f"Truncation K = {K}: change of the smooth-rail dynamic force (RMS) when K is reduced "
                  f"to {int(0.8 * K)}", "", "; ".join(rows), AGREES if worst < 0.01 else DIFFERS, "< 1 %")]


def run_checks(cases: Cases, figures: dict, tables: dict, *, crosscheck: bool = False,
               log: Callable[[str], None] = lambda m: None) -> dict:
    """All checks of the paper's statements, grouped by section.

    Parameters
    ----------
    cases : Cases
    figures, tables : dict
        The figures' (`FigureData`) and tables' (`TableData`) data by name, every figure and table.
    crosscheck : bool
        Also run the time-domain cross-check (about a minute).
    log : callable
        Receives progress lines.

    Returns
    -------
    dict
        Section title -> list of `Check`, in report order.
    """
    groups = {}
    steps = [
        ("Fig. 2 and Sec. 4.1: equivalent roughness", lambda: checks_fig02(cases, figures)),
        ("Fig. 3: receptances", lambda: checks_fig03(cases, figures)),
        ("Fig. 4 and Table 2: smooth railhead, one wheel", lambda: checks_fig04(cases, figures)
         + checks_table2(cases, tables)),
        ("Fig. 5: position-history, smooth railhead", lambda: checks_fig05(cases)),
        ("Table 3 and Figs. 6-8: harmonic railhead", lambda: table3_check(tables) + checks_fig06_08(cases, figures)),
        ("Fig. 9: component at the excitation frequency", lambda: checks_fig09(cases, figures)),
        ("Figs. 10-11: roughness-induced position-histories", lambda: checks_fig10_11(cases)),
        ("Figs. 12-16: four wheels", lambda: checks_four(cases, figures)),
        ("Sec. 2.7 and numerics", lambda: checks_existence(cases) + checks_numerics(cases)),
        ("Alternative (errata hypothesis, not the default)", lambda: alternative_checks(cases)),
    ]
    for title, fn in steps:
        log(f"  checks: {title}")
        groups[title] = fn()
    if crosscheck:
        log("  checks: time-domain cross-check")
        groups["Time-domain cross-check"] = crosscheck_checks(cases, log)
    return groups


