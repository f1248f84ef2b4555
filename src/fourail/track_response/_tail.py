"""The far field of a passing wheel at a fixed point: the ``1/d`` tail of hysteretic damping in closed form.

``w_l(x, d) = (1/pi) int Im alpha(x, x + s; 0+) P_l(x + s) / (d + s) ds`` (``docs/theory.md`` Section 8,
"The far field"), by Gauss-Legendre panels in ``s`` and Chebyshev interpolation in ``y = 1/d``; zero for
``constant`` and ``viscous`` damping, whose quasi-static field decays exponentially.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.polynomial import chebyshev

from ..arrays import sorted_unique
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
    br = sorted_unique(np.concatenate([[-reach, 0.0, reach], sleepers]))
    br = br[(br >= -reach) & (br <= reach)]
    br = br[np.concatenate([[True], np.diff(br) > 1e-9 * L])]
    g, gw = np.polynomial.legendre.leggauss(_GAUSS)
    lo, hi = br[:-1, None], br[1:, None]
    s = ((lo + hi) / 2 + (hi - lo) / 2 * g).ravel()
    w = ((hi - lo) / 2 * gw).ravel()
    ima = transfer_receptance(track, [_OMEGA_PLUS], x, x + s)[0].imag
    return s, w * ima / math.pi


def far_field(track: Track, result: Any, x: np.ndarray, d: np.ndarray, margin: float) -> np.ndarray:
    """The far field [m], downwards, ``(X, wheels, T)``, of every wheel at ``|d| > margin`` (zero elsewhere)."""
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
