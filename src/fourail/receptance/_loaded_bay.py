"""The loaded bay of the stationary transfer receptance, between the semi-infinite tracks on either side.

The track on either side acts on the bay's end nodes with the stiffnesses
``K11 + K12 X`` (right) and ``K22 + K21 Y`` (left) of the solvents of `_bay`;
the loaded bay, split at the load point, is a 6x6 linear system per
frequency. Positions in units of ``L``; conventions of `_bay`.
"""

from __future__ import annotations

import math

import numpy as np

from ..components.track import Track
from ._bay import beam_data, segment_stiffness, solvents

__all__ = ["BaySolver", "response"]


# A position closer than this fraction of L to a node is taken to be on the node.
_NODE_SNAP = 1e-10


class BaySolver:
    """Per-call data at the frequencies `omega`: beam, bay stiffness, solvents, and caches of segments and loads."""

    def __init__(self, track: Track, omega: np.ndarray):
        self.beam = beam_data(track, omega)
        self.n = omega.size
        self._cache: dict[float, np.ndarray] = {}
        self._loads: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self.k_bay = self.segment(1.0)
        self.x, self.y = solvents(self.k_bay, self.beam.support, omega)
        self.z_right = self.k_bay[:, :2, :2] + self.k_bay[:, :2, 2:] @ self.x
        self.z_left = self.k_bay[:, 2:, 2:] + self.k_bay[:, 2:, :2] @ self.y
        self.s = np.zeros((self.n, 2, 2), dtype=complex)
        self.s[:, 0, 0] = self.beam.support

    def segment(self, length: float) -> np.ndarray:
        """Non-dimensional stiffness ``(n, 4, 4)`` of a segment of `length` (units of ``L``), cached."""
        key = float(length)
        if key not in self._cache:
            self._cache[key] = segment_stiffness(self.beam, key)
        return self._cache[key]

    def load_nodes(self, xi0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nodal ``[w, psi]`` ``(n, 2)`` at 0, the load point `xi0` (``0 <= xi0 < 1``) and 1 for a unit load, cached."""
        if xi0 not in self._loads:
            self._loads[xi0] = self._solve_load(xi0)
        return self._loads[xi0]

    def _solve_load(self, xi0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        f = np.zeros((self.n, 2), dtype=complex)
        f[:, 0] = 1.0
        if xi0 == 0.0:
            u0 = np.linalg.solve(self.z_left + self.z_right + self.s, f[..., None])[..., 0]
            return u0, u0, np.einsum("nij,nj->ni", self.x, u0)
        ka, kb = self.segment(xi0), self.segment(1.0 - xi0)
        big = np.zeros((self.n, 6, 6), dtype=complex)
        big[:, :2, :2] = self.z_left + self.s + ka[:, :2, :2]
        big[:, :2, 2:4] = ka[:, :2, 2:]
        big[:, 2:4, :2] = ka[:, 2:, :2]
        big[:, 2:4, 2:4] = ka[:, 2:, 2:] + kb[:, :2, :2]
        big[:, 2:4, 4:] = kb[:, :2, 2:]
        big[:, 4:, 2:4] = kb[:, 2:, :2]
        big[:, 4:, 4:] = kb[:, 2:, 2:] + self.s + self.z_right
        rhs = np.zeros((self.n, 6, 1), dtype=complex)
        rhs[:, 2, 0] = 1.0
        u = np.linalg.solve(big, rhs)[..., 0]
        return u[:, :2], u[:, 2:4], u[:, 4:]

    def interior(self, left: np.ndarray, right: np.ndarray, a: float, b: float) -> np.ndarray:
        """Vertical displacement at distance `a` right of a node and `b` left of the next (units of ``L``)."""
        kc, kd = self.segment(a), self.segment(b)
        mat = kc[:, 2:, 2:] + kd[:, :2, :2]
        rhs = -(np.einsum("nij,nj->ni", kc[:, 2:, :2], left) + np.einsum("nij,nj->ni", kd[:, :2, 2:], right))
        return np.linalg.solve(mat, rhs[..., None])[:, 0, 0]


def _power(m: np.ndarray, p: int) -> np.ndarray:
    return np.linalg.matrix_power(m, p) if p > 0 else np.broadcast_to(np.eye(2), m.shape)


def _snap(xi: float) -> tuple[int, float]:
    """Split a position in units of L into (bay index, fraction in [0, 1))."""
    j = math.floor(xi)
    frac = xi - j
    if frac < _NODE_SNAP:
        frac = 0.0
    elif frac > 1.0 - _NODE_SNAP:
        j, frac = j + 1, 0.0
    return j, frac


def response(solver: BaySolver, xr: float, xl: float) -> np.ndarray:
    """Non-dimensional ``w`` per frequency at `xr` for a unit load at `xl` (units of ``L``)."""
    j0, xi0 = _snap(xl)
    shift = float(j0)
    u0, ua, u1 = solver.load_nodes(xi0)
    m, xi = _snap(xr - shift)
    if m == 0:
        if xi == xi0:
            return ua[:, 0]
        if xi == 0.0:
            return u0[:, 0]
        if xi < xi0:
            return solver.interior(u0, ua, xi, xi0 - xi)
        return solver.interior(ua, u1, xi - xi0, 1.0 - xi)
    if m >= 1:
        um = np.einsum("nij,nj->ni", _power(solver.x, m - 1), u1)
        if xi == 0.0:
            return um[:, 0]
        up = np.einsum("nij,nj->ni", solver.x, um)
        return solver.interior(um, up, xi, 1.0 - xi)
    # m <= -1: node m is |m| bays left of node 0
    up = np.einsum("nij,nj->ni", _power(solver.y, -m - 1), u0)  # node m + 1
    um = np.einsum("nij,nj->ni", solver.y, up)
    if xi == 0.0:
        return um[:, 0]
    return solver.interior(um, up, xi, 1.0 - xi)
