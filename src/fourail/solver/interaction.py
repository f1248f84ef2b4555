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
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..arrays import sorted_unique
from ..receptance.moving import check_speed, quasi_receptance_blocks
from ..roughness.periodic import Roughness, Smooth
from ..components.track import FunctionSupport, Track
from ..validation import InputError, check_positive
from ..components.wheel import Wheel

__all__ = ["InteractionSolver", "solve", "DEFAULT_HARMONICS"]

DEFAULT_HARMONICS = 50


@dataclass
class _Block:
    sigma: float
    matrix: np.ndarray
    keep: np.ndarray  # k indices (with k=0 removed for n = 0)
    axle_rhs: np.ndarray | None  # -sum_j r^{lj}_{-k}(0) W_j, shape (M, len(keep)) for n = 0
    row0: np.ndarray | None  # r^{lj}_{m}(m Omega0) for k = 0 (mean rail displacement), shape (M, M, 2K+1)
    lu: tuple | None = None  # LU factorisation, made when the block is solved a third time
    solves: int = 0

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """``A^-1 rhs`` (rhs of shape (n,) or (n, R)).

        The first two solves use ``numpy.linalg.solve`` (a single case or a
        sweep needs no more, and ``scipy.linalg`` takes a third of a second to
        import); from the third on, the LU factorisation is kept and re-used.
        """
        self.solves += 1
        if self.lu is None and self.solves <= 2:
            return np.linalg.solve(self.matrix, rhs)
        from scipy import linalg

        if self.lu is None:
            self.lu = linalg.lu_factor(self.matrix, check_finite=False)
        return linalg.lu_solve(self.lu, rhs, check_finite=False)


class InteractionSolver:
    """Factorised Fourier-series systems of one track, wheel set and speed.

    Parameters
    ----------
    track : Track
    wheels : sequence of Wheel
        Wheels with their initial positions ``a_l`` [m] (wheel at ``a_l + c t``).
    speed : float
        Running speed ``c`` [m/s].
    harmonics : int
        Truncation ``K`` (orders ``-K..K`` in every block).
    rtol : float
        Quadrature tolerance of the receptances (relative to the static
        deflection scale).
    extra_segments : int or None
        Brillouin-zone segments beyond ``+-K`` in the receptance integrals
        (None: the method's default).
    method : {"auto", "residues", "quadrature"}
        How the moving-load receptance blocks are computed (see
        `fourail.receptance.moving.quasi_receptance_block`).
    """

    def __init__(
        self,
        track: Track,
        wheels: Sequence[Wheel],
        speed: float,
        harmonics: int = DEFAULT_HARMONICS,
        *,
        rtol: float = 1e-8,
        extra_segments: int | None = None,
        method: str = "auto",
    ) -> None:
        if not wheels:
            raise InputError("wheels: at least one wheel is needed")
        if not isinstance(harmonics, (int, np.integer)) or not (1 <= harmonics <= 400):
            raise InputError(f"solver.harmonics must be an integer in 1..400, got {harmonics!r}")
        self.track = track
        self.wheels = tuple(wheels)
        self.speed = check_positive("motion.speed", speed, "m/s")
        check_speed(track, self.speed)
        self.harmonics = int(harmonics)
        self.rtol = rtol
        self.extra_segments = extra_segments
        self.method = method
        pos = np.array([w.position for w in self.wheels])
        if sorted_unique(np.round(pos, 9)).size != pos.size:
            raise InputError("wheels: two wheels have the same position")
        self.positions = pos
        self.loads = np.array([w.static_load for w in self.wheels])
        # time responses are real: r_mu(-Omega) = conj r_{-mu}(Omega) (see cross_receptances)
        self._real_time = (track.damping.kind in ("hysteretic", "viscous")
                           and not isinstance(track.support, FunctionSupport))
        self._blocks: dict[float, _Block] = {}
        self._cross_cache: dict[float, np.ndarray] = {}
        self._source: InteractionSolver | None = None  # set by `reduced`
        self.timing = {"receptances": 0.0, "solve": 0.0}  # wall seconds

    # -- geometry --------------------------------------------------------
    @property
    def omega0(self) -> float:
        """Sleeper-passing radian frequency ``Omega0 = 2 pi c / L`` [rad/s]."""
        return self.track.beta0 * self.speed

    @property
    def orders(self) -> np.ndarray:
        return np.arange(-self.harmonics, self.harmonics + 1)

    def _offsets(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.positions[:, None] - self.positions[None, :]
        uniq, inv = sorted_unique(np.round(d, 12), return_inverse=True)
        return uniq, inv.reshape(d.shape)

    # -- blocks -----------------------------------------------------------
    def reduced(self, harmonics: int) -> "InteractionSolver":
        """Solver of truncation ``harmonics < K`` whose blocks are sub-blocks of this one's.

        Its cross receptances are the entries ``|k|, |m| <= harmonics`` of
        this solver's (computed here on first use), so the truncation check
        costs no receptance evaluation.
        """
        if not (1 <= harmonics < self.harmonics):
            raise InputError(f"reduced harmonics must be in 1..{self.harmonics - 1}, got {harmonics}")
        small = InteractionSolver(self.track, self.wheels, self.speed, harmonics, rtol=self.rtol,
                                  extra_segments=self.extra_segments, method=self.method)
        small._source = self
        return small

    def cross_receptances(self, sigma: float) -> np.ndarray:
        """``C[l, j, k, m] = r^{lj}_{m-k}((m + sigma) Omega0)`` [m/N], k, m in -K..K.

        When the track's response is real in time (hysteretic or viscous
        damping, no user-function support) the blocks ``sigma`` and ``1 -
        sigma`` are conjugate mirror images,
        ``C_{1-sigma}[l, j, k, m] = conj C_sigma[l, j, -1-k, -1-m]``
        (from ``r_mu(-Omega; d) = conj r_{-mu}(Omega; d)``): one evaluation on
        the orders ``-K-1..K`` serves both, and the second is taken from the
        cache.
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
        """Cross receptances of the blocks `keys` (rounded sigmas), evaluated together."""
        t0 = time.perf_counter()
        K = self.harmonics
        uniq, inv = self._offsets()
        for pair in (False, True):
            group = [k for k in keys if (self._real_time and k not in (0.0, 0.5)) == pair]
            if not group:
                continue
            k = np.arange(-K - 1, K + 1) if pair else self.orders
            Es = quasi_receptance_blocks(
                self.track, self.speed, group, k, offsets=uniq,
                rtol=self.rtol, extra_segments=self.extra_segments, method=self.method,
            )
            # exp(-i (m - k) beta0 a_j) = exp(i k beta0 a_j) exp(-i m beta0 a_j)
            ph = np.exp(1j * self.track.beta0 * np.outer(self.positions, k))  # (M, n)
            phase = ph[None, :, :, None] * np.conj(ph)[None, :, None, :]
            for key, E in zip(group, Es):
                C = E[inv] * phase
                if pair:
                    self._cross_cache[round(1.0 - key, 12)] = np.conj(C[:, :, -2::-1, -2::-1])
                    C = C[:, :, 1:, 1:]
                self._cross_cache[key] = C
        self.timing["receptances"] += time.perf_counter() - t0

    def prepare(self, sigmas: Sequence[float]) -> None:
        """Factorise the blocks `sigmas` (fractions ``n/N``), their receptances evaluated together.

        Equivalent to calling `block` for each, but the receptance blocks not
        yet known are computed in one pass (one pole search for all of them),
        and of each conjugate pair ``sigma``, ``1 - sigma`` only one is
        evaluated.
        """
        keys = sorted({round(float(s), 12) for s in sigmas})
        for key in keys:
            if not (0.0 <= key < 1.0):
                raise InputError(f"block sigma must satisfy 0 <= sigma < 1, got {key!r}")
        if self._source is None:
            todo, seen = [], set()
            for key in keys:
                if key in self._cross_cache or key in seen:
                    continue
                todo.append(key)
                seen.add(key)
                if self._real_time:
                    seen.add(round(1.0 - key, 12))  # comes with its partner
            if todo:
                self._compute_cross(todo)
        elif keys:
            self._source.prepare(keys)
        for key in keys:
            self.block(key)

    def wheel_diagonal(self, sigma: float) -> np.ndarray:
        """``g^l((k + sigma) Omega0) + 1/k_H^l`` [m/N], shape (M, 2K+1); NaN where omega = 0."""
        om = (self.orders + sigma) * self.omega0
        out = np.empty((len(self.wheels), om.size), dtype=complex)
        nz = om != 0
        for l, w in enumerate(self.wheels):
            out[l, nz] = w.wheel_receptance(om[nz]) + w.contact_receptance()
            out[l, ~nz] = np.nan
        return out

    def assemble(self, sigma: float, C: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Coefficient matrix of Eq. (22)/(24)/(32) for block ``sigma``.

        Returns the matrix (wheel-major: row ``l*len(keep) + i``), the kept
        orders ``keep`` and the cross receptances ``C``.
        """
        if C is None:
            C = self.cross_receptances(sigma)
        K = self.harmonics
        keep = self.orders if sigma != 0.0 else self.orders[self.orders != 0]
        idx = keep + K
        M = len(self.wheels)
        nk = idx.size
        A = C[:, :, idx][:, :, :, idx].transpose(0, 2, 1, 3).reshape(M * nk, M * nk).copy()
        diag = self.wheel_diagonal(sigma)[:, idx].reshape(-1)
        A[np.arange(M * nk), np.arange(M * nk)] += diag
        return A, keep, C

    def block(self, sigma: float) -> _Block:
        """The factorised block of fractional frequency ``sigma = n/N``."""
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

    def axle_load_excitation(self) -> tuple[np.ndarray, np.ndarray]:
        """Moving-axle-load excitation of Eq. (20), ``-sum_j r^{lj}_{-k}(0) W_j`` [m].

        Returns
        -------
        orders : numpy.ndarray
            ``k = -K..K`` without 0.
        excitation : numpy.ndarray
            Complex, shape ``(M, 2K)``: the right-hand side of wheel ``l`` at order ``k``.
        """
        blk = self.block(0.0)
        return blk.keep.copy(), blk.axle_rhs.copy()

    # -- solving ------------------------------------------------------------
    def solve(self, roughness: Roughness | None = None, *, axle_load: bool = True):
        """Solve for the force coefficients with roughness `roughness`.

        Parameters
        ----------
        roughness : Roughness, optional
            Periodic roughness (default smooth rail).
        axle_load : bool
            Include the moving-axle-load excitation (Eq. 20). False gives the
            response to the roughness alone.

        Returns
        -------
        fourail.results.interaction.InteractionResult
        """
        from ..results.interaction import InteractionResult

        roughness = Smooth() if roughness is None else roughness
        L = self.track.sleeper_spacing
        K = self.harmonics
        N = roughness.period_bays(L)
        Z = roughness.coefficients(L, K)  # (N, 2K+1)
        P = np.zeros((N, len(self.wheels), 2 * K + 1), dtype=complex)
        for n in range(N):
            if n > 0 and not np.any(Z[n]):
                continue  # a block without excitation has the zero solution (if regular)
            P[n] = self.solve_block(n / N, Z[n][None], axle_load=axle_load and n == 0)[0]
        if axle_load:
            P[0, :, K] = self.loads
        else:
            P[0, :, K] = 0.0
        return InteractionResult(
            solver=self, roughness=roughness, period_bays=N, coefficients=P,
            roughness_coefficients=Z, axle_load=axle_load,
        )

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
        blk = self.block(sigma)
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

    # -- existence and uniqueness (Eq. 32) -----------------------------------
    def existence_check(self, points: int = 8, *, rtol: float = 1e-6, extra_segments: int | None = None) -> dict:
        """Regularity of the Eq. (32) matrices over ``sigma`` in ``[0, 1)``.

        Returns a dict with the sampled ``sigma``, the smallest singular value
        and the condition number of each (rows scaled by their diagonal), and
        their worst values. For ``sigma = 0`` the reduced matrix of Eq. (27)
        (``k != 0``) is used, the rigid wheel receptance being undefined at 0 Hz.
        """
        sig = np.arange(points) / points
        keys = [round(float(s), 12) for s in sig]
        missing = [k for k in keys if k not in self._blocks]
        other = None
        if missing:
            # the blocks not solved yet, evaluated together (and in conjugate pairs)
            other = InteractionSolver(self.track, self.wheels, self.speed, self.harmonics,
                                      rtol=rtol, extra_segments=extra_segments, method=self.method)
            other.prepare(missing)
        smin, cond = [], []
        for key in keys:
            A = (self._blocks[key] if key in self._blocks else other.block(key)).matrix
            d = np.abs(np.diag(A))
            As = A / d[:, None]
            sv = np.linalg.svd(As, compute_uv=False)
            smin.append(float(sv[-1]))
            cond.append(float(sv[0] / sv[-1]))
        return {
            "sigma": sig.tolist(),
            "smallest_singular_value": smin,
            "condition_number": cond,
            "worst_smallest_singular_value": min(smin),
            "worst_condition_number": max(cond),
        }


def solve(
    track: Track,
    wheels: Sequence[Wheel] | Wheel,
    speed: float,
    roughness: Roughness | None = None,
    harmonics: int = DEFAULT_HARMONICS,
    **kwargs,
):
    """Solve one case: track, wheels, speed, roughness (see `InteractionSolver`)."""
    if isinstance(wheels, Wheel):
        wheels = [wheels]
    return InteractionSolver(track, wheels, speed, harmonics, **kwargs).solve(roughness)
