"""Cross-check of the Fourier-series results against the independent time-domain model.

The time-domain model (`fourail.timedomain`) steps a finite-element track
with dashpots, so both methods use the track with ``viscous`` damping here
(loss factors matched at 1 kHz), not the paper's hysteretic damping. The
harmonics of the steady-state force are compared, complex (amplitude and
phase, time origin at the wheel's initial position).
"""

from __future__ import annotations

import time
from typing import Callable

import numpy as np

from .. import paper_track
from ..roughness.periodic import Harmonic
from ..solver.interaction import InteractionSolver
from .cases import Cases
from .checks import AGREES, DIFFERS, Check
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
    """Run every case of `CROSSCHECK_CASES` with both methods; one dict per case."""
    from ..timedomain import HarmonicRoughness, SimulationError, TimeDomainSettings, simulate

    track = paper_track(damping="viscous")
    L = track.sleeper_spacing
    rows = []
    for label, ws, speed, fexc, epb, nh in CROSSCHECK_CASES:
        wheels = cases.wheels(ws)
        f1 = speed / L
        t0 = time.perf_counter()
        solver = InteractionSolver(track, wheels, speed, cases.settings.harmonics,
                                   rtol=cases.settings.rtol, extra_segments=cases.settings.extra_segments)
        rough = None if fexc is None else Harmonic(amplitude=ROUGHNESS_AMPLITUDE, wavelength=speed / fexc)
        fs = solver.solve(rough)
        t_fs = time.perf_counter() - t0
        t0 = time.perf_counter()
        td_rough = None if fexc is None else HarmonicRoughness(amplitude=ROUGHNESS_AMPLITUDE, wavelength=speed / fexc)
        # the waves behind a fast wheel are long: a longer model at 80 m/s keeps the end reflections small
        settings = TimeDomainSettings(elements_per_bay=epb, max_frequency=max(3000.0, 1.5 * nh * f1),
                                      margin_bays=20 if speed < 60 else 50)
        try:
            td = simulate(track, wheels, speed, roughness=td_rough, fundamental_frequency=f1, periods=10,
                          settings=settings)
        except SimulationError as exc:
            rows.append({"label": label, "error": str(exc), "speed": speed, "harmonics": nh,
                         "elements_per_bay": epb})
            log(f"    time-domain cross-check '{label}': time-domain run stopped: {exc}")
            continue
        t_td = time.perf_counter() - t0
        harm = td.harmonics(f1, nh)
        K = cases.settings.harmonics
        worst, amp = 0.0, []
        for l in range(len(wheels)):
            p_fs = np.array([fs.coefficients[0, l, K + k] for k in range(1, nh + 1)])
            p_td = np.array([c.amplitude for c in harm[l]])
            scale = float(np.abs(p_fs).max())
            worst = max(worst, float(np.abs(p_td - p_fs).max()) / scale)
            amp.append((2 * np.abs(p_fs), 2 * np.abs(p_td)))
        rows.append({"label": label, "speed": speed, "harmonics": nh, "elements_per_bay": epb,
                     "max_relative_difference": worst, "amplitudes": amp,
                     "seconds_fourier": t_fs, "seconds_timedomain": t_td, "warnings": list(td.warnings)})
        log(f"    time-domain cross-check '{label}': {100 * worst:.2f} % ({t_fs:.0f} s Fourier, {t_td:.0f} s "
            "time domain)")
    return rows


def crosscheck_checks(cases: Cases, log: Callable[[str], None] = lambda m: None) -> list[Check]:
    """The cross-check as report rows."""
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
            f"largest harmonic (no. {k + 1}, wheel 1) {fs[k]:.1f} N vs {td[k]:.1f} N; run time "
            f"{r['seconds_fourier']:.0f} s vs {r['seconds_timedomain']:.0f} s"
            + (f"; time-domain warnings: {'; '.join(r['warnings'])}" if r["warnings"] else ""),
            AGREES if r["max_relative_difference"] < TOLERANCE else DIFFERS,
            f"< {100 * TOLERANCE:g} % (the time-domain mesh and time step errors are of order 0.1-1 %)"))
    return out
