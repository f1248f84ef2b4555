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

__all__ = ["resolved_case", "case_from_output", "tables_of_components", "wear_table", "given_tables"]

#: Keys naming a file relative to the case file, per table.
_FILE_KEYS = {"roughness": ("file",), "wheels": ("receptance_file",)}


def _absolute(value: Any, folder: Path) -> str:
    return str((folder / str(value)).resolve())


def given_tables(spec: Mapping[str, Any], folder: str | os.PathLike = ".") -> dict[str, Any]:
    """The case-file tables as given, their file names made absolute (what `fourail.Case.with_tables` changes).

    Parameters
    ----------
    spec : mapping (the case file's tables)
    folder : path-like (the case file's folder)

    Returns
    -------
    dict
    """
    folder = Path(folder)
    out = dict(spec)
    rough = out.get("roughness")
    if isinstance(rough, Mapping):
        out["roughness"] = {k: _absolute(v, folder) if k in _FILE_KEYS["roughness"] else v for k, v in rough.items()}
    wheels = out.get("wheels")
    if isinstance(wheels, list):
        out["wheels"] = [{k: _absolute(v, folder) if k in _FILE_KEYS["wheels"] else v for k, v in w.items()}
                         if isinstance(w, Mapping) else w for w in wheels]
    return out


def _track(spec: Mapping[str, Any], track: Any) -> dict[str, Any]:
    preset = spec.get("preset", "paper")
    merged = merge_tables(load_preset(preset).get("track", {}), {k: v for k, v in spec.items() if k != "preset"})
    merged = {"preset": preset, **merged}
    merged.update(track.damping.table())
    return merged


def _wheel(spec: Mapping[str, Any], wheel: Any, folder: Path) -> dict[str, Any]:
    out = dict(spec)
    # Hertz radii are kept as given (the contact filter may use them), with the stiffness they give
    out.update(position=float(wheel.position), mass=float(wheel.mass), static_load=float(wheel.static_load),
               contact_stiffness=float(wheel.contact_stiffness))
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
    rough = _roughness(spec.get("roughness", {"type": "smooth"}))
    for key in _FILE_KEYS["roughness"]:
        if key in rough:
            rough[key] = _absolute(rough[key], folder)
    out["roughness"] = rough
    if spec.get("contact_filter"):
        out["contact_filter"] = _contact_filter(spec, case)
    if spec.get("timedomain"):
        out["timedomain"] = dict(spec["timedomain"])
    if "wear" in spec and getattr(case, "growth", None) is not None:
        out["wear"] = wear_table(case.growth)
    if spec.get("traffic"):
        out["traffic"] = [dict(entry) for entry in spec["traffic"]]
    if getattr(case, "sweep", None) is not None:
        out["sweep"] = case.sweep.to_table()
    if getattr(case, "noise", None) is not None:
        out["noise"] = case.noise.to_table()
    out["solver"] = case.solver.to_table()
    return out


def _roughness(spec: Mapping[str, Any]) -> dict[str, Any]:
    """The ``[roughness]`` table with the defaults its type uses filled in."""
    from ..roughness.periodic import MAX_PERIOD_BAYS, WAVELENGTH_RTOL
    from .profile_table import SHORTEST_WAVELENGTH

    out = dict(spec)
    kind = out.setdefault("type", "smooth")
    if kind in ("harmonic", "harmonics"):
        if kind == "harmonic":
            out.setdefault("phase", 0.0)
        elif isinstance(out.get("components"), list):
            out["components"] = [{"phase": 0.0, **c} if isinstance(c, Mapping) else c for c in out["components"]]
        out.setdefault("wavelength_rtol", WAVELENGTH_RTOL)
        out.setdefault("max_period_bays", MAX_PERIOD_BAYS)
    elif kind == "profile":
        out.setdefault("shortest_wavelength", SHORTEST_WAVELENGTH)
        out.setdefault("resample", False)
    elif kind == "spectrum":
        out.setdefault("shortest_wavelength", SHORTEST_WAVELENGTH)
        out.setdefault("realisations", 1)  # the seed: drawn when the case is read (`fourail.io.case_from_mapping`)
    return out


def _contact_filter(spec: Mapping[str, Any], case: Any) -> dict[str, Any]:
    """The ``[contact_filter]`` table with its model and the patch it gives (and the Hertz inputs used)."""
    from .roughness_table import HERTZ_DEFAULTS, contact_filter_inputs

    given = spec["contact_filter"]
    filt = case.contact_filter
    out = dict(given)
    out["model"] = filt.model
    if filt.model == "1d":
        out["weighting"] = filt.weighting
    else:
        out["half_width"] = float(filt.half_width)
    if "half_length" not in given:  # the Hertz patch: its inputs, then the half-length they give
        inputs = contact_filter_inputs(spec, case.wheels)
        out.setdefault("load", inputs["wheel_load"])
        for key in ("wheel_radius", "rail_radius"):
            if inputs[key] is not None:
                out.setdefault(key, float(inputs[key]))
        for key, value in HERTZ_DEFAULTS.items():
            out.setdefault(key, value)
        out["half_length"] = float(filt.half_length)
    return out


def wear_table(growth: Any) -> dict[str, Any]:
    """The ``[wear]`` table of a case's growth inputs, every value filled in.

    Parameters
    ----------
    growth : fourail.io.growth_table.GrowthSetup

    Returns
    -------
    dict
        The wear law's values (``relaxation_length`` left out when it is the Hertz half-length), then
        ``period_bays`` (when given) and ``linearisation``.
    """
    from dataclasses import asdict

    out = {k: v for k, v in asdict(growth.wear).items() if v is not None}
    if growth.period_bays is not None:
        out["period_bays"] = int(growth.period_bays)
    out["linearisation"] = growth.linearisation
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


def layout_tables(layout: Any, support: Any) -> dict[str, Any]:
    """``supercell`` and ``dampers`` tables of a `fourail.components.Supercell` (each sleeper's whole support).

    Parameters
    ----------
    layout : Supercell
    support : DiscreteSupport (the track's, which the sleepers not listed keep)

    Returns
    -------
    dict
    """
    cell: dict[str, Any] = {"bays": int(layout.bays)}
    if layout.spacings is not None:
        cell["spacings"] = [float(v) for v in layout.spacings]
    sleepers = []
    for index, s in layout.supports:
        sleepers.append({"index": int(index),
                         "pad": {"stiffness": float(s.pad.stiffness), "loss_factor": float(s.pad.loss_factor)},
                         "sleeper": {"mass": float(s.sleeper_mass)},
                         "ballast": {"stiffness": float(s.ballast.stiffness),
                                     "loss_factor": float(s.ballast.loss_factor)}})
    if sleepers:
        cell["sleepers"] = sleepers
    out: dict[str, Any] = {"supercell": cell}
    if layout.dampers:
        out["dampers"] = [{"position": float(d.position), "mass": float(d.mass), "stiffness": float(d.stiffness),
                           "loss_factor": float(d.loss_factor)} for d in layout.dampers]
    return out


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
        **t.damping.table()}}
    notes = []
    if getattr(case, "layout", None) is not None:
        out["track"].update(layout_tables(case.layout, sup))
    wheels = []
    for i, w in enumerate(case.wheels):
        if w.receptance is not None:
            notes.append(f"wheels[{i}]: a tabulated wheel receptance has no case-file table (give receptance_file)")
        table = {"position": float(w.position), "mass": float(w.mass), "static_load": float(w.static_load),
                 "contact_stiffness": float(w.contact_stiffness)}
        if w.modes:
            table["modes"] = [{"frequency": float(m.frequency), "modal_mass": float(m.modal_mass),
                               "loss_factor": float(m.loss_factor)} for m in w.modes]
        wheels.append(table)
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
    if getattr(case, "noise", None) is not None:
        out["noise"] = case.noise.to_table()
    out["solver"] = case.solver.to_table()
    return out, notes
