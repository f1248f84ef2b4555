"""CSV data files of a case: roughness profiles and tabulated wheel receptances (formats: ``docs/cases.md``).

Reading skips ``#`` and blank lines, a header line is optional; a profile written by `write_profile_csv`
carries the self-describing header of `fourail.export` and reads back exactly.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError
from ..validation import check_finite_array

__all__ = ["read_profile_csv", "write_profile_csv", "read_receptance_table", "PROFILE_HEADER", "RECEPTANCE_HEADER"]

#: Header of a profile file: position and height [m].
PROFILE_HEADER = ("x_m", "z_m")
#: Header of a wheel receptance table: frequency [Hz], real and imaginary part [m/N].
RECEPTANCE_HEADER = ("frequency_hz", "real_m_per_n", "imag_m_per_n")


def _data_lines(path: str | os.PathLike, what: str) -> list[str]:
    """The non-blank, non-comment lines of a text file; errors say ``cannot read <what> <path>``."""
    name = os.fspath(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"cannot read {what} {name!r}: No such file or directory") from None
    except IsADirectoryError:
        raise InputError(f"cannot read {what} {name!r}: it is a directory") from None
    except UnicodeDecodeError:
        raise InputError(f"cannot read {what} {name!r}: not a UTF-8 text file") from None
    except OSError as exc:
        raise InputError(f"cannot read {what} {name!r}: {exc.strerror or exc}") from None
    return [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]


def _numbers(line: str) -> list[float] | None:
    """The comma-separated numbers of a line, or None if a field is not a number."""
    try:
        return [float(v) for v in line.split(",")]
    except ValueError:
        return None


def read_profile_csv(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a roughness profile: at least 4 rows of position ``x`` (increasing) and height ``z``.

    Parameters
    ----------
    path : path-like
        CSV file; every data line holds ``x,z`` (further columns are ignored).

    Returns
    -------
    x, z : numpy.ndarray
        Positions [m] and heights [m], positive upwards.
    """
    name = os.fspath(path)
    lines = _data_lines(path, "profile file")
    if lines and _numbers(lines[0]) is None:
        header = [h.strip() for h in lines[0].split(",")]
        if len(header) < 2:
            raise InputError(f"{name}: header must be 'x_m,z_m', got {lines[0]!r}")
        lines = lines[1:]
    rows = []
    for i, ln in enumerate(lines, start=1):
        values = _numbers(ln)
        if values is None or len(values) < 2:
            raise InputError(f"{name}: every data row must be two numbers x_m,z_m (row {i}: {ln!r})")
        if not all(math.isfinite(v) for v in values[:2]):
            raise InputError(f"{name}: x_m and z_m must be finite numbers (row {i}: {ln!r})")
        if rows and not values[0] > rows[-1][0]:
            raise InputError(f"{name}: x_m must increase from row to row (row {i}: {ln!r} after x_m = {rows[-1][0]:g})")
        rows.append(values[:2])
    if len(rows) < 4:
        raise InputError(f"{name}: needs at least 4 rows of x_m,z_m")
    data = np.array(rows, dtype=float)
    return data[:, 0].copy(), data[:, 1].copy()


def write_profile_csv(path: str | os.PathLike, x: ArrayLike, z: ArrayLike, *, source: str = "") -> Path:
    """Write a roughness profile as CSV ``x_m,z_m`` (full double precision).

    Parameters
    ----------
    path : path-like (the file to write)
    x, z : array_like (positions [m] and heights [m], positive upwards)
    source : str
        What produced the profile (written as ``# source: ...``).

    Returns
    -------
    Path
    """
    from ..export import Column, write_csv

    xx = check_finite_array("x", x)
    zz = check_finite_array("z", z)
    if xx.ndim != 1 or zz.shape != xx.shape:
        raise InputError(f"x and z must be 1-D of equal length, got shapes {xx.shape} and {zz.shape}")
    columns = [
        Column(PROFILE_HEADER[0], xx.tolist(), "m", "position along the rail, x = 0 on a sleeper"),
        Column(PROFILE_HEADER[1], zz.tolist(), "m", "roughness height, positive upwards"),
    ]
    return write_csv(path, columns, title="railhead roughness profile", source=" ".join(source.split()))


def read_receptance_table(path: str | os.PathLike, name: str = "receptance_file"):
    """Read a tabulated wheel point receptance ``frequency_hz,real_m_per_n,imag_m_per_n``.

    Parameters
    ----------
    path : path-like
        CSV file: frequency [Hz], real and imaginary part [m/N] (time factor ``exp(+i omega t)``), after an
        optional header line.
    name : str
        Name of the field in error messages (e.g. ``"wheels[0].receptance_file"``).

    Returns
    -------
    fourail.components.wheel.TabulatedReceptance
    """
    from ..components.wheel import TabulatedReceptance

    if not Path(path).is_file():
        raise InputError(f"{name} not found: {path}")
    lines = _data_lines(path, name)
    if lines and _numbers(lines[0]) is None:
        lines = lines[1:]  # the header
    rows = []
    for i, ln in enumerate(lines, start=1):
        values = _numbers(ln)
        if values is None or len(values) != 3:
            raise InputError(f"{name} must have columns {','.join(RECEPTANCE_HEADER)} (file {path}, row {i}: {ln!r})")
        rows.append(values)
    if not rows:
        raise InputError(f"{name} {path}: no data rows")
    data = np.array(rows, dtype=float)
    return TabulatedReceptance(frequency=tuple(data[:, 0]), receptance=tuple(data[:, 1] + 1j * data[:, 2]))
