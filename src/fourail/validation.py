"""Input checks that name the offending field and the accepted range."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["InputError", "check_positive", "check_nonnegative", "check_finite", "check_finite_array"]


class InputError(ValueError):
    """Invalid user input; the message names the field and the accepted range."""


def _is_real_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def check_finite(name: str, value: Any) -> float:
    """Return ``value`` as float if it is a finite real number, else raise `InputError`."""
    if not _is_real_number(value) or not math.isfinite(float(value)):
        raise InputError(f"{name} must be a finite real number, got {value!r}")
    return float(value)


def check_positive(name: str, value: Any, unit: str = "") -> float:
    """Return ``value`` as float if it is finite and > 0, else raise `InputError`."""
    v = check_finite(name, value)
    if v <= 0:
        raise InputError(f"{name} must be > 0{(' ' + unit) if unit else ''}, got {value!r}")
    return v


def check_nonnegative(name: str, value: Any, unit: str = "") -> float:
    """Return ``value`` as float if it is finite and >= 0, else raise `InputError`."""
    v = check_finite(name, value)
    if v < 0:
        raise InputError(f"{name} must be >= 0{(' ' + unit) if unit else ''}, got {value!r}")
    return v


def check_finite_array(name: str, values: Any) -> np.ndarray:
    """Return a float array of ``values``, raising `InputError` if any is not finite."""
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be real numbers, got {values!r}") from None
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must all be finite, got {values!r}")
    return arr
