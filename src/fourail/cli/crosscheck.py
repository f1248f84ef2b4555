"""``fourail crosscheck``: the Fourier-series solver against the time-domain model."""

from __future__ import annotations

import math
import sys
import time

import numpy as np

from .common import print_json, progress

EPILOG = """examples:
  fourail crosscheck                  the default case (one paper wheel, 40 m/s, smooth rail)
  fourail crosscheck case.toml --json

Both methods run the case with viscous damping (k(1 + i eta omega/omega_ref),
exact dashpots in the time domain) and linear contact. For each wheel the
leading non-zero components (amplitude above 0.1% of the largest) up to
max(8 c/L, 1.2 x the highest roughness frequency) are compared;
relative_difference = |P_td - P_fs| / |P_fs| of the complex amplitudes.
A [timedomain] table in the case file sets the time-domain settings
(elements_per_bay, max_frequency, steps_per_period, ...); the cross-check
uses 20 elements per bay unless told otherwise: near the pinned-pinned
frequency 10 elements per bay shift the FE resonance enough to change the
force by several per cent (measured: 8th harmonic at 80 m/s, 62% with 10,
0.7% with 20 elements per bay).
"""


def add_parser(sub) -> None:
    import argparse

    p = sub.add_parser(
        "crosscheck", help="compare the Fourier-series solution with the time-domain model",
        description="Run a case by both methods (viscous damping, linear contact) and compare the force components.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help="TOML case file (default: the default case of fourail run)")
    p.add_argument("--speed", type=float, help="running speed [m/s], overrides [motion] speed")
    p.add_argument("--json", action="store_true", help="print the comparison as JSON on stdout")
    p.add_argument("--threshold", type=float, default=1e-3,
                   help="compare components above this fraction of the largest (default 1e-3)")
    p.set_defaults(func=main)


def crosscheck(case, *, threshold: float = 1e-3, report=None) -> dict:
    """Run `case` by both methods with viscous damping; return the comparison dictionary."""
    from dataclasses import replace

    from ..solver.interaction import InteractionSolver
    from ..timedomain import TimeDomainSettings, simulate
    from ..validation import InputError

    if not (0 < threshold < 1):
        raise InputError(f"--threshold must be in (0, 1), got {threshold!r}")
    track = case.track if case.track.damping.kind == "viscous" else case.track.with_damping("viscous")
    case = replace(case, track=track)
    L = track.sleeper_spacing
    t0 = time.perf_counter()
    fs = InteractionSolver(track, case.wheels, case.speed, case.harmonics,
                           rtol=case.rtol, extra_segments=case.extra_segments).solve(case.roughness)
    t_fs = time.perf_counter() - t0
    N = fs.period_bays
    f1 = case.speed / (N * L)
    fmax = 8 * case.speed / L
    Z = fs.roughness_coefficients
    if np.any(Z):
        kk = np.arange(-fs.harmonics, fs.harmonics + 1)
        fz = (kk[None, :] + np.arange(N)[:, None] / N) * case.speed / L
        fmax = max(fmax, 1.2 * float(np.max(np.abs(fz[Z != 0]))))
    n_harm = int(math.floor(fmax / f1 + 1e-9))
    if report:
        report(f"Fourier series: {t_fs:.2f} s; time-domain model up to {n_harm} x {f1:.4g} Hz ...")
    from .simulate import timedomain_options

    options, periods, _ = timedomain_options(dict(case.timedomain))
    settings = TimeDomainSettings(**({"elements_per_bay": 20} | options))
    t1 = time.perf_counter()
    td = simulate(track, case.wheels, case.speed, roughness=None if case.roughness.is_smooth() else case.roughness,
                  contact="linear", fundamental_frequency=f1, settings=settings, periods=periods,
                  progress=_progress_printer() if report else None)
    t_td = time.perf_counter() - t1
    harm = td.harmonics(f1, n_harm)
    wheels = []
    for l, w in enumerate(case.wheels):
        comps_fs = {round(c.frequency_hz / f1): c for c in fs.components(l)}
        biggest = max((c.amplitude_n for c in comps_fs.values()), default=0.0)
        rows = []
        for c_td in harm[l]:
            m = round(c_td.frequency_hz / f1)
            c_fs = comps_fs.get(m)
            if c_fs is None or c_fs.amplitude_n < threshold * biggest:
                continue
            p_fs = 0.5 * c_fs.amplitude_n * np.exp(1j * c_fs.phase_rad)
            p_td = c_td.amplitude
            rows.append({
                "frequency_hz": c_fs.frequency_hz,
                "fourier_amplitude_n": c_fs.amplitude_n,
                "timedomain_amplitude_n": c_td.amplitude_n,
                "fourier_phase_rad": c_fs.phase_rad,
                "timedomain_phase_rad": c_td.phase_rad,
                "relative_difference": float(abs(p_td - p_fs) / abs(p_fs)),
            })
        rows.sort(key=lambda r: r["frequency_hz"])
        wheels.append({"position_m": w.position, "components": rows})
    return {
        "speed_m_s": case.speed,
        "damping": "viscous",
        "reference_frequency_hz": track.damping.reference_frequency,
        "fundamental_frequency_hz": f1,
        "timing_s": {"fourier": t_fs, "timedomain": t_td},
        "wheels": wheels,
    }


class _progress_printer:
    def __init__(self) -> None:
        self.last = -1

    def __call__(self, fraction: float) -> None:
        pct = int(100 * fraction)
        if pct // 10 > self.last // 10 or fraction >= 1.0:
            print(f"time-domain model: {pct} %", file=sys.stderr, flush=True)
        self.last = pct


def main(args) -> int:
    from ..io.case import load_case
    from ..timedomain import SimulationError

    case = load_case(args.case, speed=args.speed)
    try:
        out = crosscheck(case, threshold=args.threshold, report=progress)
    except SimulationError as exc:
        print(f"fourail: error: time-domain model: {exc}", file=sys.stderr)
        return 1
    if args.json:
        print_json(out)
        return 0
    print(f"speed {out['speed_m_s']:g} m/s, viscous damping (f_ref = {out['reference_frequency_hz']:g} Hz), "
          f"linear contact; Fourier {out['timing_s']['fourier']:.2f} s, time domain {out['timing_s']['timedomain']:.2f} s")
    for w in out["wheels"]:
        print(f"\nwheel at a = {w['position_m']:g} m")
        print(f"  {'f [Hz]':>10} {'Fourier [N]':>12} {'time dom. [N]':>14} {'phase FS':>9} {'phase TD':>9} {'rel. diff':>10}")
        for c in w["components"]:
            print(f"  {c['frequency_hz']:10.3f} {c['fourier_amplitude_n']:12.2f} {c['timedomain_amplitude_n']:14.2f} "
                  f"{c['fourier_phase_rad']:9.4f} {c['timedomain_phase_rad']:9.4f} {c['relative_difference']:10.2e}")
    return 0
