"""Parameter sets shipped with fourail (``data/presets/*.toml``), each naming its source.

A preset holds a ``[track]`` table in the schema of the case files, a
``[wheel]`` table and, optionally, a ``[locomotive]`` table of wheel positions.
`paper_track`, `paper_wheel` and `paper_locomotive` build the reference paper's
components (Table 1 with I = 30.55e-6 m^4; the 1350 kg, 100 kN locomotive
wheel; its four wheels at 0, -3.3, -10 and -13.3 m).
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from functools import lru_cache
from importlib import resources
from typing import Any

from ..errors import InputError

from ..validation import check_keys
from .damping import Damping
from .supercell import RailDamper, Supercell
from .track import DiscreteSupport, Rail, Spring, Track
from .wheel import Wheel

__all__ = [
    "available_presets",
    "load_preset",
    "merge_tables",
    "track_from_mapping",
    "supercell_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "paper_track",
    "paper_wheel",
    "paper_locomotive",
]


def available_presets() -> list[str]:
    """Names of the shipped presets."""
    folder = resources.files("fourail") / "data" / "presets"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


@lru_cache(maxsize=None)
def _load(name: str) -> dict[str, Any]:
    folder = resources.files("fourail") / "data" / "presets"
    path = folder / f"{name}.toml"
    if not path.is_file():
        raise InputError(
            f"unknown preset {name!r}; available: {', '.join(available_presets())}"
        )
    with path.open("rb") as fh:
        return tomllib.load(fh)


def load_preset(name: str) -> dict[str, Any]:
    """Raw contents of preset `name` (see `available_presets`), a fresh deep copy.

    Parameters
    ----------
    name : str

    Returns
    -------
    dict
    """
    import copy

    return copy.deepcopy(_load(name))


_RAIL_KEYS = {
    "density", "youngs_modulus", "shear_modulus", "loss_factor", "area",
    "second_moment", "shear_coefficient", "theory",
}
_SPRING_KEYS = {"stiffness", "loss_factor"}
_TRACK_KEYS = {
    "preset", "sleeper_spacing", "damping", "damping_reference_frequency", "damping_band", "damping_stiffness_at",
    "rail", "pad", "sleeper", "ballast", "supercell", "dampers",
}
_SUPERCELL_KEYS = {"bays", "spacings", "sleepers"}
_SLEEPER_OVERRIDE_KEYS = {"index", "pad", "sleeper", "ballast"}
_DAMPER_KEYS = {"position", "mass", "stiffness", "tuned_frequency", "loss_factor"}


def merge_tables(base: dict[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """Deep merge of two tables: values of `over` replace those of `base` (not modified), sub-tables merge.

    Parameters
    ----------
    base : dict
    over : mapping

    Returns
    -------
    dict
    """
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = merge_tables(dict(out[key]), value)
        else:
            out[key] = value
    return out


def _number(section: str, mapping: Mapping[str, Any], key: str) -> Any:
    if key not in mapping:
        raise InputError(f"[{section}] needs key {key!r}")
    return mapping[key]


def _prefixed(section: str):
    """Context that re-raises InputError with the section name prepended."""

    class _Ctx:
        def __enter__(self):
            return self

        def __exit__(self, exc_type, exc, tb):
            if exc_type is InputError and not str(exc).startswith(f"{section}."):
                msg = str(exc)
                for short in ("stiffness", "loss_factor"):
                    if msg.startswith(short):
                        raise InputError(f"{section}.{msg}") from None
            return False

    return _Ctx()


def _support(section: str, tables: Mapping[str, Any]) -> DiscreteSupport:
    """The pad, sleeper and ballast of `tables` (keys ``pad``, ``sleeper``, ``ballast``; errors name `section`)."""
    springs = {}
    for name in ("pad", "ballast"):
        table = tables.get(name, {})
        check_keys(f"{section}.{name}", table, _SPRING_KEYS)
        with _prefixed(f"{section}.{name}"):
            springs[name] = Spring(
                stiffness=_number(f"{section}.{name}", table, "stiffness"),
                loss_factor=table.get("loss_factor", 0.0),
            )
    sleeper = tables.get("sleeper", {})
    check_keys(f"{section}.sleeper", sleeper, {"mass"})
    return DiscreteSupport(
        pad=springs["pad"],
        sleeper_mass=_number(f"{section}.sleeper", sleeper, "mass"),
        ballast=springs["ballast"],
    )


def track_from_mapping(spec: Mapping[str, Any]) -> Track:
    """Build a `Track` from a ``[track]`` table (preset plus overrides; `InputError` naming a bad key or value).

    Parameters
    ----------
    spec : mapping
        Keys ``preset`` (default ``"paper"``), ``sleeper_spacing`` [m],
        ``damping`` (``"hysteretic"``, ``"constant"``, ``"viscous"``, ``"causal"``),
        ``damping_reference_frequency`` [Hz], ``damping_band`` and ``damping_stiffness_at`` (`Damping`) and the
        tables ``rail``
        (``density`` [kg/m^3], ``youngs_modulus`` [Pa], ``shear_modulus`` [Pa],
        ``loss_factor``, ``area`` [m^2], ``second_moment`` [m^4],
        ``shear_coefficient``, ``theory``), ``pad`` and ``ballast``
        (``stiffness`` [N/m], ``loss_factor``) and ``sleeper`` (``mass`` [kg]);
        a key left out takes the preset's value.

    Returns
    -------
    Track
    """
    check_keys("track", spec, _TRACK_KEYS)
    preset = spec.get("preset", "paper")
    if not isinstance(preset, str):
        raise InputError(f"track.preset must be a preset name, got {preset!r}")
    base = load_preset(preset).get("track")
    if base is None:
        raise InputError(f"preset {preset!r} has no [track] table")
    merged = merge_tables(base, {k: v for k, v in spec.items() if k not in ("preset", "supercell", "dampers")})
    rail = merged.get("rail", {})
    check_keys("track.rail", rail, _RAIL_KEYS)
    try:
        rail_obj = Rail(**{k: rail[k] for k in _RAIL_KEYS if k in rail})
    except TypeError as exc:
        raise InputError(f"[track.rail] incomplete: {exc}") from None
    support = _support("track", merged)
    damping = Damping.from_table(merged)
    unused = [k for k in ("damping_band", "damping_stiffness_at") if k in spec]
    if unused and "damping" in spec and damping.kind != "causal":
        from ..errors import InputDroppedWarning, issue

        issue(f"track.{' and track.'.join(unused)} used by damping = \"causal\" only; this case's damping is "
              f"{damping.kind!r} (fourail passby takes it too)", InputDroppedWarning, stacklevel=3)
    return Track(
        rail=rail_obj,
        support=support,
        sleeper_spacing=_number("track", merged, "sleeper_spacing"),
        damping=damping,
    )


def track_from_preset(name: str) -> Track:
    """The track of preset `name`.

    Parameters
    ----------
    name : str

    Returns
    -------
    Track
    """
    return track_from_mapping({"preset": name})


def wheel_from_preset(name: str, position: float = 0.0) -> Wheel:
    """The wheel of preset `name` at initial position `position` ``a_l`` [m].

    Parameters
    ----------
    name : str
    position : float

    Returns
    -------
    Wheel
    """
    spec = load_preset(name).get("wheel")
    if spec is None:
        raise InputError(f"preset {name!r} has no [wheel] table")
    return Wheel(
        position=position,
        mass=spec["mass"],
        static_load=spec["static_load"],
        contact_stiffness=spec["contact_stiffness"],
    )


def paper_track(damping: str = "hysteretic") -> Track:
    """The track of the reference paper's Table 1 (with I = 30.55e-6 m^4).

    UIC60 rail (Timoshenko) on pads 3.5e8 N/m (eta 0.25), half sleepers 162 kg,
    ballast 50e6 N/m (eta 1.0), sleeper spacing 0.6 m.

    Parameters
    ----------
    damping : {"hysteretic", "constant", "viscous"}
        Loss-factor convention (`fourail.components.damping.Damping`).

    Returns
    -------
    Track
    """
    track = track_from_preset("paper")
    return track if damping == "hysteretic" else track.with_damping(damping)


def paper_wheel(position: float = 0.0) -> Wheel:
    """The paper's locomotive wheel (1350 kg, 100 kN, k_H = 1.4e9 N/m) at `position` ``a_l`` [m] at ``t = 0``.

    Parameters
    ----------
    position : float

    Returns
    -------
    Wheel
    """
    return wheel_from_preset("paper", position=position)


def paper_locomotive() -> tuple[Wheel, ...]:
    """The four wheels of the paper's locomotive (Section 4.3), first wheel first.

    Paper wheels at ``a = 0, -3.3, -10, -13.3`` m (wheelbase 3.3 m, bogie
    centres 10 m apart).

    Returns
    -------
    tuple of Wheel
    """
    positions = load_preset("paper")["locomotive"]["positions"]
    return tuple(paper_wheel(float(a)) for a in positions)


def supercell_from_mapping(spec: Mapping[str, Any], track: Track) -> Supercell | None:
    """The `Supercell` of a ``[track]`` table's ``[track.supercell]`` and ``[[track.dampers]]`` (None if neither).

    Parameters
    ----------
    spec : mapping
        The ``[track]`` table: ``supercell`` (``bays``, optional ``spacings`` [m], ``[[track.supercell.sleepers]]``
        with ``index`` and any of ``pad``/``ballast`` (``stiffness`` [N/m], ``loss_factor``) and ``sleeper``
        (``mass`` [kg]) overriding the track's) and ``dampers`` (``position`` [m] from sleeper 0, ``mass`` [kg],
        ``tuned_frequency`` [Hz] or ``stiffness`` [N/m], ``loss_factor``).
    track : Track
        The track the overrides start from.

    Returns
    -------
    Supercell or None
    """
    cell = spec.get("supercell")
    dampers = spec.get("dampers")
    if cell is None and dampers is None:
        return None
    cell = {"bays": 1} if cell is None else cell
    if not isinstance(cell, Mapping):
        raise InputError("[track.supercell] must be a table")
    check_keys("track.supercell", cell, _SUPERCELL_KEYS)
    if "bays" not in cell:
        raise InputError("[track.supercell] needs key 'bays'")
    spacings = cell.get("spacings")
    if spacings is not None and not isinstance(spacings, list):
        raise InputError(f"track.supercell.spacings must be an array of bay lengths [m], got {spacings!r}")
    sleepers = cell.get("sleepers", [])
    if not isinstance(sleepers, list) or not all(isinstance(t, Mapping) for t in sleepers):
        raise InputError("[[track.supercell.sleepers]] must be an array of tables")
    supports = []
    base = track.support
    default = {"pad": {"stiffness": base.pad.stiffness, "loss_factor": base.pad.loss_factor},
               "sleeper": {"mass": base.sleeper_mass},
               "ballast": {"stiffness": base.ballast.stiffness, "loss_factor": base.ballast.loss_factor}}
    for table in sleepers:
        check_keys("track.supercell.sleepers", table, _SLEEPER_OVERRIDE_KEYS)
        if "index" not in table:
            raise InputError("[[track.supercell.sleepers]] needs key 'index' (0 .. bays-1)")
        given = {k: v for k, v in table.items() if k != "index"}
        supports.append((table["index"], _support("track.supercell.sleepers", merge_tables(default, given))))
    if dampers is None:
        dampers = []
    if not isinstance(dampers, list) or not all(isinstance(t, Mapping) for t in dampers):
        raise InputError("[[track.dampers]] must be an array of tables")
    out = []
    for table in dampers:
        check_keys("track.dampers", table, _DAMPER_KEYS)
        for key in ("position", "mass"):
            if key not in table:
                raise InputError(f"[[track.dampers]] needs key {key!r}")
        if ("stiffness" in table) == ("tuned_frequency" in table):
            raise InputError("[[track.dampers]] needs exactly one of 'tuned_frequency' [Hz] and 'stiffness' [N/m]")
        common = dict(position=table["position"], mass=table["mass"], loss_factor=table.get("loss_factor", 0.0))
        out.append(RailDamper.tuned(tuned_frequency=table["tuned_frequency"], **common)
                   if "tuned_frequency" in table else RailDamper(stiffness=table["stiffness"], **common))
    return Supercell(bays=cell["bays"], spacings=None if spacings is None else tuple(spacings),
                     supports=tuple(supports), dampers=tuple(out))
