"""Input checks that name the offending field and the accepted range."""

from __future__ import annotations

import math
from typing import Any

from collections.abc import Mapping

import numpy as np

from . import errors as _errors

__all__ = [
    "check_positive",
    "check_nonnegative",
    "check_range",
    "check_integer",
    "check_finite",
    "check_finite_array",
    "check_integer_array",
    "check_keys",
    "check_wheel_spacing",
    "MIN_WHEEL_SPACING",
    "MAX_WHEEL_POSITION",
]


def _is_real_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def check_finite(name: str, value: Any) -> float:
    """`value` as float if it is a finite real number, else an `InputError` naming `name`.

    Parameters
    ----------
    name : str (field name for the message)
    value : any

    Returns
    -------
    float
    """
    if not _is_real_number(value) or not math.isfinite(float(value)):
        raise _errors.InputError(f"{name} must be a finite real number, got {value!r}")
    return float(value)


def check_positive(name: str, value: Any, unit: str = "") -> float:
    """`value` as float if it is finite and > 0, else an `InputError`.

    Parameters
    ----------
    name, value : As `check_finite`.
    unit : str (unit shown in the message)

    Returns
    -------
    float
    """
    v = check_finite(name, value)
    if v <= 0:
        raise _errors.InputError(f"{name} must be > 0{(' ' + unit) if unit else ''}, got {value!r}")
    return v


def check_nonnegative(name: str, value: Any, unit: str = "") -> float:
    """`value` as float if it is finite and >= 0, else an `InputError`.

    Parameters
    ----------
    name, value, unit : As `check_positive`.

    Returns
    -------
    float
    """
    v = check_finite(name, value)
    if v < 0:
        raise _errors.InputError(f"{name} must be >= 0{(' ' + unit) if unit else ''}, got {value!r}")
    return v


def check_range(name: str, value: Any, low: float, high: float, unit: str = "") -> float:
    """`value` as float if finite and between ``low`` and ``high`` (included), else an `InputError` naming the range.

    Parameters
    ----------
    name, value, unit : As `check_positive`.
    low, high : float (the accepted range)

    Returns
    -------
    float
    """
    v = check_finite(name, value)
    if not low <= v <= high:
        raise _errors.InputError(f"{name} must be in {low:g}..{high:g}{(' ' + unit) if unit else ''}, got {value!r}")
    return v


def check_integer(name: str, value: Any, minimum: int = 1, maximum: int | None = None) -> int:
    """`value` as an ``int`` if it is an integer (Python or numpy, not a bool) in ``minimum..maximum``, else an
    `InputError` naming the field and the range.

    Parameters
    ----------
    name : str (the field, as the user wrote it)
    value : object
    minimum : int (the least accepted)
    maximum : int, optional (the largest accepted; None: no bound)

    Returns
    -------
    int
    """
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if not ok or value < minimum or (maximum is not None and value > maximum):
        accepted = f">= {minimum}" if maximum is None else f"in {minimum}..{maximum}"
        raise _errors.InputError(f"{name} must be an integer {accepted}, got {value!r}")
    return int(value)


def check_finite_array(name: str, values: Any) -> np.ndarray:
    """A float array of `values`; an `InputError` if any is not finite.

    Parameters
    ----------
    name : str (field name for the message)
    values : array_like

    Returns
    -------
    numpy.ndarray
    """
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise _errors.InputError(f"{name} must be real numbers, got {values!r}") from None
    if not np.all(np.isfinite(arr)):
        raise _errors.InputError(f"{name} must all be finite, got {values!r}")
    return arr


def check_integer_array(name: str, values: Any) -> np.ndarray:
    """An int array (at least 1-D) of `values`; an `InputError` unless every value is a whole number.

    Parameters
    ----------
    name, values : As `check_finite_array` (integers, or floats with whole values).

    Returns
    -------
    numpy.ndarray
    """
    arr = np.atleast_1d(np.asarray(values))
    if np.issubdtype(arr.dtype, np.integer):
        return arr
    try:
        whole = np.all(np.isfinite(arr)) and np.all(arr == np.round(arr))
    except TypeError:
        whole = False
    if not whole:
        raise _errors.InputError(f"{name} must be integers, got {values!r}")
    return arr.astype(int)


def check_keys(section: str, mapping: Mapping[str, Any], allowed: set[str] | frozenset[str]) -> None:
    """Raise an `InputError` naming any key of `mapping` not in `allowed`, listing the accepted keys.

    Parameters
    ----------
    section : str
        Name of the table in messages (e.g. ``"track.pad"``).
    mapping : mapping
        The table read from a case file (an error if it is not a table).
    allowed : set of str (the accepted keys)
    """
    if not isinstance(mapping, Mapping):
        raise _errors.InputError(f"[{section}] must be a table, got {type(mapping).__name__}")
    unknown = sorted(set(mapping) - set(allowed))
    if unknown:
        raise _errors.InputError(
            f"unknown key{'s' if len(unknown) > 1 else ''} in [{section}]: "
            f"{', '.join(unknown)}; accepted: {', '.join(sorted(allowed))}"
        )


#: Smallest distance between two wheels on the rail [m]: wheel centres closer
#: than this (far less than any railway wheel's diameter, 0.6-1.25 m) are not
#: two wheels but a mistyped position.
MIN_WHEEL_SPACING = 0.1
#: Largest distance of a wheel from ``x = 0`` [m] (a 10 km train); beyond it the
#: phases ``exp(i k beta0 a)`` lose their digits.
MAX_WHEEL_POSITION = 1e4


def check_wheel_spacing(name: str, positions: Any) -> np.ndarray:
    """The wheel positions as an array if no two are closer than `MIN_WHEEL_SPACING`.

    Parameters
    ----------
    name : str
        Field name for the message (e.g. ``"wheels"``).
    positions : array_like
        Initial wheel positions ``a_l`` [m], within `MAX_WHEEL_POSITION` of ``x = 0``.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InputError
        Naming the two wheels (from 0) and their distance.
    """
    pos = check_finite_array(f"{name} positions", positions).ravel()
    if pos.size and float(np.max(np.abs(pos))) > MAX_WHEEL_POSITION:
        raise _errors.InputError(f"{name}: wheel positions must be within +-{MAX_WHEEL_POSITION:g} m of x = 0, "
                         f"got {float(pos[np.argmax(np.abs(pos))]):g} m")
    order = np.argsort(pos, kind="stable")
    gaps = np.diff(pos[order])
    if gaps.size and float(np.min(gaps)) < MIN_WHEEL_SPACING:
        i = int(np.argmin(gaps))
        a, b = sorted((int(order[i]), int(order[i + 1])))
        if gaps[i] == 0:
            raise _errors.InputError(f"{name}: wheels {a} and {b} have the same position")
        raise _errors.InputError(
            f"{name}: wheels {a} and {b} are {float(gaps[i]):.3g} m apart; wheel positions must be at least "
            f"{MIN_WHEEL_SPACING:g} m apart (two wheels cannot be closer than their diameter)"
        )
    return pos
