"""Brute-force reference: harmonic response of a long finite rail on explicit discrete supports.

An independent check of the periodic (infinite-track) receptances and of
"super-cell" methods: the rail is a *finite* beam with free ends, resting on
an explicit list of supports (each may differ: hanging sleepers, soft pads)
and carrying an explicit list of tuned mass dampers. Nothing of fourail's
own receptance code is used; only the meaning of the component parameters
is shared (`fourail.components`).

Conventions
-----------
SI units; time factor ``exp(+i omega t)``; rail displacement ``w`` and
forces positive downwards; the load is a unit harmonic point force at
``load_x`` and the result is the receptance [m/N]: the complex amplitude of
``w`` at each response position.

A spring of real stiffness ``k`` and loss factor ``eta`` has the complex
stiffness ``k * c(eta, omega)``, with ``c = 1 + i eta sgn(omega)``
("hysteretic", default), ``1 + i eta`` ("constant") or ``1 + i eta
omega/omega_ref`` ("viscous", ``omega_ref = 2 pi f_ref``). The same factor
with the rail's loss factor multiplies ``E`` and ``G``.

* Support (rail pad ``k_P``, sleeper mass ``m_S``, ballast ``k_B``), seen
  by the rail: ``k_s = k_P (k_B - m_S omega^2) / (k_P + k_B - m_S omega^2)``.
* Damper (mass ``m_d`` on a spring ``k_d``), seen by the rail:
  ``k_d (-m_d omega^2) / (k_d - m_d omega^2)``.

Method
------
The rail between two consecutive nodes is an exact beam element: its 4x4
dynamic stiffness follows from the 4x4 transfer matrix of the beam
equations (``T = expm(A h)``) by condensation. Every support, damper, load
and response position is a node (two degrees of freedom: ``w`` and the
cross-section rotation ``psi``, or ``w' `` for Euler-Bernoulli); long
gaps are split into sub-segments by extra nodes so that ``|k| h <= 1`` for
the largest wavenumber ``k`` at the highest frequency. The element matrices
are assembled into a banded (half-bandwidth 3) complex symmetric global
matrix, solved by `scipy.linalg.solve_banded` for each frequency.

Why this route: the matrix exponential is exact for any frequency
including ``omega = 0`` (no closed-form branches, no cancellation when a
wavenumber vanishes, the same code for Timoshenko and Euler-Bernoulli),
and short sub-segments keep it well conditioned: ``exp(|k| h)`` stays
``O(1)`` (no growing evanescent waves) and the clamped-clamped resonances
of an element, where the condensation is singular, lie far above the
frequencies computed (first one at ``|k| h = 4.73``). The matrix is made
dimensionless by the element length before the exponential, so all its
entries are ``O(1)``. Elements much shorter than needed only cost
digits (the global matrix is then stiffer than it need be: 1 cm elements
give 6e-8 instead of 5e-9 on the bare rail), so none are added below
``1 / |k|_max``.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.linalg import expm, solve_banded

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover - threadpoolctl is a test dependency
    threadpool_limits = None

__all__ = [
    "finite_track_receptance",
    "complex_factor",
    "support_stiffness",
    "damper_stiffness",
    "beam_element_stiffness",
    "uniform_supports",
    "supports_from_track",
]

DAMPING_KINDS = ("hysteretic", "constant", "viscous")
#: Nodes closer than this [m] are one node.
NODE_TOLERANCE = 1e-9
#: Longest element [m] whatever the frequency (only the static case reaches it).
DEFAULT_MAX_ELEMENT = 1.0


def complex_factor(
    loss_factor: float, omega: ArrayLike, damping: str = "hysteretic", reference_frequency: float = 1000.0
) -> np.ndarray:
    """Complex factor ``c(eta, omega)`` multiplying a real stiffness.

    Parameters
    ----------
    loss_factor : float
        Loss factor ``eta`` [-].
    omega : array_like
        Radian frequency [rad/s], any sign.
    damping : {"hysteretic", "constant", "viscous"}
        ``1 + i eta sgn(omega)``, ``1 + i eta`` or ``1 + i eta omega / omega_ref``.
    reference_frequency : float
        ``f_ref`` [Hz] of the viscous kind (``omega_ref = 2 pi f_ref``).

    Returns
    -------
    numpy.ndarray
        Complex, the shape of `omega`.
    """
    omega = np.asarray(omega, dtype=float)
    if damping == "hysteretic":
        return 1.0 + 1j * loss_factor * np.sign(omega)
    if damping == "constant":
        return np.full(omega.shape, 1.0 + 1j * loss_factor)
    if damping == "viscous":
        return 1.0 + 1j * loss_factor * omega / (2.0 * np.pi * reference_frequency)
    raise ValueError(f"damping must be one of {DAMPING_KINDS}, got {damping!r}")


def support_stiffness(
    pad_stiffness: float,
    pad_loss_factor: float,
    sleeper_mass: float,
    ballast_stiffness: float,
    ballast_loss_factor: float,
    omega: ArrayLike,
    damping: str = "hysteretic",
    reference_frequency: float = 1000.0,
) -> np.ndarray:
    """Dynamic stiffness of a pad / sleeper / ballast support seen by the rail [N/m].

    ``k_s = k_P (k_B - m_S omega^2) / (k_P + k_B - m_S omega^2)`` with complex ``k_P``, ``k_B``.

    Parameters
    ----------
    pad_stiffness : float
        Rail pad stiffness ``k_P`` [N/m].
    pad_loss_factor : float
        Pad loss factor [-].
    sleeper_mass : float
        Sleeper mass ``m_S`` [kg] (the half sleeper under one rail).
    ballast_stiffness : float
        Ballast stiffness ``k_B`` [N/m].
    ballast_loss_factor : float
        Ballast loss factor [-].
    omega : array_like
        Radian frequency [rad/s].
    damping : {"hysteretic", "constant", "viscous"}
        Loss-factor convention (`complex_factor`).
    reference_frequency : float
        ``f_ref`` [Hz] of the viscous kind.

    Returns
    -------
    numpy.ndarray
        Complex, the shape of `omega`.
    """
    omega = np.asarray(omega, dtype=float)
    kp = pad_stiffness * complex_factor(pad_loss_factor, omega, damping, reference_frequency)
    kb = ballast_stiffness * complex_factor(ballast_loss_factor, omega, damping, reference_frequency)
    kb = kb - sleeper_mass * omega**2
    return kp * kb / (kp + kb)


def damper_stiffness(
    mass: float,
    stiffness: float,
    loss_factor: float,
    omega: ArrayLike,
    damping: str = "hysteretic",
    reference_frequency: float = 1000.0,
) -> np.ndarray:
    """Dynamic stiffness of a mass on a spring seen by the rail [N/m]: ``k_d (-m_d omega^2) / (k_d - m_d omega^2)``.

    Parameters
    ----------
    mass : float
        Damper mass ``m_d`` [kg].
    stiffness : float
        Damper spring stiffness ``k_d`` [N/m] (real part).
    loss_factor : float
        Loss factor of the damper spring [-].
    omega : array_like
        Radian frequency [rad/s].
    damping : {"hysteretic", "constant", "viscous"}
        Loss-factor convention (`complex_factor`).
    reference_frequency : float
        ``f_ref`` [Hz] of the viscous kind.

    Returns
    -------
    numpy.ndarray
        Complex, the shape of `omega`.
    """
    omega = np.asarray(omega, dtype=float)
    kd = stiffness * complex_factor(loss_factor, omega, damping, reference_frequency)
    mw2 = mass * omega**2
    return kd * (-mw2) / (kd - mw2)


def _rail_properties(rail, omega: np.ndarray, damping: str, reference_frequency: float):
    """Complex ``EI``, ``kappa G A`` (None for Euler-Bernoulli), ``rho A``, ``rho I`` of `rail` at `omega`."""
    theory = rail.theory.replace("_", "-")
    if theory not in ("timoshenko", "euler-bernoulli"):
        raise ValueError(f"rail.theory must be 'timoshenko' or 'euler-bernoulli', got {rail.theory!r}")
    c = complex_factor(rail.loss_factor, omega, damping, reference_frequency)
    ei = rail.youngs_modulus * rail.second_moment * c
    rho_a = rail.density * rail.area
    if theory == "euler-bernoulli":
        return ei, None, rho_a, 0.0
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area * c
    return ei, kga, rho_a, rail.density * rail.second_moment


def _state_matrix(ei, kga, rho_a, rho_i, omega, length):
    """Dimensionless state matrix ``A_hat`` (shape ``(len(length), len(omega), 4, 4)``) of beam elements.

    State ``z = [w, psi, Q, M]`` with the shear force ``Q = kGA (w' - psi)``
    (``= -M'`` for Euler-Bernoulli) and the bending moment ``M = EI psi'``;
    the equations ``EI psi'' + kGA (w' - psi) + rho I omega^2 psi = 0`` and
    ``kGA (w'' - psi') + rho A omega^2 w = 0`` read ``w' = psi + Q/kGA``,
    ``psi' = M/EI``, ``Q' = -rho A omega^2 w``, ``M' = -Q - rho I omega^2 psi``.
    Scaled by ``x = h xi``, ``w = h w_hat``, ``Q = (EI/h^2) Q_hat``,
    ``M = (EI/h) M_hat`` they have the coefficients ``phi = EI/(kGA h^2)``,
    ``lam4 = rho A omega^2 h^4 / EI`` and ``r = rho I omega^2 h^2 / EI``.
    """
    h = np.asarray(length, dtype=float).reshape(-1, 1)
    a = np.zeros((h.shape[0], omega.size, 4, 4), dtype=complex)
    a[..., 0, 1] = 1.0
    if kga is not None:
        a[..., 0, 2] = ei / (kga * h**2)
    a[..., 1, 3] = 1.0
    a[..., 2, 0] = -rho_a * omega**2 * h**4 / ei
    a[..., 3, 1] = -rho_i * omega**2 * h**2 / ei
    a[..., 3, 2] = -1.0
    return a


def _expm(a: np.ndarray) -> np.ndarray:
    """`scipy.linalg.expm` of a stack of matrices, with one BLAS thread.

    Its many products of 4x4 matrices run a hundred times slower when
    OpenBLAS spreads them over threads on a busy machine.
    """
    if threadpool_limits is None:
        return expm(a)
    with threadpool_limits(limits=1, user_api="blas"):
        return expm(a)


def _element_stiffness(rail, lengths, omega, damping, reference_frequency) -> np.ndarray:
    """`beam_element_stiffness` for several lengths at once: shape ``(len(lengths), len(omega), 4, 4)``."""
    ei, kga, rho_a, rho_i = _rail_properties(rail, omega, damping, reference_frequency)
    t = _expm(_state_matrix(ei, kga, rho_a, rho_i, omega, lengths))
    t11, t12, t21, t22 = t[..., :2, :2], t[..., :2, 2:], t[..., 2:, :2], t[..., 2:, 2:]
    t12_inv = np.linalg.inv(t12)
    k_hat = np.empty_like(t)
    k_hat[..., :2, :2] = t12_inv @ t11
    k_hat[..., :2, 2:] = -t12_inv
    k_hat[..., 2:, :2] = t21 - t22 @ t12_inv @ t11
    k_hat[..., 2:, 2:] = t22 @ t12_inv
    # back to physical units: p = diag(EI/h^2, EI/h, ...) K_hat diag(1/h, 1, ...) d
    h = np.asarray(lengths, dtype=float).reshape(-1, 1)
    one = np.ones_like(h)
    force_scale = np.stack([1.0 / h**2, 1.0 / h, 1.0 / h**2, 1.0 / h], axis=-1)[..., None]
    disp_scale = np.stack([1.0 / h, one, 1.0 / h, one], axis=-1)[..., None, :]
    return ei[None, :, None, None] * force_scale * k_hat * disp_scale


def beam_element_stiffness(
    rail, length: float, omega: ArrayLike, damping: str = "hysteretic", reference_frequency: float = 1000.0
) -> np.ndarray:
    """Exact dynamic stiffness matrix of a rail segment (Timoshenko or Euler-Bernoulli).

    With the transfer matrix ``T = expm(A h)`` split into 2x2 blocks,
    ``u(h) = T11 u(0) + T12 s(0)``, ``s(h) = T21 u(0) + T22 s(0)``
    (``u = [w, psi]``, ``s = [Q, M]``), the forces the two nodes apply to
    the segment, ``p = [-Q(0), -M(0), Q(h), M(h)]`` (work-conjugate to
    ``[w0, psi0, w1, psi1]``, from the boundary term ``[Q dw + M dpsi]`` of
    the virtual work), are ``p = K [u(0), u(h)]`` with
    ``K = [[T12^-1 T11, -T12^-1], [T21 - T22 T12^-1 T11, T22 T12^-1]]``.
    `K` is symmetric (a test checks it); the element should be short,
    ``|k| h <~ 1`` for its largest wavenumber ``k``, for full accuracy.

    Parameters
    ----------
    rail : fourail.components.Rail
        The rail (any object with its attributes).
    length : float
        Segment length ``h`` [m], > 0.
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D.
    damping : {"hysteretic", "constant", "viscous"}
        Loss-factor convention for ``E`` and ``G``.
    reference_frequency : float
        ``f_ref`` [Hz] of the viscous kind.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), 4, 4)``: forces [N] and moments [N m]
        on the segment at ``[w0, psi0, w1, psi1]`` (displacements [m],
        rotations [rad]) per unit nodal displacement.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    return _element_stiffness(rail, [length], omega, damping, reference_frequency)[0]


def _largest_wavenumber(rail, omega_max: float, damping: str, reference_frequency: float) -> float:
    """Largest ``|k|`` [rad/m] of the free rail at `omega_max` (eigenvalues of the state matrix with ``h = 1`` m)."""
    w = np.array([omega_max])
    ei, kga, rho_a, rho_i = _rail_properties(rail, w, damping, reference_frequency)
    return float(np.max(np.abs(np.linalg.eigvals(_state_matrix(ei, kga, rho_a, rho_i, w, 1.0)[0, 0]))))


def _nodes(points: np.ndarray, ends: tuple[float, float], max_length: float) -> np.ndarray:
    """Sorted node positions [m]: `points` and `ends` (merged within `NODE_TOLERANCE`), gaps split to <= `max_length`."""
    x = np.sort(np.concatenate([points, ends]))
    x = x[np.concatenate([[True], np.diff(x) > NODE_TOLERANCE])]
    out = [x[:1]]
    for a, b in zip(x[:-1], x[1:]):
        n = max(1, int(np.ceil((b - a) / max_length - 1e-12)))
        out.append(a + (b - a) * np.arange(1, n + 1) / n)
    nodes = np.concatenate(out)
    nodes[-1] = x[-1]
    return nodes


def _node_index(nodes: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Index of the node at each position of `x` (within `NODE_TOLERANCE`)."""
    i = np.clip(np.searchsorted(nodes, x), 1, nodes.size - 1)
    i = np.where(np.abs(nodes[i - 1] - x) <= np.abs(nodes[i] - x), i - 1, i)
    if np.any(np.abs(nodes[i] - x) > NODE_TOLERANCE):
        raise AssertionError("a position was not made a node")
    return i


def finite_track_receptance(
    rail,
    supports: Sequence[Sequence[float]],
    dampers: Sequence[Sequence[float]],
    omega: ArrayLike,
    load_x: float,
    response_x: ArrayLike,
    *,
    damping: str = "hysteretic",
    reference_frequency: float = 1000.0,
    rail_ends: tuple[float, float] | None = None,
    max_element_length: float | None = None,
) -> np.ndarray:
    """Receptance of a finite free-free rail on explicit discrete supports and dampers.

    Parameters
    ----------
    rail : fourail.components.Rail
        The rail: ``density`` [kg/m^3], ``youngs_modulus`` and
        ``shear_modulus`` [N/m^2], ``loss_factor`` [-] (on ``E`` and ``G``),
        ``area`` [m^2], ``second_moment`` [m^4], ``shear_coefficient`` [-],
        ``theory`` ("timoshenko" or "euler-bernoulli").
    supports : sequence of tuple
        One ``(x [m], pad_stiffness [N/m], pad_loss_factor, sleeper_mass [kg],
        ballast_stiffness [N/m], ballast_loss_factor)`` per sleeper, any order,
        each may differ (see `support_stiffness`).
    dampers : sequence of tuple
        One ``(x [m], mass [kg], stiffness [N/m], loss_factor)`` per damper: a
        single mass on a spring attached to the rail at ``x`` (see
        `damper_stiffness`); may be empty.
    omega : array_like
        Radian frequencies [rad/s], scalar or 1-D, any sign, 0 included (the
        static flexibility, if the supports hold the rail).
    load_x : float
        Position of the unit downward harmonic point force [m].
    response_x : array_like
        Response positions [m], scalar or 1-D.
    damping : {"hysteretic", "constant", "viscous"}
        Loss-factor convention for every spring and for the rail (`complex_factor`).
    reference_frequency : float
        ``f_ref`` [Hz] of the viscous kind.
    rail_ends : tuple of float, optional
        Free ends of the rail ``(x_start, x_end)`` [m]. Default: half the end
        bay beyond the first and the last support (a uniform track of ``N``
        supports at spacing ``L`` is then ``N L`` long, each sleeper at the
        centre of its bay).
    max_element_length : float, optional
        Longest beam element [m]. Default: ``1 / |k|_max`` at the highest
        ``|omega|`` (at most 1 m).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(len(omega), len(response_x))`` [m/N]: downward rail
        displacement at each response position per unit downward force
        ``exp(i omega t)`` at `load_x`.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    response_x = np.atleast_1d(np.asarray(response_x, dtype=float))
    if omega.ndim != 1 or response_x.ndim != 1:
        raise ValueError("omega and response_x must be scalars or 1-D")
    sup = np.asarray(supports, dtype=float).reshape(-1, 6)
    dmp = np.asarray(dampers, dtype=float).reshape(-1, 4)

    if rail_ends is None:
        xs = np.sort(sup[:, 0])
        if xs.size < 2:
            raise ValueError("rail_ends are needed with fewer than two supports")
        rail_ends = (xs[0] - 0.5 * (xs[1] - xs[0]), xs[-1] + 0.5 * (xs[-1] - xs[-2]))
    x0, x1 = float(rail_ends[0]), float(rail_ends[1])
    points = np.concatenate([sup[:, 0], dmp[:, 0], [float(load_x)], response_x])
    if np.any(points < x0 - NODE_TOLERANCE) or np.any(points > x1 + NODE_TOLERANCE):
        raise ValueError(f"every support, damper, load and response must lie on the rail [{x0}, {x1}] m")

    if max_element_length is None:
        k_max = _largest_wavenumber(rail, float(np.max(np.abs(omega))), damping, reference_frequency)
        max_element_length = DEFAULT_MAX_ELEMENT if k_max == 0.0 else min(DEFAULT_MAX_ELEMENT, 1.0 / k_max)
    nodes = _nodes(points, (x0, x1), max_element_length)
    n_nodes = nodes.size
    n_dof = 2 * n_nodes

    # element matrices, once per distinct length: shape (n_lengths, n_omega, 4, 4)
    lengths = np.diff(nodes)
    keys = np.round(lengths, 12)
    unique, which = np.unique(keys, return_inverse=True)
    k_el = _element_stiffness(rail, unique, omega, damping, reference_frequency)

    # springs at the nodes (w dofs): shape (n_omega, n_nodes)
    k_node = np.zeros((omega.size, n_nodes), dtype=complex)
    for x, kp, ep, ms, kb, eb in sup:
        k_node[:, _node_index(nodes, np.array([x]))[0]] += support_stiffness(
            kp, ep, ms, kb, eb, omega, damping, reference_frequency
        )
    for x, md, kd, ed in dmp:
        k_node[:, _node_index(nodes, np.array([x]))[0]] += damper_stiffness(
            md, kd, ed, omega, damping, reference_frequency
        )

    load_dof = 2 * _node_index(nodes, np.array([float(load_x)]))[0]
    resp_dof = 2 * _node_index(nodes, response_x)
    rhs = np.zeros(n_dof, dtype=complex)
    rhs[load_dof] = 1.0
    first_dof = 2 * np.arange(n_nodes - 1)
    out = np.empty((omega.size, response_x.size), dtype=complex)
    for m in range(omega.size):
        # banded storage ab[3 + i - j, j] = K[i, j], half-bandwidth 3 (two nodes of two dofs)
        ab = np.zeros((7, n_dof), dtype=complex)
        ke = k_el[which, m]  # (n_elements, 4, 4)
        for a in range(4):
            for b in range(4):
                ab[3 + a - b, first_dof + b] += ke[:, a, b]
        ab[3, 0::2] += k_node[m]
        w = solve_banded((3, 3), ab, rhs, check_finite=False)
        out[m] = w[resp_dof]
    return out


def uniform_supports(
    n: int,
    spacing: float,
    pad_stiffness: float,
    pad_loss_factor: float,
    sleeper_mass: float,
    ballast_stiffness: float,
    ballast_loss_factor: float,
) -> list[tuple[float, ...]]:
    """`n` identical supports at ``x = j * spacing``, ``j = -(n // 2), ..., n - 1 - n // 2`` (one at ``x = 0``).

    Parameters
    ----------
    n : int
        Number of supports.
    spacing : float
        Support spacing ``L`` [m].
    pad_stiffness, pad_loss_factor, sleeper_mass, ballast_stiffness, ballast_loss_factor : float
        As `support_stiffness` [N/m, -, kg, N/m, -].

    Returns
    -------
    list of tuple
        The `supports` argument of `finite_track_receptance`.
    """
    j = np.arange(n) - n // 2
    return [
        (float(spacing * jj), pad_stiffness, pad_loss_factor, sleeper_mass, ballast_stiffness, ballast_loss_factor)
        for jj in j
    ]


def supports_from_track(track, n: int) -> list[tuple[float, ...]]:
    """`n` supports of a fourail `Track` with a pad / sleeper / ballast support, one at ``x = 0``.

    Parameters
    ----------
    track : fourail.components.Track
        Its ``support`` must have ``pad``, ``sleeper_mass`` and ``ballast``.
    n : int
        Number of supports.

    Returns
    -------
    list of tuple
        As `uniform_supports`.
    """
    s = track.support
    return uniform_supports(
        n,
        track.sleeper_spacing,
        s.pad.stiffness,
        s.pad.loss_factor,
        s.sleeper_mass,
        s.ballast.stiffness,
        s.ballast.loss_factor,
    )
