"""Cross-check of the Fourier-series results against the independent time-domain model.

The time-domain model (`fourail.timedomain`) steps a finite-element track with dashpots, so both methods
use the track with ``viscous`` damping here (loss factors matched at 1 kHz). The harmonics of the
steady-state force are compared, complex (time origin at the wheel's initial position).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..lines import single_sided
from .. import paper_track
from ..roughness.periodic import Harmonic
from .cases import Cases
from .verdicts import AGREES, DIFFERS, Check
from .settings import ROUGHNESS_AMPLITUDE

__all__ = ["CROSSCHECK_CASES", "crosscheck_checks", "run_crosscheck"]

#: (label, wheel set, speed [m/s], excitation frequency [Hz] or None, elements per bay, harmonics compared).
#: The element-passing frequency c * elements / L is kept well above the harmonics compared (the time-domain
#: model's mesh artefact, see `fourail.timedomain.TimeDomainResult.mesh_frequency`).
CROSSCHECK_CASES = (
    ("one wheel, 40 m/s, smooth", "single", 40.0, None, 10, 8),
    ("one wheel, 80 m/s, smooth", "single", 80.0, None, 20, 8),
    ("one wheel, 40 m/s, 10 µm at 1000 Hz", "single", 40.0, 1000.0, 30, 20),
    ("four wheels, 40 m/s, smooth", "locomotive", 40.0, None, 10, 8),
)
#: Agreement criterion: largest complex difference of the compared harmonics relative to the largest one.
TOLERANCE = 0.02


def run_crosscheck(cases: Cases, log: Callable[[str], None] = lambda m: None) -> list[dict]:
    """Run every case of `CROSSCHECK_CASES` with both methods (`fourail.cross_check`).

    Parameters
    ----------
    cases : Cases
        The reproduction's cases (wheel sets and solver resolution).
    log : callable
        Receives one line per case.

    Returns
    -------
    list of dict
        Per case ``label``, ``speed``, ``harmonics``, ``elements_per_bay`` and either ``error`` or
        ``max_relative_difference``, ``amplitudes`` (per wheel ``2|P|`` [N] of both methods),
        ``seconds_fourier``, ``seconds_timedomain`` and ``warnings``.
    """
    from ..io.case import Case, TimeDomainOptions
    from ..timedomain import SimulationError
    from ..workflows import cross_check

    track = paper_track(damping="viscous")
    L = track.sleeper_spacing
    s = cases.settings
    rows = []
    for label, ws, speed, fexc, epb, nh in CROSSCHECK_CASES:
        f1 = speed / L
        rough = None if fexc is None else Harmonic(amplitude=ROUGHNESS_AMPLITUDE, wavelength=speed / fexc)
        # the waves behind a fast wheel are long: a longer model at 80 m/s keeps the end reflections small
        settings = {"elements_per_bay": epb, "max_frequency": max(3000.0, 1.5 * nh * f1),
                    "margin_bays": 20 if speed < 60 else 50}
        case = Case(track, cases.wheels(ws), speed, rough, solver=s.solver,
                    timedomain_options=TimeDomainOptions(tuple(sorted(settings.items())), periods=10))
        try:
            cc = cross_check(case, n_harmonics=nh, fundamental_frequency=f1)
        except SimulationError as exc:
            rows.append({"label": label, "error": str(exc), "speed": speed, "harmonics": nh,
                         "elements_per_bay": epb})
            log(f"    time-domain cross-check '{label}': time-domain run stopped: {exc}")
            continue
        worst = cc.max_relative_difference()
        amp = [(single_sided(p_fs), single_sided(p_td)) for p_fs, p_td in zip(cc.fourier, cc.timedomain)]
        rows.append({"label": label, "speed": speed, "harmonics": nh, "elements_per_bay": epb,
                     "max_relative_difference": worst, "amplitudes": amp,
                     "seconds_fourier": cc.seconds_fourier, "seconds_timedomain": cc.seconds_timedomain,
                     "warnings": cc.warnings()})
        log(f"    time-domain cross-check '{label}': {100 * worst:.2f} % ({cc.seconds_fourier:.0f} s Fourier, "
            f"{cc.seconds_timedomain:.0f} s time domain)")
    return rows


def crosscheck_checks(cases: Cases, log: Callable[[str], None] = lambda m: None) -> list[Check]:
    """The cross-check as report rows: agrees below `TOLERANCE` of the largest harmonic.

    Parameters
    ----------
    cases, log : As `run_crosscheck`.

    Returns
    -------
    list of Check
    """
    out = []
    for r in run_crosscheck(cases, log):
        if "error" in r:
            out.append(Check("Time domain", f"{r['label']}: Fourier series vs time stepping", "",
                             f"the time-domain run stopped: {r['error']}", DIFFERS, "run completes"))
            continue
        fs, td = r["amplitudes"][0]
        k = int(np.argmax(fs))
        out.append(Check(
            "Time domain", f"{r['label']}: harmonics 1..{r['harmonics']} of c/L, Fourier series vs time stepping "
            f"({r['elements_per_bay']} elements per bay)", "",
            f"largest complex difference {100 * r['max_relative_difference']:.2f} % of the largest harmonic; "
            f"largest harmonic (no. {k + 1}, wheel 0) {fs[k]:.1f} N vs {td[k]:.1f} N; run time "
            f"{r['seconds_fourier']:.0f} s vs {r['seconds_timedomain']:.0f} s"
            + (f"; time-domain warnings: {'; '.join(r['warnings'])}" if r["warnings"] else ""),
            AGREES if r["max_relative_difference"] < TOLERANCE else DIFFERS,
            f"< {100 * TOLERANCE:g} % (the time-domain mesh and time step errors are of order 0.1-1 %)"))
    return out
