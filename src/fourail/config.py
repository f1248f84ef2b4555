"""Case files (TOML) and presets to objects, with validation that names the key.

A case file has the sections ``[track]`` (optional ``preset``, overrides
``sleeper_spacing``, ``damping``, ``damping_reference_frequency``,
``[track.rail]``, ``[track.pad]``, ``[track.sleeper]``, ``[track.ballast]``),
``[[wheels]]``, ``[motion]``, ``[roughness]`` and ``[solver]``. Every section
may be omitted and takes the default case's values. Unknown keys are errors.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Mapping

from .damping import Damping
from .presets import load_preset
from .track import DiscreteSupport, Rail, Spring, Track
from .validation import InputError
from .wheel import Wheel

__all__ = [
    "track_from_mapping",
    "track_from_preset",
    "wheel_from_preset",
    "read_toml",
    "check_keys",
]

_RAIL_KEYS = {
    "density", "youngs_modulus", "shear_modulus", "loss_factor", "area",
    "second_moment", "shear_coefficient", "theory",
}
_SPRING_KEYS = {"stiffness", "loss_factor"}
_TRACK_KEYS = {
    "preset", "sleeper_spacing", "damping", "damping_reference_frequency",
    "rail", "pad", "sleeper", "ballast",
}


def check_keys(section: str, mapping: Mapping[str, Any], allowed: set[str]) -> None:
    """Raise `InputError` naming any key of `mapping` not in `allowed`."""
    if not isinstance(mapping, Mapping):
        raise InputError(f"[{section}] must be a table, got {type(mapping).__name__}")
    unknown = sorted(set(mapping) - allowed)
    if unknown:
        raise InputError(
            f"unknown key{'s' if len(unknown) > 1 else ''} in [{section}]: "
            f"{', '.join(unknown)}; accepted: {', '.join(sorted(allowed))}"
        )


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file, turning syntax errors into `InputError`."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise InputError(f"case file not found: {path}") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: invalid TOML: {exc}") from None


def _merge(base: dict[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = _merge(dict(out[key]), value)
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


def track_from_mapping(spec: Mapping[str, Any]) -> Track:
    """Build a `Track` from a ``[track]`` table (preset plus overrides)."""
    check_keys("track", spec, _TRACK_KEYS)
    preset = spec.get("preset", "paper")
    if not isinstance(preset, str):
        raise InputError(f"track.preset must be a preset name, got {preset!r}")
    base = load_preset(preset).get("track")
    if base is None:
        raise InputError(f"preset {preset!r} has no [track] table")
    merged = _merge(base, {k: v for k, v in spec.items() if k != "preset"})
    rail = merged.get("rail", {})
    check_keys("track.rail", rail, _RAIL_KEYS)
    try:
        rail_obj = Rail(**{k: rail[k] for k in _RAIL_KEYS if k in rail})
    except TypeError as exc:
        raise InputError(f"[track.rail] incomplete: {exc}") from None
    springs = {}
    for name in ("pad", "ballast"):
        table = merged.get(name, {})
        check_keys(f"track.{name}", table, _SPRING_KEYS)
        with _prefixed(f"track.{name}"):
            springs[name] = Spring(
                stiffness=_number(f"track.{name}", table, "stiffness"),
                loss_factor=table.get("loss_factor", 0.0),
            )
    sleeper = merged.get("sleeper", {})
    check_keys("track.sleeper", sleeper, {"mass"})
    support = DiscreteSupport(
        pad=springs["pad"],
        sleeper_mass=_number("track.sleeper", sleeper, "mass"),
        ballast=springs["ballast"],
    )
    damping = Damping(
        kind=merged.get("damping", "hysteretic"),
        reference_frequency=merged.get("damping_reference_frequency", 1000.0),
    )
    return Track(
        rail=rail_obj,
        support=support,
        sleeper_spacing=_number("track", merged, "sleeper_spacing"),
        damping=damping,
    )


def track_from_preset(name: str) -> Track:
    """The track of preset `name`."""
    return track_from_mapping({"preset": name})


def wheel_from_preset(name: str, position: float = 0.0) -> Wheel:
    """The wheel of preset `name` at initial position `position` [m]."""
    spec = load_preset(name).get("wheel")
    if spec is None:
        raise InputError(f"preset {name!r} has no [wheel] table")
    return Wheel(
        position=position,
        mass=spec["mass"],
        static_load=spec["static_load"],
        contact_stiffness=spec["contact_stiffness"],
    )
