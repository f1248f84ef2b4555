"""Finite-element model of a finite length of the discretely supported track.

The rail has `elements_per_bay` beam elements per bay, a node on every
sleeper. Each sleeper is a rigid mass ``m_S`` with one vertical DOF, tied to
the rail node above by the pad (spring ``k_P``, dashpot ``c_P``) and to the
ground by the ballast (``k_B``, ``c_B``); with a `Supercell`, sleeper ``j`` takes the support of ``j mod S``
and each rail damper is a mass with one DOF tied to a rail node by its spring and dashpot. The rail ends are
free. Towards each
end an absorbing layer adds Rayleigh damping graded with the depth into it,
so that waves leaving the analysed region are dissipated, not reflected.
Displacements [m] positive downwards, ``psi`` [rad] the bending rotation,
supports at ``x = j L``. ``viscous`` damping ``k (1 + i eta omega/omega_ref)``
is a dashpot ``c = eta k / omega_ref`` beside each spring; for the rail
``C_rail = (eta_R / omega_ref) K_rail``. ``causal`` damping (the generalised
Maxwell law of `fourail.components.Damping`) is each spring's static stiffness
``s k`` in `K` and, for every relaxation frequency ``omega_j``, a Maxwell arm
of stiffness ``s a_j(eta) k`` in series with a dashpot ``s a_j k / omega_j``
(`MaxwellArms`: the arms of all springs with the same ``omega_j`` in one
matrix ``A_j``, the rail's ``K_rail`` scaled as a whole, since ``eta_R``
multiplies both ``E`` and ``G``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp
from scipy.linalg import cholesky_banded, lapack

from ..arrays import sorted_unique
from ..components.supercell import Supercell, SupercellTrack
from ..components.track import DiscreteSupport, Track
from ..errors import InputError
from ..validation import check_integer
from .elements import (
    element_bubble_flexibility,
    element_mass,
    element_stiffness,
    shape_functions,
    shear_parameter,
)

__all__ = ["AbsorbingLayer", "TrackModel", "MaxwellArms", "check_track", "check_cell"]


@dataclass(frozen=True)
class MaxwellArms:
    """The Maxwell arms of a causal track model, grouped by relaxation frequency.

    The arm force of group ``j`` is ``A_j S_j``, with the arm state ``S_j`` (a displacement-like vector over the
    DOFs) obeying ``dS_j/dt + omega_j S_j = du/dt``: ``S_j = 0`` when relaxed, the force per unit deformation
    ``A_j i omega / (omega_j + i omega)`` at frequency ``omega``.

    Attributes
    ----------
    omega : numpy.ndarray
        Relaxation frequencies ``omega_j`` [rad/s].
    matrices : tuple of scipy.sparse.csr_matrix
        ``A_j`` [N/m], the arm stiffnesses of every spring assembled.
    """

    omega: np.ndarray
    matrices: tuple

    def step(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """The exact step of an arm whose deformation varies linearly over a time step.

        ``S_j(t + dt) = e_j S_j(t) + c_j (u(t + dt) - u(t))``, ``e_j = exp(-omega_j dt)``,
        ``c_j = (1 - e_j) / (omega_j dt)``.

        Parameters
        ----------
        dt : float
            Time step [s].

        Returns
        -------
        e, c : numpy.ndarray
            ``e_j`` and ``c_j`` per relaxation frequency.
        """
        e = np.exp(-self.omega * dt)
        return e, -np.expm1(-self.omega * dt) / (self.omega * dt)


@dataclass(frozen=True, kw_only=True)
class AbsorbingLayer:
    """Graded Rayleigh damping ``s (alpha M + beta K)``, ``s = (d / D)^2`` at depth ``d`` into a layer ``D`` long.

    Attributes
    ----------
    bays : int
        Layer length in sleeper bays (0: no layer, reflecting free ends).
    mass_damping : float
        ``alpha`` [1/s] at the end of the track (slow, low-frequency waves).
    stiffness_damping : float
        ``beta`` [s] at the end of the track (fast, high-frequency waves).
    """

    bays: int = 25
    mass_damping: float = 300.0
    stiffness_damping: float = 3e-5

    def __post_init__(self) -> None:
        check_integer("absorbing_layer.bays", self.bays, 0)
        for name in ("mass_damping", "stiffness_damping"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise InputError(f"absorbing_layer.{name} must be a finite number >= 0, got {v!r}")


def check_track(track: Track, undamped: bool = False) -> DiscreteSupport:
    """The support of `track` if it can be represented exactly in the time domain (else `InputError`).

    Parameters
    ----------
    track : Track
        A `DiscreteSupport` and, unless `undamped`, ``viscous`` or ``causal`` damping.
    undamped : bool
        Drop all damping (then the damping kind does not matter).

    Returns
    -------
    DiscreteSupport
    """
    if not isinstance(track, Track):
        raise InputError(f"track must be a fourail.Track, got {type(track).__name__}")
    if not isinstance(track.support, DiscreteSupport):
        raise InputError(
            "track.support must be a DiscreteSupport (pad, sleeper mass, ballast) for the "
            f"time-domain model, got {type(track.support).__name__}"
        )
    if not undamped and track.damping.kind not in ("viscous", "causal"):
        raise InputError(
            f"track.damping.kind is {track.damping.kind!r}; the time-domain model needs 'viscous' "
            "(k(1 + i eta omega/omega_ref), exact dashpots) or 'causal' (Maxwell arms). Use "
            "track.with_damping('viscous')."
        )
    return track.support


def check_cell(cell: Any) -> Any:
    """`cell` if the time-domain model can hold it: a `Supercell` (its dampers on rail nodes, checked by the model).

    Parameters
    ----------
    cell : Supercell or None

    Returns
    -------
    Supercell or None
    """
    if cell is None:
        return None
    if not isinstance(cell, Supercell):
        raise InputError(f"cell must be a fourail.Supercell, got {type(cell).__name__}")
    return cell


def _to_upper_banded(a: sp.spmatrix, bandwidth: int) -> np.ndarray:
    """Upper banded storage of a symmetric sparse matrix for LAPACK (``ab[u + i - j, j] = a[i, j]``)."""
    coo = sp.triu(a, format="coo")
    ab = np.zeros((bandwidth + 1, a.shape[0]))
    ab[bandwidth + coo.row - coo.col, coo.col] = coo.data
    return ab


class BandedSPD:
    """Cholesky factor of a symmetric positive definite banded matrix, factorised once.

    Parameters
    ----------
    a : scipy.sparse matrix
        The matrix (only its upper triangle is read).
    """

    def __init__(self, a: sp.spmatrix) -> None:
        coo = sp.triu(a, format="coo")
        self.bandwidth = int(np.max(coo.col - coo.row)) if coo.nnz else 0
        self._factor = cholesky_banded(_to_upper_banded(a, self.bandwidth), lower=False)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """``x`` with ``A x = rhs``, the shape of `rhs` (``(n,)`` or ``(n, k)``).

        Parameters
        ----------
        rhs : numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        x, info = lapack.dpbtrs(self._factor, rhs, lower=0)
        if info != 0:  # pragma: no cover - only for malformed input
            raise ValueError(f"banded Cholesky solve failed (info = {info})")
        return x


class TrackModel:
    """Sparse mass, damping and stiffness matrices of a finite track.

    Parameters
    ----------
    track : Track
    first_sleeper : int
        Index ``j0`` of the sleeper at the left end (``x = j0 L``).
    bays : int
        Sleeper bays of the model (``bays + 1`` sleepers), the layers included.
    elements_per_bay : int
        Rail elements per bay (length ``h = L / elements_per_bay``).
    absorbing_layer : AbsorbingLayer
    undamped : bool
        Drop all damping (track and layer), e.g. to check energy conservation.
    cell : Supercell, optional
        Sleepers whose support differs, repeating every ``S`` bays (sleeper ``j`` takes the support of
        ``j mod S``), bays of their own lengths (each bay `elements_per_bay` elements of its length), and rail
        dampers (a mass on a spring and dashpot, one DOF each, on a rail node).

    Attributes
    ----------
    x_nodes : numpy.ndarray
        Rail node positions [m].
    w_dof, psi_dof, sleeper_dof : numpy.ndarray
        DOF indices of ``w`` and ``psi`` at every rail node and of every sleeper
        (sleeper ``i`` under rail node ``sleeper_node[i]``).
    damper_node, damper_dof : numpy.ndarray
        Rail node and DOF of every rail damper's mass (empty without dampers).
    layout : SupercellTrack or None
        The track with `cell` (bay lengths, sleeper positions and supports of the super-cell).
    period, dofs_per_period : int
        Bays after which the track repeats (``S``, 1 without a super-cell) and the DOFs of that many bays.
    M, C, K : scipy.sparse.csr_matrix
        Mass [kg], damping [N s/m] and (static) stiffness [N/m] matrices.
    arms : MaxwellArms or None
        The Maxwell arms of ``causal`` damping (None for the other kinds and undamped models).
    """

    def __init__(
        self,
        track: Track,
        *,
        first_sleeper: int,
        bays: int,
        elements_per_bay: int = 10,
        absorbing_layer: AbsorbingLayer | None = None,
        undamped: bool = False,
        cell=None,
    ) -> None:
        support = check_track(track, undamped)
        self.cell = check_cell(cell)
        elements_per_bay = check_integer("elements_per_bay", elements_per_bay)
        layer = AbsorbingLayer(bays=0) if absorbing_layer is None else absorbing_layer
        if not isinstance(bays, int) or bays < max(1, 2 * layer.bays + 1):
            raise InputError(
                f"bays must be an integer >= {max(1, 2 * layer.bays + 1)} (more than two "
                f"absorbing layers of {layer.bays} bays), got {bays!r}"
            )
        self.track = track
        self.undamped = bool(undamped)
        self.layer = layer
        self.support = support
        L = track.sleeper_spacing
        self.sleeper_spacing = L
        self.elements_per_bay = elements_per_bay
        self.bays = bays
        self.first_sleeper = int(first_sleeper)
        self.period = 1 if self.cell is None else int(self.cell.bays)
        n_nodes = bays * elements_per_bay + 1
        self.layout = None if self.cell is None else SupercellTrack(track=track, cell=self.cell)
        spacings = None if self.cell is None else self.cell.spacings
        self.uneven = spacings is not None and any(abs(v - L) > 1e-12 * L for v in spacings)
        if not self.uneven:
            self.cell_length = self.period * L
            self.h = L / elements_per_bay
            self.h_el = np.full(n_nodes - 1, self.h)
            self.x_nodes = (self.first_sleeper + np.arange(n_nodes) / elements_per_bay) * L
        else:
            self.cell_length = self.layout.length
            within = self.layout.sleeper_positions
            j = self.first_sleeper + np.arange(bays + 1)
            xs = (j // self.period) * self.cell_length + within[j % self.period]  # the sleepers' positions
            lengths = np.diff(xs)
            frac = np.arange(elements_per_bay) / elements_per_bay
            self.x_nodes = np.append((xs[:-1, None] + lengths[:, None] * frac[None, :]).ravel(), xs[-1])
            self.h_el = np.repeat(lengths / elements_per_bay, elements_per_bay)
            self.h = float(self.h_el.min())  # the shortest element (mesh frequency, finite-difference steps)
        self.x_left = float(self.x_nodes[0])
        self.x_right = float(self.x_nodes[-1])
        self._damper_nodes(n_nodes)
        self._number_dofs(n_nodes)
        s_el, s_sl = self._layer_grading()
        self.layer_weight = s_el
        self._springs: list = []  # (unit-stiffness matrix, loss factor) of every spring, for causal damping
        K, M, C = self._rail_matrices(s_el)
        K, M, C = self._add_supports(K, M, C, s_sl)
        self.arms = None
        if self.track.damping.kind == "causal" and not self.undamped:
            K, self.arms = self._maxwell_arms()
        self.K = K.tocsr()
        self.M = M.tocsr()
        self.C = C.tocsr()

    # -- assembly ------------------------------------------------------------
    def _damper_nodes(self, n_nodes: int) -> None:
        """The rail node and the damper of every damper instance in the model (sorted by node)."""
        nodes, which = [], []
        if self.cell is not None and self.cell.dampers:
            S, SL = self.period, self.cell_length
            tol = 1e-9 * self.sleeper_spacing
            for i, d in enumerate(self.cell.dampers):
                m0 = int(math.floor(self.x_nodes[0] / SL)) - 1
                for m in range(m0, m0 + self.bays // S + 3):
                    x = m * SL + d.position
                    if x < self.x_nodes[0] - tol or x > self.x_nodes[-1] + tol:
                        continue
                    n = int(np.argmin(np.abs(self.x_nodes - x)))
                    if abs(self.x_nodes[n] - x) > tol:
                        raise InputError(f"track.dampers.position {d.position:g} m: the time-domain model puts each "
                                         f"damper on a rail node (bay lengths / elements_per_bay = "
                                         f"{self.elements_per_bay} elements per bay)")
                    nodes.append(n)
                    which.append(i)
        order = np.argsort(np.asarray(nodes, dtype=int), kind="stable")
        self.damper_node = np.asarray(nodes, dtype=int)[order]
        self._damper_index = np.asarray(which, dtype=int)[order]

    def _number_dofs(self, n_nodes: int) -> None:
        """DOF numbering node by node (w, psi, then the sleeper under it, then its dampers): bandwidth 4 (more
        with dampers)."""
        is_sleeper = (np.arange(n_nodes) % self.elements_per_bay) == 0
        dampers = np.bincount(self.damper_node, minlength=n_nodes)
        per_node = 2 + is_sleeper.astype(int) + dampers
        start = np.concatenate([[0], np.cumsum(per_node)[:-1]])
        self.w_dof = start
        self.psi_dof = start + 1
        self.sleeper_node = np.flatnonzero(is_sleeper)
        self.sleeper_dof = start[is_sleeper] + 2
        rank = np.zeros(self.damper_node.size, dtype=int)  # the k-th damper on its node
        for k in range(1, self.damper_node.size):
            rank[k] = rank[k - 1] + 1 if self.damper_node[k] == self.damper_node[k - 1] else 0
        self.damper_dof = start[self.damper_node] + 2 + is_sleeper[self.damper_node].astype(int) + rank
        self.n_dof = int(per_node.sum())
        self.dofs_per_period = self.period * (2 * self.elements_per_bay + 1) + (
            0 if self.cell is None else len(self.cell.dampers))
        self.element_dofs = np.stack(
            [self.w_dof[:-1], self.psi_dof[:-1], self.w_dof[1:], self.psi_dof[1:]], axis=1
        )

    def _layer_grading(self) -> tuple[np.ndarray, np.ndarray]:
        """Layer weights ``s = (d/D)^2`` of every element centre and every sleeper (0 outside the layers)."""
        layer = self.layer
        n_el = self.x_nodes.size - 1
        if layer.bays == 0 or self.undamped:
            return np.zeros(n_el), np.zeros(self.sleeper_node.size)
        depth_len = layer.bays * self.sleeper_spacing
        x_mid = 0.5 * (self.x_nodes[:-1] + self.x_nodes[1:])
        d = np.maximum(self.x_left + depth_len - x_mid, x_mid - (self.x_right - depth_len))
        s_el = np.clip(d / depth_len, 0.0, 1.0) ** 2
        xs = self.x_nodes[self.sleeper_node]
        ds = np.maximum(self.x_left + depth_len - xs, xs - (self.x_right - depth_len))
        s_sl = np.clip(ds / depth_len, 0.0, 1.0) ** 2
        return s_el, s_sl

    def _rail_matrices(self, s_el: np.ndarray) -> tuple[sp.coo_matrix, sp.coo_matrix, sp.coo_matrix]:
        """Stiffness, mass and damping of the rail elements (rail loss factor and layer damping)."""
        rail = self.track.rail
        layer = self.layer
        self.bending_stiffness = rail.bending_stiffness
        self.shear_stiffness = None if rail.theory == "euler-bernoulli" else rail.shear_stiffness
        self.phi = shear_parameter(self.bending_stiffness, self.shear_stiffness, self.h)
        rotary = 0.0 if rail.theory == "euler-bernoulli" else rail.density * rail.second_moment
        lengths, self.h_class = sorted_unique(np.round(self.h_el, 12), return_inverse=True)
        self.h_values = lengths
        ke_c = np.stack([element_stiffness(self.bending_stiffness, self.shear_stiffness, h) for h in lengths])
        me_c = np.stack([element_mass(rail.mass_per_length, rotary, self.bending_stiffness, self.shear_stiffness, h)
                         for h in lengths])
        edofs = self.element_dofs
        rows = np.repeat(edofs, 4, axis=1).ravel()
        cols = np.tile(edofs, (1, 4)).ravel()
        viscous = self.track.damping.kind == "viscous" and not self.undamped
        rail_c = self.track.damping.dashpot(1.0, rail.loss_factor) if viscous else 0.0  # eta_R / omega_ref [s]
        ke_el = ke_c[self.h_class].reshape(-1, 16)
        me_el = me_c[self.h_class].reshape(-1, 16)
        c_el = (rail_c + s_el * layer.stiffness_damping)[:, None] * ke_el
        c_el = c_el + (s_el * layer.mass_damping)[:, None] * me_el
        n = self.n_dof
        K = sp.coo_matrix((ke_el.ravel(), (rows, cols)), shape=(n, n))
        self._springs.append((K, rail.loss_factor))
        M = sp.coo_matrix((me_el.ravel(), (rows, cols)), shape=(n, n))
        C = sp.coo_matrix((c_el.ravel(), (rows, cols)), shape=(n, n))
        return K, M, C

    def _add_supports(self, K, M, C, s_sl: np.ndarray) -> tuple:
        """Pad between rail ``w`` and sleeper, ballast from sleeper to ground, sleeper mass and layer damping."""
        damping = self.track.damping
        n = self.n_dof
        rw = self.w_dof[self.sleeper_node]
        rs = self.sleeper_dof
        viscous = damping.kind == "viscous" and not self.undamped
        kp, kb, ms, cp, cb, ep, eb = (np.zeros(rs.size) for _ in range(7))
        for i, sup in enumerate(self.sleeper_supports()):
            kp[i], kb[i], ms[i] = sup.pad.stiffness, sup.ballast.stiffness, sup.sleeper_mass
            ep[i], eb[i] = sup.pad.loss_factor, sup.ballast.loss_factor
            if viscous:
                cp[i] = damping.dashpot(kp[i], ep[i])
                cb[i] = damping.dashpot(kb[i], eb[i])
        pr = np.concatenate([rw, rw, rs, rs, rs])
        pc = np.concatenate([rw, rs, rw, rs, rs])
        for eta in sorted_unique(np.concatenate([ep, eb])):
            on_p, on_b = np.where(ep == eta, kp, 0.0), np.where(eb == eta, kb, 0.0)
            self._springs.append((sp.coo_matrix((np.concatenate([on_p, -on_p, -on_p, on_p, on_b]), (pr, pc)),
                                                shape=(n, n)), float(eta)))
        K = K + sp.coo_matrix((np.concatenate([kp, -kp, -kp, kp, kb]), (pr, pc)), shape=(n, n))
        C = C + sp.coo_matrix((np.concatenate([cp, -cp, -cp, cp, cb]), (pr, pc)), shape=(n, n))
        M = M + sp.coo_matrix((ms, (rs, rs)), shape=(n, n))
        if not self.undamped:
            C = C + sp.coo_matrix((self.layer.mass_damping * s_sl * ms, (rs, rs)), shape=(n, n))
        if self.damper_node.size:  # each damper: spring k_d and dashpot between its rail node and its mass m_d
            ds = [self.cell.dampers[i] for i in self._damper_index]
            kd = np.array([d.stiffness for d in ds])
            md = np.array([d.mass for d in ds])
            cd = np.array([damping.dashpot(d.stiffness, d.loss_factor) for d in ds]) if viscous else \
                np.zeros(kd.size)
            rw, rd = self.w_dof[self.damper_node], self.damper_dof
            pr = np.concatenate([rw, rw, rd, rd])
            pc = np.concatenate([rw, rd, rw, rd])
            ed = np.array([d.loss_factor for d in ds])
            for eta in sorted_unique(ed):
                on = np.where(ed == eta, kd, 0.0)
                self._springs.append((sp.coo_matrix((np.concatenate([on, -on, -on, on]), (pr, pc)), shape=(n, n)),
                                      float(eta)))
            K = K + sp.coo_matrix((np.concatenate([kd, -kd, -kd, kd]), (pr, pc)), shape=(n, n))
            C = C + sp.coo_matrix((np.concatenate([cd, -cd, -cd, cd]), (pr, pc)), shape=(n, n))
            M = M + sp.coo_matrix((md, (rd, rd)), shape=(n, n))
        return K, M, C

    def _maxwell_arms(self) -> tuple:
        """The static stiffness ``sum s K_eta`` and the `MaxwellArms` of the springs grouped by loss factor."""
        damping = self.track.damping
        n = self.n_dof
        K = sp.csr_matrix((n, n))
        omega, arms = None, None
        for unit, eta in self._springs:
            law = damping.ladder(eta)
            unit = unit.tocsr()
            K = K + law.scale * unit
            if law.a_j.size:  # the relaxation frequencies depend on the band only: one grid for every eta
                omega = law.omega_j
                arms = [(law.scale * a) * unit if arms is None else arms[j] + (law.scale * a) * unit
                        for j, a in enumerate(law.a_j)]
        if arms is None:
            return K, None
        return K, MaxwellArms(omega=np.asarray(omega, dtype=float), matrices=tuple(A.tocsr() for A in arms))

    def shift_dofs(self, bays: int) -> int:
        """DOFs the state moves by when the wheels have rolled `bays` bays.

        Parameters
        ----------
        bays : int (a whole number of periods, ``S`` bays each)

        Returns
        -------
        int
        """
        if bays % self.period:
            raise InputError(f"the state moves by whole super-cells of {self.period} bays, not {bays}")
        return bays // self.period * self.dofs_per_period

    def sleeper_supports(self) -> list:
        """The `DiscreteSupport` of each sleeper of the model, left to right (the super-cell's where it differs)."""
        count = self.sleeper_node.size
        if self.layout is None:
            return [self.support] * count
        return [self.layout.support((self.first_sleeper + i) % self.period) for i in range(count)]

    # -- geometry ------------------------------------------------------------
    def locate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Element indices and local coordinates ``xi`` in [0, 1] of positions on the rail (else `InputError`).

        Parameters
        ----------
        x : numpy.ndarray
            Positions [m].

        Returns
        -------
        (numpy.ndarray of int, numpy.ndarray)
        """
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if np.any(x < self.x_left) or np.any(x > self.x_right):
            raise InputError(
                f"positions {x.min():g}..{x.max():g} m outside the model rail "
                f"{self.x_left:g}..{self.x_right:g} m"
            )
        if not self.uneven:
            s = (x - self.x_left) / self.h
            e = np.minimum(np.floor(s).astype(int), self.x_nodes.size - 2)
            return e, s - e
        e = np.clip(np.searchsorted(self.x_nodes, x, side="right") - 1, 0, self.x_nodes.size - 2)
        return e, np.clip((x - self.x_nodes[e]) / self.h_el[e], 0.0, 1.0)

    def point_values(self, e: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Shape-function values ``(n, 4)`` and bubble flexibilities ``(n,)`` [m/N] at ``xi`` in elements `e`.

        Parameters
        ----------
        e, xi : numpy.ndarray (element indices and local coordinates in [0, 1], the same shape)

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
        """
        e = np.asarray(e)
        xi = np.asarray(xi, dtype=float)
        values = np.empty(xi.shape + (4,))
        bubble = np.empty(xi.shape)
        classes = self.h_class[e]
        for c, h in enumerate(self.h_values):  # one pass per element length (one without uneven bays)
            on = classes == c
            if not np.any(on):
                continue
            phi = shear_parameter(self.bending_stiffness, self.shear_stiffness, h)
            values[on] = shape_functions(xi[on], h, phi)[0]
            bubble[on] = element_bubble_flexibility(xi[on], self.bending_stiffness, self.shear_stiffness, h)
        return values, bubble

    def shift_length(self, bays: np.ndarray) -> np.ndarray:
        """Length [m] of `bays` bays, each a whole number of super-cells (the model moves on by them).

        Parameters
        ----------
        bays : array_like of int

        Returns
        -------
        numpy.ndarray
        """
        b = np.asarray(bays)
        if not self.uneven:
            return b * self.sleeper_spacing
        return (b // self.period) * self.cell_length

    def load_vectors(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(dofs, values, bubble)`` of unit downward point loads, shapes ``(n, 4)``, ``(n, 4)``, ``(n,)``.

        The rail displacement at ``x[i]`` is ``values[i] @ u[dofs[i]]``, a load ``P``
        there enters as ``values[i] * P`` on ``dofs[i]``, and ``bubble`` [m/N] is the
        flexibility of the clamped element under it (`elements.element_bubble_flexibility`).

        Parameters
        ----------
        x : numpy.ndarray
            Positions along the rail [m].

        Returns
        -------
        tuple of numpy.ndarray
        """
        e, xi = self.locate(x)
        values, bubble = self.point_values(e, xi)
        return self.element_dofs[e], values, bubble

    def rail_displacement(self, u: np.ndarray, x: np.ndarray) -> np.ndarray:
        """Rail displacement [m, down] at positions `x` [m] from a nodal vector `u` (no bubble).

        Parameters
        ----------
        u, x : numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        dofs, values, _ = self.load_vectors(x)
        return np.einsum("ij,ij->i", values, u[dofs])

    # -- linear algebra --------------------------------------------------------
    def static_solution(self, x: np.ndarray, loads: np.ndarray) -> np.ndarray:
        """Static nodal displacement vector [m, rad] under downward point loads `loads` [N] at `x` [m].

        Parameters
        ----------
        x, loads : numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        dofs, values, _ = self.load_vectors(x)
        f = np.zeros(self.n_dof)
        np.add.at(f, dofs.ravel(), (values * np.asarray(loads, dtype=float)[:, None]).ravel())
        return BandedSPD(self.K).solve(f)

    def energy(self, u: np.ndarray, v: np.ndarray) -> float:
        """Kinetic plus strain energy [J] of the track for displacements `u` and velocities `v` of every DOF.

        Parameters
        ----------
        u, v : numpy.ndarray

        Returns
        -------
        float
        """
        return 0.5 * float(v @ (self.M @ v) + u @ (self.K @ u))

