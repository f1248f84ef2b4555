r"""The Fourier-series wheel/rail interaction solver (paper Sections 2.3-2.7).

With the roughness periodic over ``N`` bays, each compressive force is ``P_l(t) = sum_{n<N} sum_k P[n, l, k]
exp(i (k + n/N) Omega0 t)`` (Eq. 9), and block ``n`` solves on its own (Eqs. 16, 20-25)

.. math::
    (g^l_{nk} + 1/k_H^l) P^l_{nk} + \sum_m \sum_j r^{lj}_{m-k}((m + n/N)\Omega_0) P^j_{nm}
        = Z_{nk} e^{i (k + n/N) \beta_0 a_l}
          \; [- \sum_j r^{lj}_{-k}(0) W_j \text{ for } n = 0],

with ``k, m`` in ``-K..K`` (``k, m != 0`` for ``n = 0``, where ``P_00 = W``) and ``r^{lj}_mu(Omega) =
r_mu(Omega; a_l - a_j) exp(-i mu beta0 a_j)``. The matrices do not depend on the roughness: `InteractionSolver`
keeps them and their LU factors. Derivation: ``docs/theory.md``, section 5.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import Any, Sequence

import numpy as np

from ..arrays import sorted_unique
from ..components.supercell import SupercellTrack
from ..components.track import FunctionSupport, Track
from ..components.wheel import Wheel
from ..errors import MemoryEstimateWarning, issue, noted_warnings
from ..receptance.moving import check_speed, quasi_receptance_blocks
from ..results.interaction import Existence, InteractionResult
from ..roughness.periodic import Roughness, Smooth
from ..settings import SolverSettings
from ..errors import InputError
from ..validation import check_integer, check_positive, check_wheel_spacing
from ._conjugate import RealForm, partners, real_form
from .checks import default_reduced_harmonics, regularity_summary, truncation_summary

__all__ = ["InteractionSolver", "BlockSystem", "prepare_together"]




@dataclass(frozen=True)
class BlockSystem:
    """The coefficient matrix of one block (paper Eqs. 22, 24 and 32), read-only.

    Attributes
    ----------
    sigma : float (fractional frequency ``n/N`` of the block, ``0 <= sigma < 1``)
    matrix : numpy.ndarray
        Complex square matrix [m/N], wheel-major (row ``l * len(orders) + i``: wheel ``l``, order ``orders[i]``).
    orders : numpy.ndarray
        The orders ``k`` solved for (``k = 0`` removed for ``sigma = 0``, where ``P_00 = W``).
    """

    sigma: float
    matrix: np.ndarray
    orders: np.ndarray

    def __repr__(self) -> str:
        n = self.matrix.shape[0]
        return f"BlockSystem(sigma={self.sigma:g}, {n}x{n}, orders {int(self.orders[0])}..{int(self.orders[-1])})"


def _read_only(a: np.ndarray) -> np.ndarray:
    v = a.view()
    v.setflags(write=False)
    return v


@dataclass
class _Block:
    sigma: float
    matrix: np.ndarray
    keep: np.ndarray  # k indices (with k=0 removed for n = 0)
    axle_rhs: np.ndarray | None  # -sum_j r^{lj}_{-k}(0) W_j, shape (M, len(keep)) for n = 0
    row0: np.ndarray | None  # r^{lj}_{m}(m Omega0) for k = 0 (mean rail displacement), shape (M, M, 2K+1)
    lu: tuple | None = None  # LU factorisation, made when the block is solved a third time
    solves: int = 0
    real: Any = None  # its `RealForm` (False where it has none), made on the first solve

    def public(self) -> BlockSystem:
        return BlockSystem(sigma=self.sigma, matrix=_read_only(self.matrix), orders=_read_only(self.keep))

    def real_form(self) -> RealForm | None:
        """The real form of a conjugate-symmetric block (``sigma = 0``, real time responses), else None."""
        if self.real is None:
            M = self.matrix.shape[0] // self.keep.size
            self.real = real_form(self.matrix, partners(self.keep, self.sigma, M), self.keep) or False
        return self.real or None

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """``A^-1 rhs`` (in real form where the block has one); LU factors kept from the third solve on (one or two
        solves spare importing scipy.linalg)."""
        self.solves += 1
        rf = self.real_form()
        A, b = (self.matrix, rhs) if rf is None else (rf.matrix, rf.rhs(rhs))
        if self.lu is None and self.solves <= 2:
            x = np.linalg.solve(A, b)
        else:
            from scipy import linalg

            if self.lu is None:
                self.lu = linalg.lu_factor(A, check_finite=False)
            x = linalg.lu_solve(self.lu, b, check_finite=False)
        return x if rf is None else rf.solution(x)

    def solve_split(self, rhs: np.ndarray, inner: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(A^-1 rhs, A11^-1 rhs_1)`` with ``A11`` the rows and columns `inner`: `_split` of the real system
        where the block has a real form and `inner` is closed under the order reflection, else of the complex."""
        self.solves += 1
        rf = self.real_form()
        sub = None if rf is None else rf.indices(inner)
        if sub is None:
            return _split(self.matrix, rhs, inner)
        pairs, rows = sub
        x, y1 = _split(rf.matrix, rf.rhs(rhs), rows)
        return rf.solution(x), rf.solution(y1, pairs, inner)


def _split(A: np.ndarray, rhs: np.ndarray, inner: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(A^-1 rhs, A11^-1 rhs_1)``: one factorisation of ``A11`` and one of its Schur complement ``S = A22 -
    A21 A11^-1 A12``, in place of factorising ``A`` and ``A11``."""
    mask = np.ones(A.shape[0], dtype=bool)
    mask[inner] = False
    outer = np.flatnonzero(mask)  # (not np.setdiff1d: its np.unique imports numpy.ma)
    A12, A21 = A[np.ix_(inner, outer)], A[np.ix_(outer, inner)]
    both = np.linalg.solve(A[np.ix_(inner, inner)], np.concatenate([A12, rhs[inner]], axis=1))
    Y, y1 = both[:, :outer.size], both[:, outer.size:]
    x2 = np.linalg.solve(A[np.ix_(outer, outer)] - A21 @ Y, rhs[outer] - A21 @ y1)
    x = np.empty_like(rhs)
    x[inner], x[outer] = y1 - Y @ x2, x2
    return x, y1


def assemble_matrix(C: np.ndarray, diagonal: np.ndarray, keep: np.ndarray, harmonics: int) -> np.ndarray:
    """Wheel-major matrix of Eq. (22)/(24): cross receptances ``C`` on the kept orders plus the wheel diagonal.

    Parameters
    ----------
    C : numpy.ndarray (``C[l, j, k, m]`` [m/N], orders ``-K..K``)
    diagonal : numpy.ndarray
        ``g^l + 1/k_H^l`` [m/N], shape ``(M, 2K+1)``.
    keep : numpy.ndarray (orders kept)
    harmonics : int (``K``)

    Returns
    -------
    numpy.ndarray
    """
    idx = keep + harmonics
    M = C.shape[0]
    nk = idx.size
    A = C[:, :, idx][:, :, :, idx].transpose(0, 2, 1, 3).reshape(M * nk, M * nk).copy()
    A[np.arange(M * nk), np.arange(M * nk)] += diagonal[:, idx].reshape(-1)
    return A



class InteractionSolver:
    """Factorised Fourier-series systems of one track, wheel set and speed.

    Parameters
    ----------
    track : Track or SupercellTrack
        The track (rail, discrete supports, damping); a `SupercellTrack` repeats every ``S_L`` and its blocks
        are in harmonics of ``c/S_L`` (``L`` below reads ``S_L``; the roughness period a whole number of
        super-cells).
    wheels : Wheel or sequence of Wheel
        Wheels with their initial positions ``a_l`` [m] (wheel at ``a_l + c t``).
    speed : float
        Running speed ``c`` [m/s], below the critical speed of the track.
    harmonics : int, optional
        Truncation ``K`` (orders ``-K..K`` in every block), 1..400; replaces ``settings.harmonics``.
    settings : SolverSettings, optional
        Truncation, receptance method and tolerances (default: `SolverSettings()`).
    """

    def __init__(
        self,
        track: Track,
        wheels: Sequence[Wheel] | Wheel,
        speed: float,
        harmonics: int | None = None,
        *,
        settings: SolverSettings | None = None,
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
        if settings is not None and not isinstance(settings, SolverSettings):
            raise InputError(f"settings must be a SolverSettings, got {type(settings).__name__}")
        self.settings = (settings or SolverSettings()).with_harmonics(harmonics)
        self.track = track
        self.wheels = tuple(wheels)
        self.speed = check_positive("motion.speed", speed, "m/s")
        check_speed(track, self.speed)
        self.harmonics = self.settings.harmonics
        self.positions = check_wheel_spacing("wheels", [w.position for w in self.wheels])
        self.loads = np.array([w.static_load for w in self.wheels])
        # time responses are real: r_mu(-Omega) = conj r_{-mu}(Omega) (see cross_receptances)
        self._real_time = (track.damping.real_time
                           and not (isinstance(track, Track) and isinstance(track.support, FunctionSupport)))
        self._blocks: dict[float, _Block] = {}
        self._cross_cache: dict[float, np.ndarray] = {}
        self._source: InteractionSolver | None = None  # set by `reduced`
        self._reduced: dict[int, InteractionSolver] = {}
        self.timing = {"receptances": 0.0, "solve": 0.0}  # wall seconds
        self._notes: list = []  # FourailWarning messages issued while computing (receptances, ...)

    def check_resources(self, blocks: int) -> Any:
        """Estimate memory and time of `blocks` blocks; refuse above the memory limit, warn above a quarter or a minute.

        Parameters
        ----------
        blocks : int
            Blocks (values of ``n/N``) with excitation.

        Returns
        -------
        fourail.resources.ResourceEstimate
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

    def _offsets(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.positions[:, None] - self.positions[None, :]
        uniq, inv = sorted_unique(np.round(d, 12), return_inverse=True)
        return uniq, inv.reshape(d.shape)

    def cross_receptances(self, sigma: float) -> np.ndarray:
        """``C[l, j, k, m] = r^{lj}_{m-k}((m + sigma) Omega0)`` [m/N], k, m in -K..K, complex ``(M, M, 2K+1, 2K+1)``.

        For a response real in time (hysteretic or viscous damping) the blocks ``sigma`` and ``1 - sigma`` are
        mirror images, ``C_{1-sigma}[l, j, k, m] = conj C_sigma[l, j, -1-k, -1-m]``: one evaluation serves both.

        Parameters
        ----------
        sigma : float (fractional frequency ``n/N`` of the block)

        Returns
        -------
        numpy.ndarray
        """
        key = round(float(sigma), 12)
        if self._source is not None:
            parent = self._source
            if key not in parent._cross_cache:
                parent.block(key)
            cut = slice(parent.harmonics - self.harmonics, parent.harmonics + self.harmonics + 1)
            return parent._cross_cache[key][:, :, cut, cut]
        if key not in self._cross_cache:
            self._compute_cross([key])
        return self._cross_cache[key]

    def _compute_cross(self, keys: Sequence[float]) -> None:
        t0 = time.perf_counter()
        for request, meta in self._cross_requests(keys):
            self._store_cross(meta, quasi_receptance_blocks(*request))
        self.timing["receptances"] += time.perf_counter() - t0

    def _cross_requests(self, keys: Sequence[float]) -> list[tuple]:
        """``(request, meta)`` per group of `keys`: the `quasi_receptance_blocks` arguments and what
        `_store_cross` needs (the conjugate pairs' blocks carry one order more)."""
        K = self.harmonics
        uniq, inv = self._offsets()
        out = []
        for pair in (False, True):
            group = [k for k in keys if (self._real_time and k not in (0.0, 0.5)) == pair]
            if not group:
                continue
            k = np.arange(-K - 1, K + 1) if pair else self.orders
            out.append(((self.track, self.speed, group, k, None, uniq, self.settings), (pair, group, k, inv)))
        return out

    def _store_cross(self, meta: tuple, Es: list) -> None:
        pair, group, k, inv = meta
        # exp(-i (m - k) beta0 a_j) = exp(i k beta0 a_j) exp(-i m beta0 a_j)
        ph = np.exp(1j * self.track.beta0 * np.outer(self.positions, k))  # (M, n)
        phase = ph[None, :, :, None] * np.conj(ph)[None, :, None, :]
        for key, E in zip(group, Es):
            C = E[inv] * phase
            if pair:
                self._cross_cache[round(1.0 - key, 12)] = np.conj(C[:, :, -2::-1, -2::-1])
                C = C[:, :, 1:, 1:]
            self._cross_cache[key] = C

    def _missing(self, keys: Sequence[float]) -> list[float]:
        """The keys whose receptances are not cached (one of each conjugate pair)."""
        todo, seen = [], set()
        for key in keys:
            if key in self._cross_cache or key in seen:
                continue
            todo.append(key)
            seen.add(key)
            if self._real_time:
                seen.add(round(1.0 - key, 12))  # comes with its partner
        return todo

    def prepare(self, sigmas: Sequence[float]) -> None:
        """Assemble the blocks `sigmas`, their missing receptances evaluated in one pass (one of each conjugate pair).

        Parameters
        ----------
        sigmas : sequence of float (fractional frequencies ``n/N``, each in ``[0, 1)``)
        """
        keys = _block_keys(sigmas)
        if self._source is None:
            todo = self._missing(keys)
            if todo:
                self._compute_cross(todo)
        elif keys:
            self._source.prepare(keys)
        for key in keys:
            self._block(key)

    def wheel_diagonal(self, sigma: float) -> np.ndarray:
        """``g^l((k + sigma) Omega0) + 1/k_H^l`` [m/N], shape (M, 2K+1); NaN where omega = 0.

        Parameters
        ----------
        sigma : float (fractional frequency ``n/N`` of the block)

        Returns
        -------
        numpy.ndarray
        """
        om = (self.orders + sigma) * self.omega0
        out = np.empty((len(self.wheels), om.size), dtype=complex)
        nz = om != 0
        for l, w in enumerate(self.wheels):
            out[l, nz] = w.wheel_receptance(om[nz]) + w.contact_receptance()
            out[l, ~nz] = np.nan
        return out

    def assemble(self, sigma: float, C: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Coefficient matrix of Eq. (22)/(24)/(32) for block `sigma`.

        Parameters
        ----------
        sigma : float (fractional frequency ``n/N`` of the block)
        C : numpy.ndarray, optional
            Its cross receptances (`cross_receptances`), computed when omitted.

        Returns
        -------
        matrix, keep, C : numpy.ndarray
            The wheel-major matrix, the kept orders (``k = 0`` removed for ``sigma = 0``) and the cross receptances.
        """
        if C is None:
            C = self.cross_receptances(sigma)
        keep = self.orders if sigma != 0.0 else self.orders[self.orders != 0]
        return assemble_matrix(C, self.wheel_diagonal(sigma), keep, self.harmonics), keep, C

    def _block(self, sigma: float) -> _Block:
        """The private block of `sigma`, assembled on first use."""
        key = round(float(sigma), 12)
        if key in self._blocks:
            return self._blocks[key]
        A, keep, C = self.assemble(key)
        if not np.all(np.isfinite(A)):
            raise InputError(
                f"the block matrix of sigma = {key:g} has non-finite entries (receptances or wheel "
                "receptance at these frequencies): check the track and wheel data"
            )
        axle = row0 = None
        if key == 0.0:
            K = self.harmonics
            # moving-axle-load excitation: -sum_j r^{lj}_{-k}(0) W_j  (column m = 0)
            axle = -np.einsum("ljk,j->lk", C[:, :, keep + K, K], self.loads)
            row0 = C[:, :, K, :]
        blk = _Block(sigma=key, matrix=A, keep=keep, axle_rhs=axle, row0=row0)
        self._blocks[key] = blk
        return blk

    def block(self, sigma: float) -> BlockSystem:
        """The coefficient matrix of block ``sigma = n/N`` (assembled on first use), read-only.

        Parameters
        ----------
        sigma : float (fractional frequency ``n/N``, ``0 <= sigma < 1``)

        Returns
        -------
        BlockSystem
        """
        return self._block(sigma).public()

    def axle_load_excitation(self) -> tuple[np.ndarray, np.ndarray]:
        """Moving-axle-load excitation of Eq. (20), ``-sum_j r^{lj}_{-k}(0) W_j`` [m].

        Returns
        -------
        orders, excitation : numpy.ndarray
            ``k = -K..K`` without 0, and the complex ``(M, 2K)`` right-hand side of wheel ``l`` at order ``k``.
        """
        blk = self._block(0.0)
        return blk.keep.copy(), blk.axle_rhs.copy()

    @property
    def omega0(self) -> float:
        """Sleeper-passing radian frequency ``Omega0 = 2 pi c / L`` [rad/s]."""
        return self.track.beta0 * self.speed

    @property
    def orders(self) -> np.ndarray:
        """The orders ``k = -K..K``."""
        return np.arange(-self.harmonics, self.harmonics + 1)

    def reduced(self, harmonics: int) -> "InteractionSolver":
        """Solver of truncation ``harmonics < K`` on sub-blocks of this one's (kept, one per ``K_r``).

        Its cross receptances are entries of this solver's: a truncation check costs no receptance evaluation.

        Parameters
        ----------
        harmonics : int (truncation ``K_r`` of the reduced solver, ``1 <= K_r < K``)

        Returns
        -------
        InteractionSolver
        """
        if not isinstance(harmonics, (int, np.integer)) or not (1 <= harmonics < self.harmonics):
            raise InputError(f"reduced harmonics must be in 1..{self.harmonics - 1}, got {harmonics}")
        harmonics = int(harmonics)
        if harmonics not in self._reduced:
            small = InteractionSolver(self.track, self.wheels, self.speed, harmonics, settings=self.settings)
            small._source = self
            self._reduced[harmonics] = small
        return self._reduced[harmonics]

    def force_coefficients(
        self, roughness: Roughness | None = None, *, axle_load: bool = True, reduced: int | None = None
    ) -> tuple[np.ndarray, ...]:
        """Roughness and force coefficients of a solution, as arrays.

        Parameters
        ----------
        roughness : Roughness, optional
            Periodic roughness (default smooth rail).
        axle_load : bool
            Include the moving-axle-load excitation (Eq. 20).
        reduced : int, optional
            Also the forces of truncation ``K_r`` (the truncation check, ``1 <= K_r < K``), from the same
            factorisations: each block's ``|k| <= K_r`` sub-block is the reduced solver's block.

        Returns
        -------
        Z, P : numpy.ndarray
            Complex ``Z[n, k + K]`` [m] and ``P[n, l, k + K]`` [N] (``P[0, l, K] = W_l`` with the axle load);
            with `reduced`, also ``Pr[n, l, k + K_r]`` [N].
        """
        roughness = Smooth() if roughness is None else roughness
        L = self.track.period
        K = self.harmonics
        N = roughness.period_bays(L)
        Z = roughness.coefficients(L, K)  # (N, 2K+1)
        self.check_resources(1 + int(np.count_nonzero(np.any(Z[1:] != 0, axis=1))))
        P = np.zeros((N, len(self.wheels), 2 * K + 1), dtype=complex)
        Pr = None if reduced is None else np.zeros((N, len(self.wheels), 2 * reduced + 1), dtype=complex)
        for n in range(N):
            if n > 0 and not np.any(Z[n]):
                continue  # a block without excitation has the zero solution (if regular)
            if Pr is None:
                P[n] = self.solve_block(n / N, Z[n][None], axle_load=axle_load and n == 0)[0]
            else:
                full, small = self.solve_block(n / N, Z[n][None], axle_load=axle_load and n == 0, reduced=reduced)
                P[n], Pr[n] = full[0], small[0]
        P[0, :, K] = self.loads if axle_load else 0.0
        return (Z, P) if Pr is None else (Z, P, Pr)

    def excited_blocks(self, roughness: Roughness | None = None) -> list[float]:
        """The blocks ``sigma = n/N`` that `solve` evaluates for `roughness` (block 0 and the excited others).

        Parameters
        ----------
        roughness : Roughness, optional (default smooth rail)

        Returns
        -------
        list of float
        """
        roughness = Smooth() if roughness is None else roughness
        N = roughness.period_bays(self.track.period)
        Z = roughness.coefficients(self.track.period, self.harmonics)
        return [n / N for n in range(N) if n == 0 or np.any(Z[n])]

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
            Include the moving-axle-load excitation (Eq. 20); False: the response to the roughness alone.
        check_truncation : bool
            Also solve with ``K_r = floor(0.8 K)`` (same receptances) and store the change of the dynamic force
            (`InteractionResult.convergence`); skipped for ``K = 1``.
        check_existence : bool
            Also run `existence_check` (paper Eq. 32) and store it in the result.
        existence_points : int (values of ``sigma`` of the existence check)

        Returns
        -------
        InteractionResult
            Frozen data: coefficients, mean displacement, equivalent roughness and the checks asked for.
        """
        roughness = Smooth() if roughness is None else roughness
        with noted_warnings() as noted:
            if check_truncation and self.harmonics >= 2:  # both truncations from one factorisation per block
                Kr = default_reduced_harmonics(self.harmonics)
                Z, P, Pr = self.force_coefficients(roughness, axle_load=axle_load, reduced=Kr)
                truncation = self._truncation_summaries(Z[None], P[None], Pr[None], Kr)[0]
            else:
                Z, P = self.force_coefficients(roughness, axle_load=axle_load)
                truncation = None
            existence = self.existence_check(existence_points) if check_existence else None
        result = self.build_result(roughness, Z, P, axle_load=axle_load, truncation=truncation, existence=existence,
                                   notes=noted)
        for w in [w for w in result.warnings() if w not in result.notes]:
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
        existence: Existence | None = None,
        notes: list | tuple = (),
    ) -> InteractionResult:
        """The `InteractionResult` of coefficients this solver solved.

        Parameters
        ----------
        roughness : Roughness
        Z, P : numpy.ndarray
            Its coefficients ``Z[n, k + K]`` [m] and the forces ``P[n, l, k + K]`` [N].
        axle_load : bool (whether ``P`` includes the moving-axle-load excitation)
        truncation, existence : dict, optional (results of `truncation_checks` and `existence_check` to store)
        notes : sequence of WarningMessage
            Warnings issued while solving (added to those of the solver's earlier solves: they share receptances).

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
            speed=self.speed, sleeper_spacing=self.track.period, harmonics=self.harmonics,
            supercell_bays=self.track.cell.bays if isinstance(self.track, SupercellTrack) else 1,
            wheels=self.wheels, roughness=roughness, period_bays=int(Z.shape[0]), coefficients=P,
            roughness_coefficients=Z, axle_load=axle_load, mean_rail_displacement=mean,
            equivalent_orders=keep[pos].copy(), equivalent_coefficients=z[:, pos],
            truncation=truncation, existence=existence, notes=tuple(self._note(notes)),
        )

    def truncation_checks(
        self, Z: np.ndarray, P: np.ndarray, *, axle_load: bool, reduced: int | None = None
    ) -> list[dict[str, Any] | None]:
        """Truncation checks of ``R`` solutions: lines ``|k| <= K_r`` solved again on the sub-blocks.

        Parameters
        ----------
        Z, P : numpy.ndarray
            Complex roughness ``(R, N, 2K+1)`` [m] and force ``(R, N, M, 2K+1)`` [N] coefficients.
        axle_load : bool (whether ``P`` includes the moving-axle-load excitation)
        reduced : int, optional
            ``K_r`` (default ``floor(0.8 K)``).

        Returns
        -------
        list of dict or None
            One `fourail.solver.checks.truncation_summary` per solution; None for ``K = 1``.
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
        return self._truncation_summaries(Z, P, Pr, Kr)

    def _truncation_summaries(self, Z: np.ndarray, P: np.ndarray, Pr: np.ndarray, Kr: int) -> list[dict[str, Any]]:
        """`truncation_summary` of each of ``R`` solutions ``P`` (``K``) and ``Pr`` (``K_r``)."""
        dynamic = np.ones(Z.shape[1:], dtype=bool)
        dynamic[0, self.harmonics] = False
        return [truncation_summary(P[r], Pr[r], dynamic, Kr, Z[r] != 0) for r in range(len(Z))]

    def solve_many(self, Z: np.ndarray, *, axle_load: bool = False) -> np.ndarray:
        """Force coefficients for many roughness inputs of one period at once.

        Parameters
        ----------
        Z : numpy.ndarray
            Complex ``(R, N, 2K+1)`` roughness coefficients [m] (``R`` inputs of period ``N`` bays).
        axle_load : bool (add the moving-axle-load excitation to block 0)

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

    def solve_block(self, sigma: float, Z: np.ndarray, *, axle_load: bool = False,
                    reduced: int | None = None) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
        """Force coefficients of one block for many roughness inputs.

        Parameters
        ----------
        sigma : float (fractional frequency ``n/N`` of the block, ``0 <= sigma < 1``)
        Z : numpy.ndarray
            Complex ``(R, 2K+1)`` roughness coefficients ``Z_{nk}`` [m], orders ``k = -K..K``.
        axle_load : bool
            Add the moving-axle-load excitation (``sigma = 0`` only; the ``k = 0`` entry is then ``W``).
        reduced : int, optional
            Also the forces of truncation ``K_r`` (``1 <= K_r < K``) on the block's ``|k| <= K_r`` sub-block, whose
            right-hand side is the same roughness and axle load there (`_Block.solve_split`).

        Returns
        -------
        numpy.ndarray
            Complex ``(R, M, 2K+1)`` force coefficients ``P^l_{nk}`` [N]; with `reduced`, also the
            ``(R, M, 2K_r+1)`` ones of ``K_r``.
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
        if reduced is not None:
            if not (isinstance(reduced, (int, np.integer)) and 1 <= reduced < K):
                raise InputError(f"reduced harmonics must be in 1..{K - 1}, got {reduced!r}")
            near = np.abs(kk) <= reduced
            inner = (np.arange(M)[:, None] * kk.size + np.flatnonzero(near)[None, :]).ravel()
            x, y = blk.solve_split(rhs.reshape(R, -1).T, inner)
            small = np.zeros((R, M, 2 * reduced + 1), dtype=complex)
            small[:, :, kk[near] + reduced] = y.T.reshape(R, M, int(near.sum()))
            if axle_load:
                small[:, :, reduced] = self.loads
        else:
            x = blk.solve(rhs.reshape(R, -1).T)
        out = np.zeros((R, M, 2 * K + 1), dtype=complex)
        out[:, :, kk + K] = x.T.reshape(R, M, kk.size)
        if axle_load:
            out[:, :, K] = self.loads
        self.timing["solve"] += time.perf_counter() - t0
        return out if reduced is None else (out, small)

    def existence_check(self, points: int = 8, settings: SolverSettings | None = None) -> Existence:
        """Regularity of the Eq. (32) matrices over ``sigma`` in ``[0, 1)``, solved blocks reused.

        For ``sigma = 0`` the reduced matrix of Eq. (27) (``k != 0``): the rigid wheel receptance is undefined at 0 Hz.

        Parameters
        ----------
        points : int (number of values ``sigma = i / points``)
        settings : SolverSettings, optional
            For the blocks not solved yet (default: this solver's, ``rtol = 1e-6``, the methods' own segments).

        Returns
        -------
        fourail.results.Existence
        """
        check_integer("existence check points", points)
        sig = np.arange(points) / points
        keys = [round(float(s), 12) for s in sig]
        missing = [k for k in keys if k not in self._blocks]
        if settings is None:
            settings = replace(self.settings, rtol=1e-6, extra_segments=None)
        other = InteractionSolver(self.track, self.wheels, self.speed, self.harmonics,
                                  settings=settings) if missing else None
        if other is not None:  # the blocks not solved yet, evaluated together (and in conjugate pairs)
            other.prepare(missing)
        matrices = [(self._blocks[k] if k in self._blocks else other._block(k)).matrix for k in keys]
        return regularity_summary(sig, matrices)

    def __repr__(self) -> str:
        return (f"InteractionSolver({len(self.wheels)} wheel(s), {self.speed:g} m/s, K = {self.harmonics}, "
                f"{len(self._blocks)} block(s) assembled)")


def _block_keys(sigmas: Sequence[float]) -> list[float]:
    keys = sorted({round(float(s), 12) for s in sigmas})
    for key in keys:
        if not (0.0 <= key < 1.0):
            raise InputError(f"block sigma must satisfy 0 <= sigma < 1, got {key!r}")
    return keys


def prepare_together(solvers: Sequence[InteractionSolver], sigmas: Sequence[Sequence[float]]) -> None:
    """`InteractionSolver.prepare` of several solvers (neighbouring study points), their receptances evaluated
    in one pass: the Floquet poles of every point's blocks by one Newton iteration where the problems allow it
    (`fourail.receptance.moving.quasi_receptance_blocks_batch`); each solver's blocks as its own `prepare`
    makes them (to rounding).

    Parameters
    ----------
    solvers : sequence of InteractionSolver
    sigmas : sequence of sequence of float
        Per solver, its blocks' fractional frequencies ``n/N``, each in ``[0, 1)`` (`excited_blocks`).
    """
    from ..receptance.moving import quasi_receptance_blocks_batch

    if len(sigmas) != len(solvers):
        raise InputError(f"prepare_together needs one list of blocks per solver, got {len(sigmas)} for "
                         f"{len(solvers)}")
    keys = [_block_keys(sg) for sg in sigmas]
    t0 = time.perf_counter()
    pending = [(s, r) for s, k in zip(solvers, keys) if s._source is None
               for r in s._cross_requests(s._missing(k))]
    for (solver, (_, meta)), Es in zip(pending, quasi_receptance_blocks_batch([r for _, (r, _) in pending])):
        solver._store_cross(meta, Es)
    share = (time.perf_counter() - t0) / max(1, len({id(s) for s, _ in pending}))
    for solver in {id(s): s for s, _ in pending}.values():
        solver.timing["receptances"] += share
    for solver, k in zip(solvers, keys):
        solver.prepare(k)
