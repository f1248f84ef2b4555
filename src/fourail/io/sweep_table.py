"""The ``[sweep]`` table of a case: the harmonic-roughness sweep of ``fourail sweep``.

The table holds all a sweep of ``z = A cos(2 pi f x / c)`` over frequencies ``f`` and speeds ``c`` needs, so
a sweep read back from its output repeats the computation. Keys, ranges and defaults: ``docs/cases.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from ..errors import InputError

from ..validation import check_keys, check_positive

__all__ = ["SWEEP_KEYS", "SweepSetup", "sweep_setup"]

#: Keys of ``[sweep]``.
SWEEP_KEYS = frozenset({"speeds", "frequencies", "fmin", "fmax", "points", "amplitude", "max_bays", "harmonics"})
#: Defaults of the frequency grid and the roughness.
_DEFAULTS = {"fmin": 50.0, "fmax": 3000.0, "points": 300, "amplitude": 1e-5, "max_bays": 8}


@dataclass(frozen=True)
class SweepSetup:
    """The checked ``[sweep]`` table.

    Parameters
    ----------
    speeds : tuple of float (running speeds [m/s])
    frequencies : tuple of float or None
        Excitation frequencies [Hz]; None: the log grid ``fmin .. fmax``.
    fmin, fmax : float (ends of the log grid [Hz])
    points : int (frequencies of the log grid)
    amplitude : float (roughness amplitude [m])
    max_bays : int
        Largest roughness period ``N`` [bays]: each frequency moves to the nearest ``(k + n/N) c/L``.
    harmonics : int or None
        Truncation ``K`` (None: automatic per speed, the highest excitation order + 10).
    """

    speeds: tuple
    frequencies: tuple | None = None
    fmin: float = 50.0
    fmax: float = 3000.0
    points: int = 300
    amplitude: float = 1e-5
    max_bays: int = 8
    harmonics: int | None = None

    def frequency_hz(self) -> np.ndarray:
        """The excitation frequencies [Hz] asked for (before they are moved onto the grid)."""
        if self.frequencies is not None:
            return np.asarray(self.frequencies, dtype=float)
        return np.geomspace(self.fmin, self.fmax, self.points)

    def to_table(self) -> dict[str, Any]:
        """The table with every value filled in (TOML-ready: no None values)."""
        out: dict[str, Any] = {"speeds": list(self.speeds)}
        if self.frequencies is not None:
            out["frequencies"] = list(self.frequencies)
        else:
            out.update(fmin=self.fmin, fmax=self.fmax, points=self.points)
        out.update(amplitude=self.amplitude, max_bays=self.max_bays)
        if self.harmonics is not None:
            out["harmonics"] = self.harmonics
        return out


def _positive_list(name: str, value: Any, unit: str) -> tuple:
    values = [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else value
    if not isinstance(values, (list, tuple)) or not values:
        raise InputError(f"{name} must be a non-empty list of numbers [{unit}], got {value!r}")
    out = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise InputError(f"{name} must hold finite numbers > 0 [{unit}], got {v!r}")
        out.append(float(v))
    return tuple(out)


def _integer(name: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not (lo <= value <= hi):
        raise InputError(f"{name} must be an integer in {lo}..{hi}, got {value!r}")
    return int(value)


def sweep_setup(table: Mapping[str, Any], speed: float) -> SweepSetup:
    """Check the ``[sweep]`` table and fill in its defaults.

    Parameters
    ----------
    table : mapping
        The table (keys `SWEEP_KEYS`).
    speed : float (``[motion] speed`` [m/s], the default speed)

    Returns
    -------
    SweepSetup
    """
    check_keys("sweep", table, SWEEP_KEYS)
    t = {**_DEFAULTS, **table}
    speeds = _positive_list("sweep.speeds", t.get("speeds", [speed]), "m/s")
    freqs = None
    if "frequencies" in table:
        if any(k in table for k in ("fmin", "fmax", "points")):
            raise InputError("[sweep]: give either frequencies or fmin, fmax and points, not both")
        freqs = _positive_list("sweep.frequencies", table["frequencies"], "Hz")
    fmin = check_positive("sweep.fmin", t["fmin"], "Hz")
    fmax = check_positive("sweep.fmax", t["fmax"], "Hz")
    if fmax <= fmin:
        raise InputError(f"sweep.fmin and sweep.fmax must satisfy 0 < fmin < fmax, got {fmin:g}, {fmax:g} Hz")
    points = _integer("sweep.points", t["points"], 2, 100000)
    amplitude = check_positive("sweep.amplitude", t["amplitude"], "m")
    max_bays = _integer("sweep.max_bays", t["max_bays"], 1, 64)
    harmonics = None if t.get("harmonics") is None else _integer("sweep.harmonics", t["harmonics"], 1, 400)
    return SweepSetup(speeds=speeds, frequencies=freqs, fmin=fmin, fmax=fmax, points=points,
                      amplitude=amplitude, max_bays=max_bays, harmonics=harmonics)
