"""The errata's hypothesis, as an explicitly labelled alternative (never the default).

Hypothesis: the paper's Fig. 4 shape and Table 2's first column are closer to what one gets when the
moving-axle-load excitation ``-r_{-k}(0) W`` of Eq. (20) is replaced by the harmonics ``-a_k W`` of the
static deflection (no dynamic amplification of the moving static load); `Cases.quasi_static` solves it.
"""

from __future__ import annotations

import numpy as np

from .. import paper_track
from ..bands import REFERENCE_ROUGHNESS, level_db
from ..receptance.stationary import stationary_receptance
from ..solver.interaction import InteractionSolver
from .cases import Cases
from .features import dip_depth, dynamic_spectrum as _spec, peak_prominence
from .settings import PAPER_TABLE2, SINGLE_SPEEDS, TABLE2_SPEEDS
from .tables import first_components
from .verdicts import AGREES, DIFFERS, INFO, PARTLY, Check, join_values as _fmt

__all__ = ["alternative_checks", "alternative_table2", "damping_convention_check"]


def alternative_table2(cases: Cases) -> list[tuple[float, list[float], list[float]]]:
    """``(speed, quasi-static %, method %)`` of the first three components at the Table 2 speeds.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    list of (float, list of float, list of float)
        Speed [m/s]; components [% of the static load] with the quasi-static excitation and with the method.
    """
    out = []
    for c in TABLE2_SPEEDS:
        qs = [v for _, v in first_components(cases.quasi_static(c))]
        me = [v for _, v in first_components(cases.smooth(c))]
        out.append((c, qs, me))
    return out


def alternative_checks(cases: Cases) -> list[Check]:
    """The errata's hypothesis (static-deflection excitation) checked as a labelled alternative.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    list of Check
    """
    out = []
    rows = alternative_table2(cases)
    for col in (0, 1, 2):
        paper = [PAPER_TABLE2[c][col] for c, _, _ in rows]
        qs = [r[1][col] for r in rows]
        me = [r[2][col] for r in rows]
        err_q = float(np.mean([abs(q - p) for q, p in zip(qs, paper)]))
        err_m = float(np.mean([abs(m - p) for m, p in zip(me, paper)]))
        ok = [abs(q - p) <= 0.15 * p + 0.05 for q, p in zip(qs, paper)]
        out.append(Check("Table 2 (alternative)", f"Component {col + 1}, % of the static load, 20 / 40 / 60 / 80 "
                         "m/s, with the static-deflection harmonics as excitation", _fmt(paper),
                         f"alternative {_fmt(qs, '{:.2f}')}; method {_fmt(me, '{:.2f}')}; mean |difference| from "
                         f"the paper {err_q:.2f} (alternative) vs {err_m:.2f} (method)",
                         AGREES if all(ok) else (PARTLY if any(ok) else DIFFERS),
                         "verdict of the alternative, with the tolerance of Table 2",
                         "closer to the paper than the method" if err_q < err_m else
                         "not closer to the paper than the method"))
    sp = {c: _spec(cases.quasi_static(c)) for c in SINGLE_SPEEDS}
    proms = [peak_prominence(*sp[c], (800.0, 1400.0), (300.0, 2000.0)) for c in SINGLE_SPEEDS]
    dips = [dip_depth(*sp[c], (400.0, 650.0), (150.0, 1000.0)) for c in SINGLE_SPEEDS]
    okp = [p[1] >= 3 for p in proms]
    okd = [d[1] >= 3 for d in dips]
    out.append(Check("Fig. 4 (alternative)", "Broad peak near the first pinned-pinned frequency, with the "
                     "static-deflection harmonics as excitation", "broad peak near 1070 Hz",
                     "highest level in 800-1400 Hz at " + _fmt([p[0] for p in proms], "{:.0f}") + " Hz, "
                     + _fmt([p[1] for p in proms]) + " dB above the minima on either side (20 / 40 / 80 m/s)",
                     AGREES if all(okp) else (PARTLY if any(okp) else DIFFERS), "as for Fig. 4"))
    out.append(Check("Fig. 4 (alternative)", "Dip near 500 Hz, with the static-deflection harmonics as excitation",
                     "dip near 500 Hz", "lowest level in 400-650 Hz at " + _fmt([d[0] for d in dips], "{:.0f}")
                     + " Hz, " + _fmt([d[1] for d in dips]) + " dB below the maxima on either side",
                     AGREES if all(okd) else (PARTLY if any(okd) else DIFFERS), "as for Fig. 4"))
    # how far the moving static load departs from the static deflection
    a = cases.static_deflection_harmonics()
    K = cases.settings.harmonics
    W = cases.wheels("single")[0].static_load
    txt, first = [], []
    for c in TABLE2_SPEEDS:
        keep, rhs = cases.solver(c).axle_load_excitation()
        r = -rhs[0] / W  # r_{-k}(0), k in keep
        ratio = [abs(r[keep == k][0]) / abs(a[k + K]) for k in (1, 2, 3)]
        first.append(ratio[0])
        txt.append(f"{c:g} m/s: " + _fmt(ratio, "{:.2f}", ", "))
    out.append(Check("Sec. 3 (alternative)", "Moving static load vs static deflection: |r_{-k}(0)| / |a_k| for "
                     "k = 1, 2, 3 (1 = no dynamic amplification)", "", "; ".join(txt), INFO,
                     "a_k from the stationary receptance at 0 Hz along the bay; r_{-k}(0) from the solver's block",
                     f"At the lowest speed the first harmonic of the moving static load is already "
                     f"{100 * (first[0] - 1):+.0f} % from the static deflection's; the errata point to the "
                     "loss-factor convention k(1 + i eta sgn omega) with the ballast's eta_B = 1 as a reason a "
                     "slowly moving load need not reproduce the static deflection."))
    L = cases.sleeper_spacing
    lev = level_db(2.0 * np.abs(W * a[K + 1:]) ** 2, REFERENCE_ROUGHNESS)  # z_rms^2 = 2 |Z|^2
    out.append(Check("Fig. 2 (alternative)", "Equivalent roughness with the static-deflection harmonics, "
                     "Z_k = -a_k W (the same at every speed)", "0.3 / 0.6 m > 0 dB; +3 dB at 0.3 m for 80 m/s",
                     f"{lev[0]:.1f} dB at {L:g} m, {lev[1]:.1f} dB at {L / 2:g} m, {lev[2]:.1f} dB at {L / 3:.2g} m",
                     INFO, "", "Speed-independent by construction: this alternative cannot give the paper's +3 dB "
                     "at 0.3 m for 80 m/s."))
    out.append(damping_convention_check(cases))
    return out


def damping_convention_check(cases: Cases, kind: str = "constant") -> Check:
    """Moving static load and Table 2 with the loss factors as ``k(1 + i eta)`` at all frequencies.

    Tests the errata's remark that ``k(1 + i eta sgn omega)`` makes the slowly moving static load differ from
    the static deflection: the ratio ``|r_{-k}(0)| / |a_k|`` and the first three smooth-rail components are
    computed again with the convention ``kind`` (``a_k`` too).

    Parameters
    ----------
    cases : Cases
    kind : {"constant", "viscous"}
        The damping convention to compare with.

    Returns
    -------
    Check
    """
    track = paper_track().with_damping(kind)
    s = cases.settings
    K = s.harmonics
    samples = 1024
    x = np.arange(samples) * cases.sleeper_spacing / samples
    a = np.fft.fft(stationary_receptance(track, np.array([0.0]), x)[0]) / samples
    wheel = cases.wheels("single")
    W = wheel[0].static_load
    ratios, comps = [], []
    for c in TABLE2_SPEEDS:
        solver = InteractionSolver(track, wheel, c, settings=s.solver)
        res = solver.solve()
        keep, rhs = solver.axle_load_excitation()
        r = -rhs[0] / W
        ratios.append([abs(r[keep == k][0]) / abs(a[k]) for k in (1, 2, 3)])
        comps.append([v for _, v in first_components(res)])
        cases.log(f"  damping convention '{kind}', {c:g} m/s solved")
    method = [[v for _, v in first_components(cases.smooth(c))] for c in TABLE2_SPEEDS]
    change = max(abs(m - q) / m for mm, qq in zip(method, comps) for m, q in zip(mm[:2], qq[:2]))
    return Check("Sec. 3 (alternative)", f"Damping convention k(1 + i eta) at all frequencies ('{kind}') instead of "
                 "k(1 + i eta sgn omega)", "",
                 "|r_{-k}(0)| / |a_k|, k = 1, 2, 3: " + "; ".join(
                     f"{c:g} m/s: " + _fmt(rr, "{:.2f}", ", ") for c, rr in zip(TABLE2_SPEEDS, ratios))
                 + ". Table 2 components 1-3 [%]: " + "; ".join(
                     f"{c:g} m/s: " + _fmt(cc, "{:.2f}", ", ") for c, cc in zip(TABLE2_SPEEDS, comps))
                 + f" (largest change of components 1-2 from the default convention {100 * change:.1f} %)",
                 INFO, "",
                 ("With this convention the slowest moving static load reproduces the static deflection "
                  if abs(ratios[0][0] - 1) < 0.02 else "With this convention the slowest moving static load still "
                  "differs from the static deflection ")
                 + f"(ratio {ratios[0][0]:.3f} at {TABLE2_SPEEDS[0]:g} m/s), and Table 2 changes by at most "
                 f"{100 * change:.1f} %: the loss-factor convention "
                 + ("does not explain" if change < 0.05 else "contributes to")
                 + " the difference of our first column from the paper's.")

