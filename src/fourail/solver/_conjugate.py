r"""Real form of a block whose unknowns come in conjugate pairs.

For ``sigma = 0`` and a damping law with real time responses, ``r(-omega) = conj r(omega)``, the receptances
and the wheel diagonal of orders ``k`` and ``-k`` are conjugate: the block matrix obeys ``A[J, J] = conj(A)``,
``J`` the order reflection ``k -> -k`` within each wheel (``k = 0`` is not an unknown of that block). For a
right-hand side with ``b[J] = conj(b)`` (a real roughness, the axle load) the solution has ``x[J] = conj(x)``;
with ``x_p = a + i c`` and ``x_q = a - i c`` for each pair ``(p, q = J p)`` the rows ``p`` are the real system

.. math::
    \begin{pmatrix} \mathrm{Re}\, U & -\mathrm{Im}\, V \\ \mathrm{Im}\, U & \mathrm{Re}\, V \end{pmatrix}
    \begin{pmatrix} a \\ c \end{pmatrix} = \begin{pmatrix} \mathrm{Re}\, b_p \\ \mathrm{Im}\, b_p \end{pmatrix},
    \qquad U = A_{pp} + A_{pq}, \quad V = A_{pp} - A_{pq},

of the complex system's size ``n``, whose LU factorisation is a quarter of the flops. Any right-hand side is
``b = b_1 + i b_2`` with ``b_1 = (b + conj(b[J]))/2`` and ``b_2 = (b - conj(b[J]))/(2 i)`` both of that kind,
solved as two real columns. The transformation is orthogonal (up to a factor ``sqrt 2``): the real system is as
well conditioned as the complex one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: A block is taken as conjugate-symmetric when ``A conj(v[J])`` and ``conj(A v)[J]`` of a random ``v`` agree to
#: this fraction of their largest entry (rounding is ~1e-15; a damping law without real time responses differs
#: by the order of its loss factors).
SYMMETRY_RTOL = 1e-11


@dataclass(frozen=True, eq=False)
class RealForm:
    """The real ``n x n`` matrix of a conjugate-symmetric block and its pairs ``(p[t], q[t])`` of unknowns."""

    p: np.ndarray
    q: np.ndarray
    matrix: np.ndarray

    def rhs(self, b: np.ndarray) -> np.ndarray:
        """The real ``(n, 2R)`` right-hand sides of complex ``(n, R)`` ones (``b_1`` then ``b_2`` columns)."""
        bp, bq = b[self.p], np.conj(b[self.q])
        both = np.concatenate([0.5 * (bp + bq), -0.5j * (bp - bq)], axis=1)
        return np.concatenate([both.real, both.imag])

    def solution(self, y: np.ndarray, pairs: np.ndarray | None = None, at: np.ndarray | None = None) -> np.ndarray:
        """Complex ``(n, R)`` solutions of real ``(n, 2R)`` ones; `pairs`, `at`: of the sub-system of those
        pairs (`indices`), returned at the unknowns `at` (closed under ``J``)."""
        h = y.shape[0] // 2
        R = y.shape[1] // 2
        z = y[:h] + 1j * y[h:]  # a + i c of b_1 (first R columns) and of b_2
        z1, z2 = z[:, :R], z[:, R:]
        p, q = (self.p, self.q) if pairs is None else (self.p[pairs], self.q[pairs])
        x = np.empty((self.matrix.shape[0], R), dtype=complex)
        x[p] = z1 + 1j * z2
        x[q] = np.conj(z1) + 1j * np.conj(z2)
        return x if at is None else x[at]

    def indices(self, inner: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """The pairs whose unknowns are in `inner` and their rows and columns here; None unless `inner` is
        closed under ``J`` (a sub-system of whole pairs)."""
        member = np.zeros(self.matrix.shape[0], dtype=bool)
        member[inner] = True
        pairs = np.flatnonzero(member[self.p])
        if not (np.all(member[self.q[pairs]]) and 2 * pairs.size == np.count_nonzero(member) == len(inner)):
            return None
        return pairs, np.concatenate([pairs, pairs + self.p.size])


def partners(keep: np.ndarray, sigma: float, wheels: int) -> np.ndarray | None:
    """Wheel-major index of each unknown's mirror ``k -> -k`` (``sigma = 0``), or None where there is none
    (other ``sigma``, orders not closed under the reflection, or ``k = 0`` among them)."""
    if sigma != 0.0 or np.any(keep == 0):
        return None
    pos = {int(k): i for i, k in enumerate(keep)}
    try:
        mirror = np.array([pos[-int(k)] for k in keep])
    except KeyError:
        return None
    nk = keep.size
    return (np.arange(wheels)[:, None] * nk + mirror[None, :]).ravel()


def real_form(A: np.ndarray, partner: np.ndarray | None, keep: np.ndarray) -> RealForm | None:
    """The `RealForm` of block matrix `A` (wheel-major, orders `keep`) with mirrors `partner`, or None if
    ``A[J, J] = conj(A)`` does not hold (checked on a random vector, `SYMMETRY_RTOL`)."""
    if partner is None:
        return None
    n = A.shape[0]
    v = np.random.default_rng(20261225).standard_normal((n, 2)) @ np.array([1.0, 1j])
    w, w_mirror = A @ v, A @ np.conj(v[partner])
    scale = max(float(np.max(np.abs(w))), float(np.max(np.abs(w_mirror))))
    if not (np.isfinite(scale) and scale > 0.0
            and np.max(np.abs(w_mirror[partner] - np.conj(w))) <= SYMMETRY_RTOL * scale):
        return None
    nk = keep.size
    p = np.flatnonzero(np.tile(keep > 0, n // nk))
    q = partner[p]
    App, Apq = A[np.ix_(p, p)], A[np.ix_(p, q)]
    U, V = App + Apq, App - Apq
    return RealForm(p, q, np.block([[U.real, -V.imag], [U.imag, V.real]]))
