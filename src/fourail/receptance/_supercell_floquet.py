"""Floquet poles of a super-cell's moving-load integrand (``docs/theory.md`` Section 11).

With ``omega(u) = sigma Omega_S - u c`` (``u`` [rad/m], ``Omega_S = b_S c``,
``b_S = 2 pi/S_L``) the integrand of `supercell_moving` is, on the whole real
axis of ``u``,

.. math::
    f_{km}(u) = \\Big[H_k \\delta_{km} - \\frac{1}{S_L} H_k H_m\\, g_k^T T \\hat g_m\\Big] e^{i \\beta_k d},
    \\qquad \\beta_k = u + k b_S,

``T = Sd (I + G Sd)^{-1}`` with the full phased lattice sums ``G_pq = (1/S_L)
sum_n H(beta_n) exp(i beta_n (x_p - x_q))`` (home wave included: off the real
axis nothing is singular). Each element ``p`` (a sleeper's support, a damper)
has ``k_p = N_p/D_p`` (`CellBranch.elements`), so ``I + G Sd = M diag(D)^{-1}``
with ``M = diag(D) + G diag(N)`` and ``T = diag(N) M^{-1}``: the poles of
``f`` are the zeros of ``det M``. ``G`` has rank-one poles where ``cos u S_L
= cos b_r S_L`` (``b_r^2`` the roots of the free rail's dispersion relation
in ``beta^2``), so

.. math::
    F(u) = \\det\\big(M(u) \\operatorname{diag}(s)^{-1}\\big)\\, \\prod_r \\frac{C - C_r}{1 + |C_r|},
    \\qquad C = \\cos u S_L,\\; C_r = \\cos b_r S_L,

(``s_p`` the static ``|D_p(0)|``, a scale) is analytic wherever the damping
law is (everywhere for constant and viscous damping, on each branch for
hysteretic damping, above the axis for causal damping). For ``S = 1`` without
dampers its zeros are those of ``P`` of `_floquet`.

Seeds: the super-cell's Floquet wavenumbers (`_supercell_chain.Chain`) at the real
frequency of each zone's centre (width ``b_S``; the guard's repairs add a quarter
zone either side), rings around the elements' resonances (``D_p = 0``) and the
moving-load poles of the equivalent continuously supported rail near ``omega =
0``; a quasi-Newton iteration with a forward difference for ``F'``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..arrays import sorted_unique
from ..components.supercell import SupercellTrack
from ._beam import partial_fractions
from ._floquet import Branch, winkler_seeds
from ._phased_lattice import reduce_separations
from ._pole_search import unique_index
from ._supercell_chain import Chain

__all__ = ["CellBranch", "CellProblem", "newton"]


class CellBranch:
    """The rail's moduli and the point elements' ``(N_p, D_p)`` on one side of ``omega = 0`` (`sign`)."""

    def __init__(self, track: SupercellTrack, sign) -> None:
        self.track, self.sign = track, sign
        self.rail = Branch(track.track, sign)
        self.kind = track.damping.kind
        # per element (k_a, eta_a, k_b, eta_b, m): a sleeper's pad, ballast and mass; a damper's spring, none, mass
        elems = [(sup.pad.stiffness, sup.pad.loss_factor, sup.ballast.stiffness, sup.ballast.loss_factor,
                  sup.sleeper_mass) for sup in (track.support(j) for j in range(track.cell.bays))]
        elems += [(d.stiffness, d.loss_factor, 0.0, 0.0, d.mass) for d in track.cell.dampers]
        self._resonances = None
        self._columns = tuple(np.array(col, dtype=float) for col in zip(*elems))  # (P,) each
        etas, back = sorted_unique(np.concatenate([self._columns[1], self._columns[3]]), return_inverse=True)
        self._etas = (etas, back.reshape(2, -1))
        _, D0 = self.elements(np.zeros(1))
        self.scale = np.abs(D0[0])  # (P,)

    def with_sign(self, sign) -> "CellBranch":
        """The same track on the other hysteretic branch (other kinds: this branch)."""
        return CellBranch(self.track, sign) if self.kind == "hysteretic" else self

    def factor(self, eta: float, om):
        """The law's complex factor ``k*/k`` at complex `om` [rad/s] on this branch (`Damping.factor`, the
        hysteretic law at its branch's sign)."""
        return self.track.damping.factor(eta, self.sign if self.kind == "hysteretic" else om)

    def _springs(self, om) -> tuple[np.ndarray, np.ndarray]:
        """``(a, b)`` ``om.shape + (P,)`` [N/m]: each element is ``a`` in series with ``b - m omega^2`` (``k_p = a
        (b - m w^2)/(a + b - m w^2)``; a damper's ``b`` is 0: ``Z = k_d* (-m w^2)/(k_d* - m w^2)``), the law's factor
        once per distinct loss factor."""
        ka, _, kb, _, _ = self._columns
        etas, back = self._etas
        fac = np.empty(om.shape + (len(etas),), complex)
        for i, eta in enumerate(etas):
            fac[..., i] = self.factor(eta, om)
        return ka * fac[..., back[0]], kb * fac[..., back[1]]

    def elements(self, om) -> tuple[np.ndarray, np.ndarray]:
        """``(N, D)`` ``om.shape + (P,)`` with ``k_p = N_p/D_p`` [N/m] at complex `om` [rad/s]."""
        om = np.asarray(om)
        a, b = self._springs(om)
        b = b - self._columns[4] * (om * om)[..., None]
        return (a * b).astype(complex), (a + b).astype(complex)

    def resonances(self) -> np.ndarray:
        """Complex ``omega`` [rad/s] near which some ``D_p = 0`` (sleeper on its springs, damper mass), both signs
        of ``Re omega`` (seeds: a fixed-point estimate for the frequency-dependent laws)."""
        if self._resonances is None:
            self._resonances = self._fixed_points()
        return self._resonances.copy()

    def _fixed_points(self) -> np.ndarray:
        """The iteration of `resonances`, ``omega = +-sqrt((a + b)(omega)/m)`` per element (`_springs`), both
        signs of each element in turn."""
        m = self._columns[4]
        P = m.size
        out = np.empty((P, 2), complex)
        a, b = self._springs(np.zeros(1))
        for i, s in enumerate((1.0, -1.0)):
            w = s * np.sqrt(np.abs(a[0] + b[0]) / m) + 0j
            for _ in range(30):
                a, b = self._springs(w)  # (P, P): element p's springs at its own omega on the diagonal
                w = s * np.sqrt(np.diagonal(a + b) / m)
            out[:, i] = w
        return out.ravel()


def _add_bounded_fraction(total: np.ndarray, coef: np.ndarray, z: np.ndarray, d0: np.ndarray, period: float,
                          buf: np.ndarray, grid: tuple | None) -> None:
    """``total += coef e^{i z d0}/(1 - e^{i z S_L})`` ``(n, D)`` for ``z``, `coef` ``(n, 1)``, as
    ``-e^{i z (d0 - S_L)}/(1 - e^{-i z S_L})`` where ``Im z < 0`` (``0 <= d0 < S_L``: every exponential below 1;
    `buf` the work array). With `grid` ``(m, M)`` (``d0 = m S_L/M``) the exponentials are the powers of the one
    of ``S_L/M``, ``e^{+-i z S_L/M}`` (below 1), by a running product: one complex exponential per point instead
    of one per separation."""
    low = z.imag < 0
    sign = np.where(low, -1.0, 1.0)
    iz = 1j * z
    if grid is None:
        np.multiply(iz, np.where(low, d0 - period, d0), out=buf)
        np.exp(buf, out=buf)
        last = np.exp(sign * iz * period)
    else:
        m, M = grid
        powers = np.empty((z.shape[0], M + 1), complex)
        powers[:, 0] = 1.0
        powers[:, 1:] = np.exp(sign * iz * (period / M))
        np.cumprod(powers, axis=1, out=powers)
        np.copyto(buf, np.where(low, powers[:, M - m], powers[:, m]))
        last = powers[:, M:]
    buf *= coef * sign / (1.0 - last)
    total += buf


def _grid(d0: np.ndarray, period: float, most: int = 64) -> tuple | None:
    """``(m, M)`` with ``d0 = m S_L/M`` (integers ``m``, to ``1e-11`` of a step), the smallest ``M <= most``, or
    None (separations off every such grid)."""
    for M in range(1, most + 1):
        m = d0 * (M / period)
        k = np.round(m)
        if np.all(np.abs(m - k) <= 1e-11):
            return k.astype(int), M
    return None


def _distinct_separations(delta: np.ndarray, period: float) -> tuple[np.ndarray, np.ndarray]:
    """``(d0, back)``: the distinct ``Delta0`` of `delta` reduced to ``[0, S_L)``, values within ``1e-12 S_L`` one
    (and ``S_L - epsilon`` 0: ``G~`` is periodic and continuous in ``Delta``), ``d0[back]`` each separation's."""
    tol = 1e-12 * period
    d0 = reduce_separations(delta, period)[0]
    d0 = np.where(d0 > period - tol, 0.0, d0)
    order = np.argsort(d0, kind="stable")
    first = np.r_[True, np.diff(d0[order]) > tol]
    back = np.empty(delta.size, dtype=int)
    back[order] = np.cumsum(first) - 1
    return d0[order][first], back


class CellProblem:
    """The super-cell block problem at one speed and ``sigma`` (in units of ``Omega_S``)."""

    def __init__(self, track: SupercellTrack, speed: float, sigma: float) -> None:
        self.track = track
        self.c, self.sigma = float(speed), float(sigma)
        self.period = track.length
        self.bs = 2.0 * math.pi / self.period
        self.Ws = self.bs * self.c
        self.b0, self.W0 = self.bs, self.Ws  # the names of `_floquet.Problem` (`_contour.free_poles` reads them)
        self.x = track.element_positions
        # 0 <= Delta0 < S_L: the gauge cancels the j of Delta = Delta0 + j S_L; the separations' distinct values
        # (rounding makes 1.2 - 0.3 and 0.9 two: the complex exponentials of each are most of `F`'s cost)
        self._d0, self._back = _distinct_separations((self.x[:, None] - self.x[None, :]).ravel(), self.period)
        self._grid = _grid(self._d0, self.period)

    def omega(self, u):
        """``omega(u) = sigma Omega_S - u c`` [rad/s]."""
        return self.sigma * self.Ws - u * self.c

    def omega_to_u(self, om):
        """``u = (sigma Omega_S - omega)/c`` [rad/m]."""
        return (self.sigma * self.Ws - np.asarray(om)) / self.c

    def lattice(self, br: CellBranch, u: np.ndarray, om: np.ndarray | None = None, h=None):
        """``(G~, fac)``: the gauged phased lattice sums ``G~_pq = G_pq exp(-i u (x_p - x_q))`` ``(n, P, P)``
        [m/N] at complex `u` (bounded in both half planes: ``G`` itself grows like ``exp(|Im u| |x_p - x_q|)``) and
        the pole factor ``prod_r (C - C_r) exp(i h u S_L)/(1 + |C_r|)`` ``(n,)`` of `F`, bounded in the half
        plane `h` (+-1 per point; default the point's own)."""
        u = np.asarray(u, dtype=complex)
        om = self.omega(u) if om is None else om
        h = np.where(u.imag >= 0, 1.0, -1.0) if h is None else h
        bp = br.rail.beam(om)
        Lam = self.period
        turn = np.exp(1j * h * u * Lam)
        C = 0.5 * (1.0 + np.exp(2j * h * u * Lam))  # cos(u S_L) exp(i h u S_L)
        d0 = self._d0[None, :]
        total = np.zeros((u.size, d0.size), complex)
        buf = np.empty_like(total)
        fac = 1.0
        for c_r, X in partial_fractions(bp):
            b = np.sqrt(np.asarray(X, dtype=complex))
            b = np.where(b.imag < 0, -b, b)[:, None]
            E = np.exp(1j * b * Lam)
            # the sum of the module times exp(-i u Delta) = exp(-i u Delta0) exp(-i u j S_L), its j cancelled; each
            # fraction in the form whose exponentials stay below 1 (numerator and denominator times exp(-i z S_L)
            # where Im z < 0: the other form overflows far from the axis)
            bu, bv = b - u[:, None], -(b + u[:, None])  # first: e^{i bu d0}/(1 - e^{i bu L}); second: bv likewise
            coef = np.asarray(c_r)[..., None] * (0.5j * Lam / b)
            with np.errstate(all="ignore"):
                _add_bounded_fraction(total, coef, bu, d0, Lam, buf, self._grid)
                _add_bounded_fraction(total, -coef, bv, d0, Lam, buf, self._grid)
            with np.errstate(all="ignore"):  # far down the legs (which need G only) cos(b S_L) overflows
                Cr = 0.5 * (E[:, 0] + 1.0 / E[:, 0])
                fac = fac * (C - Cr * turn) / (1.0 + np.abs(Cr))
        P = self.x.size
        G = total[:, self._back].reshape(u.size, P, P) / Lam
        return G, fac

    def matrix(self, br: CellBranch, u: np.ndarray, h=None):
        """``(M~, fac, N, D, G~)`` at complex `u`: ``M~ = diag(D) + G~ diag(N)`` ``(n, P, P)``, the gauged ``M``
        (``M = X M~ X^-1``, ``X = diag(exp(i u x_p))``: the same determinant, null vectors ``X^-1 r`` and ``l^T X``)."""
        om = self.omega(np.asarray(u, dtype=complex))
        G, fac = self.lattice(br, u, om, h)
        N, D = br.elements(om)
        M = G * N[:, None, :]
        idx = np.arange(D.shape[-1])
        M[:, idx, idx] += D
        return M, fac, N, D, G

    def F(self, br: CellBranch, u: np.ndarray, h=None) -> np.ndarray:
        """The dispersion function ``F(u)`` of the module at complex `u` [rad/m], times ``exp(2 i h u S_L)``
        (bounded in the half plane `h`, +-1 per point; default the point's own)."""
        M, fac, *_ = self.matrix(br, np.atleast_1d(u), h)
        with np.errstate(all="ignore"):
            return np.linalg.det(M / br.scale[None, None, :]) * fac

    def seeds(self, br: CellBranch, zones: np.ndarray, half: int = 0) -> np.ndarray:
        """Newton seeds in `zones` (``u`` near ``n b_S``), in half plane `half` if +-1: the Floquet wavenumbers at
        each zone's centre (`chain_seeds`; the guard's repairs add those a quarter zone to either side), rings
        around the elements' resonances and the moving-load poles of the mean support near ``omega = 0``."""
        bs = self.bs
        lo, hi = (zones.min() - 0.5) * bs, (zones.max() + 0.5) * bs
        seeds = [self.chain_seeds(br, zones * bs, half)]
        extra = []
        for wk in br.resonances():
            uk = self.omega_to_u(wk)
            if uk.real + 1.5 * bs < lo or uk.real - 1.5 * bs > hi:
                continue
            ang = np.exp(2j * np.pi * np.arange(12) / 12)
            extra.append(uk + bs * np.concatenate([[0.0], *(r * ang for r in (0.1, 0.25, 0.45))]))
        # near omega = 0: the moving-load poles of the rail on the super-cell's mean support
        kf = sum(float(np.real(self.track.support_stiffness(j, np.array([0.0]))[0]))
                 for j in range(self.track.cell.bays)) / self.period
        extra.append(winkler_seeds(br.rail.EI0, br.rail.rhoA, kf, self.sigma * self.Ws, self.c, lo - bs, hi + bs))
        extra = np.concatenate(extra)
        if half:
            extra = extra[extra.imag * half > -0.05 * bs]
        seeds.append(extra)
        out = np.concatenate(seeds)
        return out[np.isfinite(out)]

    def chain_seeds(self, br: CellBranch, uc: np.ndarray, half: int = 0) -> np.ndarray:
        """The Floquet wavenumbers of the super-cell's chain at the real frequencies ``omega(uc)``, each placed in
        the zone of its `uc` [rad/m] (half plane `half` if +-1, else both)."""
        bs = self.bs
        om = self.omega(uc)
        om = np.where(np.abs(om) < 1e-3, 1e-3, om)  # the chain at omega = 0 is singular for a free end
        track = self.track
        if br.kind == "hysteretic":  # the branch at every real omega: k(1 + i eta), conjugated for sign -1
            base = dataclasses.replace(track.track, damping=dataclasses.replace(track.damping, kind="constant"))
            track = dataclasses.replace(track, track=base)
        with np.errstate(all="ignore"):
            lam = np.linalg.eigvals(Chain(track, om).x)  # (n, 2), |lambda| < 1: decaying to the right
        if br.kind == "hysteretic" and np.ndim(br.sign) == 0 and br.sign < 0:
            lam = np.conj(lam)
        q = -1j * np.log(lam + 0j) / self.period  # e^{i q S_L} = lambda, Im q > 0
        v = q if half == 1 else -q if half == -1 else np.concatenate([q, -q], axis=1)
        return (v + np.round((uc[:, None] - v.real) / bs) * bs).ravel()


def newton(pr: CellProblem, br: CellBranch, u: np.ndarray, iters: int = 30,
           known: np.ndarray | None = None) -> np.ndarray:
    """Refine seeds `u` [rad/m] to zeros of ``F``; seeds still moving are dropped. ``F'`` by a forward difference,
    refreshed on the first two steps and every second after (a quasi-Newton iteration: the zeros are those of
    ``F``, located to its rounding).

    `known`: zeros divided out (``F / prod (u - z)``, each seed seeing those within two zones of it), so that
    seeds drawn to them find the others; a seed still taking steps of a tenth of a zone after 16 is dropped
    (deflated, some wander without end; those that find a zero have settled by 12)."""
    u = np.asarray(u, dtype=complex)
    near = None
    if known is not None and known.size:
        near = np.abs(u[:, None].real - known[None, :].real) < 2.0 * pr.bs  # (seeds, known)
    bs = pr.bs
    h = 1e-6 * bs
    cap = 0.25 * bs
    done = []
    last = np.full(u.size, np.inf)
    # F grows like exp(2 S_L |Im u|) off the axis: `F` is normalised for the seed's half plane (fixed per seed:
    # the same zeros), whose linearisation then holds over the zone's width
    grow = np.where(u.imag >= 0, 1.0, -1.0)
    dF = np.zeros(u.size, complex)
    for it in range(iters):
        n = u.size
        if n == 0:
            break
        if it < 2 or it % 2 == 0:
            vals = pr.F(br, np.concatenate([u, u + h]), np.tile(grow, 2))
            F0 = vals[:n]
            dF = (vals[n:] - F0) / h
        else:
            F0 = pr.F(br, u, grow)
        with np.errstate(all="ignore"):
            dlog = dF / F0
            if near is not None:
                dlog = dlog - np.sum(np.where(near, 1.0 / (u[:, None] - known[None, :]), 0.0), axis=1)
            step = 1.0 / dlog
        a = np.abs(step)
        ok = np.isfinite(a)
        if near is not None and it >= 16:
            ok &= a <= 0.1 * bs
        u, step, a, last, grow, dF = u[ok], step[ok], a[ok], last[ok], grow[ok], dF[ok]
        if near is not None:
            near = near[ok]
        big = a > cap
        step = np.where(big, step * (cap / np.where(big, a, 1.0)), step)
        u = u - step
        conv = a < 1e-12 * (1.0 + np.abs(u))
        done.append(u[conv])
        u, last, grow, dF = u[~conv], a[~conv], grow[~conv], dF[~conv]
        if near is not None:
            near = near[~conv]
        if it in (2, 6, 12):
            keep = unique_index(u, 1e-6 * bs)
            u, last, grow, dF = u[keep], last[keep], grow[keep], dF[keep]
            if near is not None:
                near = near[keep]
    if u.size:  # limited by the rounding noise of F: tiny last step
        done.append(u[last < 1e-8 * (1.0 + np.abs(u))])
    roots = np.concatenate(done) if done else np.zeros(0, complex)
    roots = roots[unique_index(roots, 1e-7 * bs)]
    # a zero is where |F| is small against its values a little away (a tiny Newton step alone also stops where F
    # overflows or varies on a scale far below the zone's)
    dz = 1e-3 * bs
    n = roots.size
    side = np.tile(np.where(roots.imag >= 0, 1.0, -1.0), 4)
    vals = np.abs(pr.F(br, np.concatenate([roots, roots + dz, roots - dz, roots + 1j * dz]), side))
    with np.errstate(all="ignore"):
        ok = vals[:n] <= 1e-6 * np.min(vals[n:].reshape(3, n), axis=0)
    return roots[ok & np.isfinite(vals[:n])]
