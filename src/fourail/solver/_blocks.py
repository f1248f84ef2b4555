"""The block systems of the solver: one coefficient matrix per fractional frequency ``sigma = n/N``.

`_BlockAssembly` (the base of `InteractionSolver`) computes the cross
receptances of the wheels, block by block or many at once, and assembles
the blocks; `_Block` holds the assembled matrix of paper Eq. (22)/(24) of one block, the
orders it keeps, the moving-axle-load right-hand side and the receptance row
of the mean rail displacement (Eq. 19) for ``sigma = 0``, and, once it has
been solved a third time, its LU factorisation. `BlockSystem` is the read-only
public view `InteractionSolver.block` hands out.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from ..arrays import sorted_unique
from ..receptance.moving import quasi_receptance_blocks
from ..validation import InputError

if TYPE_CHECKING:  # pragma: no cover
    from ..components.track import Track

__all__ = ["BlockSystem"]


@dataclass(frozen=True)
class BlockSystem:
    """The coefficient matrix of one block (paper Eqs. 22, 24 and 32), read-only.

    Attributes
    ----------
    sigma : float
        Fractional frequency ``n/N`` of the block, ``0 <= sigma < 1``.
    matrix : numpy.ndarray
        Complex ``(M * len(orders), M * len(orders))`` matrix [m/N],
        wheel-major (row ``l * len(orders) + i`` is wheel ``l``, order
        ``orders[i]``).
    orders : numpy.ndarray
        The orders ``k`` the block solves for (``k = 0`` removed for
        ``sigma = 0``, where ``P_00 = W``).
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

    def public(self) -> BlockSystem:
        """The read-only public view of this block."""
        return BlockSystem(sigma=self.sigma, matrix=_read_only(self.matrix), orders=_read_only(self.keep))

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


def assemble_matrix(C: np.ndarray, diagonal: np.ndarray, keep: np.ndarray, harmonics: int) -> np.ndarray:
    """Matrix of Eq. (22)/(24): cross receptances ``C`` on the kept orders plus the wheel diagonal.

    Parameters
    ----------
    C : numpy.ndarray
        ``C[l, j, k, m]`` [m/N], orders ``-K..K``.
    diagonal : numpy.ndarray
        ``g^l + 1/k_H^l`` [m/N], shape ``(M, 2K+1)``.
    keep : numpy.ndarray
        Orders kept.
    harmonics : int
        ``K``.

    Returns
    -------
    numpy.ndarray
        Wheel-major matrix (row ``l*len(keep) + i``).
    """
    idx = keep + harmonics
    M = C.shape[0]
    nk = idx.size
    A = C[:, :, idx][:, :, :, idx].transpose(0, 2, 1, 3).reshape(M * nk, M * nk).copy()
    A[np.arange(M * nk), np.arange(M * nk)] += diagonal[:, idx].reshape(-1)
    return A


class _BlockAssembly:
    """Cross receptances and block matrices of `InteractionSolver` (its base class).

    Needs the attributes ``track``, ``wheels``, ``speed``, ``harmonics``,
    ``rtol``, ``extra_segments``, ``method``, ``positions``, ``loads``,
    ``orders``, ``omega0``, ``_real_time``, ``_blocks``, ``_cross_cache``,
    ``_source``, ``_start_poles``, ``poles`` and ``timing`` set by `InteractionSolver`.
    """

    track: "Track"

    def _offsets(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.positions[:, None] - self.positions[None, :]
        uniq, inv = sorted_unique(np.round(d, 12), return_inverse=True)
        return uniq, inv.reshape(d.shape)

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
                poles=self._start_poles, found=self.poles,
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

        Parameters
        ----------
        sigmas : sequence of float
            Fractional frequencies ``n/N``, each in ``[0, 1)``.

        Raises
        ------
        InputError
            If a ``sigma`` is outside ``[0, 1)``.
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
            self._block(key)

    def wheel_diagonal(self, sigma: float) -> np.ndarray:
        """``g^l((k + sigma) Omega0) + 1/k_H^l`` [m/N], shape (M, 2K+1); NaN where omega = 0.

        Parameters
        ----------
        sigma : float
            Fractional frequency ``n/N`` of the block.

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
        """Coefficient matrix of Eq. (22)/(24)/(32) for block ``sigma``.

        Parameters
        ----------
        sigma : float
            Fractional frequency ``n/N`` of the block.
        C : numpy.ndarray, optional
            Its cross receptances (`cross_receptances`), computed when omitted.

        Returns
        -------
        matrix : numpy.ndarray
            Wheel-major: row ``l*len(keep) + i``.
        keep : numpy.ndarray
            The kept orders (``k = 0`` removed for ``sigma = 0``).
        C : numpy.ndarray
            The cross receptances.
        """
        if C is None:
            C = self.cross_receptances(sigma)
        keep = self.orders if sigma != 0.0 else self.orders[self.orders != 0]
        return assemble_matrix(C, self.wheel_diagonal(sigma), keep, self.harmonics), keep, C

    def _block(self, sigma: float) -> _Block:
        """The (private) block of ``sigma``, assembled on first use."""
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
        sigma : float
            Fractional frequency ``n/N``, ``0 <= sigma < 1``.

        Returns
        -------
        BlockSystem
            ``sigma``, the matrix and the orders it solves for.
        """
        return self._block(sigma).public()

    def axle_load_excitation(self) -> tuple[np.ndarray, np.ndarray]:
        """Moving-axle-load excitation of Eq. (20), ``-sum_j r^{lj}_{-k}(0) W_j`` [m].

        Returns
        -------
        orders : numpy.ndarray
            ``k = -K..K`` without 0.
        excitation : numpy.ndarray
            Complex, shape ``(M, 2K)``: the right-hand side of wheel ``l`` at order ``k``.
        """
        blk = self._block(0.0)
        return blk.keep.copy(), blk.axle_rhs.copy()

    # -- solving ------------------------------------------------------------
