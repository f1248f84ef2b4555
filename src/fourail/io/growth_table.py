"""The ``[wear]`` and ``[[traffic]]`` tables of a case file, read into `fourail.growth` objects.

``[wear]``: the wear law, ``period_bays`` and ``linearisation``; each ``[[traffic]]`` table: one traffic
class (default: the case's wheels at its speed, one pass). Keys and defaults: ``docs/cases.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Mapping

from ..growth.model import Traffic
from ..growth.wear import WearLaw
from ..errors import InputError
from ..validation import check_keys, check_positive, check_wheel_spacing

__all__ = ["GrowthSetup", "growth_setup", "WEAR_KEYS", "TRAFFIC_KEYS"]

WEAR_KEYS = frozenset({"wear_coefficient", "creepage", "traction_coefficient", "relaxation_length",
                       "wheel_radius", "rail_radius", "contact_filter", "period_bays", "linearisation"})
TRAFFIC_KEYS = frozenset({"passes", "speed", "positions", "label"})


@dataclass(frozen=True)
class GrowthSetup:
    """The growth inputs of a case.

    Parameters
    ----------
    wear : WearLaw
    traffic : tuple of Traffic (the traffic of one cycle)
    period_bays : int or None
        Roughness period of the computation [bays] (None: the roughness's).
    linearisation : {"smooth", "static"} (the linearisation of the contact)
    """

    wear: WearLaw
    traffic: tuple
    period_bays: int | None = None
    linearisation: str = "smooth"


def _wear(spec: Mapping[str, Any]) -> tuple[WearLaw, int | None, str]:
    check_keys("wear", spec, WEAR_KEYS)
    kw = {k: spec[k] for k in WEAR_KEYS - {"period_bays", "linearisation"} if k in spec}
    for k, v in kw.items():
        if k != "contact_filter" and (isinstance(v, bool) or not isinstance(v, (int, float))):
            raise InputError(f"wear.{k} must be a number, got {v!r}")
    law = WearLaw(**kw)
    nb = spec.get("period_bays")
    if nb is not None and (isinstance(nb, bool) or not isinstance(nb, int) or not 1 <= nb <= 400):
        raise InputError(f"wear.period_bays must be a whole number of bays in 1..400, got {nb!r}")
    lin = spec.get("linearisation", "smooth")
    if lin not in ("smooth", "static"):
        raise InputError(f"wear.linearisation must be 'smooth' or 'static', got {lin!r}")
    return law, nb, lin


def _traffic(i: int, spec: Mapping[str, Any], wheels: tuple, speed: float) -> Traffic:
    name = f"traffic[{i}]"
    if not isinstance(spec, Mapping):
        raise InputError(f"[[traffic]] entry {i} must be a table")
    check_keys(name, spec, TRAFFIC_KEYS)
    if "passes" not in spec:
        raise InputError(f"{name}.passes is required: passes per traffic cycle, > 0")
    passes = spec["passes"]
    if isinstance(passes, bool) or not isinstance(passes, (int, float)) or not passes > 0:
        raise InputError(f"{name}.passes must be a number > 0 (passes per traffic cycle), got {passes!r}")
    v = check_positive(f"{name}.speed", spec.get("speed", speed), "m/s")
    ws = wheels
    if "positions" in spec:
        pos = spec["positions"]
        if not isinstance(pos, list) or not pos or not all(isinstance(p, (int, float)) and not isinstance(p, bool)
                                                           for p in pos):
            raise InputError(f"{name}.positions must be a non-empty list of wheel positions [m]")
        try:
            ws = tuple(replace(wheels[0], position=float(p)) for p in pos)
        except InputError as exc:
            raise InputError(f"{name}.positions: {exc}") from None
        check_wheel_spacing(f"{name}.positions", [w.position for w in ws])
    return Traffic(ws, v, float(passes), str(spec.get("label", "")))


def growth_setup(spec: Mapping[str, Any], wheels: tuple, speed: float) -> GrowthSetup:
    """Read ``[wear]`` and ``[[traffic]]`` of a case mapping (both may be absent).

    Parameters
    ----------
    spec : mapping (the case file's tables)
    wheels : tuple of Wheel (the case's wheels)
    speed : float (the case's speed [m/s])

    Returns
    -------
    GrowthSetup
    """
    wear = spec.get("wear", {})
    if not isinstance(wear, Mapping):
        raise InputError(f"[wear] must be a table, got {type(wear).__name__}")
    law, nb, lin = _wear(wear)
    tr = spec.get("traffic")
    if tr is None:
        traffic = (Traffic(tuple(wheels), speed, 1.0, "case"),)
    else:
        if not isinstance(tr, list) or not tr:
            raise InputError("[[traffic]] must be a non-empty array of tables, each with passes > 0")
        traffic = tuple(_traffic(i, t, tuple(wheels), speed) for i, t in enumerate(tr))
    return GrowthSetup(law, traffic, nb, lin)
