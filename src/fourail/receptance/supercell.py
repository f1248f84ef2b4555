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

import numpy as np
from numpy.typing import ArrayLike

from ..components.supercell import SupercellTrack
from ._bay import check_omega, check_pairs
from ._loaded_bay import _power
from ._supercell_chain import Chain

__all__ = ["supercell_transfer_receptance", "supercell_floquet_multipliers"]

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
    chain = Chain(track, w)
    out = np.empty((w.size, xr.size), dtype=complex)
    for i, (a, b) in enumerate(zip(xr / chain.L, xl / chain.L)):
        out[:, i] = _response(chain, float(a), float(b))
    return out * chain.beam.scale


def _response(chain: Chain, xr: float, xl: float) -> np.ndarray:
    """Non-dimensional ``w`` per frequency at `xr` for a unit load at `xl` (units of ``L``)."""
    cl, load = chain.split(xl)
    cr, local = chain.split(xr)
    m = cr - cl
    if m == 0:
        nodes = chain.nodes_with([load, local])
        K = chain.assemble(nodes, with_ends=True)
        f = np.zeros((chain.n, 2 * len(nodes), 1), dtype=complex)
        f[:, 2 * nodes.index(chain.key(load)), 0] = 1.0
        u = np.linalg.solve(K, f)[..., 0]
        return u[:, 2 * nodes.index(chain.key(local))]
    # the end nodes of the loaded super-cell, then those of the response's
    nodes = chain.nodes_with([load])
    K = chain.assemble(nodes, with_ends=True)
    f = np.zeros((chain.n, 2 * len(nodes), 1), dtype=complex)
    f[:, 2 * nodes.index(chain.key(load)), 0] = 1.0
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
    K = chain.assemble(nodes, with_ends=False)
    N = 2 * len(nodes)
    inner = np.arange(2, N - 2)
    ends = np.r_[0, 1, N - 2, N - 1]
    ub = np.concatenate([a, b], axis=1)[..., None]
    ui = -np.linalg.solve(K[:, inner][:, :, inner], K[:, inner][:, :, ends] @ ub)[..., 0]
    return ui[:, 2 * nodes.index(chain.key(local)) - 2]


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
    chain = Chain(track, w)
    lam = np.linalg.eigvals(chain.x)
    order = np.argsort(np.abs(lam), axis=-1)
    return np.take_along_axis(lam, order, axis=-1)
