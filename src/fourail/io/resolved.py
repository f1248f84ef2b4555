"""The resolved case: a case file with every default filled in, carried by every output.

TOML-equivalent JSON of every value the reader used (absolute file names): `fourail.io.case_from_mapping`
of it gives the same `Case`; outputs carry it, `case_from_output` reads it back.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..components.presets import load_preset, merge_tables
from ..errors import InputError

__all__ = ["resolved_case", "case_from_output", "tables_of_components"]

#: Keys naming a file relative to the case file, per table.
_FILE_KEYS = {"roughness": ("file",), "wheels": ("receptance_file",)}


def _absolute(value: Any, folder: Path) -> str:
    return str((folder / str(value)).resolve())


def _track(spec: Mapping[str, Any], track: Any) -> dict[str, Any]:
    preset = spec.get("preset", "paper")
    merged = merge_tables(load_preset(preset).get("track", {}), {k: v for k, v in spec.items() if k != "preset"})
    merged = {"preset": preset, **merged}
    merged["damping"] = track.damping.kind
    merged["damping_reference_frequency"] = float(track.damping.reference_frequency)
    return merged


def _wheel(spec: Mapping[str, Any], wheel: Any, folder: Path) -> dict[str, Any]:
    out = dict(spec)
    out.update(position=float(wheel.position), mass=float(wheel.mass), static_load=float(wheel.static_load))
    if "wheel_radius" not in spec:  # Hertz radii are kept as given: the contact filter may use them
        out["contact_stiffness"] = float(wheel.contact_stiffness)
    for key in _FILE_KEYS["wheels"]:
        if key in out:
            out[key] = _absolute(out[key], folder)
    return out


def resolved_case(spec: Mapping[str, Any], case: Any, folder: str | os.PathLike = ".") -> dict[str, Any]:
    """The resolved case-file tables of `case`.

    Parameters
    ----------
    spec : mapping (the case file's tables, command-line overrides applied)
    case : fourail.io.Case (the case built from them)
    folder : path-like
        The case file's folder (relative file names refer to it).

    Returns
    -------
    dict
        ``title``, ``track``, ``wheels``, ``motion``, ``roughness``, ``solver`` and the other tables given,
        every value filled in; JSON-ready, TOML-equivalent (no None values).
    """
    folder = Path(folder)
    out: dict[str, Any] = {"title": case.title}
    out["track"] = _track(spec.get("track", {}), case.track)
    wheels_spec = spec.get("wheels") or [{} for _ in case.wheels]
    out["wheels"] = [_wheel(s, w, folder) for s, w in zip(wheels_spec, case.wheels)]
    out["motion"] = {"speed": float(case.speed)}
    rough = dict(spec.get("roughness", {"type": "smooth"}))
    rough.setdefault("type", "smooth")
    for key in _FILE_KEYS["roughness"]:
        if key in rough:
            rough[key] = _absolute(rough[key], folder)
    out["roughness"] = rough
    for name in ("contact_filter", "timedomain", "wear"):
        if spec.get(name):
            out[name] = dict(spec[name])
    if spec.get("traffic"):
        out["traffic"] = [dict(entry) for entry in spec["traffic"]]
    if getattr(case, "sweep", None) is not None:
        out["sweep"] = case.sweep.to_table()
    out["solver"] = case.solver.to_table()
    return out


def case_from_output(path: str | os.PathLike) -> dict[str, Any]:
    """The resolved case stored in an output of fourail (JSON ``"case"`` or CSV ``# case:`` line).

    Parameters
    ----------
    path : path-like (a ``.json`` or ``.csv`` output file)

    Returns
    -------
    dict
        The case-file tables (for `fourail.io.case_from_mapping`).
    """
    from ..export import read_text

    p = Path(path)
    text = read_text(p, "output file")
    if p.suffix.lower() == ".json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(f"{p}: not valid JSON ({exc.msg}, line {exc.lineno})") from None
        case = doc.get("case") if isinstance(doc, Mapping) else None
    else:
        from ..export import CASE_PREFIX

        lines = [ln[len(CASE_PREFIX):] for ln in text.splitlines() if ln.startswith(CASE_PREFIX)]
        try:
            case = json.loads(lines[0]) if lines else None
        except json.JSONDecodeError as exc:
            raise InputError(f"{p}: the '{CASE_PREFIX.strip()}' line is not valid JSON ({exc.msg})") from None
    if not isinstance(case, Mapping):
        raise InputError(f"{p} carries no case (a fourail output file has a \"case\" key or a "
                         f"'{CASE_PREFIX.strip()}' header line)")
    return dict(case)


def tables_of_components(case: Any) -> tuple[dict[str, Any], list[str]]:
    """The case-file tables of a case built from components, as far as tables can say it.

    Parameters
    ----------
    case : fourail.io.Case

    Returns
    -------
    tables : dict
        As `resolved_case` (empty when the track has no table).
    notes : list of str
        What has no table (a tabulated support or wheel receptance, a measured profile, a realisation).
    """
    from dataclasses import asdict

    from ..components.track import DiscreteSupport
    from ..roughness.periodic import Harmonic, HarmonicSum, Smooth

    t = case.track
    if not isinstance(t.support, DiscreteSupport):
        return {}, [f"the {type(t.support).__name__} of the track has no case-file table"]
    sup = t.support
    out: dict[str, Any] = {"title": case.title, "track": {
        "preset": "paper", "sleeper_spacing": float(t.sleeper_spacing), "rail": asdict(t.rail),
        "pad": {"stiffness": float(sup.pad.stiffness), "loss_factor": float(sup.pad.loss_factor)},
        "sleeper": {"mass": float(sup.sleeper_mass)},
        "ballast": {"stiffness": float(sup.ballast.stiffness), "loss_factor": float(sup.ballast.loss_factor)},
        "damping": t.damping.kind, "damping_reference_frequency": float(t.damping.reference_frequency)}}
    notes = []
    wheels = []
    for i, w in enumerate(case.wheels):
        if w.receptance is not None:
            notes.append(f"wheels[{i}]: a tabulated wheel receptance has no case-file table (give receptance_file)")
        wheels.append({"position": float(w.position), "mass": float(w.mass), "static_load": float(w.static_load),
                       "contact_stiffness": float(w.contact_stiffness)})
    out["wheels"] = wheels
    out["motion"] = {"speed": float(case.speed)}
    r = case.roughness

    def harmonic(h: Harmonic) -> dict[str, Any]:
        return {"amplitude": float(h.amplitude), "wavelength": float(h.wavelength), "phase": float(h.phase)}

    if isinstance(r, Smooth):
        out["roughness"] = {"type": "smooth"}
    elif isinstance(r, Harmonic):
        out["roughness"] = {"type": "harmonic", **harmonic(r)}
    elif isinstance(r, HarmonicSum):
        out["roughness"] = {"type": "harmonics", "components": [harmonic(h) for h in r.harmonics]}
    else:
        notes.append(f"a {type(r).__name__} roughness has no case-file table (give [roughness] file or spectrum)")
    out["solver"] = case.solver.to_table()
    return out, notes
