"""Exceptions and warnings of fourail.

A user's error is an `InputError` naming the field and the accepted range; where the linear periodic model
or a result is not to be trusted, a `FourailWarning` is issued and listed in the result's ``warnings``
(what to do about each: ``docs/guide/warnings.md``).
"""

from __future__ import annotations

__all__ = [
    "InputError",
    "SimulationError",
    "FourailWarning",
    "ContactLossWarning",
    "TruncationWarning",
    "ExistenceWarning",
    "ReceptanceFallbackWarning",
    "InputDroppedWarning",
    "MemoryEstimateWarning",
    "DampingConversionWarning",
    "ResampledInputWarning",
    "WarningMessage",
    "warning_message",
    "issue",
    "warnings_json",
    "merged_warnings",
    "noted_warnings",
]


class InputError(ValueError):
    """Invalid user input; the message names the field and the accepted range."""


class SimulationError(RuntimeError):
    """A time-domain run that became unstable or inaccurate (NaN, blow-up, reflections)."""


class FourailWarning(UserWarning):
    """Base class of the warnings fourail issues about the validity of a result."""


class ContactLossWarning(FourailWarning):
    """A wheel/rail force becomes tensile: the linear model (no loss of contact) is not valid."""


class TruncationWarning(FourailWarning):
    """The Fourier truncation ``K`` (or another numerical truncation) has not converged."""


class ExistenceWarning(FourailWarning):
    """The existence and uniqueness condition (paper Eq. 32) is close to failing."""


class ReceptanceFallbackWarning(FourailWarning):
    """The fast receptance method could not be trusted and a slower method was used."""


class InputDroppedWarning(FourailWarning):
    """Part of the input (e.g. roughness below the shortest wavelength) was not used."""


class MemoryEstimateWarning(FourailWarning):
    """The requested computation needs much memory or time."""


class DampingConversionWarning(FourailWarning):
    """The case's damping convention was replaced by another one the method can represent (e.g. viscous)."""


class ResampledInputWarning(FourailWarning):
    """Input data were interpolated onto the grid the method needs (e.g. a measured profile)."""


class WarningMessage(str):
    """The text of a warning (a `str`, compared and printed as its text) that carries its `FourailWarning` category.

    Parameters
    ----------
    message : str (the warning's one-sentence text)
    category : type
        A subclass of `FourailWarning` (default the base class).
    """

    category: type

    def __new__(cls, message: str, category: type = FourailWarning) -> "WarningMessage":
        if not (isinstance(category, type) and issubclass(category, FourailWarning)):
            raise TypeError(f"category must be a FourailWarning subclass, got {category!r}")
        obj = super().__new__(cls, message)
        obj.category = category
        return obj

    def to_dict(self) -> dict[str, str]:
        """JSON form ``{"category": <class name>, "message": <text>}``."""
        return {"category": self.category.__name__, "message": str(self)}


def warning_message(message: str, category: type = FourailWarning) -> WarningMessage:
    """A `WarningMessage` (keeps the category of a message that already has one).

    Parameters
    ----------
    message : str
        The text (or a `WarningMessage`).
    category : type (category of a plain string)

    Returns
    -------
    WarningMessage
    """
    if isinstance(message, WarningMessage):
        return message
    return WarningMessage(str(message), category)


def issue(message: str, category: type = FourailWarning, stacklevel: int = 2) -> WarningMessage:
    """Issue a fourail warning with `warnings.warn` and return it as a `WarningMessage`.

    Parameters
    ----------
    message : str
        The text (a `WarningMessage` keeps its own category).
    category : type (a subclass of `FourailWarning`)
    stacklevel : int
        As for `warnings.warn`, counted from the caller of `issue`.

    Returns
    -------
    WarningMessage
    """
    import warnings

    msg = warning_message(message, category)
    warnings.warn(str(msg), msg.category, stacklevel=stacklevel + 1)
    return msg


def warnings_json(messages) -> list[dict[str, str]]:
    """The JSON form (`WarningMessage.to_dict`) of a list of warnings; plain strings get the base category.

    Parameters
    ----------
    messages : iterable of str (`WarningMessage` objects or plain strings)

    Returns
    -------
    list of dict
    """
    return [warning_message(m).to_dict() for m in messages]


def merged_warnings(*groups) -> list[WarningMessage]:
    """The warnings of every group in order, each text once (the first one's category kept).

    Parameters
    ----------
    *groups : iterable of str
        `WarningMessage` objects, plain strings (the base category) or their JSON form
        (``{"category": ..., "message": ...}``).

    Returns
    -------
    list of WarningMessage
    """
    import sys

    module = sys.modules[__name__]
    out: list[WarningMessage] = []
    seen: set[str] = set()
    for group in groups:
        for m in group:
            if isinstance(m, dict):
                category = getattr(module, str(m.get("category")), FourailWarning)
                if not (isinstance(category, type) and issubclass(category, FourailWarning)):
                    category = FourailWarning
                m = WarningMessage(str(m.get("message", "")), category)
            text = " ".join(str(m).splitlines())
            if text not in seen:
                seen.add(text)
                out.append(warning_message(m))
    return out


class noted_warnings:
    """Context manager: record the warnings of a block, re-issue them after it, keep the fourail ones.

    Lets a solver list in its result the `FourailWarning` issued while computing it, without hiding them
    from the caller. With ``reissue=False`` the fourail warnings are only noted (a study's worker: the study
    issues each once); the others are still issued again.

    Parameters
    ----------
    reissue : bool
        Issue the fourail warnings again after the block (default True).

    Examples
    --------
    >>> with noted_warnings() as notes:
    ...     pass
    >>> notes
    []
    """

    def __init__(self, reissue: bool = True) -> None:
        self.notes: list[WarningMessage] = []
        self.reissue = reissue

    def __enter__(self) -> list[WarningMessage]:
        import warnings

        self._ctx = warnings.catch_warnings(record=True)
        self._caught = self._ctx.__enter__()
        warnings.simplefilter("always")
        return self.notes

    def __exit__(self, *exc) -> None:
        import warnings

        self._ctx.__exit__(*exc)
        for w in self._caught:
            if isinstance(w.category, type) and issubclass(w.category, FourailWarning):
                msg = WarningMessage(str(w.message), w.category)
                if msg not in self.notes:
                    self.notes.append(msg)
                if not self.reissue:
                    continue
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
