"""The numerical settings of the Fourier-series solution: one frozen object, the ``[solver]`` table."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, replace
from typing import Any

from .errors import InputError

from .validation import check_integer, check_keys, check_positive

__all__ = ["SolverSettings", "METHODS", "GUARD_MODES", "GUARD_SPEED", "MAX_HARMONICS"]

#: How the moving-load receptance blocks are computed.
METHODS = ("auto", "residues", "quadrature")
#: When the completeness guard of the residue method runs.
GUARD_MODES = ("auto", "always", "never")
#: Speed [m/s] below which the ``auto`` guard runs (at creeping speeds poles can be lost).
GUARD_SPEED = 5.0
#: Largest truncation ``K``.
MAX_HARMONICS = 400


@dataclass(frozen=True)
class SolverSettings:
    """Numerical settings of a solution, as the ``[solver]`` table of a case file.

    Parameters
    ----------
    harmonics : int (truncation ``K``: orders ``-K..K`` in every block, 1..400)
    rtol : float
        Tolerance of the receptance quadratures relative to the track's static deflection scale,
        ``0 < rtol < 0.01`` (the residue method uses at most 1e-10 for its real-axis part).
    extra_segments : int or None
        Brillouin-zone segments beyond ``+-K`` in the receptance integrals, 2..2000; None: each method's
        default (24 for the quadrature; ``max(20, ceil(500 m/s / c))`` for the residues, doubled while the
        remainder exceeds 1e-8 of the block).
    method : {"auto", "residues", "quadrature"}
        Moving-load receptance blocks by Floquet-pole residues (pad/sleeper/ballast supports, super-cells
        included), by the reference wavenumber quadrature (any support), or ``"auto"``: residues where they
        apply.
    guard : {"auto", "always", "never"}
        The completeness guard of the residue method (an argument-principle count of the poles per zone):
        on every block (default; 11-16 % of a one-wheel solve with hysteretic damping, 18-26 % with
        constant or viscous damping, 15-27 % with causal damping, 53 % at 80 m/s), on none, or ``"auto"``:
        below `GUARD_SPEED` only.
    """

    harmonics: int = 50
    rtol: float = 1e-8
    extra_segments: int | None = None
    method: str = "auto"
    guard: str = "always"

    def __post_init__(self) -> None:
        K = self.harmonics
        check_integer("solver.harmonics", K, 1, MAX_HARMONICS)
        rtol = check_positive("solver.rtol", self.rtol)
        if rtol >= 1e-2:
            raise InputError(f"solver.rtol must be < 0.01, got {self.rtol!r}")
        extra = self.extra_segments
        if extra is not None:
            check_integer("solver.extra_segments", extra, 2, 2000)
        for key, value, modes in (("method", self.method, METHODS), ("guard", self.guard, GUARD_MODES)):
            if value not in modes:
                raise InputError(f"solver.{key} must be one of {', '.join(map(repr, modes))}, got {value!r}")
        object.__setattr__(self, "harmonics", int(K))
        object.__setattr__(self, "rtol", float(rtol))
        object.__setattr__(self, "extra_segments", None if extra is None else int(extra))

    @classmethod
    def from_table(cls, table: Mapping[str, Any]) -> SolverSettings:
        """The settings of a ``[solver]`` table (omitted keys take the defaults).

        Parameters
        ----------
        table : mapping (keys of `SolverSettings`)

        Returns
        -------
        SolverSettings
        """
        if not isinstance(table, Mapping):
            raise InputError(f"[solver] must be a table, got {type(table).__name__}")
        check_keys("solver", table, set(cls.__dataclass_fields__))
        return cls(**table)

    def to_table(self) -> dict[str, Any]:
        """The ``[solver]`` table of these settings (``extra_segments`` left out when None)."""
        return {k: v for k, v in asdict(self).items() if v is not None}

    def with_harmonics(self, harmonics: int | None) -> SolverSettings:
        """These settings with another truncation ``K``.

        Parameters
        ----------
        harmonics : int or None
            The truncation (None: these settings unchanged).

        Returns
        -------
        SolverSettings
        """
        return self if harmonics is None or harmonics == self.harmonics else replace(self, harmonics=harmonics)

    def guard_on(self, speed: float) -> bool:
        """Whether the completeness guard runs for a load at `speed`.

        Parameters
        ----------
        speed : float (load speed [m/s])

        Returns
        -------
        bool
        """
        return self.guard == "always" or (self.guard == "auto" and speed < GUARD_SPEED)

