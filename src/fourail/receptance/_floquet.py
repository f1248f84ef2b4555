"""Floquet poles of the moving-load integrand: the zeros of ``1 + kappa S`` as those of an entire function.

With ``omega(u) = sigma Omega0 - u c`` (``u`` [rad/m], the wavenumber of the
integral of `_residues`), the lattice sum in partial fractions ``S =
A_1/(C_1 - C) + A_2/(C_2 - C)``, ``C = cos uL``, ``C_i = cos b_i L``, ``A_i =
c_i (L/2 b_i) sin b_i L`` (``b_i^2`` the roots of the free-rail dispersion
relation in ``beta^2``, ``c_i`` the partial-fraction coefficients of ``H``),
and ``kappa = N/(L D_s)`` (``N = k_P (k_B - m_S omega^2)``, ``D_s = k_P + k_B -
m_S omega^2``), the poles are the zeros of

.. math::
    P(u) = D_s (C_1 - C)(C_2 - C) + \\frac{N}{L}\\,[A_1 (C_2 - C) + A_2 (C_1 - C)].

With causal damping ``k_P``, ``k_B``, ``E I`` and ``kappa A G`` are
rational in ``omega`` (the Maxwell arms, `_Arms`), poles at ``omega = i
omega_j``: ``P`` is then analytic in the upper half plane of ``u`` only.

`Branch` holds the moduli and springs on one side of ``omega = 0``, `Problem`
the block at one speed and ``sigma``; the search is in `_pole_search`.
"""

from __future__ import annotations

import numpy as np

from ..components.track import DiscreteSupport, Track
from ..errors import InputError
from ._beam import BeamProperties

__all__ = ["Branch", "Problem", "winkler_seeds", "dispersion_slope"]


class _Arms:
    """The generalised Maxwell laws of the rail, pad and ballast (``damping = "causal"``) on one set of arms.

    Each factor ``f(omega) = s (1 + sum_j a_j i omega/(omega_j + i omega))`` is written ``f = A - sum_j b_j
    R_j`` with ``R_j = 1/(omega_j + i omega)``, ``A = s (1 + sum_j a_j)``, ``b_j = s a_j omega_j``: one array of
    ``R_j`` per evaluation serves the four values. Poles at ``omega = i omega_j`` (upper half plane of
    ``omega``, lower of ``u``): analytic where the upper closure needs them.
    """

    def __init__(self, wj: np.ndarray, static: np.ndarray, arms: np.ndarray) -> None:
        self.wj, self.static, self.arms = wj, static, arms  # (J,), (4,), (J, 4)

    @classmethod
    def of(cls, track: Track) -> "_Arms":
        d, rail, sup = track.damping, track.rail, track.support
        base = (rail.bending_stiffness, rail.shear_stiffness, sup.pad.stiffness, sup.ballast.stiffness)
        laws = [d.ladder(eta) for eta in (rail.loss_factor, rail.loss_factor, sup.pad.loss_factor,
                                          sup.ballast.loss_factor)]
        wj = np.unique(np.concatenate([law.omega_j for law in laws]))
        static = np.empty(4)
        arms = np.zeros((wj.size, 4))
        for i, (k, law) in enumerate(zip(base, laws)):
            static[i] = k * law.scale * (1.0 + float(np.sum(law.a_j)))
            arms[np.searchsorted(wj, law.omega_j), i] = k * law.scale * law.a_j * law.omega_j
        return cls(wj, static, arms)

    def __call__(self, om) -> tuple:
        """``(E I, kappa A G, k_P, k_B)`` at `om` [rad/s] (any shape, complex allowed)."""
        om = np.asarray(om)
        R = 1.0 / (self.wj + 1j * om[..., None])
        v = self.static - R @ self.arms
        return v[..., 0], v[..., 1], v[..., 2], v[..., 3]

    def support_roots(self, ms: float) -> np.ndarray:
        """The sleeper resonances: ``omega`` with ``k_P + k_B - m_S omega^2 = 0`` (both signs of ``Re omega``)."""
        _, _, kp, kb = self(np.asarray(0.0))
        w = complex(np.sqrt((kp + kb) / ms))
        for _ in range(60):  # the springs stiffen slowly with omega: the fixed point converges
            _, _, kp, kb = self(np.asarray(w))
            new = complex(np.sqrt((kp + kb) / ms))
            if abs(new - w) <= 1e-12 * abs(w):
                break
            w = new
        return np.array([new, -np.conj(new)])


class Branch:
    """The track's complex moduli and support ``k_s = N/D_s`` on one side of ``omega = 0`` (`sign`)."""

    def __init__(self, track: Track, sign) -> None:
        if not isinstance(track.support, DiscreteSupport):
            raise InputError("residue_block needs a DiscreteSupport (pad, sleeper, ballast)")
        self.track = track
        self.sign = sign
        rail = track.rail
        self.rhoA = rail.density * rail.area
        self.timoshenko = rail.theory == "timoshenko"
        self.rhoI = rail.density * rail.second_moment if self.timoshenko else 0.0
        self.L = track.sleeper_spacing
        self.kind = track.damping.kind
        sup = track.support
        self.ms = sup.sleeper_mass
        self.EI0, self.GA0 = rail.bending_stiffness, rail.shear_stiffness
        def values(at):  # (EI, GA, k_P, k_B) at `at`
            return (*track.rail_moduli(at), sup.pad.dynamic(at, track.damping), sup.ballast.dynamic(at, track.damping))

        self._fixed = self._linear = self._arms = None
        if self.kind == "viscous":
            # linear in omega: (EI, GA, k_P, k_B) = a + b omega, two products per evaluation (the inner loop)
            v0, v1 = values(np.asarray(0.0)), values(np.asarray(1.0))
            self._linear = tuple((complex(a), complex(b) - complex(a)) for a, b in zip(v0, v1))
        elif self.kind == "causal":
            self._arms = _Arms.of(track)
        else:  # constant on the branch: one evaluation
            at = np.asarray(sign, dtype=float) if self.kind == "hysteretic" else np.asarray(0.0)
            fixed = values(at)
            # one branch: Python scalars (cheaper than 0-d arrays in the inner loop)
            self._fixed = tuple(complex(v) for v in fixed) if at.ndim == 0 else fixed

    def with_sign(self, sign) -> "Branch":
        """The same track on other hysteretic branch(es), one sign or one per point (other kinds: this branch)."""
        return Branch(self.track, sign) if self.kind == "hysteretic" else self

    def values(self, om) -> tuple:
        """``(E I, kappa A G, k_P, k_B)`` on the branch at `om` [rad/s] (complex allowed; for causal damping in the
        lower half plane of ``omega`` and on the real axis, where the Maxwell arms are analytic)."""
        if self._fixed is not None:
            return self._fixed
        if self._linear is not None:
            return tuple(a + b * om for a, b in self._linear)
        return self._arms(om)

    def moduli(self, om):
        """Complex ``(E I, kappa A G)`` [N m^2, N] on the branch at `om` [rad/s] (complex allowed)."""
        return self.values(om)[:2]

    def springs(self, om):
        """Complex pad and ballast stiffnesses ``(k_P, k_B)`` [N/m] on the branch at `om` [rad/s]."""
        return self.values(om)[2:]

    def beam(self, om) -> BeamProperties:
        """`BeamProperties` of the branch at `om` [rad/s] (any shape, complex allowed)."""
        bp = BeamProperties.__new__(BeamProperties)
        bp.rhoA, bp.rhoI, bp.timoshenko, bp.L = self.rhoA, self.rhoI, self.timoshenko, self.L
        bp.omega = om
        bp.EI, bp.GA = self.moduli(om)
        return bp

    def support(self, om, vals: tuple | None = None):
        """``(N, D_s)`` with ``k_s = N/D_s`` [N/m] at `om`: pad and ballast-plus-sleeper in series (`vals`: the
        branch's `values` at `om`, if already evaluated)."""
        kp, kb = (self.values(om) if vals is None else vals)[2:]
        kb = kb - self.ms * om * om
        return kp * kb, kp + kb

    def support_poles(self) -> np.ndarray:
        """Complex ``omega`` where ``D_s = 0`` (sleeper resonance) [rad/s]."""
        if self.kind == "viscous":
            # D_s = k_P(omega) + k_B(omega) - m_S omega^2, both springs linear in omega
            kp0, kb0 = self.springs(np.asarray(0.0))
            kp1, kb1 = self.springs(np.asarray(1.0))
            return np.roots([-self.ms, (kp1 - kp0) + (kb1 - kb0), kp0 + kb0])
        if self.kind == "causal":
            return self._arms.support_roots(self.ms)
        kp, kb = self.springs(0.0)
        r = np.sqrt((kp + kb) / self.ms)
        return np.array([r, -r])

    def arm_poles(self) -> np.ndarray:
        """``omega = i omega_j`` [rad/s] where the causal law's Maxwell arms are singular (none for other kinds)."""
        return np.zeros(0, complex) if self._arms is None else 1j * self._arms.wj

    def lattice(self, om, vals: tuple | None = None):
        """``(A1, A2, C1, C2)`` of ``S = A1/(C1 - C) + A2/(C2 - C)`` at `om` (few array operations: the inner loop;
        `vals` as in `support`)."""
        w2 = om * om
        EI, GA = (self.values(om) if vals is None else vals)[:2]
        L = self.L
        if self.timoshenko:
            a = EI * GA
            t = GA - self.rhoI * w2
            mb = w2 * (GA * self.rhoI + self.rhoA * EI)  # -b of the quadratic
            disc = np.sqrt(mb * mb + (4.0 * self.rhoA) * a * w2 * t)
            inv2a = 0.5 / a
            X1 = (mb + disc) * inv2a
            X2 = (mb - disc) * inv2a
            # a (X1 - X2) = disc
            idisc = 1.0 / disc
            c1 = (EI * X1 + t) * idisc
            c2 = -(EI * X2 + t) * idisc
        else:
            X1 = np.sqrt(self.rhoA * w2 / EI)
            X2 = -X1
            c1 = 0.5 / (EI * X1)
            c2 = -c1
        b1, b2 = np.sqrt(X1), np.sqrt(X2)
        # sin and cos from one exponential and its reciprocal each
        iL = 1j * L
        e1, e2 = np.exp(iL * b1), np.exp(iL * b2)
        i1, i2 = 1.0 / e1, 1.0 / e2
        A1 = (e1 - i1) * ((-0.25j * L) * c1 / b1)
        A2 = (e2 - i2) * ((-0.25j * L) * c2 / b2)
        return A1, A2, 0.5 * (e1 + i1), 0.5 * (e2 + i2)

    def dispersion(self, om, C, parts: bool = False):
        """Entire dispersion function ``P(C, omega)`` and ``dP/dC`` (`parts`: also ``C1 - C``, ``C2 - C`` and ``N``)."""
        vals = self.values(om)
        A1, A2, C1, C2 = self.lattice(om, vals)
        N, Ds = self.support(om, vals)
        NL = N / self.L
        d1, d2 = C1 - C, C2 - C
        P = Ds * d1 * d2 + NL * (A1 * d2 + A2 * d1)
        dP = -Ds * (d1 + d2) - NL * (A1 + A2)
        if parts:
            return P, dP, d1, d2, N
        return P, dP

    def quadratic_roots(self, om):
        """The two roots ``C`` of ``P(C, omega) = 0`` at fixed `om`."""
        vals = self.values(om)
        A1, A2, C1, C2 = self.lattice(om, vals)
        N, Ds = self.support(om, vals)
        NL = N / self.L
        a = Ds
        b = -(Ds * (C1 + C2) + NL * (A1 + A2))
        c0 = Ds * C1 * C2 + NL * (A1 * C2 + A2 * C1)
        d = np.sqrt(b * b - 4 * a * c0)
        return (-b + d) / (2 * a), (-b - d) / (2 * a)


def winkler_seeds(EI: float, rhoA: float, kf: float, W: float, c: float, lo: float, hi: float) -> np.ndarray:
    """Seeds near ``omega = 0`` with ``lo <= Re u <= hi``: the moving-load poles of the rail (``EI`` [N m^2],
    ``rhoA`` [kg/m]) on the equivalent continuous support ``kf`` [N/m^2], ``EI u^4 - rhoA (W - u c)^2 + kf = 0``
    (``W = sigma Omega0`` [rad/s], `c` [m/s]), and a ring of six around each."""
    comp = np.zeros((4, 4))
    comp[np.arange(1, 4), np.arange(3)] = 1.0
    comp[:, -1] = -np.array([kf - rhoA * W * W, 2.0 * rhoA * W * c, -rhoA * c**2, 0.0]) / EI
    roots = np.linalg.eigvals(comp)
    ring = np.exp(2j * np.pi * np.arange(6) / 6)
    near0 = np.concatenate([roots, (roots[:, None] + 0.3 * np.abs(roots)[:, None] * ring).ravel()])
    return near0[(near0.real >= lo) & (near0.real <= hi)]


class Problem:
    """The block problem at one speed and ``sigma``."""

    def __init__(self, track: Track, speed: float, sigma: float) -> None:
        self.track = track
        self.c = speed
        self.sigma = sigma
        self.L = track.sleeper_spacing
        self.b0 = track.beta0
        self.W0 = self.b0 * speed
        self.hysteretic = track.damping.kind == "hysteretic"
        #: Per branch sign, zone -> largest |Im u| of the quadratic's roots there (filled by `seeds`).
        self.zone_heights: dict = {}

    def omega(self, u):
        """``omega(u) = sigma Omega0 - u c`` [rad/s] at wavenumbers `u` [rad/m]."""
        return self.sigma * self.W0 - u * self.c

    def omega_to_u(self, om):
        """The wavenumbers [rad/m] where ``omega(u)`` is `om` [rad/s]: ``u = (sigma Omega0 - omega)/c``."""
        return (self.sigma * self.W0 - np.asarray(om)) / self.c

    def P(self, br: Branch, u):
        """The entire dispersion function ``P`` at complex wavenumbers `u` [rad/m]."""
        return br.dispersion(self.omega(u), np.cos(u * self.L))[0]

    def dP_du(self, br: Branch, u, radius: float = 0.5, points: int = 4, parts: bool = False):
        """``(P, P')`` at `u`: exact ``dP/dC``, circle rule for ``dP/domega`` (4 points, 0.5 rad/s: 2e-12 relative)."""
        return dispersion_slope(br, self.omega(u), u, self.L, self.c, radius, points, parts)


    def seeds(self, br: Branch, zones: np.ndarray, half: int = 0) -> np.ndarray:
        """Newton seeds in `zones` (``u`` near ``n beta0``), in half plane `half` if +-1 (see `_pole_search`)."""
        uc, extra = self.seed_points(br, zones, half)
        return self.seeds_from_roots(br, zones, half, uc, np.stack(br.quadratic_roots(self.omega(uc) + 0j)), extra)

    def seed_points(self, br: Branch, zones: np.ndarray, half: int = 0) -> tuple[np.ndarray, list]:
        """The wavenumbers ``u_c`` [rad/m] whose frequencies give the quadratic's seeds (two per zone on the real
        axis, complex ones near the poles of ``kappa``), and the seeds found otherwise (`seeds` in two steps: the
        quadratic's roots at ``omega(u_c)`` between them, for several problems at once)."""
        b0 = self.b0
        lo, hi = (zones.min() - 0.5) * b0, (zones.max() + 0.5) * b0
        # a heavily damped support puts zeros of 1 + kappa S far off the axis, out of reach of real seeds
        uc = [np.concatenate([zones - 0.25, zones + 0.25]) * b0]
        extra = []
        for wk in br.support_poles():
            uk = (self.sigma * self.W0 - wk) / self.c
            if uk.real + 1.5 * b0 < lo or uk.real - 1.5 * b0 > hi:
                continue
            ang = np.exp(2j * np.pi * np.arange(12) / 12)
            extra.append(uk + b0 * np.concatenate([[0.0], *(r * ang for r in (0.1, 0.25, 0.45, 0.7))]))
            nk = np.round(uk.real / b0) + np.arange(-1, 2)
            ys = b0 * np.array([0.5])
            ys = np.concatenate([ys, -ys]) if not half else half * ys
            uc.append(((nk[:, None] + np.array([-0.25, 0.25])[None, :]).ravel() * b0)[:, None] + 1j * ys[None, :])
        # near omega = 0 (the zone of u = sigma beta0) the moving load on the
        # equivalent continuously supported rail has its own poles, far from the
        # stationary branches: EI u^4 - rho A (sigma Omega0 - u c)^2 + k_s(0)/L = 0
        extra.append(winkler_seeds(br.EI0, br.rhoA, self._static_support() / self.L, self.sigma * self.W0, self.c,
                                   lo - b0, hi + b0))
        return np.concatenate([a.ravel() for a in uc]), extra

    def seeds_from_roots(self, br: Branch, zones: np.ndarray, half: int, uc: np.ndarray, C: np.ndarray,
                         extra: list) -> np.ndarray:
        """`seeds` from `seed_points` and the quadratic's roots ``C`` ``(2, len(uc))`` at ``omega(uc)``."""
        b0, L = self.b0, self.L
        th = np.arccos(C + 0j) / L
        if np.ndim(br.sign) == 0:  # the guard's rectangle heights: the roots' |Im| at the zones' two real points
            y = np.nan_to_num(np.max(np.abs(th[:, :2 * zones.size].imag), axis=0), nan=0.0, posinf=0.0)
            y = np.maximum(y[:zones.size], y[zones.size:])
            self.zone_heights.setdefault(float(br.sign), {}).update(zip(zones.astype(int).tolist(), y.tolist()))
        if half:  # the sign that puts the seed in the wanted half plane
            v = np.where(th.imag * half < 0, -th, th)
        else:
            v = np.concatenate([th, -th])
        # shift into the zone of u_c
        seeds = [(v + np.round((uc.real - v.real) / b0) * b0).ravel()]
        extra = np.concatenate(extra)
        if half:
            extra = extra[extra.imag * half > -0.05 * b0]
        seeds.append(extra)
        return np.concatenate(seeds)

    def _static_support(self) -> float:
        """Static stiffness of one support ``k_s(0)`` [N/m] (pad and ballast in series)."""
        sup, damping = self.track.support, self.track.damping
        kp, kb = (float(np.real(s.dynamic(0.0, damping))) for s in (sup.pad, sup.ballast))
        return kp * kb / (kp + kb)


def dispersion_slope(br: Branch, om, u, L: float, c, radius: float = 0.5, points: int = 4, parts: bool = False):
    """`Problem.dP_du` at frequencies `om` [rad/s] of the wavenumbers `u` [rad/m], speed `c` [m/s] (a scalar, or one
    per point with a branch of per-point arrays for the ``points + 1`` evaluations of each, point-major: several
    problems at once)."""
    om, u = np.asarray(om), np.asarray(u)
    C = np.cos(u * L)
    z = radius * np.exp(2j * np.pi * np.arange(points) / points)
    # the point itself and the circle in one evaluation (flat: a branch of per-point arrays matches it)
    shape = om.shape + (points + 1,)
    Pall, dall, d1, d2, N = (v.reshape(shape) for v in br.dispersion(
        (om[..., None] + np.concatenate([[0.0], z])).reshape(-1), np.broadcast_to(C[..., None], shape).reshape(-1),
        parts=True))
    P, dPdC = Pall[..., 0], dall[..., 0]
    dPdw = np.mean(Pall[..., 1:] / z, axis=-1)
    dP = dPdC * (-L * np.sin(u * L)) - c * dPdw
    if parts:
        return P, dP, d1[..., 0] * d2[..., 0], N[..., 0]
    return P, dP
