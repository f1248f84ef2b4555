"""The paper's stated results, each computed and compared (the content of ``validation.md``).

Every check states the paper's claim, the paper's number (if any), ours,
and a verdict from a criterion fixed in the code before comparing (written
into the check so the reader can judge it): nothing here is tuned to the
paper. Where we differ, the note gives the cause only if it was tested
(e.g. by the errata's alternative excitation in `fourail.reproduce.alternative`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from ..solver.moving_roughness import moving_roughness_force
from ..receptance.stationary import floquet_multipliers, stationary_receptance
from .cases import Cases
from .figures import FigureData, db, local_extrema
from .settings import PAPER_TABLE2, ROUGHNESS_AMPLITUDE, SINGLE_SPEEDS, TABLE2_SPEEDS
from .tables import TableData, first_components

__all__ = ["Check", "run_checks", "AGREES", "DIFFERS", "PARTLY", "INFO"]

AGREES, DIFFERS, PARTLY, INFO = "agrees", "differs", "partly", "info"


@dataclass
class Check:
    """One statement of the paper next to ours.

    Attributes
    ----------
    section : str
        Where the paper states it (``"Fig. 2"``, ``"Table 2"``, ...).
    statement : str
        The paper's claim, quoted or closely paraphrased.
    paper : str
        The paper's number(s), or "" if qualitative.
    ours : str
        fourail's number(s).
    verdict : str
        `AGREES`, `DIFFERS`, `PARTLY` or `INFO`.
    criterion : str
        The test applied.
    note : str
        Cause of a difference (tested), or context.
    """

    section: str
    statement: str
    paper: str
    ours: str
    verdict: str
    criterion: str = ""
    note: str = ""


def _fmt(values, fmt="{:.1f}", sep=" / ") -> str:
    return sep.join(fmt.format(v) for v in values)


def _spec(result, wheel: int = 0):
    """Dynamic spectrum ``(f, level dB re 1 N)`` of a result, zero components dropped."""
    f, a, _ = result.spectrum(wheel)
    keep = a > 1e-9 * result.wheels[wheel].static_load
    return f[keep], db(a[keep])


def peak_prominence(f: np.ndarray, lev: np.ndarray, band: tuple[float, float],
                    context: tuple[float, float]) -> tuple[float, float]:
    """Highest level in `band` [Hz] and how far [dB] it stands above the lowest level on each side
    within `context` (the smaller of the two drops); a monotonic slope gives 0."""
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
    """Lowest level in `band` and how far [dB] it lies below the highest level on each side in `context`."""
    fp, prom = peak_prominence(f, -lev, band, context)
    return fp, prom


# ---------------------------------------------------------------------------------------------
def checks_fig02(cases: Cases, figures: dict) -> list[Check]:
    out = []
    L = cases.sleeper_spacing
    z = cases.harmonic_roughness(40.0, 1000.0).coefficients(L, cases.settings.harmonics)
    level = 20 * math.log10(math.sqrt(2) * np.abs(z).max() / 1e-6)
    out.append(Check("Sec. 4.2.2", "A roughness amplitude of 10 µm is 17 dB re 1 µm", "17 dB", f"{level:.2f} dB",
                     AGREES if abs(level - 17) < 0.5 else DIFFERS,
                     "level 20 log10(z_rms / 1 µm) of the solver's roughness coefficients, z_rms = sqrt(2)|Z|; "
                     "agreement to the paper's integer dB"))
    lev = {c: cases.smooth(c).equivalent_roughness_levels(0)[1] for c in SINGLE_SPEEDS}
    lam = cases.smooth(SINGLE_SPEEDS[0]).equivalent_roughness_levels(0)[0]
    at = {c: (lev[c][0], lev[c][1]) for c in SINGLE_SPEEDS}
    ok = all(v > 0 for c in at for v in at[c]) and max(v for c in at for v in at[c]) > 10
    out.append(Check("Fig. 2", "At wavelengths of 0.3 and 0.6 m the equivalent roughness levels are greater than "
                     "0 dB and can exceed 10 dB", "> 0 dB, up to > 10 dB",
                     "0.6 m: " + _fmt([at[c][0] for c in SINGLE_SPEEDS]) + " dB; 0.3 m: "
                     + _fmt([at[c][1] for c in SINGLE_SPEEDS]) + " dB (20 / 40 / 80 m/s)",
                     AGREES if ok else DIFFERS, "all four levels > 0 dB and the largest > 10 dB"))
    # straight line below L/3
    sel = (lam <= 0.2 + 1e-12) & (lam >= 0.02 - 1e-12)
    fits = []
    for c in SINGLE_SPEEDS:
        x = np.log10(lam[sel])
        p = np.polyfit(x, lev[c][sel], 1)
        res = lev[c][sel] - np.polyval(p, x)
        fits.append((p[0], math.sqrt(float(np.mean(res ** 2))), float(np.max(np.abs(res)))))
    ok = all(r < 1.5 for _, r, _ in fits)
    out.append(Check("Fig. 2", "For wavelengths shorter than L/3 = 0.2 m the levels follow a linear relationship "
                     "with wavelength", "straight line",
                     "slope " + _fmt([s for s, _, _ in fits], "{:.0f}") + " dB/decade; RMS deviation from the line "
                     + _fmt([r for _, r, _ in fits]) + " dB, largest " + _fmt([m for _, _, m in fits])
                     + " dB (20 / 40 / 80 m/s)",
                     AGREES if ok else (PARTLY if min(r for _, r, _ in fits) < 1.5 else DIFFERS),
                     "least-squares line of level vs log10(wavelength) over 0.02-0.2 m (k = 3..30); "
                     "linear if the RMS deviation is < 1.5 dB"))
    d2040 = np.abs(lev[40.0] - lev[20.0])
    short = lam <= 0.2 + 1e-12
    out.append(Check("Fig. 2", "The levels for 20 and 40 m/s are indistinguishable", "indistinguishable",
                     f"|L40 - L20|: {d2040[0]:.2f} dB at 0.6 m, {d2040[1]:.2f} dB at 0.3 m, up to "
                     f"{d2040[short & (lam >= 0.02)].max():.1f} dB (median {np.median(d2040[short & (lam >= 0.02)]):.1f} dB)"
                     " over 0.02-0.2 m",
                     AGREES if d2040[lam >= 0.02].max() < 1.0 else (PARTLY if max(d2040[:2]) < 1.0 else DIFFERS),
                     "indistinguishable if |L40 - L20| < 1 dB at every wavelength >= 0.02 m",
                     ("Indistinguishable at 0.6 and 0.3 m only. " if max(d2040[:2]) < 1.0 else "")
                     + "The paper explains the 80 m/s increase at 0.3 m by k c/L meeting the receptance dip B; "
                     "the same mechanism acts on the harmonics of 20 and 40 m/s at shorter wavelengths. The errata "
                     "list this statement as one a self-consistent implementation may not reproduce; the "
                     "static-deflection alternative is speed-independent by construction."))
    inc = lev[80.0] - 0.5 * (lev[20.0] + lev[40.0])
    out.append(Check("Fig. 2", "For 80 m/s the level is increased by about 3 dB only at 0.3 m (266 Hz, near the "
                     "receptance dip B)", "+3 dB at 0.3 m",
                     f"L80 - mean(L20, L40): {inc[1]:+.1f} dB at 0.3 m, {inc[0]:+.1f} dB at 0.6 m, "
                     f"{inc[2]:+.1f} dB at 0.2 m, {inc[3]:+.1f} dB at 0.15 m",
                     AGREES if abs(inc[1] - 3) <= 1 and abs(inc[0]) < 1 else PARTLY,
                     "increase within 3 +- 1 dB at 0.3 m and < 1 dB at 0.6 m; the other wavelengths listed"))
    fB = figures["fig03"].meta["features"]["letters"].get("B")
    f266 = 80.0 / 0.3
    if fB:
        out.append(Check("Fig. 2 / Fig. 3", "0.3 m at 80 m/s is 266 Hz, near the track's receptance dip B",
                         "266 Hz", f"{f266:.1f} Hz; dip B at {fB[1]:.0f} Hz ({fB[0]})",
                         AGREES if abs(math.log(f266 / fB[1])) < math.log(1.1) else DIFFERS, "within 10 %"))
    return out


def checks_fig03(cases: Cases, figures: dict) -> list[Check]:
    fd: FigureData = figures["fig03"]
    feats = fd.meta["features"]
    letters = feats["letters"]
    out = []
    from .figures import PAPER_FEATURES

    tol = {"B": (200.0, 300.0), "C": (400.0, 600.0), "D": (1000.0, 1150.0), "F": (2500.0, 3000.0)}
    for letter, (kind, f_paper, text) in PAPER_FEATURES.items():
        hit = letters.get(letter)
        if not hit:
            out.append(Check("Fig. 3", f"{letter}: {text}", f"{f_paper:g} Hz", "not found", DIFFERS))
            continue
        lo, hi = tol[letter]
        where = "above a sleeper" if hit[0] == "sleeper" else "at mid-span"
        out.append(Check("Fig. 3", f"{letter}: {text}", {"B": "200-300 Hz (266 Hz)", "C": "about 500 Hz",
                                                           "D": "about 1070 Hz", "F": "2500-3000 Hz"}[letter],
                         f"{hit[2]} of the stationary receptance {where} at {hit[1]:.0f} Hz",
                         AGREES if lo <= hit[1] <= hi else DIFFERS, f"inside {lo:g}-{hi:g} Hz"))
    # analytic pinned-pinned frequencies of a Timoshenko span
    r = cases.track.rail
    L = cases.sleeper_spacing
    pp = []
    for n in (1, 2):
        k = n * math.pi / L
        EI, GA = r.youngs_modulus * r.second_moment, r.shear_coefficient * r.area * r.shear_modulus
        rA, rI = r.density * r.area, r.density * r.second_moment
        # (EI k^2 + GA - rI w^2)(GA k^2 - rA w^2) = (GA k)^2, lower root in w^2
        a = rI * rA
        b = -(rI * GA * k ** 2 + rA * (EI * k ** 2 + GA))
        cc = EI * GA * k ** 4
        w2 = (-b - math.sqrt(b * b - 4 * a * cc)) / (2 * a)
        pp.append(math.sqrt(w2) / (2 * math.pi))
    sl = [e for e in feats["extrema"]]
    out.append(Check("Fig. 3", "Pinned-pinned frequencies (independent check): bending modes of one span with "
                     "nodes at the sleepers", "about 1070 Hz; 2500-3000 Hz",
                     f"Timoshenko span, simply supported: {pp[0]:.0f} Hz and {pp[1]:.0f} Hz; nearest receptance "
                     "extrema: " + "; ".join(
                         ", ".join(f"{e[2]} {e[0]} {e[1]:.0f} Hz" for e in sorted(
                             sl, key=lambda e: abs(math.log(e[1] / fp)))[:2]) for fp in pp),
                     INFO, "closed form of the simply supported Timoshenko beam (same rail data)",
                     "The second pinned-pinned mode has nodes at the sleepers and at mid-span, so neither point "
                     "receptance peaks at it."))
    # moving load vs stationary near pinned-pinned
    f, st_s, st_m = fd.meta["grid"]
    fm, mv_s, mv_m = fd.meta["moving"]
    ratio = {}
    for name, mv, st in (("sleeper", mv_s, st_s), ("mid-span", mv_m, st_m)):
        sti = np.interp(np.log(fm), np.log(f), np.log(np.abs(st)))
        d = np.abs(db(np.abs(mv)) - 20 * sti / math.log(10))
        near = (fm >= 900) & (fm <= 1300)
        far = (fm >= 50) & ((fm < 700) | ((fm > 1500) & (fm < 2400)))
        ratio[name] = (float(d[near].max()), float(d[far].max()))
    ok = all(v[0] > 2 * v[1] and v[0] > 3 for v in ratio.values())
    out.append(Check("Sec. 1 / Fig. 3", "The displacement-to-load ratio of a moving harmonic load differs "
                     "significantly from the stationary receptance near the pinned-pinned frequency", "",
                     "; ".join(f"{k}: up to {v[0]:.1f} dB in 900-1300 Hz vs {v[1]:.1f} dB elsewhere "
                               f"(50-700, 1500-2400 Hz)" for k, v in ratio.items()) + " (80 m/s)",
                     AGREES if ok else DIFFERS,
                     "largest |difference| near pinned-pinned > 3 dB and > twice that elsewhere"))
    return out


def checks_fig04(cases: Cases, figures: dict, tables: dict) -> list[Check]:
    out = []
    sp = {c: _spec(cases.smooth(c)) for c in SINGLE_SPEEDS}
    proms = {c: peak_prominence(*sp[c], (800.0, 1400.0), (300.0, 2000.0)) for c in SINGLE_SPEEDS}
    ok = [p[1] >= 3 for p in proms.values()]
    out.append(Check("Fig. 4", "The smooth-rail force spectrum shows a broad peak around the first pinned-pinned "
                     "frequency (D, about 1070 Hz)", "broad peak near 1070 Hz",
                     "highest level in 800-1400 Hz at " + _fmt([p[0] for p in proms.values()], "{:.0f}")
                     + " Hz stands " + _fmt([p[1] for p in proms.values()]) + " dB above the lowest level on "
                     "either side (20 / 40 / 80 m/s)",
                     AGREES if all(ok) else (PARTLY if any(ok) else DIFFERS),
                     "a peak: the maximum in 800-1400 Hz lies >= 3 dB above the minimum on each side within "
                     "300-2000 Hz",
                     ("No such peak in our spectra. " if not any(ok) else "")
                     + "The errata list this shape as one the self-consistent moving-load term may not reproduce; "
                     "the static-deflection variant is tested in the alternative section."))
    dips = {c: dip_depth(*sp[c], (400.0, 650.0), (150.0, 1000.0)) for c in SINGLE_SPEEDS}
    ok = [d[1] >= 3 for d in dips.values()]
    out.append(Check("Fig. 4", "A dip at about 500 Hz caused by the high receptance C", "dip near 500 Hz",
                     "lowest level in 400-650 Hz at " + _fmt([d[0] for d in dips.values()], "{:.0f}")
                     + " Hz lies " + _fmt([d[1] for d in dips.values()]) + " dB below the highest level on either "
                     "side (20 / 40 / 80 m/s)",
                     AGREES if all(ok) else (PARTLY if any(ok) else DIFFERS),
                     "a dip: the minimum in 400-650 Hz lies >= 3 dB below the maximum on each side within "
                     "150-1000 Hz", "The static-deflection variant is tested in the alternative section."))
    r40 = cases.smooth(40.0)
    c1 = r40.components(0)[0]
    cpp = r40.component_at(1070.0)
    out.append(Check("Fig. 4", "The peak near pinned-pinned is much less than the component at the sleeper-passing "
                     "frequency (67 Hz at 40 m/s)", "67 Hz; much less",
                     f"c/L = {c1.frequency_hz:.1f} Hz, {c1.amplitude_n:.0f} N; at {cpp.frequency_hz:.0f} Hz "
                     f"{cpp.amplitude_n:.1f} N ({db(cpp.amplitude_n / c1.amplitude_n):.0f} dB)",
                     AGREES if cpp.amplitude_n < 0.1 * c1.amplitude_n and abs(c1.frequency_hz - 66.7) < 0.5
                     else DIFFERS, "ratio < -20 dB"))
    # all components increase with speed
    fr = np.linspace(SINGLE_SPEEDS[-1] / cases.sleeper_spacing, 3000.0, 400)
    inter = {}
    for c in SINGLE_SPEEDS:
        f, lev = sp[c]
        inter[c] = np.where(fr <= f.max(), np.interp(fr, f, lev), np.nan)
    valid = ~np.isnan(inter[20.0]) & ~np.isnan(inter[40.0]) & ~np.isnan(inter[80.0])
    ordered = (inter[20.0] < inter[40.0]) & (inter[40.0] < inter[80.0])
    frac = float(np.mean(ordered[valid]))
    frac4080 = float(np.mean((inter[40.0] < inter[80.0])[~np.isnan(inter[40.0])]))
    out.append(Check("Fig. 4", "All the dynamic force components increase as the wheel speed increases", "",
                     f"level(20) < level(40) < level(80 m/s) at {100 * frac:.0f} % of the frequencies "
                     f"{fr[0]:.0f}-{fr[valid].max():.0f} Hz; level(40) < level(80) at {100 * frac4080:.0f} % up to "
                     "3000 Hz", AGREES if frac >= 0.95 else (PARTLY if frac >= 0.7 else DIFFERS),
                     "spectra interpolated (in dB) on a common frequency grid; agrees if ordered at >= 95 %"))
    return out


def checks_table2(cases: Cases, tables: dict) -> list[Check]:
    out = []
    t2: TableData = tables["table2"]
    for col in (1, 2, 3):
        ours = [r[3] for r in t2.rows if r[1] == col]
        paper = [PAPER_TABLE2[c][col - 1] for c in TABLE2_SPEEDS]
        if col < 3:
            ok = [abs(o - p) <= 0.15 * p + 0.05 for o, p in zip(ours, paper)]
            rel = [100 * (o - p) / p for o, p in zip(ours, paper)]
            out.append(Check("Table 2", f"Component {col} (at {col} c/L) of the smooth-rail force, % of the static "
                             "load, 20 / 40 / 60 / 80 m/s", _fmt(paper), _fmt(ours, "{:.2f}") + " (relative "
                             + _fmt(rel, "{:+.0f}") + " %)", AGREES if all(ok) else (PARTLY if any(ok) else DIFFERS),
                             "|ours - paper| <= 15 % of the paper's value + 0.05 (half its last printed digit)",
                             (f"Ours are higher at every speed ({min(rel):+.0f} to {max(rel):+.0f} %). "
                              if all(r > 0 for r in rel) else "")
                             + ("The static-deflection variant is compared in the alternative section."
                                if col == 1 else "")))
        else:
            ok = [abs(o - p) <= 0.15 * p + 0.05 for o, p in zip(ours, paper)]
            out.append(Check("Table 2", "Component 3 (at 3 c/L), % of the static load, 20 / 40 / 60 / 80 m/s",
                             _fmt(paper), _fmt(ours, "{:.2f}"), AGREES if all(ok) else DIFFERS,
                             "same tolerance",
                             "The paper's identical 0.4 % at 200, 300 and 400 Hz is flagged in the errata. Our third "
                             f"component is largest at {TABLE2_SPEEDS[int(np.argmax(ours))]:g} m/s "
                             f"({3 * TABLE2_SPEEDS[int(np.argmax(ours))] / cases.sleeper_spacing:.0f} Hz)."))
    comps = {c: first_components(cases.smooth(c)) for c in TABLE2_SPEEDS}
    dom = {c: comps[c][0][1] / max(comps[c][1][1], comps[c][2][1]) for c in TABLE2_SPEEDS}
    r21 = {c: comps[c][1][1] / comps[c][0][1] for c in TABLE2_SPEEDS}
    ok = dom[20.0] > 1.5 and r21[60.0] >= 0.8
    out.append(Check("Table 2", "Below 40 m/s the component at the sleeper-passing frequency is dominant; at higher "
                     "speeds the second can be as strong as the first (its frequency lies in the receptance "
                     "minimum B, 200-300 Hz)", "",
                     "first / largest other: " + _fmt(dom.values(), "{:.1f}") + "; second / first: "
                     + _fmt(r21.values(), "{:.2f}") + " (20 / 40 / 60 / 80 m/s); second component at "
                     + _fmt([comps[c][1][0] for c in TABLE2_SPEEDS], "{:.0f}") + " Hz",
                     AGREES if ok else DIFFERS,
                     "first > 1.5 x the others at 20 m/s and second >= 0.8 x first at 60 m/s",
                     f"At 40 m/s the largest other component is {100 / dom[40.0]:.0f} % of the first."))
    return out


def checks_fig05(cases: Cases) -> list[Check]:
    L = cases.sleeper_spacing
    x = np.linspace(0.0, L, 1201)
    pos = []
    for c in SINGLE_SPEEDS:
        p = cases.smooth(c).position_history(x, 0)
        pos.append(float(x[np.argmax(p)]))
    dist = [min(v, L - v) for v in pos]
    return [Check("Fig. 5", "The maximum wheel/rail force does not necessarily occur at a sleeper", "",
                  "maximum at x = " + _fmt(pos, "{:.3f}") + " m (20 / 40 / 80 m/s; sleepers at 0 and 0.6 m)",
                  AGREES if max(dist) > 0.05 else DIFFERS, "at least one maximum > 0.05 m from a sleeper")]


def _exc_component(result, f):
    c = result.component_at(f, 0)
    return c.amplitude_n


def checks_fig06_08(cases: Cases, figures: dict) -> list[Check]:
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
            f, lev = _spec(tot)
            i = int(np.argmin(np.abs(f - fe)))
            sm_f, sm_l = _spec(cases.smooth(c))
            above_smooth = lev[i] - np.interp(fe, sm_f, sm_l)
            peak_ok.append(bool(lev[i] >= lev[max(i - 1, 0)] and lev[i] >= lev[min(i + 1, f.size - 1)]
                                and above_smooth > 20))
            if not peak_ok[-1]:
                failed.append(f"{int(fe)} Hz at {c:g} m/s: {lev[i]:.1f} dB between {lev[max(i - 1, 0)]:.1f} and "
                              f"{lev[min(i + 1, f.size - 1)]:.1f} dB, {above_smooth:.0f} dB above the smooth rail")
            fr, lr = _spec(rough)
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
    out = []
    sw40, sw80 = cases.sweep(40.0), cases.sweep(80.0)
    f40, l40 = sw40.frequency_hz, sw40.level_db(0)
    f80, l80 = sw80.frequency_hz, sw80.level_db(0)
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
        d = sw.level_db(l) - sr.level_db(0)
        lows.append(float(np.abs(d[f < 600]).max()))
        highs.append(float(np.abs(d[f > 600]).max()))
        lev = 10 ** (sw.level_db(l) / 20)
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
    decay = -20 * np.log10(np.abs(lam).max(axis=1))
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
    rows, worst = [], 0.0
    for speed, ws in cases.solved_keys():
        ex = cases.existence(speed, ws)
        worst = max(worst, ex["worst_condition_number"])
        rows.append(f"{speed:g} m/s {ws}: {len(ex['sigma'])} sigma, cond <= {ex['worst_condition_number']:.2g}")
    return [Check("Sec. 2.7", "The existence and uniqueness condition (Eq. 32) holds for all cases studied", "holds",
                  "; ".join(rows), AGREES if worst < 1e10 else DIFFERS,
                  "coefficient matrices (rows scaled by their diagonal) regular: condition number < 1e10")]


def checks_numerics(cases: Cases) -> list[Check]:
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
    """All checks, grouped by section title (an ordered dict of lists of `Check`)."""
    from .alternative import alternative_checks

    groups = {}
    steps = [
        ("Fig. 2 and Sec. 4.1: equivalent roughness", lambda: checks_fig02(cases, figures)),
        ("Fig. 3: receptances", lambda: checks_fig03(cases, figures)),
        ("Fig. 4 and Table 2: smooth railhead, one wheel", lambda: checks_fig04(cases, figures, tables)
         + checks_table2(cases, tables)),
        ("Fig. 5: position-history, smooth railhead", lambda: checks_fig05(cases)),
        ("Table 3 and Figs. 6-8: harmonic railhead", lambda: _table3_check(tables) + checks_fig06_08(cases, figures)),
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
        from .crosscheck import crosscheck_checks

        log("  checks: time-domain cross-check")
        groups["Time-domain cross-check"] = crosscheck_checks(cases, log)
    return groups


def _table3_check(tables: dict) -> list[Check]:
    t3: TableData = tables["table3"]
    agree = [r for r in t3.rows if r[5] == "yes"]
    return [Check("Table 3", "Wavelengths and (k, N, n) of Eq. (8) for 500 / 1000 / 2000 Hz at 20 / 40 / 80 m/s "
                  "('—' for 2000 Hz at 20 m/s: k = 60 > K)", "9 entries",
                  f"{len(agree)} of {len(t3.rows)} entries identical", AGREES if len(agree) == len(t3.rows) else DIFFERS,
                  "exact (k, N, n) from fourail.roughness.periodic.decompose_wavelength")]
