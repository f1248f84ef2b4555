"""Reading TOML case files, with one-line errors that name the file."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

from ..errors import InputError

__all__ = ["read_toml"]


def read_toml(path: str | Path, what: str = "case file") -> dict[str, Any]:
    """Read a TOML file into a dictionary; every error is one line naming the file.

    Parameters
    ----------
    path : str or Path
        The file (UTF-8 TOML).
    what : str
        What the file is, for the messages (``"case file"``, ``"study file"``).

    Returns
    -------
    dict
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{what} not found: {path}") from None
    except IsADirectoryError:
        raise InputError(f"{what} {path} is a directory, not a TOML file") from None
    except OSError as exc:
        raise InputError(f"cannot read {what} {path}: {exc.strerror or exc}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{what} {path} is not UTF-8 text (byte {exc.start}); is it a binary file?") from None
    if "\x00" in text:
        raise InputError(f"{what} {path} is not a text file (it contains NUL bytes)")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = " ".join(str(exc).split())
        raise InputError(f"{path}: invalid TOML: {message}") from None
