"""Finding the Floquet poles: Newton's method on the entire dispersion function of `_floquet`.

Seeds: the two roots ``C`` of the quadratic ``P = 0`` at two frequencies per
zone, ``u = +-arccos(C)/L + n beta0`` (one sign when one half plane is
needed); rings around the poles of ``kappa`` (sleeper resonance) and roots of
the quadratic at complex frequencies there (zeros far off the axis for
heavily damped supports); the moving-load poles of the equivalent
continuously supported rail near ``omega = 0`` (high speeds, soft supports).
The seeds of several blocks and of both hysteretic branches are refined by
one quasi-Newton iteration (``dP/domega`` refreshed on the first three steps
and every third after) and duplicates merged (`find_pole_sets`). Seeds still
moving after 12 steps are dropped: on the paper's track the same 400 pole
sets come out with 30 steps (all damping kinds, both beam theories,
10-150 m/s), and the completeness guard checks that nothing is missed.
`count_zeros` counts the zeros in a rectangle by the argument principle.
"""

from __future__ import annotations

import math

import numpy as np

from ..components.track import Track
from ..arrays import sorted_unique
from ._floquet import Branch, Problem

__all__ = ["floquet_poles", "count_zeros", "find_pole_sets", "newton", "unique"]

_TWO_PI = 2.0 * math.pi

#: Newton seeds still moving after the last step but by less than this
#: (relative to ``1 + |u|``) are taken as roots located to the rounding noise of ``P``.
NOISE_LIMITED_STEP = 1e-8


def newton(pr: Problem, br: Branch, u, sigma, sign, group, iters: int = 12, stacked: "Stacked | None" = None):
    """Refine seeds `u` [rad/m] to zeros of ``P``, each with its own ``sigma``, sign and group (`stacked`: the
    groups are problems of their own, of one sleeper spacing, rail theory and damping law: each seed takes its
    group's speed and branch; otherwise `pr` and `br` for all)."""
    u = np.asarray(u, dtype=complex)
    # state, one column per seed: u, dP/domega, sigma, branch sign, group, |last step|
    st = np.empty((6, u.size), dtype=complex)
    st[0], st[2], st[3], st[4], st[5] = u, sigma, sign, group, np.inf
    b0, L, c, W0 = pr.b0, pr.L, pr.c, pr.W0
    iL, cap = 1j * L, 0.25 * b0
    converged = []
    branches: dict = {}  # one branch per sign, made once (a branch of per-point signs costs ~0.3 ms)
    for it in range(iters):
        n = st.shape[1]
        if n == 0:
            break
        u = st[0]
        sg, sn = st[2].real, st[3].real
        if stacked is not None:
            g = st[4].real.astype(int)
            c, W0 = stacked.c[g], stacked.W0[g]
        om = sg * W0 - u * c
        e = np.exp(iL * u)
        ei = 1.0 / e
        C, Sn = 0.5 * (e + ei), -0.5j * (e - ei)
        if it < 3 or it % 3 == 0:
            # P at omega and omega + h in one evaluation (forward difference in omega)
            h = 1e-7 * (1.0 + np.abs(om))
            both = _branch(br, np.concatenate([sn, sn]), branches) if stacked is None else \
                stacked.branch(np.concatenate([g, g]))
            PP, dd = both.dispersion(np.concatenate([om, om + h]), np.concatenate([C, C]))
            P, dPdC = PP[:n], dd[:n]
            st[1] = (PP[n:] - P) / h
        else:
            one = _branch(br, sn, branches) if stacked is None else stacked.branch(g)
            P, dPdC = one.dispersion(om, C)
        step = P / (dPdC * (-L * Sn) - c * st[1])
        a = np.abs(step)
        finite = np.isfinite(a)
        if not finite.all():
            st, step, a = st[:, finite], step[finite], a[finite]
        big = a > cap
        if big.any():
            step = np.where(big, step * (cap / np.where(big, a, 1.0)), step)
        st[0] -= step
        st[5] = a
        done = a < 1e-12 * (1.0 + np.abs(st[0]))
        converged.append(st[:, done][[0, 4]])
        st = st[:, ~done]
        if it in (1, 4, 9):
            st = st[:, unique_index(st[0], 1e-6 * b0, st[4].real.astype(int))]
    if st.shape[1]:
        # roots limited by the rounding noise of P (near omega = 0 at creeping speeds the partial fractions
        # cancel to ~1e-9): tiny last step, never below 1e-12; kept unless already found to full accuracy
        cand = st[:, st[5].real < NOISE_LIMITED_STEP * (1.0 + np.abs(st[0]))][[0, 4]]
        if cand.shape[1]:
            full = np.concatenate(converged, axis=1)
            if full.shape[1]:
                near = (np.abs(cand[0][:, None] - full[0][None, :]) < 1e-6 * b0) & (cand[1][:, None] == full[1][None, :])
                cand = cand[:, ~near.any(axis=1)]
            converged.append(cand)
    res = np.concatenate(converged, axis=1)
    roots, groups = res[0], res[1].real.astype(int)
    keep = unique_index(roots, 1e-7 * b0, groups)
    return roots[keep], groups[keep]


class Stacked:
    """The speeds and branches of several problems (one per group of seeds) for one Newton iteration over all.

    The problems share the sleeper spacing, the rail theory and the damping law; each group's branch is the
    request's own (its track and hysteretic sign). `branch(g)` is a `Branch` whose moduli, springs and masses
    are per-seed arrays (seed ``i`` of group ``g[i]``): the same arithmetic, element by element, as each
    problem's own.
    """

    def __init__(self, problems: list, branches: list) -> None:
        self.c = np.array([pr.c for pr in problems], dtype=float)
        self.W0 = np.array([pr.W0 for pr in problems], dtype=float)
        self.sigma = np.array([pr.sigma for pr in problems], dtype=float)
        self.L = problems[0].L
        self._base = branches[0]
        self._rho = np.array([(b.rhoA, b.rhoI, b.ms) for b in branches], dtype=float)
        kind = self._base.kind
        if kind == "viscous":
            self._values = np.array([[v for pair in b._linear for v in pair] for b in branches])  # (G, 8)
        elif kind == "causal":
            wj = sorted_unique(np.concatenate([b._arms.wj for b in branches]))
            self._wj = wj
            self._static = np.array([b._arms.static for b in branches])
            self._arms = np.zeros((len(branches), wj.size, 4))
            for i, b in enumerate(branches):
                self._arms[i, np.searchsorted(wj, b._arms.wj)] = b._arms.arms
        else:
            self._values = np.array([b._fixed for b in branches], dtype=complex)  # (G, 4)

    @staticmethod
    def compatible(requests) -> bool:
        """Whether the problems of `requests` ``(problem, branch, ...)`` can share one iteration."""
        pr0, br0 = requests[0][0], requests[0][1]
        return all(pr.L == pr0.L and br.timoshenko == br0.timoshenko and br.kind == br0.kind
                   and (br.kind != "hysteretic" or np.ndim(br.sign) == 0) for pr, br, *_ in requests)

    def P(self, g: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The dispersion function of each point's problem ``g`` at `u` (`Problem.P`, element by element)."""
        om = self.sigma[g] * self.W0[g] - u * self.c[g]
        return self.branch(g).dispersion(om, np.cos(u * self.L))[0]

    def branch(self, g: np.ndarray) -> Branch:
        """The branch of seeds in groups `g`."""
        out = Branch.__new__(Branch)
        out.__dict__.update(self._base.__dict__)
        out.rhoA, out.rhoI, out.ms = self._rho[g, 0], self._rho[g, 1], self._rho[g, 2]
        if self._base.kind == "viscous":
            v = self._values[g]
            out._linear = tuple((v[:, 2 * i], v[:, 2 * i + 1]) for i in range(4))
        elif self._base.kind == "causal":
            out._arms = _SeedArms(self._wj, self._static[g], self._arms[g])
        else:
            v = self._values[g]
            out._fixed = tuple(v[:, i] for i in range(4))
        return out


class _SeedArms:
    """`_floquet._Arms` with per-seed arms (one problem's per seed), for 1-D ``omega``."""

    def __init__(self, wj: np.ndarray, static: np.ndarray, arms: np.ndarray) -> None:
        self.wj, self.static, self.arms = wj, static, arms  # (J,), (n, 4), (n, J, 4)

    def __call__(self, om) -> tuple:
        R = 1.0 / (self.wj + 1j * np.asarray(om)[:, None])
        v = self.static - np.einsum("nj,njk->nk", R, self.arms)
        return v[:, 0], v[:, 1], v[:, 2], v[:, 3]


def _branch(br: Branch, signs: np.ndarray, cache: dict) -> Branch:
    """`br` on the branch(es) `signs`: a cached single-sign branch when all agree."""
    if br.kind != "hysteretic":
        return br
    first = signs[0] if signs.size else 1.0
    if signs.size and np.all(signs == first):
        key = float(first)
        if key not in cache:
            cache[key] = br.with_sign(key)
        return cache[key]
    for key in (1.0, -1.0):
        if key not in cache:
            cache[key] = br.with_sign(key)
    # both branches: the per-point moduli picked from the two single-sign ones
    plus, minus = cache[1.0], cache[-1.0]
    out = Branch.__new__(Branch)
    out.__dict__.update(plus.__dict__)
    out.sign = signs
    pos = signs > 0
    out._fixed = tuple(np.where(pos, a, b) for a, b in zip(plus._fixed, minus._fixed))
    return out


def unique(u: np.ndarray, tol: float) -> np.ndarray:
    """`u` without the points closer than `tol` to an earlier one (sorted by real part)."""
    return u[unique_index(u, tol)]


def unique_index(u: np.ndarray, tol: float, group: np.ndarray | None = None) -> np.ndarray:
    """Indices into `u` of the points kept by `unique` (merging only within a `group`)."""
    order = np.argsort(u.real) if group is None else np.lexsort((u.real, group))
    if u.size < 2:
        return order
    u = u[order]
    g = None if group is None else group[order]
    keep = np.ones(u.size, bool)
    # compare with the next few neighbours in the (group, real part) order
    for shift in range(1, 9):
        if shift >= u.size:
            break
        near = np.abs(u[shift:] - u[:-shift]) < tol
        close_re = np.abs(u[shift:].real - u[:-shift].real) < tol
        if g is not None:
            same = g[shift:] == g[:-shift]
            near &= same
            close_re &= same
        keep[shift:][near & keep[:-shift]] = False
        if not np.any(close_re):
            break
    return order[keep]


def floquet_poles(track: Track, speed: float, sigma: float, u_range: tuple[float, float],
                  sign: int = 0, half: int = 0) -> np.ndarray:
    """Zeros of ``1 + kappa S`` with ``Re u`` in `u_range` [rad/m] on branch `sign`, in half plane `half` (0: both)."""
    pr = Problem(track, speed, sigma)
    br = Branch(track, sign)
    return find_pole_sets([(pr, br, u_range, half)])[0]


def find_pole_sets(requests) -> list[np.ndarray]:
    """Poles of several ``(problem, branch, u_range, half[, guarded])`` requests at once: one Newton iteration
    over all seeds, of one problem or of several (each seed with its problem's speed and branch, `Stacked`)."""
    if not requests:
        return []
    keys = [(id(pr.track), pr.c) for pr, *_ in requests]
    stacked = None
    if any(k != keys[0] for k in keys):  # several problems (tracks or speeds)
        if not Stacked.compatible(requests):
            out: list = [None] * len(requests)
            for key in dict.fromkeys(keys):
                sel = [i for i, k in enumerate(keys) if k == key]
                for i, r in zip(sel, find_pole_sets([requests[i] for i in sel])):
                    out[i] = r
            return out
        stacked = Stacked([r[0] for r in requests], [r[1] for r in requests])
    pr0, br0 = requests[0][0], requests[0][1]
    b0 = pr0.b0
    seeds, sig, sgn, grp = [], [], [], []
    with np.errstate(all="ignore"):
        made = None if stacked is None else _stacked_seeds(requests, stacked)
    for g, (pr, br, rng, hh, *_) in enumerate(requests):
        if not rng[1] > rng[0]:
            # an empty range (e.g. the far branch of a block whose index range
            # lies wholly on one side of omega = 0, above ~27 c/L): no poles
            seeds.append(np.zeros(0, complex))
        elif made is not None:
            seeds.append(made[g])
        else:
            zones = np.arange(math.floor(rng[0] / b0) - 1, math.ceil(rng[1] / b0) + 2)
            with np.errstate(all="ignore"):
                seeds.append(pr.seeds(br, zones, hh))
        n = seeds[-1].size
        sig.append(np.full(n, pr.sigma))
        sgn.append(np.full(n, float(br.sign)))
        grp.append(np.full(n, g))
    roots, groups = [], []
    for a, b in _seed_chunks([s.size for s in seeds]):
        with np.errstate(all="ignore"):
            r, g = newton(pr0, br0, np.concatenate(seeds[a:b]), np.concatenate(sig[a:b]),
                          np.concatenate(sgn[a:b]), np.concatenate(grp[a:b]), stacked=stacked)
        roots.append(r)
        groups.append(g)
    roots, groups = np.concatenate(roots), np.concatenate(groups)
    out = []
    for g, (pr, br, rng, hh, *_) in enumerate(requests):
        sel = (groups == g) & (np.abs(roots.imag) > 1e-12) & (roots.real >= rng[0]) & (roots.real < rng[1])
        if hh:
            sel &= roots.imag * hh > 0
        r = roots[sel]
        out.append(r[np.argsort(r.real)])
    return out


#: Most seeds in one Newton run (whole requests; one larger request runs alone). The bay matrices of twice as
#: many frequencies (256 B each) then stay under 4 MB, from where numpy asks the kernel for huge pages: their
#: first touch after the allocator gave memory back was 0.24-0.27 s of system time in one run of 37 000 seeds
#: (a pass-by's 20 blocks), where the whole Newton takes 0.07-0.09 s in runs of whole blocks.
NEWTON_SEEDS = 4096


def _seed_chunks(sizes: list[int]) -> list[tuple[int, int]]:
    """Runs ``[a, b)`` of consecutive requests with at most `NEWTON_SEEDS` seeds in all (or one request)."""
    chunks, a, total = [], 0, 0
    for i, n in enumerate(sizes):
        if i > a and total + n > NEWTON_SEEDS:
            chunks.append((a, i))
            a, total = i, 0
        total += n
    chunks.append((a, len(sizes)))
    return chunks


def _stacked_seeds(requests, stacked: Stacked) -> list:
    """`Problem.seeds` of every request with a range, the quadratic's roots of all in one evaluation (each point
    with its problem's branch: the same arithmetic, element by element)."""
    b0 = requests[0][0].b0
    parts, uc, grp = {}, [], []
    for g, (pr, br, rng, hh, *_) in enumerate(requests):
        if rng[1] > rng[0]:
            zones = np.arange(math.floor(rng[0] / b0) - 1, math.ceil(rng[1] / b0) + 2)
            points, extra = pr.seed_points(br, zones, hh)
            parts[g] = (zones, points, extra)
            uc.append(pr.omega(points) + 0j)
            grp.append(np.full(points.size, g))
    if not parts:
        return [None] * len(requests)
    g = np.concatenate(grp)
    C = np.stack(stacked.branch(g).quadratic_roots(np.concatenate(uc)))
    out: list = [None] * len(requests)
    pos = 0
    for k, (zones, points, extra) in parts.items():
        pr, br, _, hh, *_ = requests[k]
        out[k] = pr.seeds_from_roots(br, zones, hh, points, C[:, pos:pos + points.size], extra)
        pos += points.size
    return out


def count_zeros(track: Track, speed: float, sigma: float, u_lo: float, u_hi: float,
                y_lo: float, y_hi: float, sign: int = 0, points: int = 4000) -> int:
    """Zeros of ``P`` in ``[u_lo, u_hi] x [y_lo, y_hi]`` [rad/m] by the argument principle (on branch `sign`)."""
    pr = Problem(track, speed, sigma)
    br = Branch(track, sign)
    corners = [complex(u_lo, y_lo), complex(u_hi, y_lo), complex(u_hi, y_hi), complex(u_lo, y_hi)]
    total = 0.0
    for a, b in zip(corners, corners[1:] + corners[:1]):
        t = np.linspace(0.0, 1.0, points)
        for _ in range(30):
            z = a + (b - a) * t
            with np.errstate(all="ignore"):
                ph = np.angle(pr.P(br, z))
            dph = np.angle(np.exp(1j * np.diff(ph)))
            bad = np.abs(dph) > 0.3
            if not np.any(bad):
                break
            t = np.sort(np.concatenate([t, 0.5 * (t[:-1][bad] + t[1:][bad])]))
        total += float(np.sum(dph))
    return int(round(total / _TWO_PI))
