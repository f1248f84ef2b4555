"""Moving-load quasi-receptances of the periodically supported rail (paper Eq. 12).

A unit downward load ``exp(i*Omega*t)`` moves at ``x = c*t`` (over a sleeper
at ``t = 0``). In steady state the downward rail displacement at
``x = c*t + d`` is

.. math::
    w(ct + d, t) = e^{i\\Omega t} \\sum_m r_m(\\Omega; d)\\, e^{-i m \\Omega_0 t},
    \\qquad \\Omega_0 = 2\\pi c / L.

Derivation (see ``docs/theory.md``): Fourier-transforming the load in space,
each wavenumber ``beta`` is a travelling load at frequency ``omega = Omega -
beta*c``; by Floquet's theorem and Poisson summation over the supports its
response has wavenumbers ``beta + n*beta0`` with amplitudes

.. math::
    A_n = H_n\\,\\delta_{n0} - \\frac{\\kappa H_n H_0}{1 + \\kappa S},\\quad
    \\kappa = k_s(\\omega)/L,\\; H_n = H(\\beta + n\\beta_0, \\omega),\\;
    S = \\sum_n H_n,

and ``r_m = (1/2 pi) int A_{-m}(beta) exp(i (beta - m beta0) d) dbeta``.
Writing ``Omega = (j + sigma) Omega0`` and ``beta = q + p beta0`` with ``q``
in the Brillouin zone, the integrand of a whole block
``E[k, m] = r_{m-k}((m + sigma) Omega0; d)`` on segment ``s = j - p``
factorises: ``E[k, m] = sum_s int dq/(2 pi) [w a_{k-s} a_{m-s} e^{i(q+(k-s)
beta0) d} + delta_{km} a_{m-s} e^{...}]`` with ``a_n = H(q + n beta0,
omega_s)``, ``omega_s = (s + sigma) Omega0 - q c`` and ``w = -kappa/(1 +
kappa S)``. One set of quadrature nodes therefore serves every
``(Omega, m)`` pair and every offset ``d``, and the block is one matrix
product.

Quadrature: adaptive Gauss-Kronrod (7, 15) on panels of every segment, all
segments refined together; panels are split at ``omega_s = 0`` (where the
hysteretic loss term changes sign). The one singular point, ``q = 0`` with
``omega = 0`` (moving static load on the free beam), is removed analytically:
on every segment the home term (``beta = q``) is kept out of the lattice sum
and the combinations ``w``, ``w a_h``, ``a_h (1 + w a_h)`` are evaluated in
forms that stay finite (see `_Integrand`). The free-beam term beyond the segments used is added from
its asymptotic expansion; the coupled term beyond them decays like ``n^-4``
and is controlled by the number of extra segments.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..validation import InputError, check_finite_array, check_positive
from ._beam import BeamProperties, dynamic_stiffness, lattice_sum_without_home, receptance
from .critical import critical_speed
from ._gauss_kronrod import GAUSS_WEIGHTS_ON_KRONROD, KRONROD_NODES, KRONROD_WEIGHTS

__all__ = ["moving_receptance", "quasi_receptance_block", "quasi_receptance_blocks", "receptance_block", "QuadratureInfo",
           "receptance_scale"]

_XK = KRONROD_NODES
_WK = KRONROD_WEIGHTS
_WDIFF = KRONROD_WEIGHTS - GAUSS_WEIGHTS_ON_KRONROD


@dataclass(frozen=True)
class QuadratureInfo:
    """How a receptance block was integrated.

    Attributes
    ----------
    panels : int
        Accepted Gauss-Kronrod panels over all segments.
    nodes : int
        Integrand evaluations (nodes) used in the final sums.
    segments : int
        Brillouin-zone segments integrated.
    error_estimate : float
        Sum of the panel error estimates [m/N] (an upper-bound-like estimate of
        the absolute error of the largest entries).
    converged : bool
        False if the refinement stopped at the panel limit before meeting the
        tolerance.
    """

    panels: int
    nodes: int
    segments: int
    error_estimate: float
    converged: bool


def receptance_scale(track: Track) -> float:
    """Static deflection of the equivalent continuously supported rail [m/N].

    ``beta_w/(2 k_f)`` with ``k_f = k_s(0)/L`` and ``beta_w = (k_f/(4EI))^(1/4)``:
    the magnitude against which quadrature tolerances are set.
    """
    kf = track.static_support_stiffness() / track.sleeper_spacing
    bw = (kf / (4.0 * track.rail.bending_stiffness)) ** 0.25
    return bw / (2.0 * kf)


def check_speed(track: Track, speed: float) -> float:
    """Return `speed` [m/s] if ``0 < speed <`` the track's critical speed, else raise `InputError`."""
    c = check_positive("speed", speed, "m/s")
    ccr = critical_speed(track)
    if c >= ccr:
        raise InputError(
            f"speed must be below the critical speed of the track ({ccr:.1f} m/s), got {c:g} m/s: "
            "no steady periodic solution exists at or above it"
        )
    return c


class _Integrand:
    """Evaluates the factorised integrand at nodes ``(segment, q)``.

    On segment ``s`` the *home* term of the lattice (``beta = q``) is the
    column of global index ``k = s``. It is the only term that can become
    singular (``q -> 0`` with ``omega_s -> 0``: the free rail under a moving
    static load) or nearly so, so it is always kept apart from the lattice
    sum: with ``D_h = D(q, omega_s)`` and ``S_r = S - 1/D_h``,

    ``w = -kappa D_h / den``, ``w a_h = -kappa / den``,
    ``a_h (1 + w a_h) = (1 + kappa S_r) / den``, ``den = D_h (1 + kappa S_r) + kappa``,

    all finite and free of cancellation.
    """

    def __init__(self, track: Track, speed: float, sigma: float, index: np.ndarray):
        self.track = track
        self.c = speed
        self.sigma = sigma
        self.L = track.sleeper_spacing
        self.b0 = track.beta0
        self.W0 = self.b0 * speed
        self.index = index  # sorted global row/column indices

    def omega(self, s: np.ndarray, q: np.ndarray) -> np.ndarray:
        return (s + self.sigma) * self.W0 - q * self.c

    def home_column(self, s: np.ndarray) -> np.ndarray:
        """Position of global index ``s`` in `index` for each node (-1 if absent)."""
        u = np.searchsorted(self.index, s)
        u = np.clip(u, 0, self.index.size - 1)
        return np.where(self.index[u] == s, u, -1)

    def __call__(self, s: np.ndarray, q: np.ndarray):
        """Return ``X, A, home`` at the nodes.

        ``X[i, u] = w a_{k_u - s}`` and ``A[i, u] = a_{k_u - s}`` except in the
        home column ``u_h`` (global index ``s``), where ``X = w a_h`` and
        ``A = 0``; ``home = (u_h, w a_h, a_h (1 + w a_h))`` carries the rest.
        """
        om = self.omega(s, q)
        bp = BeamProperties(self.track, om)
        kappa = self.track.support_stiffness(om) / self.L
        n = self.index[None, :] - s[:, None]
        beta = q[:, None] + n * self.b0
        bp2 = bp.with_arrays(om[:, None], bp.EI[:, None], bp.GA[:, None])
        uh = self.home_column(s)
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
        return X, A, (uh, fh, dh)


def _indicator(X, A, home, s, index, window):
    """Functions whose panel integrals drive the refinement.

    ``w a_n^2 + a_n`` (the diagonal entries) and ``w a_n a_{n+1}`` (the first
    off-diagonal), with the regularised values in the home column, for the
    columns within `window` of each node's home index ``k = s``: the free-rail
    poles of ``a_n`` lie there (``|q + n beta0|`` equal to a free wavenumber),
    the Floquet poles of ``w`` are common to all columns, and farther columns
    are smooth.
    """
    uh, fh, dh = home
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


def _pole_window(track: Track, omega_max: float) -> int:
    """Number of lattice indices around the home term that can hold free-rail poles."""
    rail = track.rail
    b_eb = (rail.density * rail.area * omega_max**2 / rail.bending_stiffness) ** 0.25
    c_shear = math.sqrt(rail.shear_coefficient * rail.shear_modulus / rail.density)
    b = max(1.5 * b_eb, 1.2 * omega_max / c_shear)
    return int(math.ceil(b / track.beta0)) + 3


def _initial_panels(segments: np.ndarray, integrand: _Integrand, per_zone: int, split_zero: bool):
    b0 = integrand.b0
    lo_list, hi_list, seg_list = [], [], []
    edges = np.linspace(-0.5 * b0, 0.5 * b0, per_zone + 1)
    for s in segments:
        e = edges
        if split_zero:
            qz = (s + integrand.sigma) * b0  # omega_s(qz) = 0
            if -0.5 * b0 < qz < 0.5 * b0 and not np.any(np.isclose(e, qz, rtol=0, atol=1e-12 * b0)):
                e = np.sort(np.append(e, qz))
        lo_list.append(e[:-1])
        hi_list.append(e[1:])
        seg_list.append(np.full(e.size - 1, s))
    return np.concatenate(lo_list), np.concatenate(hi_list), np.concatenate(seg_list)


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


def _tail_nodes(n: int = 48) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


_TAIL_NODES = _tail_nodes()


def _free_tail(track: Track, speed: float, Omega: float, beta_lo: float, beta_hi: float, d: float) -> complex:
    """``(1/2pi) int H(beta, Omega - beta c) e^{i beta d}`` over beta > beta_hi and beta < beta_lo.

    From the large-``|beta|`` expansion of the free-rail receptance, with the
    moduli evaluated at the cut-off frequency (exact for hysteretic and
    constant damping, whose factor is constant on each tail). With viscous
    damping the loss term grows along the tail; at ``d = 0`` the tail is then
    integrated numerically in ``t = B/beta`` (a smooth integrand on (0, 1]).
    """
    rail = track.rail
    rhoA = rail.density * rail.area
    c = speed
    total = 0.0 + 0.0j
    if track.damping.kind == "viscous" and d == 0.0:
        t, wq = _TAIL_NODES
        for B, sign in ((beta_hi, 1.0), (-beta_lo, -1.0)):
            beta = sign * B / t
            bp = BeamProperties(track, Omega - beta * c)
            total += np.sum(wq * receptance(bp, beta) * B / t**2)
        return total / (2.0 * math.pi)
    for B, sign in ((beta_hi, 1.0), (-beta_lo, -1.0)):
        om = Omega - sign * B * c
        EI, GA = track.rail_moduli(np.array(om))
        EI, GA = complex(EI), complex(GA)
        J = _tail_integrals(B, sign * d, 4)
        if rail.theory == "timoshenko":
            rhoI = rail.density * rail.second_moment
            C = GA - rhoA * c * c
            D1 = 2.0 * rhoA * Omega * c * sign  # coefficient of beta' (beta = sign*beta')
            D0 = -rhoA * Omega**2 - GA * GA / (EI - rhoI * c * c)
            total += J[2] / C - D1 / C**2 * J[3] + (D1 * D1 - D0 * C) / C**3 * J[4]
        else:
            total += J[4] / EI
    return total / (2.0 * math.pi)


def block_arguments(track: Track, speed: float, sigma: float, rows: ArrayLike, cols: ArrayLike | None,
                    offsets: ArrayLike):
    """Checked arguments of a receptance block and the union of its indices.

    Returns ``(c, sigma, rows, cols, offsets, index, ri, ci)``: speed [m/s],
    fractional frequency, integer row and column indices, offsets [m], the
    sorted union ``index`` of rows and columns and the positions ``ri``,
    ``ci`` of rows and columns in it.
    """
    c = check_speed(track, speed)
    sigma = float(sigma)
    if not (0.0 <= sigma < 1.0):
        raise InputError(f"sigma must satisfy 0 <= sigma < 1, got {sigma!r}")
    rows = np.atleast_1d(np.asarray(rows, dtype=int))
    cols = rows if cols is None else np.atleast_1d(np.asarray(cols, dtype=int))
    offsets = check_finite_array("offset", np.atleast_1d(offsets))
    index = sorted_unique(np.concatenate([rows, cols]))
    return c, sigma, rows, cols, offsets, index, np.searchsorted(index, rows), np.searchsorted(index, cols)


def receptance_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    rtol: float = 1e-8,
    extra_segments: int = 24,
    max_panels: int = 200_000,
    return_info: bool = False,
):
    """Block of quasi-receptances ``E[d][i, j] = r_{m_j - k_i}((m_j + sigma) Omega0; d)``.

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s], ``0 < c <`` critical speed.
    sigma : float
        Fractional frequency ``0 <= sigma < 1``: column ``j`` is at
        ``Omega = (m_j + sigma) * Omega0`` [rad/s], ``Omega0 = 2 pi c/L``.
    rows, cols : array_like of int
        Integer indices ``k_i`` and ``m_j`` (``cols`` defaults to ``rows``); the
        order of entry ``(i, j)`` is ``m_j - k_i``.
    offsets : array_like of float
        Offsets ``d`` [m] of the observation point ahead of the load.
    rtol : float
        Quadrature tolerance relative to `receptance_scale` (the static
        deflection of the equivalent continuously supported rail).
    extra_segments : int
        Brillouin-zone segments beyond the index range that are integrated;
        the neglected remainder decays like ``extra_segments^-3``.
    max_panels : int
        Safety limit on the number of panels.
    return_info : bool
        Also return a `QuadratureInfo`.

    Returns
    -------
    numpy.ndarray
        Complex array of shape ``(len(offsets), len(rows), len(cols))`` [m/N]:
        downward rail displacement at ``c t + d`` per unit downward load,
        coefficient of ``exp(i (Omega - (m_j - k_i) Omega0) t)``.
    """
    c, sigma, rows, cols, offsets, index, ri, ci = block_arguments(track, speed, sigma, rows, cols, offsets)
    f = _Integrand(track, c, sigma, index)
    smin, smax = int(index.min()) - extra_segments, int(index.max()) + extra_segments
    segments = np.arange(smin, smax + 1)
    split = track.damping.kind == "hysteretic" or sigma == 0.0
    lo, hi, seg = _initial_panels(segments, f, 4, split)
    omega_max = (max(abs(smin), abs(smax)) + 1.5) * f.W0
    window = _pole_window(track, omega_max)
    atol = rtol * receptance_scale(track)
    b0 = f.b0
    acc_q, acc_w, acc_s, acc_X, acc_A, acc_h = [], [], [], [], [], []
    err_total = 0.0
    converged = True
    n_panels = 0
    while lo.size:
        half = 0.5 * (hi - lo)
        mid = 0.5 * (hi + lo)
        q = (mid[:, None] + half[:, None] * _XK[None, :]).ravel()
        s = np.repeat(seg, _XK.size)
        X, A, home = f(s, q)
        ind = _indicator(X, A, home, s, index, window)
        P = lo.size
        ind = ind.reshape(P, _XK.size, -1)
        err = np.max(np.abs(np.einsum("pnk,n->pk", ind, _WDIFF)), axis=1) * half / (2 * math.pi)
        limit = 0.25 * atol * (2 * half / b0)
        ok = (err <= limit) | (n_panels + 2 * lo.size > max_panels)
        if np.any(~ok) and n_panels + 2 * lo.size > max_panels:
            converged = False
        n_panels += int(np.count_nonzero(ok))
        err_total += float(np.sum(err[ok]))
        okn = np.repeat(ok, _XK.size)
        acc_q.append(q[okn])
        acc_s.append(s[okn])
        acc_w.append((half[:, None] * _WK[None, :]).ravel()[okn] / (2 * math.pi))
        acc_X.append(X[okn])
        acc_A.append(A[okn])
        acc_h.append(tuple(h[okn] for h in home))
        bad = ~ok
        lo, hi, seg = (
            np.concatenate([lo[bad], mid[bad]]),
            np.concatenate([mid[bad], hi[bad]]),
            np.concatenate([seg[bad], seg[bad]]),
        )
    q = np.concatenate(acc_q)
    s = np.concatenate(acc_s)
    wt = np.concatenate(acc_w)
    X = np.concatenate(acc_X)
    A = np.concatenate(acc_A)
    uh, fh, dh = (np.concatenate([h[i] for h in acc_h]) for i in range(3))
    del acc_X, acc_A
    out = np.zeros((offsets.size, rows.size, cols.size), dtype=complex)
    diag_pairs = [(i, j) for j, m in enumerate(cols) for i in np.nonzero(rows == m)[0]]
    # nodes whose home column is one of the requested columns
    col_of = {int(m): j for j, m in enumerate(cols)}
    hn = np.nonzero(uh >= 0)[0]
    hcol = np.array([col_of.get(int(v), -1) for v in s[hn]], dtype=int) if hn.size else np.zeros(0, int)
    hn, hcol = hn[hcol >= 0], hcol[hcol >= 0]
    order = np.argsort(hcol, kind="stable")
    hn, hcol = hn[order], hcol[order]
    starts = np.nonzero(np.r_[True, hcol[1:] != hcol[:-1]])[0] if hn.size else np.zeros(0, int)
    # the phase exp(i (q + (k - s) beta0) d) factorises into a per-node part
    # exp(i (q - s beta0) d) and a per-index part exp(i k beta0 d)
    XW = X[:, ri] * wt[:, None]
    Aci = A[:, ci]
    Aw = A * wt[:, None]
    if hn.size:
        # home column: w a_k a_h = (w a_h) a_k for k != h, and a_h (1 + w a_h) for k = h
        v0 = A[hn] * (wt[hn] * fh[hn])[:, None]
        v0[np.arange(hn.size), uh[hn]] = wt[hn] * dh[hn]
        v0 = v0[:, ri]
    for t, d in enumerate(offsets):
        nu = np.exp(1j * (q - s * b0) * d)
        rho = np.exp(1j * index * b0 * d)
        E = (XW.T * nu[None, :]) @ Aci
        free = rho * (nu @ Aw)
        if hn.size:
            sums = np.add.reduceat(v0 * nu[hn, None], starts, axis=0)
            E[:, hcol[starts]] += sums.T
        E *= rho[ri][:, None]
        for i, j in diag_pairs:
            m = cols[j]
            u = ci[j]
            E[i, j] += free[u]
            Om = (m + sigma) * f.W0
            beta_hi = (m - smin + 0.5) * b0
            beta_lo = (m - smax - 0.5) * b0
            E[i, j] += _free_tail(track, c, Om, beta_lo, beta_hi, d)
        out[t] = E
    info = QuadratureInfo(
        panels=n_panels,
        nodes=int(q.size),
        segments=int(segments.size),
        error_estimate=err_total,
        converged=converged,
    )
    return (out, info) if return_info else out


def quasi_receptance_block(
    track: Track,
    speed: float,
    sigma: float,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    rtol: float = 1e-8,
    extra_segments: int | None = None,
    method: str = "auto",
) -> np.ndarray:
    """The block of `receptance_block` by the best available method.

    ``method``: ``"residues"`` (Floquet-pole residues,
    `fourail.receptance._residues.residue_block`; pad/sleeper/ballast supports,
    some 40 times faster and more accurate), ``"quadrature"``
    (`receptance_block`; any support) or ``"auto"`` (residues where they
    apply). ``extra_segments=None`` takes each method's default (24 for the
    quadrature; ``max(20, ceil(500 m/s / c))`` for residues, doubled while
    the estimated remainder exceeds 1e-8 of the block).
    """
    return quasi_receptance_blocks(track, speed, [sigma], rows, cols, offsets, rtol=rtol,
                                   extra_segments=extra_segments, method=method)[0]


def quasi_receptance_blocks(
    track: Track,
    speed: float,
    sigmas: ArrayLike,
    rows: ArrayLike,
    cols: ArrayLike | None = None,
    offsets: ArrayLike = (0.0,),
    *,
    rtol: float = 1e-8,
    extra_segments: int | None = None,
    method: str = "auto",
) -> list[np.ndarray]:
    """`quasi_receptance_block` for several ``sigma`` (the residue method evaluates them together)."""
    from ..components.track import DiscreteSupport

    if method not in ("auto", "residues", "quadrature"):
        raise InputError(f"solver.method must be 'auto', 'residues' or 'quadrature', got {method!r}")
    if method == "auto":
        method = "residues" if isinstance(track.support, DiscreteSupport) else "quadrature"
    sigmas = np.atleast_1d(np.asarray(sigmas, dtype=float))
    if method == "residues":
        from ._residues import residue_blocks

        return residue_blocks(track, speed, sigmas, rows, cols, offsets, rtol=min(rtol, 1e-10),
                              extra_segments=extra_segments)
    return [receptance_block(track, speed, sg, rows, cols, offsets, rtol=rtol,
                             extra_segments=24 if extra_segments is None else extra_segments)
            for sg in sigmas]


def _split_frequency(omega: np.ndarray, W0: float) -> tuple[np.ndarray, np.ndarray]:
    """``Omega = (j + sigma) Omega0`` with integer j and ``0 <= sigma < 1``."""
    x = omega / W0
    j = np.floor(x)
    sigma = x - j
    near_one = sigma > 1.0 - 1e-9
    j = np.where(near_one, j + 1, j)
    sigma = np.where(near_one | (sigma < 1e-9), 0.0, sigma)
    return j.astype(int), np.round(sigma, 12)


def moving_receptance(
    track: Track,
    speed: float,
    omega: ArrayLike,
    orders: ArrayLike,
    offset: float = 0.0,
    *,
    rtol: float = 1e-8,
    extra_segments: int | None = None,
    method: str = "auto",
) -> np.ndarray:
    """Quasi-receptance coefficients ``r_m(Omega; d)`` of paper Eq. (12).

    Parameters
    ----------
    track : Track
    speed : float
        Load speed ``c`` [m/s], below the critical speed.
    omega : array_like
        Load frequencies ``Omega`` [rad/s] (any sign, 0 = moving static load).
    orders : array_like of int
        Orders ``m``.
    offset : float
        Observation point ``d`` [m] ahead of the load (negative: behind).
    rtol, extra_segments, method
        See `quasi_receptance_block`.

    Returns
    -------
    numpy.ndarray
        Complex ``r[i, j] = r_{orders[j]}(omega[i]; offset)`` [m/N]: the
        downward rail displacement at ``x = c t + d`` under a unit downward
        load ``exp(i Omega t)`` at ``x = c t`` is
        ``exp(i Omega t) sum_m r_m exp(-i m Omega0 t)``.
    """
    c = check_speed(track, speed)
    omega = check_finite_array("frequency", np.atleast_1d(omega))
    orders = np.atleast_1d(np.asarray(orders))
    if not np.issubdtype(orders.dtype, np.integer):
        if np.any(orders != np.round(orders)):
            raise InputError(f"orders must be integers, got {orders!r}")
        orders = orders.astype(int)
    W0 = track.beta0 * c
    j, sigma = _split_frequency(omega, W0)
    out = np.empty((omega.size, orders.size), dtype=complex)
    for sg in np.unique(sigma):
        sel = np.nonzero(sigma == sg)[0]
        cols = np.unique(j[sel])
        rows = np.unique((cols[:, None] - orders[None, :]).ravel())
        E = quasi_receptance_block(
            track, c, float(sg), rows, cols, (offset,), rtol=rtol, extra_segments=extra_segments, method=method
        )[0]
        for i in sel:
            jc = np.searchsorted(cols, j[i])
            ir = np.searchsorted(rows, j[i] - orders)
            out[i] = E[ir, jc]
    return out
