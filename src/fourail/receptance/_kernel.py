"""Physics shared by the two moving-load methods: block request, lattice integrand, free-rail tail.

Both the reference quadrature (`fourail.receptance._quadrature`) and the
real-axis part of the residue method (`fourail.receptance._contour`) integrate
the factorised integrand of `fourail.receptance.moving` (see its docstring):
on segment ``s`` at the Brillouin-zone wavenumber ``q`` [rad/m] the
frequency is ``omega_s = (s + sigma) Omega0 - q c`` [rad/s] and the entries
are ``w a_{k-s}`` and ``a_{k-s}`` with ``a_n = H(q + n beta0, omega_s)``
[m^2/N], ``w = -kappa/(1 + kappa S)``, ``kappa = k_s(omega_s)/L``.
Everything here is a pure function of immutable inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..errors import InputError
from ..validation import check_finite_array
from ._beam import (
    BeamProperties,
    dynamic_stiffness,
    lattice_sum_without_home,
    receptance,
)

__all__ = ["BlockSpec", "receptance_scale", "lattice_integrand", "indicator", "pole_window", "free_rail_tail"]


@dataclass(frozen=True, eq=False)
class BlockSpec:
    """A checked request for the block ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)``.

    Attributes
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s] (checked against the critical speed by the caller).
    sigma : float
        Fractional frequency, ``0 <= sigma < 1``.
    rows, cols : numpy.ndarray of int
        Indices ``k_i`` and ``m_j``.
    offsets : numpy.ndarray of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    index : numpy.ndarray of int
        Sorted union of `rows` and `cols`.
    ri, ci : numpy.ndarray of int
        Positions of `rows` and `cols` in `index`.
    weights : numpy.ndarray or None
        Complex ``(len(cols), q)``: when given, the residue method returns
        the contracted block ``sum_j E[d][i, j] weights[j, :]`` of shape
        ``(len(offsets), len(rows), q)`` instead of the block.
    row_weights : numpy.ndarray or None
        Complex ``(len(rows), X)``, with `weights`: the rows are contracted
        too, with their index phases removed, ``sum_i row_weights[i, x]
        exp(-i k_i beta0 d) sum_j E[d][i, j] weights[j, :]``, shape
        ``(len(offsets), X, q)`` (the cost falls from rows to ``X`` per node).
    """

    track: Track
    speed: float
    sigma: float
    rows: np.ndarray
    cols: np.ndarray
    offsets: np.ndarray
    index: np.ndarray
    ri: np.ndarray
    ci: np.ndarray
    weights: np.ndarray | None = None
    row_weights: np.ndarray | None = None

    @classmethod
    def build(cls, track: Track, speed: float, sigma: float, rows: ArrayLike, cols: ArrayLike | None,
              offsets: ArrayLike) -> "BlockSpec":
        """Check the block arguments and form the union of the indices.

        Parameters
        ----------
        track : Track
        speed : float
            Load speed [m/s], already checked by the caller.
        sigma : float
            Fractional frequency ``0 <= sigma < 1``.
        rows, cols : array_like of int
            Row and column indices (`cols` None: the rows).
        offsets : array_like of float
            Offsets [m].

        Returns
        -------
        BlockSpec

        Raises
        ------
        InputError
            If `sigma` is outside ``[0, 1)`` or an offset is not finite.
        """
        sigma = float(sigma)
        if not (0.0 <= sigma < 1.0):
            raise InputError(f"sigma must satisfy 0 <= sigma < 1, got {sigma!r}")
        rows = np.atleast_1d(np.asarray(rows, dtype=int))
        cols = rows if cols is None else np.atleast_1d(np.asarray(cols, dtype=int))
        offsets = check_finite_array("offset", np.atleast_1d(offsets))
        index = sorted_unique(np.concatenate([rows, cols]))
        return cls(track=track, speed=float(speed), sigma=sigma, rows=rows, cols=cols, offsets=offsets,
                   index=index, ri=np.searchsorted(index, rows), ci=np.searchsorted(index, cols))

    @property
    def Omega0(self) -> float:
        """``Omega0 = 2 pi c / L`` [rad/s]."""
        return self.track.beta0 * self.speed


def receptance_scale(track: Track) -> float:
    """Static deflection of the equivalent continuously supported rail [m/N].

    ``beta_w/(2 k_f)`` with ``k_f = k_s(0)/L`` and ``beta_w = (k_f/(4EI))^(1/4)``:
    the magnitude against which quadrature tolerances are set.

    Parameters
    ----------
    track : Track

    Returns
    -------
    float
        [m/N].
    """
    kf = track.static_support_stiffness() / track.sleeper_spacing
    bw = (kf / (4.0 * track.rail.bending_stiffness)) ** 0.25
    return bw / (2.0 * kf)


def _home_column(index: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Position of global index ``s`` in `index` for each node (-1 if absent)."""
    u = np.searchsorted(index, s)
    u = np.clip(u, 0, index.size - 1)
    return np.where(index[u] == s, u, -1)


def lattice_integrand(track: Track, speed: float, index: np.ndarray, sigma, s: np.ndarray, q: np.ndarray):
    """The factorised integrand at nodes ``(segment s, wavenumber q)``.

    On segment ``s`` the *home* term of the lattice (``beta = q``) is the
    column of global index ``k = s``. It is the only term that can become
    singular (``q -> 0`` with ``omega_s -> 0``: the free rail under a moving
    static load) or nearly so, so it is kept apart from the lattice sum:
    with ``D_h = D(q, omega_s)`` and ``S_r = S - 1/D_h``,
    ``w = -kappa D_h / den``, ``w a_h = -kappa / den``,
    ``a_h (1 + w a_h) = (1 + kappa S_r) / den``, ``den = D_h (1 + kappa S_r) + kappa``,
    all finite and free of cancellation.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s].
    index : numpy.ndarray of int
        Sorted global indices ``k`` of the columns.
    sigma : float or numpy.ndarray
        Fractional frequency (one value, or one per node).
    s : numpy.ndarray of int
        Segment of each node.
    q : numpy.ndarray
        Wavenumber of each node in the Brillouin zone [rad/m].

    Returns
    -------
    tuple of numpy.ndarray
        ``(X, A, uh, fh, dh)``: ``X[i, u] = w a_{k_u - s}`` and ``A[i, u] =
        a_{k_u - s}`` [m^2/N] except in the home column ``uh`` (-1 if the
        node's ``s`` is not in `index`), where ``X = w a_h`` and ``A = 0``;
        ``fh = w a_h`` and ``dh = a_h (1 + w a_h)`` per node.
    """
    om = (s + sigma) * (track.beta0 * speed) - q * speed
    bp = BeamProperties(track, om)
    kappa = track.support_stiffness(om) / track.sleeper_spacing
    n = index[None, :] - s[:, None]
    beta = q[:, None] + n * track.beta0
    bp2 = bp.with_arrays(om[:, None], bp.EI[:, None], bp.GA[:, None])
    uh = _home_column(index, s)
    with np.errstate(divide="ignore", invalid="ignore"):
        A = receptance(bp2, beta)
    Dh = dynamic_stiffness(bp, q)
    Sr = lattice_sum_without_home(bp, q)
    den = Dh * (1.0 + kappa * Sr) + kappa
    w = -kappa * Dh / den
    fh = -kappa / den
    dh = (1.0 + kappa * Sr) / den
    X = w[:, None] * A
    has = uh >= 0
    rows = np.nonzero(has)[0]
    X[rows, uh[has]] = fh[has]
    A[rows, uh[has]] = 0.0
    return X, A, uh, fh, dh


def indicator(X, A, uh, fh, dh, s: np.ndarray, index: np.ndarray, window: int) -> np.ndarray:
    """Functions whose panel integrals drive the refinement of both quadratures.

    ``w a_n^2 + a_n`` (the diagonal entries) and ``w a_n a_{n+1}`` (the first
    off-diagonal), with the regularised values in the home column, for the
    columns within `window` of each node's home index ``k = s``: the free-rail
    poles of ``a_n`` lie there (``|q + n beta0|`` equal to a free wavenumber),
    the Floquet poles of ``w`` are common to all columns, and farther columns
    are smooth.

    Parameters
    ----------
    X, A, uh, fh, dh : numpy.ndarray
        The output of `lattice_integrand`.
    s : numpy.ndarray of int
        Segment of each node.
    index : numpy.ndarray of int
        Sorted global column indices.
    window : int
        Half-width of the column window (`pole_window`).

    Returns
    -------
    numpy.ndarray
        Complex ``(nodes, 4 window + 1)`` [m^2/N].
    """
    U = A.shape[1]
    rel = np.arange(-window, window + 1)
    centre = np.searchsorted(index, s)  # position of k = s (or where it would be)
    cols = centre[:, None] + rel[None, :]
    valid = (cols >= 0) & (cols < U)
    cols = np.clip(cols, 0, U - 1)
    Xg = np.take_along_axis(X, cols, axis=1)
    Ag = np.take_along_axis(A, cols, axis=1)
    I1 = Xg * Ag + Ag
    I2 = Xg[:, :-1] * Ag[:, 1:]
    has = np.nonzero(uh >= 0)[0]
    w0 = window
    I1[has, w0] = dh[has]
    # a_{h-1} w a_h and w a_h a_{h+1}
    I2[has, w0] = fh[has] * Ag[has, w0 + 1]
    I2[has, w0 - 1] = fh[has] * Ag[has, w0 - 1]
    I1 = np.where(valid, I1, 0.0)
    I2 = np.where(valid[:, :-1] & valid[:, 1:], I2, 0.0)
    return np.concatenate([I1, I2], axis=1)


def pole_window(track: Track, omega_max: float) -> int:
    """Number of lattice indices around the home term that can hold free-rail poles.

    Parameters
    ----------
    track : Track
    omega_max : float
        Largest ``|omega|`` [rad/s] of the nodes.

    Returns
    -------
    int
    """
    rail = track.rail
    b_eb = (rail.density * rail.area * omega_max**2 / rail.bending_stiffness) ** 0.25
    c_shear = math.sqrt(rail.shear_coefficient * rail.shear_modulus / rail.density)
    b = max(1.5 * b_eb, 1.2 * omega_max / c_shear)
    return int(math.ceil(b / track.beta0)) + 3


def _tail_integrals(B: float, d: float, nmax: int) -> np.ndarray:
    """``J_n = int_B^inf exp(i beta d) beta^-n dbeta`` for n = 1..nmax (B > 0)."""
    J = np.zeros(nmax + 1, dtype=complex)
    if d == 0.0:
        for n in range(2, nmax + 1):
            J[n] = B ** (1 - n) / (n - 1)
        return J
    from scipy.special import sici

    si, ci = sici(B * abs(d))
    J[1] = -ci + 1j * math.copysign(1.0, d) * (0.5 * math.pi - si)
    e = np.exp(1j * B * d)
    for n in range(2, nmax + 1):
        J[n] = e * B ** (1 - n) / (n - 1) + 1j * d / (n - 1) * J[n - 1]
    return J


def _tail_nodes(n: int = 16, octaves: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre rule on ``(0, 1]`` graded geometrically towards 0.

    Panels ``[2^-(k+1), 2^-k]``, ``k = 0..octaves-1``, with `n` nodes each: a
    pole at distance ``a`` from ``t = 0`` (the viscous loss term of the rail
    overtaking its stiffness, ``a ~ eta B c/omega_ref``) is resolved to
    rounding for any ``a`` above ``2^-octaves``; the part below it is
    ``O(4^-octaves)`` of the tail.
    """
    x, w = np.polynomial.legendre.leggauss(n)
    lo = 2.0 ** -np.arange(1, octaves + 1, dtype=float)
    half = 0.5 * lo  # panel [lo, 2 lo] has half-width lo/2
    t = (lo * 1.5)[:, None] + half[:, None] * x[None, :]
    return t.ravel(), (half[:, None] * w[None, :]).ravel()


_TAIL_NODES = _tail_nodes()


def _viscous_tail(track: Track, speed: float, Omega: float, B: float, sign: float) -> complex:
    """``int H(beta, Omega - beta c) dbeta`` over ``sign*beta > B`` at ``d = 0``, numerically in ``t = B/|beta|``.

    The panels are split at the ``t`` where ``omega = 0`` (the loss term
    changes sign there, so the integrand's smoothness scale changes).
    """
    t, wq = _TAIL_NODES
    tz = B * speed / (sign * Omega) if sign * Omega > B * speed else 0.0
    if 0.0 < tz < 1.0:
        # map each geometric panel rule onto (0, tz] and (tz, 1]
        t = np.concatenate([tz * t, tz + (1.0 - tz) * t])
        wq = np.concatenate([tz * wq, (1.0 - tz) * wq])
    beta = sign * B / t
    bp = BeamProperties(track, Omega - beta * speed)
    return complex(np.sum(wq * receptance(bp, beta) * B / t**2))


def _expanded_tail(track: Track, speed: float, Omega: float, B: float, sign: float, d: float) -> complex:
    """``int H e^{i beta d} dbeta`` over ``sign*beta > B`` from the large-``|beta|`` expansion of ``H``.

    The moduli are constant on each piece of the tail: for hysteretic
    damping the tail is cut where ``omega = Omega - beta c`` changes sign
    (``beta = Omega/c``, inside the tail at creeping speeds: the loss term
    of the rail flips there); for constant damping there is one piece; for
    viscous damping (``d != 0``) the moduli are frozen at the cut-off.
    """
    rail = track.rail
    rhoA, c = rail.density * rail.area, speed
    cuts = [B]
    if track.damping.kind == "hysteretic" and sign * Omega > B * c:
        cuts.append(sign * Omega / c)
    total = 0.0 + 0.0j
    for k, a in enumerate(cuts):
        inside = 2.0 * a if k == len(cuts) - 1 else 0.5 * (a + cuts[k + 1])  # a wavenumber on the piece
        om = Omega - sign * (a if k == 0 else inside) * c
        EI, GA = track.rail_moduli(np.array(om))
        EI, GA = complex(EI), complex(GA)
        J = _tail_integrals(a, sign * d, 4)
        if k + 1 < len(cuts):
            J = J - _tail_integrals(cuts[k + 1], sign * d, 4)
        if rail.theory == "timoshenko":
            rhoI = rail.density * rail.second_moment
            C = GA - rhoA * c * c
            D1 = 2.0 * rhoA * Omega * c * sign  # coefficient of beta' (beta = sign*beta')
            D0 = -rhoA * Omega**2 - GA * GA / (EI - rhoI * c * c)
            total += J[2] / C - D1 / C**2 * J[3] + (D1 * D1 - D0 * C) / C**3 * J[4]
        else:
            total += J[4] / EI
    return total


def free_rail_tail(track: Track, speed: float, Omega: float, beta_lo: float, beta_hi: float, d: float) -> complex:
    """``(1/2pi) int H(beta, Omega - beta c) e^{i beta d}`` over beta > beta_hi and beta < beta_lo.

    From the large-``|beta|`` expansion of the free-rail receptance, with the
    moduli constant on each piece of the tail (exact for hysteretic and
    constant damping: the hysteretic tail is cut at ``beta = Omega/c``, where
    ``omega = Omega - beta c`` and with it the sign of the rail's loss term
    change; at creeping speeds that point lies inside the tail). With
    viscous damping the loss term grows along the tail; at ``d = 0`` the tail
    is then integrated numerically in ``t = B/beta`` on panels graded
    geometrically towards ``t = 0``; at ``d != 0`` the moduli are frozen at
    the cut-off frequency.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s].
    Omega : float
        Load frequency [rad/s].
    beta_lo, beta_hi : float
        Ends of the integrated wavenumber range [rad/m], ``beta_lo < 0 < beta_hi``.
    d : float
        Offset of the observation point ahead of the load [m].

    Returns
    -------
    complex
        [m/N].
    """
    viscous = track.damping.kind == "viscous" and d == 0.0
    total = 0.0 + 0.0j
    for B, sign in ((beta_hi, 1.0), (-beta_lo, -1.0)):
        if viscous:
            total += _viscous_tail(track, speed, Omega, B, sign)
        else:
            total += _expanded_tail(track, speed, Omega, B, sign, d)
    return total / (2.0 * math.pi)
