"""Checks of the smooth-rail results: equivalent roughness (Fig. 2), receptances (Fig. 3), spectra (Fig. 4), histories (Fig. 5)."""

from __future__ import annotations

import math

import numpy as np

from ..bands import REFERENCE_ROUGHNESS, level_db
from .cases import Cases
from .features import PAPER_FEATURES, db, dip_depth, dynamic_spectrum, peak_prominence
from .figure_data import FigureData
from .settings import SINGLE_SPEEDS
from .verdicts import AGREES, DIFFERS, INFO, PARTLY, Check, join_values as _fmt

__all__ = ["checks_fig02", "checks_fig03", "checks_fig04", "checks_fig05"]


def checks_fig02(cases: Cases, figures: dict) -> list[Check]:
    """The paper's statements on the equivalent roughness of the moving axle load (Fig. 2, Sec. 4.1).

    Parameters
    ----------
    cases, figures : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    L = cases.sleeper_spacing
    z = cases.harmonic_roughness(40.0, 1000.0).coefficients(L, cases.settings.harmonics)
    level = level_db(2.0 * float(np.abs(z).max()) ** 2, REFERENCE_ROUGHNESS)  # z_rms^2 = 2 |Z|^2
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
    """The paper's statements on the receptances (Fig. 3): lettered features, pinned-pinned, moving load.

    Parameters
    ----------
    cases, figures : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
    fd: FigureData = figures["fig03"]
    feats = fd.meta["features"]
    letters = feats["letters"]
    out = []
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


def checks_fig04(cases: Cases, figures: dict) -> list[Check]:
    """The paper's statements on the smooth-rail force spectra (Fig. 4).

    Parameters
    ----------
    cases, figures : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    sp = {c: dynamic_spectrum(cases.smooth(c)) for c in SINGLE_SPEEDS}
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


def checks_fig05(cases: Cases) -> list[Check]:
    """The paper's statement on the smooth-rail position-histories (Fig. 5).

    Parameters
    ----------
    cases : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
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


