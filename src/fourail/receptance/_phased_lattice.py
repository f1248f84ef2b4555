"""Phased lattice sums of the free rail over a period ``S_L`` (``docs/theory.md`` Section 11).

For a period ``S_L`` (``b_S = 2 pi / S_L``), a Brillouin-zone wavenumber
``|q| <= b_S/2`` and a separation ``Delta`` [m],

.. math::
    G(q, \\Delta, \\omega) = \\sum_{n \\ne 0} H(q + n b_S, \\omega)\\, e^{i (q + n b_S) \\Delta}

[m^2/N] is the free rail's response at ``x + Delta`` to a row of unit
point loads at ``x + j S_L`` with phases ``exp(i q j S_L)``, less its home
wave ``H(q) e^{i q Delta}``. With ``H = sum_r c_r/(beta^2 - X_r)``
(`_beam.partial_fractions`) each term sums in closed form (for ``0 <= Delta
< S_L``, ``b = sqrt(X)``, ``Im b >= 0``, ``E = e^{i b S_L}``, ``Q = e^{-i q
S_L}``):

.. math::
    \\sum_n \\frac{e^{i \\beta_n \\Delta}}{\\beta_n^2 - b^2}
    = \\frac{i S_L}{2 b}\\left[\\frac{e^{i b \\Delta}}{1 - Q E}
      - \\frac{e^{i b (S_L - \\Delta)}}{E - Q}\\right];

other ``Delta`` by ``Delta -> Delta - j S_L`` and a factor ``Q^{-j}``. Below
``|omega| = 50`` rad/s, where the terms cancel, the static sums
``sum_{n != 0} e^{i beta_n Delta} beta_n^{-p}`` (``p = 2, 4``) come from eight
terms each side and the expansion of the rest in ``q/(n b_S)`` (Bernoulli
polynomials), plus the direct sum of ``H - H_static``.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import bernoulli, binom

from ._beam import BeamProperties, dynamic_stiffness, partial_fractions

__all__ = ["phased_lattice_sum", "reduce_separations"]

_SMALL_OMEGA = 50.0  # [rad/s], as `_beam`
_N_DIRECT = 40  # terms of H - H_static summed directly on either side
_M_DIRECT = 8  # terms of the static sums summed directly on either side
_J_TERMS = 12  # terms of the expansion of the rest in q/(n b_S)


def _bernoulli_polynomial(s: int, x: np.ndarray) -> np.ndarray:
    """``B_s(x)`` from its coefficients ``binom(s, k) B_k`` (``s <= 18``, ``0 <= x <= 1``)."""
    B = bernoulli(s)
    coeffs = [binom(s, k) * B[k] for k in range(s + 1)]  # of x^(s-k)
    out = np.zeros_like(x)
    for c in coeffs:
        out = out * x + c
    return out


def _power_sums(s: int, theta: np.ndarray) -> np.ndarray:
    """``sum_{n != 0} e^{i n theta} n^-s`` for ``0 <= theta < 2 pi``, ``s >= 2``: ``-(2 pi i)^s B_s(theta/2pi)/s!``."""
    return -((2j * math.pi) ** s) * _bernoulli_polynomial(s, theta / (2 * math.pi)) / math.factorial(s)


def _static_sums(z: np.ndarray, theta: np.ndarray, p: int) -> np.ndarray:
    """``sum_{n != 0} e^{i n theta} (n + z)^-p`` ``(nodes, D)`` for real ``|z| <= 1/2`` ``(nodes,)`` and
    ``0 <= theta < 2 pi`` ``(D,)``."""
    n = np.r_[-_M_DIRECT:0, 1:_M_DIRECT + 1].astype(float)
    ph = np.exp(1j * n[:, None] * theta[None, :])  # (2M, D)
    total = (1.0 / (n[None, :] + z[:, None]) ** p) @ ph
    for j in range(_J_TERMS + 1):
        s = p + j
        rest = _power_sums(s, theta) - (n**-s) @ ph
        total = total + (binom(p + j - 1, j) * (-z) ** j)[:, None] * rest[None, :]
    return total


def reduce_separations(delta: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray]:
    """``Delta = Delta0 + j S_L`` with ``0 <= Delta0 < S_L``: ``(Delta0, j)``."""
    j = np.floor(delta / period)
    d0 = delta - j * period
    over = d0 >= period  # rounding
    return np.where(over, d0 - period, d0), np.where(over, j + 1, j)


def _pole_sum(X: np.ndarray, q: np.ndarray, d0: np.ndarray, period: float) -> np.ndarray:
    """``sum_n e^{i beta_n Delta0} / (beta_n^2 - X)`` ``(nodes, D)``, ``0 <= Delta0 < S_L`` (closed form above)."""
    b = np.sqrt(X.astype(complex))[:, None]
    b = np.where(b.imag < 0, -b, b)
    E = np.exp(1j * b * period)
    Q = np.exp(-1j * q * period)[:, None]
    first = np.exp(1j * b * d0) / (1.0 - Q * E)
    second = np.exp(1j * b * (period - d0)) / (E - Q)
    return (0.5j * period / b) * (first - second)


def _partial_fraction_route(bp: BeamProperties, q, d0, period: float) -> np.ndarray:
    """With the home term: nodes ``(nodes,)``, separations ``0 <= d0 < S_L`` ``(D,)``."""
    return sum(c[:, None] * _pole_sum(X, q, d0, period) for c, X in partial_fractions(bp))


def _static_route(bp: BeamProperties, q, d0, period: float) -> np.ndarray:
    """Without the home term; real ``|q| <= b_S/2`` ``(nodes,)``, ``0 <= d0 < S_L`` ``(D,)``."""
    bs = 2 * math.pi / period
    z, theta = q / bs, bs * d0
    lead = np.exp(1j * q[:, None] * d0[None, :])
    s4 = _static_sums(z, theta, 4)
    total = lead * s4 / (bp.EI * bs**4)[:, None]
    if bp.timoshenko:
        total = total + lead * _static_sums(z, theta, 2) / (bp.GA * bs**2)[:, None]
    n = np.r_[-_N_DIRECT:0, 1:_N_DIRECT + 1]
    beta = q[:, None] + n * bs  # (nodes, 2N)
    sub = bp.with_arrays(bp.omega[:, None], bp.EI[:, None], bp.GA[:, None])
    b2 = beta * beta
    h_static = 1.0 / (sub.EI * b2 * b2)
    if bp.timoshenko:
        h_static = h_static + 1.0 / (sub.GA * b2)
    ph = np.exp(1j * (n * bs)[:, None] * d0[None, :])  # e^{i n b_S Delta}, the e^{i q Delta} in `lead`
    corr = ((1.0 / dynamic_stiffness(sub, beta) - h_static) @ ph) * lead
    if bp.timoshenko:
        # H - H_static ~ rho A omega^2 / (GA^2 beta^4) beyond |n| > N
        tail = lead * (s4 / bs**4 - (1.0 / b2**2) @ ph)
        corr = corr + (bp.rhoA * bp.omega**2 / bp.GA**2)[:, None] * tail
    return total + corr


def phased_lattice_sum(bp: BeamProperties, q: np.ndarray, delta: np.ndarray, period: float, *,
                       home: bool = False) -> np.ndarray:
    """``sum_{n != 0} H(q + n b_S) e^{i (q + n b_S) Delta}`` [m^2/N] (with ``n = 0`` if `home`).

    Parameters
    ----------
    bp : BeamProperties
        Rail at the frequencies ``omega`` [rad/s], shape ``(n,)``.
    q : numpy.ndarray
        Real Brillouin-zone wavenumbers [rad/m], ``|q| <= pi/S_L``, shape ``(n,)``.
    delta : numpy.ndarray
        Separations ``Delta`` [m], shape ``(D,)`` (the same for every node; repeated values computed once).
    period : float
        ``S_L`` [m].
    home : bool
        Include ``H(q) e^{i q Delta}``.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(n, D)``.
    """
    q = np.asarray(q, dtype=float)
    uniq, back = np.unique(np.asarray(delta, dtype=float), return_inverse=True)
    d0, j = reduce_separations(uniq, period)
    out = np.empty((q.size, uniq.size), dtype=complex)
    om = np.broadcast_to(bp.omega, q.shape)
    EI = np.broadcast_to(bp.EI, q.shape)
    GA = np.broadcast_to(bp.GA, q.shape)
    small = np.abs(om) < _SMALL_OMEGA
    for mask in (small, ~small):
        if not np.any(mask):
            continue
        sub = bp.with_arrays(om[mask], EI[mask], GA[mask])
        qm = q[mask]
        if mask is small:
            out[mask] = _static_route(sub, qm, d0, period)
        else:
            full = _partial_fraction_route(sub, qm, d0, period)
            out[mask] = full - np.exp(1j * qm[:, None] * d0[None, :]) / dynamic_stiffness(sub, qm)[:, None]
    out *= np.exp(1j * q[:, None] * (j * period)[None, :])
    if home:
        out += np.exp(1j * q[:, None] * uniq[None, :]) / dynamic_stiffness(bp.with_arrays(om, EI, GA), q)[:, None]
    return out[:, back.ravel()]
