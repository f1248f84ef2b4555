"""The far field of a passing wheel at a fixed point: the slow tail of hysteretic damping, in closed form.

With hysteretic damping (loss factors ``eta sgn omega``) the track's
receptance jumps at ``omega = 0``: ``alpha(x, x'; 0+) - alpha(x, x'; 0-) =
2 i Im alpha(x, x'; 0+)``. The impulse response therefore falls only like
``g(x, x'; tau) ~ -Im alpha(x, x'; 0+) / (pi tau)`` (the next jump, of
``d^2 alpha/d omega^2``, gives ``tau^-3``), and a wheel at ``a_l + ct`` with
the compressive force ``P_l`` leaves at ``x``, ``|d| = |x - a_l - ct|`` far
(``docs/theory.md`` Section 8, "The far field")

.. math::
    w_l(x, d) = \\frac{1}{\\pi} \\int \\mathrm{Im}\\,\\alpha(x, x + s; 0^+)\\,
        \\frac{P_l(x + s)}{d + s}\\, ds,

``P_l(x')`` the force when the wheel is at ``x'`` [N], downward
displacement [m] (negative ahead of the wheel, ``d > 0``, positive behind).
The kernel is the static influence line's imaginary part: it decays like
the static line (5e-5 of its peak at 10 bays on the paper track), so the
integral runs over ``|s| <= min(12 L, 0.75 margin)`` by Gauss-Legendre
panels between its kinks (the load point and the sleepers). Of the force
the orders ``|m + sigma| <= 2`` are kept: the kernel's transform falls like
``(kappa L)^-2`` beyond, so the higher orders' share is below 1e-4 of the
tail. As a function of ``y = 1/d`` the tail is analytic on each side (its
singularities ``y = -1/s`` lie beyond ``1/(0.75 margin)``), so it is
evaluated at Chebyshev nodes in ``y`` and interpolated. With ``constant``
or ``viscous`` damping the receptance is smooth at ``omega = 0`` and the
quasi-static far field decays exponentially: it is zero here. (Neither
covers the waves the wheels radiate as they pass the sleepers, which decay
at the track decay rate; `passby` therefore takes every wheel from the
series, and this far field serves `fixed_point_displacement` with a cut.)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.polynomial import chebyshev

from ..lines import line_orders
from ..components.track import Track
from ..receptance.transfer import transfer_receptance

__all__: list[str] = []

_REACH_BAYS = 12.0  # kernel range |s| [bays]
_GAUSS = 12  # Gauss-Legendre nodes per panel
_ORDERS = 2.0  # force orders |m + sigma| kept
_CHEB = 20  # Chebyshev nodes in y = 1/d per side
_OMEGA_PLUS = 1e-6  # rad/s: "0+" of the static jump


def _kernel(track: Track, x: float, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes ``s`` [m] on ``[-reach, reach]`` and the weights times ``Im alpha(x, x + s; 0+)/pi``."""
    L = track.sleeper_spacing
    sleepers = np.arange(math.ceil((x - reach) / L), math.floor((x + reach) / L) + 1) * L - x
    br = np.unique(np.concatenate([[-reach, 0.0, reach], sleepers]))
    br = br[(br >= -reach) & (br <= reach)]
    br = br[np.concatenate([[True], np.diff(br) > 1e-9 * L])]
    g, gw = np.polynomial.legendre.leggauss(_GAUSS)
    lo, hi = br[:-1, None], br[1:, None]
    s = ((lo + hi) / 2 + (hi - lo) / 2 * g).ravel()
    w = ((hi - lo) / 2 * gw).ravel()
    ima = transfer_receptance(track, [_OMEGA_PLUS], x, x + s)[0].imag
    return s, w * ima / math.pi


def far_field(track: Track, result: Any, x: np.ndarray, d: np.ndarray, margin: float) -> np.ndarray:
    """The closed-form far field [m] of every wheel at offsets ``|d| > margin``, zero elsewhere.

    Parameters
    ----------
    track : Track
    result : InteractionResult
    x : numpy.ndarray
        Points [m], ``(X,)``.
    d : numpy.ndarray
        Offsets ``x - a_l - ct`` [m], ``(X, wheels, T)``.
    margin : float
        Near-field reach [m] (the series covers ``|d| <= margin``).

    Returns
    -------
    numpy.ndarray
        Real ``(X, wheels, T)`` [m], downwards positive.
    """
    out = np.zeros(d.shape)
    far = np.abs(d) > margin
    if track.damping.kind != "hysteretic" or not far.any():
        return out
    L, K, N = result.sleeper_spacing, result.harmonics, result.period_bays
    b0 = 2 * math.pi / L
    order = line_orders(N, K)
    keep = np.abs(order) <= _ORDERS
    kappa = order[keep] * b0
    P = result.coefficients[:, :, :].transpose(1, 0, 2)[:, keep]  # (l, J)
    a = result.positions
    reach = min(_REACH_BAYS * L, 0.75 * margin)
    for i, xi in enumerate(x):
        if not far[i].any():
            continue
        s, ker = _kernel(track, float(xi), reach)
        E = ker[:, None] * np.exp(1j * np.multiply.outer(s, kappa))  # (S, J)
        Pt = P * np.exp(1j * kappa[None, :] * (xi - a[:, None]))  # (l, J): force phase at x
        for side in (1.0, -1.0):
            sel = far[i] & (np.sign(d[i]) == side)
            if not sel.any():
                continue
            y = 1.0 / d[i][sel]
            ylo, yhi = float(y.min()), float(y.max())
            half = max(0.5 * (yhi - ylo), 1e-12 * abs(yhi))
            mid = 0.5 * (yhi + ylo)
            z = np.cos(math.pi * (np.arange(_CHEB) + 0.5) / _CHEB)
            yc = mid + half * z
            G = (yc[:, None] / (1.0 + np.multiply.outer(yc, s))) @ E  # (C, J)
            fc = (G @ Pt.T).real  # (C, l)
            coef = chebyshev.chebfit(z, fc, _CHEB - 1)  # (C, l)
            il, it = np.nonzero(sel)
            zt = (y - mid) / half
            vals = chebyshev.chebval(zt, coef, tensor=True)  # (l, n_sel)
            out[i, il, it] = vals[il, np.arange(il.size)]
    return out
