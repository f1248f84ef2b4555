"""Exceptions and warnings of fourail.

Every error a user can cause is an `InputError` whose message names the field
(case-file key, CLI option or argument) and the accepted range. Where the
linear periodic model stops being valid, or a result is less trustworthy than
asked for, the library issues a `FourailWarning` (or a subclass) with
`warnings.warn` and lists it in the result's ``warnings``.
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
