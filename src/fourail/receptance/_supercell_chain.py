"""The chain of a super-cell at an array of frequencies: its exact rail segments, inner nodes, the condensed
4x4 stiffness between its end nodes and the Floquet propagators (`fourail.receptance.supercell`)."""

from __future__ import annotations

import math

import numpy as np

from ..components.supercell import SupercellTrack
from ..errors import InputError
from ._bay import beam_data, segment_stiffness, solvents

__all__ = ["Chain", "NODE_SNAP"]

NODE_SNAP = 1e-10  # positions closer than this (units of L) are one node


class Chain:
    """Per-call data of a super-cell track at the frequencies `omega` (positions in units of ``L``)."""

    def __init__(self, track: SupercellTrack, omega: np.ndarray) -> None:
        base = track.track
        self.L = base.sleeper_spacing
        self.beam = beam_data(base, omega)
        self.n = omega.size
        self.period = track.length / self.L
        scale = self.L**3 / base.rail.bending_stiffness  # the non-dimensional stiffness of `_bay`
        # fixed nodes of the super-cell: sleepers and dampers, with what they add to the vertical dof
        adds: dict[float, np.ndarray] = {}
        for j, x in enumerate(track.sleeper_positions):
            adds[self.key(x / self.L)] = track.support_stiffness(j, omega) * scale
        for d in track.cell.dampers:
            k = self.key(d.position / self.L)
            adds[k] = adds.get(k, 0.0) + d.stiffness_on_rail(omega, base.damping) * scale
        if not all(np.all(np.isfinite(v)) for v in adds.values()):
            raise InputError("support and damper stiffnesses must be finite at every omega")
        self.adds = adds
        self._segments: dict[float, np.ndarray] = {}
        inner = sorted(k for k in adds if k > 0.0)
        nodes = [0.0, *inner, self.period]
        K = self.assemble(nodes, with_ends=False)
        b = np.r_[0, 1, 2 * len(nodes) - 2, 2 * len(nodes) - 1]
        i = np.setdiff1d(np.arange(2 * len(nodes)), b)
        Kbb, Kbi, Kib, Kii = K[:, b][:, :, b], K[:, b][:, :, i], K[:, i][:, :, b], K[:, i][:, :, i]
        self.k_cell = Kbb - Kbi @ np.linalg.solve(Kii, Kib) if i.size else Kbb
        self.s0 = adds[0.0]
        self.x, self.y = solvents(self.k_cell, self.s0, omega)
        self.z_right = self.k_cell[:, :2, :2] + self.k_cell[:, :2, 2:] @ self.x
        self.z_left = self.k_cell[:, 2:, 2:] + self.k_cell[:, 2:, :2] @ self.y

    @staticmethod
    def key(xi: float) -> float:
        """Position `xi` [units of ``L``] on the grid of `NODE_SNAP` (equal positions, one node)."""
        return float(round(xi / NODE_SNAP) * NODE_SNAP)

    def segment(self, length: float) -> np.ndarray:
        """Non-dimensional stiffness ``(n, 4, 4)`` of a segment of `length` (units of ``L``), cached."""
        key = round(length, 12)
        if key not in self._segments:
            self._segments[key] = segment_stiffness(self.beam, key)
        return self._segments[key]

    def assemble(self, nodes: list[float], with_ends: bool) -> np.ndarray:
        """Chain stiffness ``(n, 2N, 2N)`` over `nodes` (ascending, 0 .. period), inner additions included; the end
        nodes carry the support of sleeper 0 and the semi-infinite tracks if `with_ends`."""
        N = len(nodes)
        K = np.zeros((self.n, 2 * N, 2 * N), dtype=complex)
        for a in range(N - 1):
            k = self.segment(nodes[a + 1] - nodes[a])
            K[:, 2 * a:2 * a + 4, 2 * a:2 * a + 4] += k
        for a in range(1, N - 1):
            add = self.adds.get(self.key(nodes[a]))
            if add is not None:
                K[:, 2 * a, 2 * a] += add
        if with_ends:
            K[:, :2, :2] += self.z_left
            K[:, 0, 0] += self.s0
            K[:, -2:, -2:] += self.z_right
            K[:, -2, -2] += self.s0
        return K

    def nodes_with(self, points: list[float]) -> list[float]:
        """The super-cell's nodes (0 .. period) with `points` (units of ``L``, in ``[0, period)``) added."""
        keys = {0.0, self.key(self.period), *(k for k in self.adds if k > 0.0), *(self.key(p) for p in points)}
        return sorted(keys)

    def split(self, xi: float) -> tuple[int, float]:
        """(super-cell index, position in it, ``0 <= . < period``) of `xi` (units of ``L``)."""
        c = math.floor(xi / self.period)
        local = xi - c * self.period
        if local > self.period - NODE_SNAP:
            c, local = c + 1, 0.0
        elif local < NODE_SNAP:
            local = 0.0
        return c, local
