"""``fourail simulate``: time-domain simulation of wheels rolling over the track.

Reads a small case file (``[track]``, ``[[wheels]]``, ``[motion]``,
``[roughness]``, optional ``[timedomain]``); without one it runs the default
case: one paper wheel at 40 m/s on a smooth rail, viscous damping.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Mapping

from ..config import check_keys, read_toml, track_from_mapping
from ..presets import load_preset
from ..validation import InputError
from ..wheel import Wheel

EXAMPLES = """\
examples:
  fourail simulate                        paper wheel, 40 m/s, smooth rail, linear contact
  fourail simulate case.toml --contact hertz --json
  fourail simulate --speed 80 --out results/

case file (every section optional):
  [track]       preset = "paper", overrides as for `fourail run` (damping must be "viscous")
  [[wheels]]    position, mass, static_load, contact_stiffness
  [motion]      speed = 40.0
  [roughness]   type = "smooth" | "harmonic"; amplitude [m], wavelength [m] or frequency [Hz], phase [rad]
  [timedomain]  elements_per_bay, max_frequency [Hz], steps_per_period, lead_in_time [s],
                fine_lead_in_time [s], lead_in_max_frequency [Hz], margin_bays, absorbing_bays,
                periods, harmonics
"""

_TOP_KEYS = {"track", "wheels", "motion", "roughness", "timedomain", "solver", "title", "description"}
_WHEEL_KEYS = {"position", "mass", "static_load", "contact_stiffness"}
_SETTINGS_KEYS = (
    "elements_per_bay", "max_frequency", "steps_per_period", "lead_in_time", "fine_lead_in_time",
    "lead_in_max_frequency", "margin_bays",
)
_TD_KEYS = set(_SETTINGS_KEYS) | {"absorbing_bays", "periods", "harmonics"}


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``simulate`` on the `subparsers` of the ``fourail`` parser."""
    p = subparsers.add_parser(
        "simulate",
        help="time-domain simulation (finite elements, Newmark) of wheels rolling over the track",
        description=(
            "Simulate wheels rolling at constant speed over the discretely supported rail with an "
            "independent finite-element time-domain model, and print the wheel/rail force harmonics "
            "over whole periods of the steady state (time origin: each wheel at its position)."
        ),
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("case", nargs="?", help="case file (TOML); default: the paper's single wheel")
    p.add_argument("--contact", choices=("linear", "hertz"), default="linear", help="contact law (default linear)")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", metavar="DIR", help="write histories (CSV) and harmonics (JSON) to DIR")
    p.add_argument("--speed", type=float, metavar="C", help="wheel speed [m/s], overrides [motion] speed")
    p.add_argument(
        "--harmonics", type=int, metavar="K",
        help="number of harmonics of the fundamental to report (default 8, or up to 1.5 times the "
        "roughness frequency if that is higher)",
    )
    p.set_defaults(func=run)
    return p


# -- case reading (kept separate so that it can be replaced by the shared case reader) ----
def read_case(path: str | None) -> dict[str, Any]:
    """Case for the time-domain model from a TOML file (or the default case when `path` is None).

    Returns
    -------
    dict
        ``track``, ``wheels``, ``speed``, ``roughness`` (spec or None),
        ``settings`` (keyword arguments of `TimeDomainSettings`), ``periods``, ``harmonics``.
    """
    data: Mapping[str, Any] = {} if path is None else read_toml(path)
    check_keys("case", data, _TOP_KEYS)
    track_spec = dict(data.get("track", {}))
    if not isinstance(track_spec, dict):
        raise InputError("[track] must be a table")
    track_spec.setdefault("damping", "viscous")
    track = track_from_mapping(track_spec)

    preset_wheel = load_preset(track_spec.get("preset", "paper")).get("wheel") or load_preset("paper")["wheel"]
    wheel_specs = data.get("wheels", [{}])
    if not isinstance(wheel_specs, list) or not wheel_specs:
        raise InputError("[[wheels]] must be a non-empty array of tables")
    wheels = []
    for i, spec in enumerate(wheel_specs):
        check_keys(f"wheels[{i}]", spec, _WHEEL_KEYS)
        values = {k: preset_wheel[k] for k in ("mass", "static_load", "contact_stiffness")}
        values["position"] = 0.0
        values.update(spec)
        try:
            wheels.append(Wheel(**values))
        except InputError as exc:
            raise InputError(f"wheels[{i}]: {exc}") from None

    motion = data.get("motion", {})
    check_keys("motion", motion, {"speed"})
    speed = motion.get("speed", 40.0)

    rough = data.get("roughness", {"type": "smooth"})
    check_keys("roughness", rough, {"type", "amplitude", "wavelength", "frequency", "phase"})
    kind = rough.get("type", "smooth")
    if kind not in ("smooth", "harmonic"):
        raise InputError(f"roughness.type must be 'smooth' or 'harmonic', got {kind!r}")
    if kind == "smooth" and set(rough) - {"type"}:
        raise InputError("roughness: type 'smooth' takes no other keys")
    if kind == "harmonic":
        if ("wavelength" in rough) == ("frequency" in rough):
            raise InputError("roughness: give exactly one of wavelength [m] or frequency [Hz]")
        if "amplitude" not in rough:
            raise InputError("roughness: type 'harmonic' needs amplitude [m]")
    td = data.get("timedomain", {})
    check_keys("timedomain", td, _TD_KEYS)
    settings = {k: td[k] for k in _SETTINGS_KEYS if k in td}
    if "absorbing_bays" in td:
        from ..timedomain import AbsorbingLayer
        from ..timedomain.settings import TimeDomainSettings

        layer = TimeDomainSettings().absorbing_layer
        settings["absorbing_layer"] = AbsorbingLayer(
            bays=td["absorbing_bays"], mass_damping=layer.mass_damping, stiffness_damping=layer.stiffness_damping
        )
    return {
        "track": track,
        "wheels": wheels,
        "speed": speed,
        "roughness": dict(rough) if kind == "harmonic" else None,
        "settings": settings,
        "periods": td.get("periods"),
        "harmonics": td.get("harmonics"),
    }


def _roughness(spec: Mapping[str, Any] | None, speed: float):
    from ..timedomain import HarmonicRoughness

    if spec is None:
        return None
    if "frequency" in spec:
        f = spec["frequency"]
        if not (isinstance(f, (int, float)) and math.isfinite(f) and f > 0):
            raise InputError(f"roughness.frequency must be a finite number > 0 Hz, got {f!r}")
        wavelength = speed / f
    else:
        wavelength = spec["wavelength"]
    return HarmonicRoughness(amplitude=spec["amplitude"], wavelength=wavelength, phase=spec.get("phase", 0.0))


class _Progress:
    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.last = -1

    def __call__(self, fraction: float) -> None:
        pct = int(100 * fraction)
        if self.tty:
            self.stream.write(f"\rsimulating: {pct:3d} %")
            if fraction >= 1.0:
                self.stream.write("\n")
            self.stream.flush()
        elif pct // 10 > self.last // 10 or fraction >= 1.0:
            self.stream.write(f"simulating: {pct} %\n")
            self.stream.flush()
        self.last = pct


def run(args: argparse.Namespace) -> int:
    """Run ``fourail simulate``; returns the exit code."""
    from ..timedomain import SimulationError, TimeDomainSettings, simulate

    case = read_case(args.case)
    speed = case["speed"] if args.speed is None else args.speed
    if not (isinstance(speed, (int, float)) and math.isfinite(speed) and speed > 0):
        raise InputError(f"motion.speed must be a finite number > 0 m/s, got {speed!r}")
    n_harm = case["harmonics"] if args.harmonics is None else args.harmonics
    if n_harm is not None and (not isinstance(n_harm, int) or isinstance(n_harm, bool) or n_harm < 1):
        raise InputError(f"harmonics must be an integer >= 1, got {n_harm!r}")
    settings = TimeDomainSettings(**case["settings"])
    roughness = _roughness(case["roughness"], speed)
    if n_harm is None:
        n_harm = 8
        if roughness is not None:
            f1 = speed / (roughness.period_bays(case["track"].sleeper_spacing) * case["track"].sleeper_spacing)
            n_harm = max(8, int(math.ceil(1.5 * (speed / roughness.wavelength) / f1)))
    print(
        f"fourail simulate: {len(case['wheels'])} wheel(s) at {speed:g} m/s, {args.contact} contact, "
        f"{'smooth rail' if roughness is None else f'roughness {roughness.amplitude:g} m at {roughness.wavelength:g} m'}",
        file=sys.stderr,
    )
    try:
        result = simulate(
            case["track"], case["wheels"], speed, roughness=roughness, contact=args.contact,
            periods=case["periods"], settings=settings, progress=_Progress(sys.stderr),
        )
    except SimulationError as exc:
        print(f"fourail: error: {exc}", file=sys.stderr)
        return 1
    summary = result.to_dict(n_harmonics=n_harm)
    print(
        f"{result.dofs} DOFs, {result.time.size - 1} steps of {result.time_step:.4g} s, {result.runtime_s:.2f} s",
        file=sys.stderr,
    )
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        result.to_csv(out / "timedomain_history.csv")
        (out / "timedomain_harmonics.json").write_text(json.dumps(summary, indent=2) + "\n")
        print(f"wrote {out / 'timedomain_history.csv'} and {out / 'timedomain_harmonics.json'}", file=sys.stderr)
    if args.json:
        payload = {
            "speed_m_s": summary["speed_m_s"],
            "contact": summary["contact"],
            "fundamental_frequency_hz": summary["fundamental_frequency_hz"],
            "wheels": [
                {k: w[k] for k in ("position_m", "static_load_n", "min_force_n", "max_force_n", "components")}
                | {"loss_of_contact_fraction": w["loss_of_contact_fraction"]}
                for w in summary["wheels"]
            ],
            "warnings": summary["warnings"],
        }
        json.dump(payload, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    print(f"speed {speed:g} m/s, {args.contact} contact, fundamental {result.fundamental_frequency:.6g} Hz")
    for w in summary["wheels"]:
        print(
            f"wheel at a = {w['position_m']:g} m: W = {w['static_load_n'] / 1e3:g} kN, "
            f"P = {w['min_force_n'] / 1e3:.4g} .. {w['max_force_n'] / 1e3:.4g} kN"
        )
        print("  frequency [Hz]   amplitude [N]   % of W   phase [rad]")
        for c in w["components"]:
            print(
                f"  {c['frequency_hz']:14.4f} {c['amplitude_n']:15.2f} {100 * c['amplitude_n'] / w['static_load_n']:8.3f}"
                f" {c['phase_rad']:13.4f}"
            )
    for msg in summary["warnings"]:
        print(f"warning: {msg}")
    return 0
