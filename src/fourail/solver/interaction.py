"""The Fourier-series wheel/rail interaction solver (paper Sections 2.3-2.7).

With the roughness periodic over ``N`` bays, each compressive wheel/rail force
is ``P_l(t) = sum_{n<N} sum_k P[n, l, k] exp(i (k + n/N) Omega0 t)`` (Eq. 9)
and the coefficients of block ``n`` solve, independently of the other blocks
(Eqs. 16, 20-25),

.. math::
    (g^l_{nk} + 1/k_H^l) P^l_{nk} + \\sum_m \\sum_j r^{lj}_{m-k}((m + n/N)\\Omega_0) P^j_{nm}
        = Z_{nk} e^{i (k + n/N) \\beta_0 a_l}
          \\; [- \\sum_j r^{lj}_{-k}(0) W_j \\text{ for } n = 0],

with ``k, m`` in ``-K..K`` (``k, m != 0`` for ``n = 0``, where ``P_00 = W``).
The cross-receptance of wheel ``l`` to the force at wheel ``j`` (initial
positions ``a_l``, ``a_j``) follows from the single-load coefficients as
``r^{lj}_mu(Omega) = r_mu(Omega; a_l - a_j) exp(-i mu beta0 a_j)``.

The coefficient matrices do not depend on the roughness: `InteractionSolver`
keeps them (and, once a block is solved repeatedly, their LU factorisations),
so a new roughness at the same speed and track is a triangular solve
(`InteractionSolver.solve`).
"""

from __future__ import annotations

import time
from typing import Any, Sequence

import numpy as np

from ..components.track import FunctionSupport, Track
from ..components.wheel import Wheel
from ..receptance.moving import PoleSet, check_speed
from ..results.interaction import InteractionResult
from ..roughness.periodic import Roughness, Smooth
from ..errors import MemoryEstimateWarning, issue, noted_warnings
from ..validation import InputError, check_positive, check_wheel_spacing
from ._blocks import BlockSystem, _Block, _BlockAssembly
from .checks import default_reduced_harmonics, regularity_summary, truncation_summary

__all__ = ["InteractionSolver", "solve", "DEFAULT_HARMONICS", "BlockSystem"]

DEFAULT_HARMONICS = 50


class InteractionSolver(_BlockAssembly):
    """Factorised Fourier-series systems of one track, wheel set and speed.

    Parameters
    ----------
    track : Track
        The track (rail, discrete supports, damping).
    wheels : Wheel or sequence of Wheel
        Wheels with their initial positions ``a_l`` [m] (wheel at ``a_l + c t``).
    speed : float
        Running speed ``c`` [m/s], below the critical speed of the track.
    harmonics : int
        Truncation ``K`` (orders ``-K..K`` in every block), 1..400.
    rtol : float
        Quadrature tolerance of the receptances (relative to the static
        deflection scale).
    extra_segments : int or None
        Brillouin-zone segments beyond ``+-K`` in the receptance integrals
        (None: the method's default).
    method : {"auto", "residues", "quadrature"}
        How the moving-load receptance blocks are computed (see
        `fourail.receptance.moving.quasi_receptance_block`).
    poles : PoleSet, optional
        Start the pole search from the Floquet poles of a neighbouring problem
        (the attribute ``poles`` of the previous solver of a chain, which holds
        the poles of every residue block evaluated), each block checked by the
        completeness guard (`fourail.receptance.moving.residue_blocks`).
    """

    def __init__(
        self,
        track: Track,
        wheels: Sequence[Wheel] | Wheel,
        speed: float,
        harmonics: int = DEFAULT_HARMONICS,
        *,
        rtol: float = 1e-8,
        extra_segments: int | None = None,
        method: str = "auto",
        poles: PoleSet | None = None,
    ) -> None:
        if isinstance(wheels, Wheel):
            wheels = [wheels]
        try:
            wheels = tuple(wheels)
        except TypeError:
            raise InputError(f"wheels must be a Wheel or a sequence of Wheel, got {type(wheels).__name__}") from None
        if not wheels:
            raise InputError("wheels: at least one wheel is needed")
        if not all(isinstance(w, Wheel) for w in wheels):
            raise InputError("wheels must be a Wheel or a sequence of Wheel")
        if not isinstance(harmonics, (int, np.integer)) or not (1 <= harmonics <= 400):
            raise InputError(f"solver.harmonics must be an integer in 1..400, got {harmonics!r}")
        self.track = track
        self.wheels = tuple(wheels)
        self.speed = check_positive("motion.speed", speed, "m/s")
        check_speed(track, self.speed)
        self.harmonics = int(harmonics)
        self.rtol, self.extra_segments, self.method = rtol, extra_segments, method
        self.positions = check_wheel_spacing("wheels", [w.position for w in self.wheels])
        self.loads = np.array([w.static_load for w in self.wheels])
        # time responses are real: r_mu(-Omega) = conj r_{-mu}(Omega) (see cross_receptances)
        self._real_time = (track.damping.kind in ("hysteretic", "viscous")
                           and not isinstance(track.support, FunctionSupport))
        self._blocks: dict[float, _Block] = {}
        self._cross_cache: dict[float, np.ndarray] = {}
        self._source: InteractionSolver | None = None  # set by `reduced`
        self._reduced: dict[int, InteractionSolver] = {}
        self.timing = {"receptances": 0.0, "solve": 0.0}  # wall seconds
        self._notes: list = []  # FourailWarning messages issued while computing (receptances, ...)
        if poles is not None and not isinstance(poles, PoleSet):
            raise InputError(f"poles must be a PoleSet (another solver's poles), got {type(poles).__name__}")
        self._start_poles, self.poles = poles, PoleSet()

    def check_resources(self, blocks: int) -> Any:
        """Estimate memory and time of `blocks` blocks (`fourail.resources`); refuse above the limit.

        Above a quarter of the limit or a minute: a `MemoryEstimateWarning`.

        Parameters
        ----------
        blocks : int
            Blocks (values of ``n/N``) with excitation.

        Returns
        -------
        fourail.resources.ResourceEstimate

        Raises
        ------
        InputError
            If the memory estimate exceeds the limit (nothing is computed).
        """
        from ..resources import check_resources, estimate_solve, format_bytes, memory_limit

        est, limit = estimate_solve(blocks, self.harmonics, len(self.wheels)), memory_limit()
        check_resources(est, limit)
        if est.memory_bytes > 0.25 * limit or est.seconds > 60.0:
            issue(f"this solve ({blocks} excited blocks of K = {self.harmonics}) needs about "
                  f"{format_bytes(est.memory_bytes)} of memory and of the order of {est.seconds:.0f} s",
                  MemoryEstimateWarning, stacklevel=3)
        return est

    def _note(self, notes) -> list:  # the warnings noted by this solver, `notes` added (once each)
        self._notes.extend(n for n in dict.fromkeys(notes) if n not in self._notes)
        return self._notes

    @property
    def omega0(self) -> float:
        """Sleeper-passing radian frequency ``Omega0 = 2 pi c / L`` [rad/s]."""
        return self.track.beta0 * self.speed

    @property
    def orders(self) -> np.ndarray:
        """The orders ``k = -K..K``."""
        return np.arange(-self.harmonics, self.harmonics + 1)

    def reduced(self, harmonics: int) -> "InteractionSolver":
        """Solver of truncation ``harmonics < K`` whose blocks are sub-blocks of this one's.

        Its cross receptances are the entries ``|k|, |m| <= harmonics`` of
        this solver's (computed here on first use), so the truncation check
        costs no receptance evaluation. The reduced solver is kept: asking
        again for the same ``harmonics`` returns the same object.

        Parameters
        ----------
        harmonics : int
            Truncation ``K_r`` of the reduced solver, ``1 <= K_r < K``.

        Returns
        -------
        InteractionSolver

        Raises
        ------
        InputError
            If ``harmonics`` is out of range.
        """
        if not isinstance(harmonics, (int, np.integer)) or not (1 <= harmonics < self.harmonics):
            raise InputError(f"reduced harmonics must be in 1..{self.harmonics - 1}, got {harmonics}")
        harmonics = int(harmonics)
        if harmonics not in self._reduced:
            small = InteractionSolver(self.track, self.wheels, self.speed, harmonics, rtol=self.rtol,
                                      extra_segments=self.extra_segments, method=self.method)
            small._source = self
            self._reduced[harmonics] = small
        return self._reduced[harmonics]

    def force_coefficients(
        self, roughness: Roughness | None = None, *, axle_load: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """Roughness and force coefficients of a solution, as arrays.

        Parameters
        ----------
        roughness : Roughness, optional
            Periodic roughness (default smooth rail).
        axle_load : bool
            Include the moving-axle-load excitation (Eq. 20).

        Returns
        -------
        Z : numpy.ndarray
            Complex roughness coefficients ``Z[n, k + K]`` [m], shape ``(N, 2K+1)``.
        P : numpy.ndarray
            Complex force coefficients ``P[n, l, k + K]`` [N], shape
            ``(N, M, 2K+1)``; ``P[0, l, K] = W_l`` with the axle load, else 0.
        """
        roughness = Smooth() if roughness is None else roughness
        L = self.track.sleeper_spacing
        K = self.harmonics
        N = roughness.period_bays(L)
        Z = roughness.coefficients(L, K)  # (N, 2K+1)
        self.check_resources(1 + int(np.count_nonzero(np.any(Z[1:] != 0, axis=1))))
        P = np.zeros((N, len(self.wheels), 2 * K + 1), dtype=complex)
        for n in range(N):
            if n > 0 and not np.any(Z[n]):
                continue  # a block without excitation has the zero solution (if regular)
            P[n] = self.solve_block(n / N, Z[n][None], axle_load=axle_load and n == 0)[0]
        P[0, :, K] = self.loads if axle_load else 0.0
        return Z, P

    def solve(
        self,
        roughness: Roughness | None = None,
        *,
        axle_load: bool = True,
        check_truncation: bool = True,
        check_existence: bool = False,
        existence_points: int = 4,
    ) -> InteractionResult:
        """Solve for the force coefficients with roughness `roughness`.

        Parameters
        ----------
        roughness : Roughness, optional
            Periodic roughness, positive upwards (default smooth rail).
        axle_load : bool
            Include the moving-axle-load excitation (Eq. 20). False gives the
            response to the roughness alone.
        check_truncation : bool
            Also solve with the reduced truncation ``floor(0.8 K)`` (same
            receptances, smaller blocks) and store the change of the dynamic
            force in the result (`InteractionResult.convergence`). Skipped
            for ``K = 1``.
        check_existence : bool
            Also run `existence_check` (paper Eq. 32; evaluates the blocks
            not solved yet) and store it in the result.
        existence_points : int
            Values of ``sigma`` of the existence check.

        Returns
        -------
        InteractionResult
            Frozen data: coefficients, mean displacement, equivalent
            roughness and the checks asked for; it holds no solver.
        """
        roughness = Smooth() if roughness is None else roughness
        with noted_warnings() as noted:
            Z, P = self.force_coefficients(roughness, axle_load=axle_load)
            truncation = self.truncation_checks(Z[None], P[None], axle_load=axle_load)[0] if check_truncation else None
            existence = self.existence_check(existence_points) if check_existence else None
        result = self.build_result(roughness, Z, P, axle_load=axle_load, truncation=truncation, existence=existence,
                                   notes=noted)
        for w in [w for w in result.warnings(check_existence=check_existence) if w not in result.notes]:
            issue(w, stacklevel=2)
        return result

    def build_result(
        self,
        roughness: Roughness,
        Z: np.ndarray,
        P: np.ndarray,
        *,
        axle_load: bool,
        truncation: dict[str, Any] | None = None,
        existence: dict[str, Any] | None = None,
        notes: list | tuple = (),
    ) -> InteractionResult:
        """The `InteractionResult` of coefficients this solver solved.

        Parameters
        ----------
        roughness : Roughness
            The roughness solved for.
        Z : numpy.ndarray
            Its coefficients ``Z[n, k + K]`` [m], shape ``(N, 2K+1)``.
        P : numpy.ndarray
            The force coefficients ``P[n, l, k + K]`` [N], shape ``(N, M, 2K+1)``.
        axle_load : bool
            Whether ``P`` includes the moving-axle-load excitation.
        truncation, existence : dict, optional
            Results of `truncation_checks` and `existence_check` to store.
        notes : sequence of WarningMessage
            Warnings issued while solving (added to those of every earlier
            solve of this solver: its receptances are shared).

        Returns
        -------
        InteractionResult
        """
        blk = self._block(0.0)
        mean = np.einsum("ljm,jm->l", blk.row0, P[0])  # Eq. (19)
        keep, rhs = blk.keep, blk.axle_rhs
        z = rhs * np.exp(-1j * (keep * self.track.beta0)[None, :] * self.positions[:, None])  # Eq. (33)
        pos = keep > 0
        return InteractionResult(
            speed=self.speed, sleeper_spacing=self.track.sleeper_spacing, harmonics=self.harmonics,
            wheels=self.wheels, roughness=roughness, period_bays=int(Z.shape[0]), coefficients=P,
            roughness_coefficients=Z, axle_load=axle_load, mean_rail_displacement=mean,
            equivalent_orders=keep[pos].copy(), equivalent_coefficients=z[:, pos],
            truncation=truncation, existence=existence, notes=tuple(self._note(notes)),
        )

    def truncation_checks(
        self, Z: np.ndarray, P: np.ndarray, *, axle_load: bool, reduced: int | None = None
    ) -> list[dict[str, Any] | None]:
        """Truncation check of solutions: the change of the dynamic force when ``K`` is reduced.

        The roughness lines with ``|k| <= K_r`` are solved again with the
        sub-blocks ``|k|, |m| <= K_r`` (the receptances are reused); the
        relative RMS change of the common components is reported per wheel
        (see `fourail.solver.checks.truncation_summary`).

        Parameters
        ----------
        Z : numpy.ndarray
            Complex ``(R, N, 2K+1)`` roughness coefficients [m] of ``R`` solutions.
        P : numpy.ndarray
            Their force coefficients, ``(R, N, M, 2K+1)`` [N].
        axle_load : bool
            Whether ``P`` includes the moving-axle-load excitation.
        reduced : int, optional
            ``K_r`` (default ``floor(0.8 K)``).

        Returns
        -------
        list of dict or None
            One summary per solution; None for ``K = 1`` (no reduced truncation).
        """
        K = self.harmonics
        if K < 2 and reduced is None:
            return [None] * len(Z)
        Kr = default_reduced_harmonics(K, reduced)
        small = self.reduced(Kr)
        R, N = Z.shape[:2]
        Zr = Z[:, :, K - Kr:K + Kr + 1]
        Pr = np.zeros((R, N, len(self.wheels), 2 * Kr + 1), dtype=complex)
        for n in range(N):
            rows = np.arange(R) if n == 0 else np.nonzero(np.any(Zr[:, n] != 0, axis=1))[0]
            if rows.size:
                Pr[rows, n] = small.solve_block(n / N, Zr[rows, n], axle_load=axle_load and n == 0)
        dynamic = np.ones(Z.shape[1:], dtype=bool)
        dynamic[0, K] = False
        return [truncation_summary(P[r], Pr[r], dynamic, Kr, Z[r] != 0) for r in range(R)]

    def solve_many(self, Z: np.ndarray, *, axle_load: bool = False) -> np.ndarray:
        """Force coefficients for many roughness inputs of one block at once.

        Parameters
        ----------
        Z : numpy.ndarray
            Complex ``(R, N, 2K+1)`` roughness coefficients (``R`` inputs of
            period ``N`` bays).
        axle_load : bool
            Add the moving-axle-load excitation to block 0.

        Returns
        -------
        numpy.ndarray
            Complex ``(R, N, M, 2K+1)`` force coefficients [N].
        """
        Z = np.asarray(Z, dtype=complex)
        R, N, nk_all = Z.shape
        K = self.harmonics
        if nk_all != 2 * K + 1:
            raise InputError(f"roughness coefficients need 2K+1 = {2 * K + 1} orders, got {nk_all}")
        out = np.zeros((R, N, len(self.wheels), nk_all), dtype=complex)
        for n in range(N):
            out[:, n] = self.solve_block(n / N, Z[:, n], axle_load=axle_load and n == 0)
        if axle_load:
            out[:, 0, :, K] = self.loads
        return out

    def solve_block(self, sigma: float, Z: np.ndarray, *, axle_load: bool = False) -> np.ndarray:
        """Force coefficients of one block for many roughness inputs.

        Parameters
        ----------
        sigma : float
            Fractional frequency ``n/N`` of the block, ``0 <= sigma < 1``.
        Z : numpy.ndarray
            Complex ``(R, 2K+1)`` roughness coefficients ``Z_{nk}`` [m] of the
            block (orders ``k = -K..K``).
        axle_load : bool
            Add the moving-axle-load excitation (``sigma = 0`` only; the
            returned ``k = 0`` entry is then ``W``, else 0).

        Returns
        -------
        numpy.ndarray
            Complex ``(R, M, 2K+1)`` force coefficients ``P^l_{nk}`` [N].
        """
        Z = np.asarray(Z, dtype=complex)
        K = self.harmonics
        if Z.ndim != 2 or Z.shape[1] != 2 * K + 1:
            raise InputError(f"roughness coefficients of a block need shape (R, 2K+1 = {2 * K + 1}), got {Z.shape}")
        if axle_load and sigma != 0.0:
            raise InputError("the moving-axle-load excitation belongs to block sigma = 0")
        blk = self._block(sigma)
        t0 = time.perf_counter()
        R, M = Z.shape[0], len(self.wheels)
        kk = blk.keep
        phase = np.exp(1j * np.outer(self.positions, (kk + blk.sigma) * self.track.beta0))
        rhs = Z[:, kk + K][:, None, :] * phase[None]
        if axle_load:
            rhs = rhs + blk.axle_rhs[None]
        x = blk.solve(rhs.reshape(R, -1).T)
        out = np.zeros((R, M, 2 * K + 1), dtype=complex)
        out[:, :, kk + K] = x.T.reshape(R, M, kk.size)
        if axle_load:
            out[:, :, K] = self.loads
        self.timing["solve"] += time.perf_counter() - t0
        return out

    def existence_check(self, points: int = 8, *, rtol: float = 1e-6, extra_segments: int | None = None) -> dict:
        """Regularity of the Eq. (32) matrices over ``sigma`` in ``[0, 1)``.

        For ``sigma = 0`` the reduced matrix of Eq. (27) (``k != 0``) is used,
        the rigid wheel receptance being undefined at 0 Hz. Blocks already
        solved are reused; the others are evaluated together (and in
        conjugate pairs) with the tolerance ``rtol``.

        Parameters
        ----------
        points : int
            Number of values ``sigma = i / points``.
        rtol : float
            Quadrature tolerance of the blocks not solved yet.
        extra_segments : int, optional
            Brillouin-zone segments of the blocks not solved yet.

        Returns
        -------
        dict
            See `fourail.solver.checks.regularity_summary`.
        """
        if not isinstance(points, (int, np.integer)) or points < 1:
            raise InputError(f"existence check points must be an integer >= 1, got {points!r}")
        sig = np.arange(points) / points
        keys = [round(float(s), 12) for s in sig]
        missing = [k for k in keys if k not in self._blocks]
        other = InteractionSolver(self.track, self.wheels, self.speed, self.harmonics, rtol=rtol,
                                  extra_segments=extra_segments, method=self.method) if missing else None
        if other is not None:  # the blocks not solved yet, evaluated together (and in conjugate pairs)
            other.prepare(missing)
        matrices = [(self._blocks[k] if k in self._blocks else other._block(k)).matrix for k in keys]
        return regularity_summary(sig, matrices)

    def __repr__(self) -> str:
        return (f"InteractionSolver({len(self.wheels)} wheel(s), {self.speed:g} m/s, K = {self.harmonics}, "
                f"{len(self._blocks)} block(s) assembled)")


def solve(
    track: Track,
    wheels: Sequence[Wheel] | Wheel,
    speed: float,
    roughness: Roughness | None = None,
    harmonics: int = DEFAULT_HARMONICS,
    **kwargs: Any,
) -> InteractionResult:
    """Solve one case: track, wheels, speed, roughness.

    Parameters
    ----------
    track : Track
        The track.
    wheels : Wheel or sequence of Wheel
        The wheels with their initial positions [m].
    speed : float
        Running speed [m/s].
    roughness : Roughness, optional
        Periodic roughness, positive upwards (default smooth rail).
    harmonics : int
        Truncation ``K``.
    **kwargs
        Passed to `InteractionSolver` (``rtol``, ``extra_segments``, ``method``).

    Returns
    -------
    InteractionResult
    """
    return InteractionSolver(track, wheels, speed, harmonics, **kwargs).solve(roughness)
