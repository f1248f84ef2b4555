"""Tracks whose supports repeat every ``S`` bays (a super-cell), and rail dampers.

A `SupercellTrack` is a `Track` (rail, the default support, the base spacing
``L``, the damping convention) with a `Supercell`: ``S`` bays of their own
lengths, sleepers whose pad, sleeper mass or ballast differ from the
default (a hanging sleeper, mixed pads), and `RailDamper` s at positions in
the super-cell. The layout repeats with the period ``S_L = sum of the bay
lengths``; sleeper 0 of every super-cell is at ``x = n S_L`` (``x = 0`` on
sleeper 0), sleeper ``j`` of it at the sum of the first ``j`` bay lengths.
A `Track` is the case ``S = 1`` without dampers.

SI units; displacement positive downwards; the loss factors follow the
track's `Damping` convention (hysteretic ``k(1 + i eta sgn omega)`` by
default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError
from ..validation import check_integer, check_range
from .damping import Damping
from .track import SLEEPER_SPACING_RANGE, DiscreteSupport, Track

__all__ = ["RailDamper", "Supercell", "SupercellTrack", "DAMPER_MASS_RANGE", "DAMPER_STIFFNESS_RANGE"]

#: Accepted damper mass [kg] and spring stiffness [N/m].
DAMPER_MASS_RANGE = (1e-3, 1e3)
DAMPER_STIFFNESS_RANGE = (1e2, 1e11)
#: Largest number of bays of a super-cell.
MAX_BAYS = 64


@dataclass(frozen=True, kw_only=True)
class RailDamper:
    """A tuned absorber on the rail: a mass on a spring with a loss factor.

    Attributes
    ----------
    position : float
        ``x`` [m] from sleeper 0 of the super-cell, ``0 <= x <`` the super-cell's length; repeated in every
        super-cell.
    mass : float
        Absorber mass ``m_d`` [kg], in `DAMPER_MASS_RANGE`.
    stiffness : float
        Spring stiffness ``k_d`` [N/m], in `DAMPER_STIFFNESS_RANGE` (`tuned` gives it from a frequency).
    loss_factor : float
        Loss factor ``eta_d`` of the spring [-], 0..2.
    """

    position: float
    mass: float
    stiffness: float
    loss_factor: float = 0.0

    def __post_init__(self) -> None:
        if not (isinstance(self.position, (int, float)) and math.isfinite(self.position)):
            raise InputError(f"track.dampers.position must be a finite number of m, got {self.position!r}")
        check_range("track.dampers.mass", self.mass, *DAMPER_MASS_RANGE, "kg")
        check_range("track.dampers.stiffness", self.stiffness, *DAMPER_STIFFNESS_RANGE, "N/m")
        check_range("track.dampers.loss_factor", self.loss_factor, 0.0, 2.0)

    @classmethod
    def tuned(cls, *, position: float, mass: float, tuned_frequency: float, loss_factor: float = 0.0) -> "RailDamper":
        """The damper whose mass on its spring resonates at `tuned_frequency` [Hz]: ``k_d = m_d (2 pi f)^2``.

        Parameters
        ----------
        position, mass, loss_factor : As the attributes.
        tuned_frequency : float
            Natural frequency of the absorber on a rigid rail [Hz], 1 Hz .. 20 kHz.

        Returns
        -------
        RailDamper
        """
        check_range("track.dampers.tuned_frequency", tuned_frequency, 1.0, 2e4, "Hz")
        return cls(position=position, mass=mass, stiffness=mass * (2.0 * math.pi * tuned_frequency) ** 2,
                   loss_factor=loss_factor)

    @property
    def tuned_frequency(self) -> float:
        """``sqrt(k_d / m_d) / 2 pi`` [Hz]."""
        return math.sqrt(self.stiffness / self.mass) / (2.0 * math.pi)

    def stiffness_on_rail(self, omega: ArrayLike, damping: Damping) -> np.ndarray:
        """Dynamic stiffness ``Z = k_d* (-m_d w^2) / (k_d* - m_d w^2)`` [N/m] the damper adds to the rail.

        The rail at the damper moves by ``w``, the mass by ``y = k_d* w / (k_d* - m_d w^2)``; the spring
        pulls the rail with ``-k_d* (w - y) = -Z w``. ``Z -> 0`` as ``w -> 0`` (the damper carries no static
        load), ``Z -> k_d*`` far above the tuning.

        Parameters
        ----------
        omega : array_like (radian frequency [rad/s], any sign)
        damping : Damping (the track's loss-factor convention)

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega)
        k = self.stiffness * damping.factor(self.loss_factor, omega)
        inertia = -self.mass * omega**2
        return k * inertia / (k + inertia)


@dataclass(frozen=True, kw_only=True)
class Supercell:
    """The layout that repeats every ``S`` bays.

    Attributes
    ----------
    bays : int
        ``S``, 1 .. 64.
    spacings : tuple of float, optional
        The ``S`` bay lengths [m] (bay ``j`` from sleeper ``j`` to ``j + 1``); None: every bay the track's
        ``sleeper_spacing``.
    supports : tuple of (int, DiscreteSupport)
        Sleepers ``0 .. S-1`` whose support differs from the track's (any index at most once).
    dampers : tuple of RailDamper
        Rail dampers of the super-cell.
    """

    bays: int
    spacings: tuple | None = None
    supports: tuple = ()
    dampers: tuple = ()

    def __post_init__(self) -> None:
        S = self.bays
        check_integer("track.supercell.bays", S, 1, MAX_BAYS)
        if self.spacings is not None:
            sp = tuple(self.spacings)
            if len(sp) != S:
                raise InputError(f"track.supercell.spacings must have bays = {S} lengths, got {len(sp)}")
            for v in sp:
                check_range("track.supercell.spacings", v, *SLEEPER_SPACING_RANGE, "m")
            object.__setattr__(self, "spacings", sp)
        seen = set()
        for item in self.supports:
            index, support = item
            if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or not 0 <= index < S:
                raise InputError(f"track.supercell.sleepers.index must be an integer in 0..{S - 1}, got {index!r}")
            if index in seen:
                raise InputError(f"track.supercell.sleepers: index {index} is given twice")
            if not isinstance(support, DiscreteSupport):
                raise InputError("track.supercell.sleepers: each sleeper needs a DiscreteSupport (pad, sleeper, "
                                 "ballast)")
            seen.add(int(index))
        for d in self.dampers:
            if not isinstance(d, RailDamper):
                raise InputError(f"track.dampers must be RailDamper objects, got {type(d).__name__}")


@dataclass(frozen=True, kw_only=True)
class SupercellTrack:
    """A track whose supports (and rail dampers) repeat every ``S`` bays.

    Attributes
    ----------
    track : Track
        Rail, default support (a `DiscreteSupport`), base spacing ``L`` and damping convention.
    cell : Supercell
    """

    track: Track
    cell: Supercell = field(default_factory=lambda: Supercell(bays=1))

    def __post_init__(self) -> None:
        if not isinstance(self.track.support, DiscreteSupport):
            raise InputError("a super-cell track needs a pad/sleeper/ballast support ([track.pad], [track.sleeper], "
                             "[track.ballast])")
        length = self.length
        for d in self.cell.dampers:
            if not 0.0 <= d.position < length:
                raise InputError(f"track.dampers.position must be in 0 .. {length:g} m (the super-cell), "
                                 f"got {d.position!r}")
        damping = self.track.damping
        if damping.kind == "causal":  # every loss factor held by the ladder, or refused naming its key
            for j, sup in self.cell.supports:
                damping.ladder(sup.pad.loss_factor, f"track.supercell.sleepers (index {j}) pad.loss_factor")
                damping.ladder(sup.ballast.loss_factor, f"track.supercell.sleepers (index {j}) ballast.loss_factor")
            for d in self.cell.dampers:
                damping.ladder(d.loss_factor, "track.dampers.loss_factor")

    @property
    def spacings(self) -> np.ndarray:
        """Bay lengths [m], ``(S,)``."""
        sp = self.cell.spacings
        return np.full(self.cell.bays, self.track.sleeper_spacing) if sp is None else np.asarray(sp, float)

    @property
    def length(self) -> float:
        """Length of the super-cell ``S_L`` [m]."""
        return float(np.sum(self.spacings))

    @property
    def period(self) -> float:
        """Length [m] after which the track repeats: ``S_L`` (`Track.period` of a periodic track)."""
        return self.length

    @property
    def beta0(self) -> float:
        """Lattice wavenumber of the period, ``2 pi / S_L`` [rad/m] (`Track.beta0` for ``S = 1``)."""
        return 2.0 * math.pi / self.length

    @property
    def damping(self) -> Damping:
        """The loss-factor convention of every element (the base track's)."""
        return self.track.damping

    @property
    def sleeper_positions(self) -> np.ndarray:
        """Positions of the super-cell's sleepers ``0 .. S-1`` [m] (sleeper 0 at 0)."""
        return np.concatenate([[0.0], np.cumsum(self.spacings)[:-1]])

    def support(self, index: int) -> DiscreteSupport:
        """The support of a sleeper of the super-cell.

        Parameters
        ----------
        index : int (sleeper ``0 .. S-1`` of the super-cell)

        Returns
        -------
        DiscreteSupport
        """
        for j, s in self.cell.supports:
            if j == index:
                return s
        return self.track.support

    def support_stiffness(self, index: int, omega: ArrayLike) -> np.ndarray:
        """Complex support stiffness ``k_s(omega)`` [N/m] of a sleeper (pad and ballast-plus-sleeper in series).

        Parameters
        ----------
        index : int (sleeper ``0 .. S-1`` of the super-cell)
        omega : array_like (radian frequency [rad/s], any sign)

        Returns
        -------
        numpy.ndarray
        """
        return np.asarray(self.support(index).stiffness(omega, self.track.damping), dtype=complex)

    @property
    def element_positions(self) -> np.ndarray:
        """Positions [m] of the super-cell's point elements on the rail: its sleepers ``0 .. S-1``, then its
        dampers, ``(S + dampers,)``."""
        return np.r_[self.sleeper_positions, [d.position for d in self.cell.dampers]]

    def element_stiffness(self, omega: ArrayLike) -> np.ndarray:
        """Complex stiffness [N/m] each point element adds to the rail, in the order of `element_positions`.

        Parameters
        ----------
        omega : array_like (radian frequency [rad/s], any sign)

        Returns
        -------
        numpy.ndarray
            ``omega.shape + (S + dampers,)``: the sleepers' ``k_s,j(omega)``, the dampers' ``Z(omega)``.
        """
        omega = np.asarray(omega)
        cols = [self.support_stiffness(j, omega) for j in range(self.cell.bays)]
        cols += [d.stiffness_on_rail(omega, self.track.damping) for d in self.cell.dampers]
        return np.stack([np.broadcast_to(np.asarray(c, complex), omega.shape) for c in cols], axis=-1)
