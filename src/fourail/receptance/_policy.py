"""Policies of the receptance evaluation set by environment variables (auto/always/never)."""

from __future__ import annotations

__all__ = ["policy"]


def policy(variable: str, modes: tuple) -> str:
    """The mode an environment variable sets (``auto`` when unset or empty), one of `modes`.

    Parameters
    ----------
    variable : str
        Name of the environment variable.
    modes : tuple of str
        The accepted modes (lower case).

    Returns
    -------
    str

    Raises
    ------
    InputError
        If the variable holds another value.
    """
    import os

    mode = os.environ.get(variable, "auto").strip().lower() or "auto"
    if mode not in modes:
        from ..errors import InputError

        raise InputError(f"{variable} must be one of {', '.join(modes)}, got {mode!r}")
    return mode
