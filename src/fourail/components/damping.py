"""Damping conventions: how a loss factor turns a real stiffness into a complex one.

With the time factor :math:`e^{+i\\omega t}` a spring of real stiffness ``k``
and loss factor ``eta`` has the complex dynamic stiffness ``k *
factor(eta, omega)`` with

``hysteretic`` (default)
    ``1 + i*eta*sgn(omega)``: the one kind whose responses at ``+omega`` and
    ``-omega`` are complex conjugates (real time responses); the static
    stiffness is real (``sgn 0 = 0``).
``constant``
    ``1 + i*eta`` at every ``omega``, negative and zero included (responses
    at ``-omega`` are not the conjugates of those at ``+omega``).
``viscous``
    ``1 + i*eta*omega/omega_ref``: a dashpot ``eta*k/omega_ref`` [N s/m]
    beside the spring, equal to the hysteretic value at ``omega_ref`` and
    exact in a time-domain model.
``causal``
    A generalised Maxwell law (a spring in parallel with Maxwell arms, each a
    spring in series with a dashpot; Tschoegl, *The Phenomenological Theory of
    Linear Viscoelastic Behavior*, 1989, Ch. 3):
    ``s * (1 + sum_j a_j i omega / (omega_j + i omega))``, ``a_j >= 0``, with the
    relaxation frequencies ``omega_j`` three per decade from half a decade below
    to half a decade above the band ``[f_lo, f_hi]`` and the weights fitted
    (non-negative least squares, weighted to the relative error) so that the
    loss factor ``Im/Re`` is ``eta`` across the band. It is causal (its poles
    ``omega = i omega_j`` lie in the upper half plane: analytic for ``Im omega <
    0`` with ``e^{+i omega t}``), gives real time responses (``factor(-omega) =
    conj factor(omega)``), its static limit is real and its loss factor falls
    to 0 outside the band. By Kramers-Kronig a loss factor held over a band
    raises the storage stiffness by about ``10^((2/pi) arctan eta)`` per decade
    (``docs/theory.md``, Section 8), so the law must say which stiffness ``k``
    is: ``stiffness_at = "static"`` (``s = 1``: ``k`` is the static stiffness,
    the dynamic one follows) or a frequency ``f_k`` [Hz] (``s`` such that the
    storage stiffness at ``f_k`` is ``k``; the static one follows).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InputError

__all__ = ["Damping", "DAMPING_KINDS", "CausalLadder"]

DAMPING_KINDS = ("hysteretic", "constant", "viscous", "causal")

#: Largest relative deviation of the causal law's loss factor from the one given, across its band.
CAUSAL_LOSS_RTOL = 0.05


@dataclass(frozen=True)
class CausalLadder:
    """A fitted generalised Maxwell law ``scale * (1 + sum_j a_j i omega / (omega_j + i omega))``.

    Attributes
    ----------
    omega_j : numpy.ndarray
        Relaxation frequencies of the arms [rad/s].
    a_j : numpy.ndarray
        Arm stiffnesses relative to the static spring [-], ``>= 0``.
    scale : float
        Static stiffness relative to the given ``k`` [-] (1 for ``stiffness_at = "static"``).
    loss_deviation : float
        Largest ``|eta(omega)/eta - 1|`` across the band (on 24 frequencies per decade).
    """

    omega_j: np.ndarray
    a_j: np.ndarray
    scale: float
    loss_deviation: float

    def __call__(self, omega: ArrayLike) -> np.ndarray:
        """The complex factor at `omega` [rad/s] (any shape; complex allowed)."""
        om = np.asarray(omega)
        iw = 1j * om[..., None]
        return self.scale * (1.0 + np.sum(self.a_j * iw / (self.omega_j + iw), axis=-1))


@functools.lru_cache(maxsize=512)
def _fit_ladder(eta: float, f_lo: float, f_hi: float, stiffness_at: str | float) -> CausalLadder:
    """The `CausalLadder` of loss factor `eta` over ``[f_lo, f_hi]`` Hz (see the module documentation)."""
    from scipy.optimize import nnls

    if eta == 0.0:
        return CausalLadder(np.zeros(0), np.zeros(0), 1.0, 0.0)
    lo, hi = math.log10(f_lo) - 0.5, math.log10(f_hi) + 0.5
    wj = 2.0 * math.pi * np.logspace(lo, hi, int(math.ceil(3 * (hi - lo))) + 1)
    decades = math.log10(f_hi / f_lo)
    wi = 2.0 * math.pi * np.logspace(math.log10(f_lo), math.log10(f_hi), int(24 * decades) + 2)
    r = wi[:, None] / wj[None, :]
    im, re = r / (1.0 + r * r), r * r / (1.0 + r * r)  # Im and Re - 1 of each arm's i r / (1 + i r)
    A, b = im - eta * re, np.full(wi.size, eta)  # Im - eta Re = 0
    weight = np.ones(wi.size)
    for _ in range(4):  # relative error: weighted by 1 / Re of the previous fit
        a, _ = nnls(A * weight[:, None], b * weight)
        weight = 1.0 / (1.0 + re @ a)
    dev = float(np.max(np.abs((im @ a) / (1.0 + re @ a) / eta - 1.0)))
    scale = 1.0
    if stiffness_at != "static":
        scale = 1.0 / float(np.real(CausalLadder(wj, a, 1.0, dev)(2.0 * math.pi * float(stiffness_at))))
    return CausalLadder(wj, a, scale, dev)


@dataclass(frozen=True, kw_only=True)
class Damping:
    """Convention by which loss factors enter the complex stiffnesses.

    Attributes
    ----------
    kind : {"hysteretic", "constant", "viscous", "causal"}
        See the module documentation.
    reference_frequency : float
        ``f_ref`` [Hz] at which a ``viscous`` element has the loss factor it is
        given (``omega_ref = 2*pi*f_ref``); unused by the other kinds.
    band : tuple of float
        ``(f_lo, f_hi)`` [Hz] over which a ``causal`` element has the loss factor
        it is given, ``0 < f_lo < f_hi``, at most 8 decades; unused by the other kinds.
    stiffness_at : "static" or float
        Which stiffness a ``causal`` element's ``k`` is: the static one, or the
        storage stiffness at this frequency [Hz]; unused by the other kinds.
    """

    kind: Literal["hysteretic", "constant", "viscous", "causal"] = "hysteretic"
    reference_frequency: float = 1000.0
    band: tuple[float, float] = (20.0, 5000.0)
    stiffness_at: str | float = "static"

    def __post_init__(self) -> None:
        if self.kind not in DAMPING_KINDS:
            raise InputError(
                f"track.damping: unknown kind {self.kind!r}; accepted: {', '.join(DAMPING_KINDS)}"
            )
        f = self.reference_frequency
        if not (isinstance(f, (int, float)) and math.isfinite(f) and f > 0):
            raise InputError(
                f"track.damping_reference_frequency must be a finite number > 0 Hz, got {f!r}"
            )
        band = self.band
        if (not isinstance(band, (tuple, list)) or len(band) != 2
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0
                           for v in band)
                or not band[0] < band[1] or band[1] > 1e8 * band[0]):
            raise InputError(f"track.damping_band must be two frequencies [f_lo, f_hi] in Hz, 0 < f_lo < f_hi "
                             f"<= 1e8 f_lo, got {band!r}")
        object.__setattr__(self, "band", (float(band[0]), float(band[1])))
        at = self.stiffness_at
        if at != "static" and not (isinstance(at, (int, float)) and not isinstance(at, bool) and math.isfinite(at)
                                   and at > 0):
            raise InputError(f"track.damping_stiffness_at must be \"static\" or a frequency > 0 Hz, got {at!r}")
        if at != "static":
            object.__setattr__(self, "stiffness_at", float(at))

    @property
    def real_time(self) -> bool:
        """Whether responses at ``-omega`` are the conjugates of those at ``+omega`` (all kinds but ``constant``)."""
        return self.kind != "constant"

    @property
    def reference_omega(self) -> float:
        """Reference radian frequency ``omega_ref`` [rad/s] of the viscous kind."""
        return 2.0 * math.pi * self.reference_frequency

    def factor(self, loss_factor: float, omega: ArrayLike) -> np.ndarray:
        """Complex factor multiplying a real stiffness (``1 + i*eta*sgn(omega)`` for the default kind).

        Parameters
        ----------
        loss_factor : float
            Loss factor ``eta`` [-], ``>= 0``.
        omega : array_like
            Radian frequency [rad/s], any sign (complex only for ``constant`` and
            ``viscous``, which are analytic in omega).

        Returns
        -------
        numpy.ndarray
        """
        omega = np.asarray(omega)
        if self.kind == "causal":
            return self.ladder(loss_factor)(omega)
        if self.kind == "hysteretic":
            return 1.0 + 1j * loss_factor * np.sign(np.real(omega))
        if self.kind == "constant":
            return np.full(np.shape(omega), 1.0 + 1j * loss_factor, dtype=complex)
        return 1.0 + 1j * loss_factor * omega / self.reference_omega

    def describe(self) -> str:
        """The law in one line, ``"<kind> damping: <form>"``, for notes and figure titles."""
        if self.kind == "hysteretic":
            return "hysteretic damping: k(1 + i eta sgn omega)"
        if self.kind == "constant":
            return "constant damping: k(1 + i eta)"
        if self.kind == "viscous":
            return f"viscous damping: k(1 + i eta f/f_ref), f_ref = {self.reference_frequency:g} Hz"
        at = "k the static stiffness" if self.stiffness_at == "static" else \
            f"k the storage stiffness at {self.stiffness_at:g} Hz"
        return f"causal damping: generalised Maxwell, eta held over {self.band[0]:g}-{self.band[1]:g} Hz, {at}"

    @classmethod
    def from_table(cls, table: Mapping[str, Any]) -> "Damping":
        """The convention of a ``[track]`` table's ``damping*`` keys (omitted ones take the defaults).

        Parameters
        ----------
        table : mapping
            ``damping`` (a kind), ``damping_reference_frequency`` [Hz], ``damping_band`` ``[f_lo, f_hi]`` [Hz],
            ``damping_stiffness_at`` (``"static"`` or [Hz]).

        Returns
        -------
        Damping
        """
        return cls(kind=table.get("damping", "hysteretic"),
                   reference_frequency=table.get("damping_reference_frequency", 1000.0),
                   band=table.get("damping_band", (20.0, 5000.0)),
                   stiffness_at=table.get("damping_stiffness_at", "static"))

    def table(self) -> dict:
        """The ``[track]`` keys of this convention (`from_table` gives it back); the causal keys only when causal."""
        out: dict = {"damping": self.kind, "damping_reference_frequency": float(self.reference_frequency)}
        if self.kind == "causal":
            out["damping_band"] = [float(self.band[0]), float(self.band[1])]
            out["damping_stiffness_at"] = self.stiffness_at
        return out

    def ladder(self, loss_factor: float, name: str = "") -> CausalLadder:
        """The fitted `CausalLadder` of the ``causal`` kind for `loss_factor` (else `InputError`).

        Parameters
        ----------
        loss_factor : float
            Loss factor ``eta`` [-] held across `band`.
        name : str
            The key of the loss factor, for the message of a loss factor the ladder cannot hold.

        Returns
        -------
        CausalLadder
        """
        if self.kind != "causal":
            raise InputError(f"damping.kind is {self.kind!r}: only 'causal' damping has a Maxwell ladder")
        eta = float(loss_factor)
        law = _fit_ladder(eta, *self.band, self.stiffness_at)
        if law.loss_deviation > CAUSAL_LOSS_RTOL:
            raise InputError(
                f"{name or 'loss factor'} = {eta:g} with damping = \"causal\": a Maxwell ladder cannot hold it across "
                f"{self.band[0]:g}-{self.band[1]:g} Hz (its loss factor is {100 * law.loss_deviation:.0f} % off; the "
                f"limit is {100 * CAUSAL_LOSS_RTOL:.0f} %): give a smaller loss factor, a narrower track.damping_band "
                "or another damping")
        return law

    def dashpot(self, stiffness: float, loss_factor: float) -> float:
        """Viscous dashpot coefficient ``c = eta*k/omega_ref`` [N s/m] (the ``viscous`` kind only, else `InputError`).

        Parameters
        ----------
        stiffness : float
            Real stiffness ``k`` [N/m].
        loss_factor : float
            Loss factor ``eta`` [-] at the reference frequency.

        Returns
        -------
        float
        """
        if self.kind != "viscous":
            raise InputError(
                f"damping.kind is {self.kind!r}: only 'viscous' damping maps exactly to dashpots"
            )
        return loss_factor * stiffness / self.reference_omega
