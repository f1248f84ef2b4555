"""Stationary receptances of a track whose supports and rail dampers repeat every ``S`` bays.

The super-cell (sleeper 0 at ``x = 0``, its ``S`` bays, the sleepers ``1 ..
S-1`` and the dampers inside it) is a chain of exact rail segments
(`fourail.receptance._bay.segment_stiffness`) whose inner nodes carry the
support stiffness ``k_s,j(omega)`` of their sleeper or the stiffness
``Z(omega)`` of a damper; condensing the inner nodes gives the super-cell's
4x4 dynamic stiffness ``K_c`` between its end nodes, and Floquet's theorem
with the period ``S_L`` gives, as for one bay (``docs/theory.md`` Section
4), the propagators ``X``, ``Y`` of the waves decaying to the right and to
the left by cyclic reduction on ``K21 + (K11 + K22 + S_0) X + K12 X^2 = 0``
(``S_0 = diag(k_s,0, 0)``, the support of the shared sleeper 0). A load at
``x_F`` acts on the chain of its own super-cell, closed at both ends by
the semi-infinite tracks (``K11 + K12 X`` and ``K22 + K21 Y``); the end
nodes of the other super-cells follow by powers of ``X`` and ``Y``, and
their inner nodes by the chain with those end values. Every response point
and the load point are nodes of their super-cell's chain.

Conventions of `fourail.receptance.stationary`: SI units, ``exp(+i omega
t)``, displacement and load positive downwards, ``x = 0`` on sleeper 0.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..components.supercell import SupercellTrack
from ..errors import InputError
from ._bay import beam_data, check_omega, check_pairs, segment_stiffness, solvents
from ._loaded_bay import _power

__all__ = ["supercell_transfer_receptance", "supercell_floquet_multipliers"]

_NODE_SNAP = 1e-10  # positions closer than this (units of L) are one node


class _Chain:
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
            adds[self._key(x / self.L)] = track.support_stiffness(j, omega) * scale
        for d in track.cell.dampers:
            k = self._key(d.position / self.L)
            adds[k] = adds.get(k, 0.0) + d.stiffness_on_rail(omega, base.damping) * scale
        if not all(np.all(np.isfinite(v)) for v in adds.values()):
            raise InputError("support and damper stiffnesses must be finite at every omega")
        self.adds = adds
        self._segments: dict[float, np.ndarray] = {}
        inner = sorted(k for k in adds if k > 0.0)
        nodes = [0.0, *inner, self.period]
        K = self._assemble(nodes, with_ends=False)
        b = np.r_[0, 1, 2 * len(nodes) - 2, 2 * len(nodes) - 1]
        i = np.setdiff1d(np.arange(2 * len(nodes)), b)
        Kbb, Kbi, Kib, Kii = K[:, b][:, :, b], K[:, b][:, :, i], K[:, i][:, :, b], K[:, i][:, :, i]
        self.k_cell = Kbb - Kbi @ np.linalg.solve(Kii, Kib) if i.size else Kbb
        self.s0 = adds[0.0]
        self.x, self.y = solvents(self.k_cell, self.s0, omega)
        self.z_right = self.k_cell[:, :2, :2] + self.k_cell[:, :2, 2:] @ self.x
        self.z_left = self.k_cell[:, 2:, 2:] + self.k_cell[:, 2:, :2] @ self.y

    @staticmethod
    def _key(xi: float) -> float:
        return float(round(xi / _NODE_SNAP) * _NODE_SNAP)

    def segment(self, length: float) -> np.ndarray:
        """Non-dimensional stiffness ``(n, 4, 4)`` of a segment of `length` (units of ``L``), cached."""
        key = round(length, 12)
        if key not in self._segments:
            self._segments[key] = segment_stiffness(self.beam, key)
        return self._segments[key]

    def _assemble(self, nodes: list[float], with_ends: bool) -> np.ndarray:
        """Chain stiffness ``(n, 2N, 2N)`` over `nodes` (ascending, 0 .. period), inner additions included; the end
        nodes carry the support of sleeper 0 and the semi-infinite tracks if `with_ends`."""
        N = len(nodes)
        K = np.zeros((self.n, 2 * N, 2 * N), dtype=complex)
        for a in range(N - 1):
            k = self.segment(nodes[a + 1] - nodes[a])
            K[:, 2 * a:2 * a + 4, 2 * a:2 * a + 4] += k
        for a in range(1, N - 1):
            add = self.adds.get(self._key(nodes[a]))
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
        keys = {0.0, self._key(self.period), *(k for k in self.adds if k > 0.0), *(self._key(p) for p in points)}
        return sorted(keys)

    def split(self, xi: float) -> tuple[int, float]:
        """(super-cell index, position in it, ``0 <= . < period``) of `xi` (units of ``L``)."""
        c = math.floor(xi / self.period)
        local = xi - c * self.period
        if local > self.period - _NODE_SNAP:
            c, local = c + 1, 0.0
        elif local < _NODE_SNAP:
            local = 0.0
        return c, local


def supercell_transfer_receptance(track: SupercellTrack, omega: ArrayLike, x_response: ArrayLike,
                                  x_load: ArrayLike) -> np.ndarray:
    """Transfer receptance of the infinite rail on a super-cell of supports and dampers.

    Parameters
    ----------
    track : SupercellTrack
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D, any sign, including 0.
    x_response, x_load : array_like
        Response and load positions [m] (any super-cell, negative allowed), broadcast to pairs.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), n_pairs)`` [m/N]: downward rail displacement at ``x_response`` per unit
        downward harmonic force at ``x_load``.
    """
    w, xr, xl = check_pairs(omega, x_response, x_load)
    chain = _Chain(track, w)
    out = np.empty((w.size, xr.size), dtype=complex)
    for i, (a, b) in enumerate(zip(xr / chain.L, xl / chain.L)):
        out[:, i] = _response(chain, float(a), float(b))
    return out * chain.beam.scale


def _response(chain: _Chain, xr: float, xl: float) -> np.ndarray:
    """Non-dimensional ``w`` per frequency at `xr` for a unit load at `xl` (units of ``L``)."""
    cl, load = chain.split(xl)
    cr, local = chain.split(xr)
    m = cr - cl
    if m == 0:
        nodes = chain.nodes_with([load, local])
        K = chain._assemble(nodes, with_ends=True)
        f = np.zeros((chain.n, 2 * len(nodes), 1), dtype=complex)
        f[:, 2 * nodes.index(chain._key(load)), 0] = 1.0
        u = np.linalg.solve(K, f)[..., 0]
        return u[:, 2 * nodes.index(chain._key(local))]
    # the end nodes of the loaded super-cell, then those of the response's
    nodes = chain.nodes_with([load])
    K = chain._assemble(nodes, with_ends=True)
    f = np.zeros((chain.n, 2 * len(nodes), 1), dtype=complex)
    f[:, 2 * nodes.index(chain._key(load)), 0] = 1.0
    u = np.linalg.solve(K, f)[..., 0]
    left, right = u[:, :2], u[:, -2:]
    if m > 0:
        a = np.einsum("nij,nj->ni", _power(chain.x, m - 1), right)
        b = np.einsum("nij,nj->ni", chain.x, a)
    else:
        b = np.einsum("nij,nj->ni", _power(chain.y, -m - 1), left)
        a = np.einsum("nij,nj->ni", chain.y, b)
    if local == 0.0:
        return a[:, 0]
    # inside that super-cell: its chain with the end values a (left) and b (right)
    nodes = chain.nodes_with([local])
    K = chain._assemble(nodes, with_ends=False)
    N = 2 * len(nodes)
    inner = np.arange(2, N - 2)
    ends = np.r_[0, 1, N - 2, N - 1]
    ub = np.concatenate([a, b], axis=1)[..., None]
    ui = -np.linalg.solve(K[:, inner][:, :, inner], K[:, inner][:, :, ends] @ ub)[..., 0]
    return ui[:, 2 * nodes.index(chain._key(local)) - 2]


def supercell_floquet_multipliers(track: SupercellTrack, omega: ArrayLike) -> np.ndarray:
    """Floquet multipliers ``lambda`` of the two right-decaying waves over one super-cell.

    Parameters
    ----------
    track : SupercellTrack
    omega : array_like (radian frequencies [rad/s], any sign)

    Returns
    -------
    numpy.ndarray
        Complex ``(len(omega), 2)``: ``u_{n+1} = lambda u_n`` from one super-cell to the next, ``|lambda| < 1``,
        sorted by increasing ``|lambda|``; ``-20 log10 |lambda| / S_L`` is the wave's decay [dB/m].
    """
    w = check_omega(omega)
    chain = _Chain(track, w)
    lam = np.linalg.eigvals(chain.x)
    order = np.argsort(np.abs(lam), axis=-1)
    return np.take_along_axis(lam, order, axis=-1)
