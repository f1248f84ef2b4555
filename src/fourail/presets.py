"""Parameter sets shipped with fourail (``presets/*.toml``), each naming its source."""

from __future__ import annotations

import tomllib
from functools import lru_cache
from importlib import resources
from typing import Any

from .validation import InputError

__all__ = ["available_presets", "load_preset"]


def available_presets() -> list[str]:
    """Names of the shipped presets."""
    folder = resources.files(__package__) / "presets"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


@lru_cache(maxsize=None)
def _load(name: str) -> dict[str, Any]:
    folder = resources.files(__package__) / "presets"
    path = folder / f"{name}.toml"
    if not path.is_file():
        raise InputError(
            f"unknown preset {name!r}; available: {', '.join(available_presets())}"
        )
    with path.open("rb") as fh:
        return tomllib.load(fh)


def load_preset(name: str) -> dict[str, Any]:
    """Raw contents of preset `name` (a fresh deep copy)."""
    import copy

    return copy.deepcopy(_load(name))
