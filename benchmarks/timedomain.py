"""Run time and force harmonics of the time-domain model for the paper's single wheel.

Usage::

    python benchmarks/timedomain.py [--speed 40] [--bays 20] [--elements-per-bay 10]
                                    [--steps-per-period 20] [--max-frequency 3000]
                                    [--lead-in 1.0] [--contact linear] [--wheels 1|4]

Prints the model size, the number of time steps, the wall-clock time of the
time stepping and the first 8 harmonics of the wheel/rail force (amplitude
2|P~| in N and % of the static load, phase in rad with t = 0 when the wheel
is at x = 0, on a sleeper), with viscous damping on a smooth rail.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import fourail
from fourail.timedomain import TimeDomainSettings, simulate


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--speed", type=float, default=40.0, help="wheel speed [m/s]")
    p.add_argument("--bays", type=int, default=20, help="analysis window [sleeper bays]")
    defaults = TimeDomainSettings()
    p.add_argument("--elements-per-bay", type=int, default=defaults.elements_per_bay)
    p.add_argument(
        "--steps-per-period", type=int, default=defaults.steps_per_period,
        help="time steps per period of --max-frequency",
    )
    p.add_argument(
        "--max-frequency", type=float, default=defaults.max_frequency, help="highest frequency of interest [Hz]"
    )
    p.add_argument("--lead-in", type=float, default=defaults.lead_in_time,
                   help="fixed lead-in time [s] (default: chosen by convergence)")
    p.add_argument("--contact", choices=("linear", "hertz"), default="linear")
    p.add_argument("--wheels", type=int, choices=(1, 4), default=1, help="1 wheel or the 4-wheel locomotive")
    p.add_argument("--json", action="store_true", help="print the harmonics as JSON")
    args = p.parse_args(argv)

    track = fourail.paper_track(damping="viscous")
    positions = [0.0] if args.wheels == 1 else [0.0, -3.3, -10.0, -13.3]
    wheels = [fourail.paper_wheel(position=a) for a in positions]
    settings = TimeDomainSettings(
        elements_per_bay=args.elements_per_bay,
        steps_per_period=args.steps_per_period,
        max_frequency=args.max_frequency,
        lead_in_time=args.lead_in,
    )
    clock = time.perf_counter()
    res = simulate(track, wheels, args.speed, contact=args.contact, periods=args.bays, settings=settings)
    total = time.perf_counter() - clock
    f1 = args.speed / track.sleeper_spacing
    harmonics = res.harmonics(f1, 8)
    if args.json:
        json.dump(
            {
                "speed_m_s": args.speed,
                "runtime_s": total,
                "wheels": [
                    {"position_m": a, "components": [c.to_dict() for c in comps]}
                    for a, comps in zip(positions, harmonics)
                ],
            },
            sys.stdout,
            indent=2,
        )
        print()
        return 0
    print(
        f"paper track, viscous damping, {len(wheels)} wheel(s) at {args.speed:g} m/s, {args.contact} contact, smooth rail"
    )
    print(
        f"model: {res.dofs} DOFs, {args.elements_per_bay} elements per bay; "
        f"{res.time.size - 1} steps (fine step {res.time_step:.4g} s), lead-in {res.lead_in.time_s:.3g} s "
        f"({'automatic' if res.lead_in.automatic else 'fixed'}, {res.lead_in.fine_time_s:.3g} s fine), "
        f"window {args.bays} bays"
    )
    print(f"run time: {total:.2f} s total, {res.runtime_s:.2f} s time stepping "
          f"({1e6 * res.runtime_s / (res.time.size - 1):.0f} us per step)")
    for a, comps in zip(positions, harmonics):
        print(f"wheel at a = {a:g} m")
        print("   k  frequency [Hz]   2|P| [N]   % of W   phase [rad]")
        for k, c in enumerate(comps, start=1):
            print(f"  {k:2d} {c.frequency_hz:14.3f} {c.amplitude_n:10.2f} {100 * c.amplitude_n / 100e3:8.3f} {c.phase_rad:12.4f}")
    print(f"steady-state check (harmonics, first vs second half of the window): {100 * res.steady_state_change(f1):.3g} %")
    for w in res.warnings:
        print(f"warning: {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
