"""The one writer of fourail's tables: CSV with a self-describing header, and JSON-ready values.

Every result container's ``to_csv(path)`` goes through `write_csv`, so every
CSV file fourail writes has the same form::

    # <title>
    # fourail <version>
    # source: <what produced the numbers>
    # <note> ...
    # column <name> [<unit>]: <description>
    name1,name2,...
    v11,v12,...

Lines starting with ``#`` are comments; `read_csv_rows` (and any CSV reader
told to skip them, e.g. ``numpy.loadtxt(comments="#")``) reads the rest.
Numbers are written with ``repr`` (round-trip exact); complex values must be
split into real and imaginary columns by the caller.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import InputError

__all__ = ["Column", "csv_text", "write_csv", "write_text", "jsonable", "read_csv_rows", "read_csv_columns"]


@dataclass(frozen=True)
class Column:
    """One column of a table.

    Attributes
    ----------
    name : str
        Header of the column (snake case with the unit as suffix, e.g.
        ``frequency_hz``).
    values : sequence
        The values, one per row (numbers, strings or None).
    unit : str
        Unit of the values (``"-"`` for none).
    description : str
        What the column holds, including its convention (e.g. "single-sided
        amplitude 2|P|").
    """

    name: str
    values: Sequence[Any]
    unit: str = "-"
    description: str = ""


def _cell(value: Any, float_format: str | None = None) -> str:
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
        return format(v, float_format) if float_format else repr(v)
    if isinstance(value, (complex, np.complexfloating)):
        raise InputError("complex values must be written as separate real and imaginary columns")
    return str(value)


def csv_text(
    columns: Sequence[Column],
    *,
    title: str,
    source: str = "",
    notes: Iterable[str] = (),
    float_format: str | None = None,
) -> str:
    """The CSV text of ``columns`` with the self-describing header (see the module notes).

    Parameters
    ----------
    columns : sequence of Column
        The columns, all of the same length.
    title : str
        First header line: what the table is.
    source : str
        What produced the numbers (e.g. the case title or the function).
    notes : iterable of str
        Further header lines (conventions, warnings).
    float_format : str, optional
        `format` specification of floats (e.g. ``".10g"``); ``repr`` (exact
        round trip) by default.

    Returns
    -------
    str
    """
    from . import __version__

    lengths = {len(c.values) for c in columns}
    if len(lengths) > 1:
        raise InputError(f"table columns differ in length: {sorted(lengths)}")
    buf = io.StringIO()
    buf.write(f"# {title}\n# fourail {__version__}\n")
    if source:
        lines = str(source).splitlines() or [""]
        buf.write(f"# source: {lines[0]}\n")
        for line in lines[1:]:
            buf.write(f"#   {line}\n")
    for note in notes:
        for line in str(note).splitlines():
            buf.write(f"# {line}\n")
    for c in columns:
        desc = f": {c.description}" if c.description else ""
        buf.write(f"# column {c.name} [{c.unit}]{desc}\n")
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow([c.name for c in columns])
    for row in zip(*(c.values for c in columns)):
        wr.writerow([_cell(v, float_format) for v in row])
    return buf.getvalue()


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` to ``path`` (UTF-8), naming the path in the error if that fails.

    Parameters
    ----------
    path : path-like
        File to write; its folder must exist.
    text : str
        The contents.

    Returns
    -------
    Path
        The path written.

    Raises
    ------
    InputError
        If the file cannot be written (missing folder, no permission).
    """
    p = Path(path)
    try:
        p.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write {p}: {exc.strerror or exc}") from None
    return p


def write_csv(
    path: str | os.PathLike,
    columns: Sequence[Column],
    *,
    title: str,
    source: str = "",
    notes: Iterable[str] = (),
    float_format: str | None = None,
) -> Path:
    """Write ``columns`` as a CSV file with the self-describing header.

    Parameters
    ----------
    path : path-like
        File to write.
    columns, title, source, notes, float_format
        As for `csv_text`.

    Returns
    -------
    Path
        The path written.
    """
    return write_text(path, csv_text(columns, title=title, source=source, notes=notes, float_format=float_format))


def read_csv_rows(path: str | os.PathLike) -> tuple[list[str], list[list[str]]]:
    """Header and rows of a CSV file, skipping ``#`` comment lines and blank lines.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    header : list of str
    rows : list of list of str

    Raises
    ------
    InputError
        If the file cannot be read or is not text.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"file not found: {p}") from None
    except IsADirectoryError:
        raise InputError(f"{p} is a directory, not a CSV file") from None
    except UnicodeDecodeError:
        raise InputError(f"{p} is not a UTF-8 text file") from None
    except OSError as exc:
        raise InputError(f"cannot read {p}: {exc.strerror or exc}") from None
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    rows = list(csv.reader(lines))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def read_csv_columns(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """The columns of a CSV file written by fourail (``#`` lines skipped), by name.

    Parameters
    ----------
    path : path-like
        The file.

    Returns
    -------
    dict of str to numpy.ndarray
        Float arrays for numeric columns (empty cells as NaN), string arrays
        otherwise.

    Raises
    ------
    InputError
        If the file cannot be read or its rows differ in length.
    """
    header, rows = read_csv_rows(path)
    if any(len(r) != len(header) for r in rows):
        raise InputError(f"{path}: rows differ in length from the header ({len(header)} columns)")
    out: dict[str, np.ndarray] = {}
    for i, name in enumerate(header):
        cells = [r[i] for r in rows]
        try:
            out[name] = np.array([float(c) if c != "" else math.nan for c in cells])
        except ValueError:
            out[name] = np.array(cells)
    return out


def jsonable(value: Any) -> Any:
    """``value`` with numpy scalars and arrays as Python numbers and lists, non-finite floats as None.

    Parameters
    ----------
    value : any
        Nested dicts, lists, tuples, numpy arrays and scalars, dataclass-free.
        Complex numbers become ``{"real": ..., "imag": ...}``.

    Returns
    -------
    any
        A value `json.dumps` accepts (strict JSON: no NaN or Infinity).
    """
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return [jsonable(v) for v in value.tolist()] if value.ndim else jsonable(value.item())
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if isinstance(value, (complex, np.complexfloating)):
        return {"real": jsonable(value.real), "imag": jsonable(value.imag)}
    if isinstance(value, Path):
        return str(value)
    return value
