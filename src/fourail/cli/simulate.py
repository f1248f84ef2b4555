"""``fourail simulate``: time-domain simulation of wheels rolling over the track.

Reads the same case files as ``fourail run`` (plus an optional
``[timedomain]`` table); without one it runs the default case of ``fourail
run``: one paper wheel at 40 m/s on a smooth rail, with viscous damping (the
only convention a time-domain model represents exactly).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from ..io.case import TIMEDOMAIN_KEYS, TIMEDOMAIN_SETTINGS_KEYS, load_case, timedomain_options
from ..validation import InputError
from .common import CASE_HELP, out_help, out_target, wanted, with_inputs, write_out

#: The file ``fourail simulate --out FILE.<suffix>`` writes, per suffix.
FILES = {".json": "timedomain_harmonics.json", ".csv": "timedomain_history.csv", ".png": "contact_force.png"}

__all__ = ["add_parser", "read_case", "run", "timedomain_options"]

EXAMPLES = """\
examples:
  fourail simulate                        paper wheel, 40 m/s, smooth rail, linear contact
  fourail simulate case.toml --contact hertz --json
  fourail simulate --speed 80 --out results/

case file: as for `fourail run`, plus the [timedomain] table. Damping other
than "viscous" is replaced by "viscous" k(1 + i eta f/f_ref) with the case's
reference frequency ([track] damping_reference_frequency, default 1000 Hz): the
two agree only at f_ref. The result says so (a DampingConversionWarning in the
JSON, the CSV header, the figure title and the printed output).

--out DIR writes timedomain_history.csv, timedomain_harmonics.json and
contact_force.png into DIR; --out FILE.csv, FILE.json or FILE.png only that file.

  [timedomain]  elements_per_bay, max_frequency [Hz], steps_per_period, lead_in_time [s],
                fine_lead_in_time [s], lead_in_max_frequency [Hz], margin_bays, absorbing_bays,
                periods, harmonics, contact ("linear" or "hertz")

--speed, --contact and --harmonics replace the case's [motion] speed and
[timedomain] contact and harmonics; the outputs carry the case with the values
used, so `fourail simulate out/timedomain_harmonics.json` repeats the run.
"""

# The [timedomain] table is read by the shared case reader (fourail.io.case).
_SETTINGS_KEYS = TIMEDOMAIN_SETTINGS_KEYS
_TD_KEYS = TIMEDOMAIN_KEYS


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``simulate`` on the `subparsers` of the ``fourail`` parser.

    Parameters
    ----------
    subparsers : argparse subparsers action
        Of the ``fourail`` parser.

    Returns
    -------
    argparse.ArgumentParser
        The ``simulate`` parser.
    """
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
    p.add_argument("case", nargs="?", help=CASE_HELP + "; default: the paper's single wheel")
    p.add_argument("--contact", choices=("linear", "hertz"),
                   help="contact law (default: [timedomain] contact, else linear)")
    p.add_argument("--json", action="store_true", help="print the result as JSON on stdout")
    p.add_argument("--out", metavar="DIR|FILE", help=out_help(FILES))
    p.add_argument("--speed", type=float, metavar="C", help="wheel speed [m/s], overrides [motion] speed")
    p.add_argument(
        "--harmonics", type=int, metavar="K",
        help="number of harmonics of the fundamental to report (default 8, or up to 1.5 times the "
        "roughness frequency if that is higher)",
    )
    p.set_defaults(func=run)
    return p


# -- case reading: the shared case reader (fourail.io.case), including [timedomain] ----------
def read_case(path: str | None, speed: float | None = None,
              overrides: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    """Case for the time-domain model (the default case of ``fourail run`` when `path` is None).

    The case file is read by the shared reader (`fourail.io.case.load_case`),
    ``[timedomain]`` included; the time-domain model represents only
    ``viscous`` damping, so another damping convention is replaced by it
    (keeping its reference frequency).

    Parameters
    ----------
    path : str or None
        The case file (TOML); None: the default case.
    speed : float, optional
        Replaces ``[motion] speed`` [m/s].
    overrides : dict, optional
        Table -> keys replacing the case's (`fourail.io.case.load_case`).

    Returns
    -------
    dict
        ``track``, ``wheels``, ``speed``, ``roughness`` (a Roughness or None),
        ``settings`` (keyword arguments of `TimeDomainSettings`), ``periods``,
        ``harmonics``, ``contact``, ``notes`` (what was changed: `WarningMessage`, e.g. a
        `DampingConversionWarning`), ``title`` and ``case`` (the `Case`).

    Raises
    ------
    InputError
        Naming the offending table and key.
    """
    from ..crosscheck import viscous_track

    case = load_case(path, speed=speed, overrides=overrides)
    track, converted = viscous_track(case.track)
    notes = list(case.notes) + ([converted] if converted is not None else [])
    options = case.timedomain_options
    return {
        "track": track,
        "wheels": list(case.wheels),
        "speed": case.speed,
        "roughness": None if case.roughness.is_smooth() else case.roughness,
        "settings": options.settings_kwargs(),
        "periods": options.periods,
        "harmonics": options.harmonics,
        "contact": options.contact,
        "notes": notes,
        "title": case.title,
        "case": case,
    }


def _highest_roughness_frequency(roughness, track, speed: float) -> float:
    """Highest frequency [Hz] at which the roughness excites the wheel (0 for a smooth rail).

    Parameters
    ----------
    roughness : fourail roughness or None
        The roughness (its coefficients up to order 400).
    track : Track
        For the sleeper spacing ``L``.
    speed : float
        ``c`` [m/s].

    Returns
    -------
    float
    """
    if roughness is None:
        return 0.0
    import numpy as np

    L = track.sleeper_spacing
    Z = roughness.coefficients(L, 400)
    N = Z.shape[0]
    k = np.arange(-400, 401)
    f = np.abs(k[None, :] + np.arange(N)[:, None] / N) * speed / L
    return float(f[Z != 0].max()) if np.any(Z) else 0.0


def _plot(result, case: dict, path: Path, damping: str = "") -> None:
    """``contact_force.png``: the contact force of every wheel over the analysis window."""
    from .. import plotting
    from ..plotting.timedomain import plot_contact_force

    curves = [result.position_history(l) for l in range(len(result.wheels))]
    labels = [f"wheel {l} (a = {w.position:g} m)" for l, w in enumerate(result.wheels)]
    ax = plot_contact_force([x for x, _ in curves], [p for _, p in curves], labels,
                            sleeper_spacing=case["track"].sleeper_spacing, speed=result.speed,
                            title=" - ".join(t for t in (case.get("title"), damping) if t) or None,
                            what=f"Wheel/rail contact force, time-domain model, {result.speed:g} m/s")
    plotting.save(ax, path)


def _json_payload(summary: dict) -> dict:
    """The ``--json`` document of ``fourail simulate`` from the result summary."""
    return {
        **{k: summary[k] for k in ("fourail_version", "command", "case") if k in summary},
        "speed_m_s": summary["speed_m_s"],
        "damping": summary["damping"],
        "timedomain_settings": summary["timedomain_settings"],
        "contact": summary["contact"],
        "fundamental_frequency_hz": summary["fundamental_frequency_hz"],
        "wheels": [
            {k: w[k] for k in ("wheel", "position_m", "static_load_n", "min_force_n", "max_force_n",
                               "components")}
            | {"loss_of_contact_fraction": w["loss_of_contact_fraction"]}
            for w in summary["wheels"]
        ],
        "lead_in": summary["lead_in"],
        "warnings": summary["warnings"],
    }


def run(args: argparse.Namespace) -> int:
    """Run ``fourail simulate``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options (``case``, ``speed``, ``contact``, ``harmonics``, ``out``, ``json``).

    Returns
    -------
    int
        Exit code: 0, or 1 when the time-domain run stops (`SimulationError`).
    """
    from ..timedomain import SimulationError, TimeDomainSettings, simulate

    from ..errors import issue, warnings_json

    out_target(args.out, FILES, "simulate")  # before the computation
    given = {k: v for k, v in (("contact", args.contact), ("harmonics", args.harmonics)) if v is not None}
    case = read_case(args.case, args.speed, overrides={"timedomain": given} if given else None)
    speed, contact = case["speed"], case["contact"]
    for note in case["notes"]:
        issue(note)  # printed once on stderr by `fourail.cli.main`, and listed in the result
    td = case["track"].damping
    converted = [n for n in case["notes"] if "damping converted" in n]
    f_ref = f"f_ref = {td.reference_frequency:g} Hz"
    damping = (f"{case['case'].track.damping.kind} damping converted to viscous at {f_ref}" if converted
               else f"viscous damping, {f_ref}")
    n_harm = case["harmonics"]
    if n_harm is not None and (not isinstance(n_harm, int) or isinstance(n_harm, bool) or n_harm < 1):
        raise InputError(f"harmonics must be an integer >= 1, got {n_harm!r}")
    settings = TimeDomainSettings(**case["settings"])
    roughness = case["roughness"]
    if n_harm is None:
        n_harm = 8
        if roughness is not None:
            L = case["track"].sleeper_spacing
            f1 = speed / (roughness.period_bays(L) * L)
            fz = _highest_roughness_frequency(roughness, case["track"], speed)
            n_harm = max(8, int(math.ceil(1.5 * fz / f1)))
    print(
        f"fourail simulate: {len(case['wheels'])} wheel(s) at {speed:g} m/s, {contact} contact, "
        f"{'smooth rail' if roughness is None else type(roughness).__name__.lower() + ' roughness'}",
        file=sys.stderr,
    )
    try:
        result = simulate(
            case["track"], case["wheels"], speed, roughness=roughness, contact=contact,
            periods=case["periods"], settings=settings, progress=True,
        )
    except SimulationError as exc:
        print(f"fourail: error: {exc}", file=sys.stderr)
        return 1
    summary = result.to_dict(n_harmonics=n_harm)
    summary["wheels"] = [{"wheel": l, **w} for l, w in enumerate(summary["wheels"])]
    summary["damping"] = {"kind": "viscous", "reference_frequency_hz": td.reference_frequency,
                          "converted": bool(converted)}
    from dataclasses import asdict

    from ..export import jsonable

    summary["timedomain_settings"] = jsonable(asdict(settings))  # every setting used, defaults included
    summary["warnings"] = warnings_json(case["notes"]) + warnings_json(summary["warnings"])
    line = getattr(args, "command_line", None)
    summary = with_inputs(summary, case["case"], line)
    lead = result.lead_in
    print(
        f"{result.dofs} DOFs, {result.time.size - 1} steps of {result.time_step:.4g} s, {result.runtime_s:.2f} s; "
        f"lead-in {lead.time_s:.3g} s ({'converged' if lead.converged else 'NOT converged'})"
        if lead is not None and lead.automatic else
        f"{result.dofs} DOFs, {result.time.size - 1} steps of {result.time_step:.4g} s, {result.runtime_s:.2f} s",
        file=sys.stderr,
    )
    if args.out:
        with write_out(args.out, FILES, "simulate", case=case["case"], command_line=line,
                       notes=[str(n) for n in case["notes"]]) as tmp:
            result.to_csv(tmp / "timedomain_history.csv")
            (tmp / "timedomain_harmonics.json").write_text(json.dumps(summary, indent=2) + "\n")
            if wanted(tmp, "contact_force.png"):
                _plot(result, case, tmp / "contact_force.png", damping)
        print(f"wrote {args.out}", file=sys.stderr)
    if args.json:
        payload = _json_payload(summary)
        json.dump(payload, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    print(f"speed {speed:g} m/s, {contact} contact, {damping}, "
          f"fundamental {result.fundamental_frequency:.6g} Hz")
    for note in converted:
        print(f"NOTE: {note}")
    for l, w in enumerate(summary["wheels"]):
        print(
            f"wheel {l} at a = {w['position_m']:g} m: W = {w['static_load_n'] / 1e3:g} kN, "
            f"P = {w['min_force_n'] / 1e3:.4g} .. {w['max_force_n'] / 1e3:.4g} kN"
        )
        print("  frequency [Hz]   amplitude [N]   % of W   phase [rad]")
        for c in w["components"]:
            print(
                f"  {c['frequency_hz']:14.4f} {c['amplitude_n']:15.2f} {100 * c['amplitude_n'] / w['static_load_n']:8.3f}"
                f" {c['phase_rad']:13.4f}"
            )
    for msg in summary["warnings"]:
        print(f"warning: {msg['message'] if isinstance(msg, dict) else msg}")
    return 0
