"""Physics shared by the two moving-load methods: block request, lattice integrand, free-rail tail.

On segment ``s`` at the Brillouin-zone wavenumber ``q`` [rad/m] the frequency
is ``omega_s = (s + sigma) Omega0 - q c`` and the integrand entries are
``w a_{k-s}`` and ``a_{k-s}``, ``a_n = H(q + n beta0, omega_s)`` [m^2/N],
``w = -kappa/(1 + kappa S)``, ``kappa = k_s(omega_s)/L``. The home term
(``beta = q``, column ``k = s``), singular as ``q -> 0`` with ``omega_s -> 0``,
is kept out of the lattice sum and combined in forms that stay finite; the
free-rail term beyond the integrated segments comes from its large-``|beta|``
expansion. Both are derived in ``docs/theory.md`` Section 3.1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..arrays import sorted_unique
from ..components.track import Track
from ..errors import InputError
from ..validation import check_finite_array, check_positive
from ._beam import (
    BeamProperties,
    dynamic_stiffness,
    lattice_sum_without_home,
    receptance,
)

#: Slowest load speed accepted [m/s]: the residue method keeps ``500 m/s / c``
#: zones on either side (10 000 at 0.05 m/s, 50 000 at this limit).
MIN_SPEED = 0.01

__all__ = ["MIN_SPEED", "check_load_speed", "BlockSpec", "receptance_scale", "lattice_integrand", "indicator",
           "pole_window", "free_rail_tail"]


def check_load_speed(speed: float, critical: float, which: str = "") -> float:
    """`speed` [m/s] if ``MIN_SPEED <= speed < critical`` [m/s], else `InputError` (`which`: how the critical
    speed was found, for the message)."""
    c = check_positive("speed", speed, "m/s")
    if c < MIN_SPEED:
        raise InputError(
            f"speed must be at least {MIN_SPEED:g} m/s, got {c:g} m/s: the number of wavenumber zones grows as "
            "1/c; for a load this slow use the stationary receptance (fourail receptance without --speed)"
        )
    if c >= critical:
        raise InputError(
            f"speed must be below the critical speed of the track ({critical:.1f} m/s{which}), got {c:g} m/s: "
            "no steady periodic solution exists at or above it"
        )
    return c


@dataclass(frozen=True, eq=False)
class BlockSpec:
    """Checked request for a block of `quasi_receptance_block` (`index`: union of `rows`, `cols`, at `ri`, `ci`)."""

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
        """Check the block arguments (``0 <= sigma < 1``, finite offsets) and form the union of the indices."""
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


def lattice_integrand(track: Track, speed, index: np.ndarray, sigma, s: np.ndarray, q: np.ndarray,
                      supports: tuple | None = None):
    """Integrand ``(X, A, uh, fh, dh)`` at nodes ``(s, q)``: ``w a``, ``a`` per column, home column regularised.

    `speed` [m/s] and `sigma` are scalars or one per node; `supports` ``(tracks, which)``: node ``i`` on the
    supports of ``tracks[which[i]]`` (tracks with the rail, spacing and damping law of `track`).
    """
    om = (s + sigma) * (track.beta0 * speed) - q * speed
    bp = BeamProperties(track, om)
    if supports is None:
        ks = track.support_stiffness(om)
    else:
        tracks, which = supports
        ks = np.empty(om.shape, dtype=complex)
        for k, other in enumerate(tracks):
            sel = which == k
            if sel.any():
                ks[sel] = other.support_stiffness(om[sel])
    kappa = ks / track.sleeper_spacing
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


def indicator(X, A, uh, fh, dh, s: np.ndarray, index: np.ndarray, window) -> np.ndarray:
    """Refinement functions: ``w a_n^2 + a_n`` and ``w a_n a_{n+1}`` for the columns within `window` of home
    (one for all nodes, or one per node: zeros beyond a node's own, out to the largest)."""
    U = A.shape[1]
    per_node = np.ndim(window) > 0
    wmax = int(np.max(window)) if per_node else int(window)
    rel = np.arange(-wmax, wmax + 1)
    centre = np.searchsorted(index, s)  # position of k = s (or where it would be)
    cols = centre[:, None] + rel[None, :]
    valid = (cols >= 0) & (cols < U)
    if per_node:
        valid &= np.abs(rel)[None, :] <= np.asarray(window)[:, None]
    cols = np.clip(cols, 0, U - 1)
    Xg = np.take_along_axis(X, cols, axis=1)
    Ag = np.take_along_axis(A, cols, axis=1)
    I1 = Xg * Ag + Ag
    I2 = Xg[:, :-1] * Ag[:, 1:]
    has = np.nonzero(uh >= 0)[0]
    w0 = wmax
    I1[has, w0] = dh[has]
    # a_{h-1} w a_h and w a_h a_{h+1}
    I2[has, w0] = fh[has] * Ag[has, w0 + 1]
    I2[has, w0 - 1] = fh[has] * Ag[has, w0 - 1]
    I1 = np.where(valid, I1, 0.0)
    I2 = np.where(valid[:, :-1] & valid[:, 1:], I2, 0.0)
    return np.concatenate([I1, I2], axis=1)


def pole_window(track: Track, omega_max: float, beta0: float | None = None) -> int:
    """Number of lattice indices (spacing `beta0`, default the track's) around the home term that can hold
    free-rail poles for ``|omega| <= omega_max``."""
    rail = track.rail
    b_eb = (rail.density * rail.area * omega_max**2 / rail.bending_stiffness) ** 0.25
    c_shear = math.sqrt(rail.shear_coefficient * rail.shear_modulus / rail.density)
    b = max(1.5 * b_eb, 1.2 * omega_max / c_shear)
    return int(math.ceil(b / (track.beta0 if beta0 is None else beta0))) + 3


def _tail_integrals(B: float, d, nmax: int) -> np.ndarray:
    """``J_n = int_B^inf exp(i beta d) beta^-n dbeta`` for n = 1..nmax (B > 0), shape ``(nmax + 1,) + shape(d)``."""
    d = np.asarray(d, dtype=float)
    flat = d.reshape(-1)
    J = np.zeros((nmax + 1, flat.size), dtype=complex)
    for n in range(2, nmax + 1):  # d = 0 (J_1 diverges there and is not used)
        J[n] = B ** (1 - n) / (n - 1)
    nz = np.flatnonzero(flat != 0.0)
    if nz.size:
        from scipy.special import sici

        dn = flat[nz]
        si, ci = sici(B * np.abs(dn))
        Jn = np.zeros((nmax + 1, nz.size), dtype=complex)
        Jn[1] = -ci + 1j * np.copysign(1.0, dn) * (0.5 * math.pi - si)
        e = np.exp(1j * B * dn)
        for n in range(2, nmax + 1):
            Jn[n] = e * B ** (1 - n) / (n - 1) + 1j * dn / (n - 1) * Jn[n - 1]
        J[:, nz] = Jn
    return J.reshape((nmax + 1,) + d.shape)


def _tail_nodes(n: int = 16, octaves: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre rule on ``(0, 1]``, `n` nodes on each of `octaves` panels halving towards 0."""
    x, w = np.polynomial.legendre.leggauss(n)
    lo = 2.0 ** -np.arange(1, octaves + 1, dtype=float)
    half = 0.5 * lo  # panel [lo, 2 lo] has half-width lo/2
    t = (lo * 1.5)[:, None] + half[:, None] * x[None, :]
    return t.ravel(), (half[:, None] * w[None, :]).ravel()


_TAIL_NODES = _tail_nodes()


def _viscous_tail(track: Track, speed: float, Omega: float, B: float, sign: float) -> complex:
    """``int H(beta, Omega - beta c) dbeta`` over ``sign*beta > B`` at ``d = 0``, numerically in ``t = B/|beta|``."""
    t, wq = _TAIL_NODES
    tz = B * speed / (sign * Omega) if sign * Omega > B * speed else 0.0
    if 0.0 < tz < 1.0:
        # map each geometric panel rule onto (0, tz] and (tz, 1]
        t = np.concatenate([tz * t, tz + (1.0 - tz) * t])
        wq = np.concatenate([tz * wq, (1.0 - tz) * wq])
    beta = sign * B / t
    bp = BeamProperties(track, Omega - beta * speed)
    return complex(np.sum(wq * receptance(bp, beta) * B / t**2))


def _expanded_tail(track: Track, speed: float, Omega: float, B: float, sign: float, d):
    """``int H e^{i beta d} dbeta`` over ``sign*beta > B`` by the large-``|beta|`` expansion (`d` scalar or array)."""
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


def free_rail_tail(track: Track, speed: float, Omega: float, beta_lo: float, beta_hi: float, d):
    """``(1/2pi) int H(beta, Omega - beta c) e^{i beta d} dbeta`` over ``beta > beta_hi`` and ``beta < beta_lo``
    (complex; an array for an array of offsets `d` [m])."""
    # moduli that vary with omega along the tail (viscous, causal): numerically at d = 0
    numeric = track.damping.kind in ("viscous", "causal")
    dd = np.atleast_1d(np.asarray(d, dtype=float))
    at0 = (dd == 0.0) if numeric else np.zeros(dd.shape, dtype=bool)
    total = np.zeros(dd.shape, dtype=complex)
    for B, sign in ((beta_hi, 1.0), (-beta_lo, -1.0)):
        if not at0.all():
            total[~at0] += _expanded_tail(track, speed, Omega, B, sign, dd[~at0])
        if at0.any():
            total[at0] += _viscous_tail(track, speed, Omega, B, sign)
    total /= 2.0 * math.pi
    return complex(total[0]) if np.ndim(d) == 0 else total.reshape(np.shape(d))
