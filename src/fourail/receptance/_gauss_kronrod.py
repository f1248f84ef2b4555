"""Adaptive Gauss-Kronrod (7, 15) quadrature (the QUADPACK ``qk15`` pair on [-1, 1]).

The one adaptive loop of the package, used by the reference moving-load
quadrature (`_quadrature`) and the real-axis part of the residue method
(`_contour`). Each round evaluates ``evaluate(x, node_tags) -> (values,
indicator)`` at the 15 nodes of all pending panels at once (``values``: arrays
with the nodes on the first axis, kept for the accepted panels;
``indicator``: ``(nodes, n)`` functions driving the refinement), accepts the
panels whose error (largest over the indicators) meets
``tolerance(half_width)`` and halves the others. Past ``max_panels`` all
pending panels are accepted and the result is marked not converged. Weights
and errors are divided by ``norm`` (e.g. ``2 pi`` for ``dq / 2 pi``).

Memory: the values of the accepted nodes are kept (the callers assemble from
them), so the panel budget is also what a quarter of
`fourail.resources.memory_limit` holds at the first round's bytes per node,
and at most `_GROWTH` times the initial panels. Once more than four times the
initial panels are pending, they are all accepted if the summed error
estimate meets the error the per-panel rule allows over the whole range
(``sum tolerance(half)`` of the initial panels: the same bound, met
globally). An integrand whose values carry noise above the tolerance (the
super-cell integrand at a double Bragg degeneracy with ``rtol = 1e-10``)
otherwise halves every panel of the noisy interval without end; the global
test accepts them when their summed error is small enough, else the budget
stops the refinement, marked not converged, before the memory does.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import math

import numpy as np

from ..arrays import run_phases
from ..errors import TruncationWarning, issue
from ..resources import memory_limit

__all__ = ["KRONROD_NODES", "KRONROD_WEIGHTS", "GAUSS_WEIGHTS_ON_KRONROD", "ERROR_WEIGHTS", "AdaptiveResult",
           "adaptive_gauss_kronrod", "phase_weights", "warn_unconverged"]

_XGK = np.array([
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.000000000000000000000000000000000,
])
_WGK = np.array([
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
])
_WG = np.array([
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
])

#: The 15 Kronrod nodes, ascending.
KRONROD_NODES = np.concatenate([-_XGK[:-1], _XGK[::-1]])
#: Kronrod weights matching `KRONROD_NODES`.
KRONROD_WEIGHTS = np.concatenate([_WGK[:-1], _WGK[::-1]])
_wg_full = np.zeros(8)
_wg_full[1::2] = _WG  # Gauss nodes are the odd-indexed Kronrod nodes
#: Gauss-7 weights on the Kronrod nodes (zero on the Kronrod-only nodes).
GAUSS_WEIGHTS_ON_KRONROD = np.concatenate([_wg_full[:-1], _wg_full[::-1]])
#: Kronrod minus Gauss weights: their sum with the integrand values estimates a panel's error.
ERROR_WEIGHTS = KRONROD_WEIGHTS - GAUSS_WEIGHTS_ON_KRONROD


@dataclass(frozen=True, eq=False)
class AdaptiveResult:
    """Accepted nodes, weights, per-node tags and values of `adaptive_gauss_kronrod`, panel count and error sum
    (in all, and per group: ``group_*``)."""

    nodes: np.ndarray
    weights: np.ndarray
    tags: tuple
    values: tuple
    panels: int
    error: float
    converged: bool
    group_panels: np.ndarray | None = None
    group_error: np.ndarray | None = None
    group_converged: np.ndarray | None = None


def adaptive_gauss_kronrod(
    lo: np.ndarray,
    hi: np.ndarray,
    tags: tuple,
    evaluate: Callable[[np.ndarray, tuple], tuple[tuple, np.ndarray]],
    tolerance: Callable[[np.ndarray], np.ndarray],
    *,
    norm: float = 1.0,
    max_panels: int,
    groups: np.ndarray | None = None,
    group_scale: np.ndarray | None = None,
) -> AdaptiveResult:
    """Globally adaptive Gauss-Kronrod (7, 15) quadrature of many panels ``[lo, hi]`` at once (see the module).

    `groups` (an int ``0..G-1`` per initial panel): the panels of each group are a quadrature of their own that
    shares the evaluations with the others (acceptance, the global test, the panel budget and convergence per
    group, as if run alone); `group_scale` ``(G,)`` multiplies group ``g``'s tolerance.
    """
    acc_x, acc_w, acc_t, acc_v = [], [], [], []
    n = KRONROD_NODES.size
    grp = np.zeros(lo.size, dtype=int) if groups is None else np.asarray(groups, dtype=int)
    G = int(grp.max(initial=-1)) + 1
    scale = np.ones(G) if group_scale is None else np.asarray(group_scale, dtype=float)
    err_total = np.zeros(G)
    n_panels = np.zeros(G, dtype=int)
    converged = np.ones(G, dtype=bool)
    # the error the per-panel rule allows over the whole range: met by the sum of the estimates, the panels
    # still pending are accepted once the refinement has grown well past the start (a noisy integrand)
    first = np.bincount(grp, minlength=G)
    whole = np.bincount(grp, weights=tolerance(0.5 * (hi - lo)) * scale[grp], minlength=G)
    budget, sized = np.minimum(max_panels, _GROWTH * first + 10_000), np.zeros(G, dtype=bool)
    while lo.size:
        half = 0.5 * (hi - lo)
        mid = 0.5 * (hi + lo)
        x = (mid[:, None] + half[:, None] * KRONROD_NODES[None, :]).ravel()
        node_tags = tuple(np.repeat(t, n) for t in tags)
        values, indicator = evaluate(x, node_tags)
        pending = np.bincount(grp, minlength=G)
        grown = pending > 4 * first
        if np.any(grown & ~sized):
            # grown well past the start: also what the kept values of a quarter of the memory limit allow
            per_panel = n * sum(v.nbytes for v in values) / max(x.size, 1)
            held = 0.25 * memory_limit() / max(per_panel, 1.0)
            if math.isfinite(held):
                now = grown & ~sized
                budget[now] = np.minimum(budget[now], np.maximum(n_panels[now] + 2 * pending[now], int(held)))
            sized |= grown
        ind = indicator.reshape(lo.size, n, -1)
        err = np.max(np.abs(np.einsum("pnk,n->pk", ind, ERROR_WEIGHTS)), axis=1) * half / norm
        good = err <= tolerance(half) * scale[grp]
        loose = grown & (err_total + np.bincount(grp, weights=err, minlength=G) <= whole)
        good |= loose[grp]
        stop = n_panels + 2 * pending > budget
        converged &= ~(stop & (np.bincount(grp, weights=~good, minlength=G) > 0))
        ok = good | stop[grp]
        n_panels += np.bincount(grp[ok], minlength=G)
        err_total += np.bincount(grp[ok], weights=err[ok], minlength=G)
        okn = np.repeat(ok, n)
        acc_x.append(x[okn])
        acc_t.append(tuple(t[okn] for t in node_tags))
        acc_w.append((half[:, None] * KRONROD_WEIGHTS[None, :]).ravel()[okn] / norm)
        acc_v.append(tuple(v[okn] for v in values))
        bad = ~ok
        lo, hi = np.concatenate([lo[bad], mid[bad]]), np.concatenate([mid[bad], hi[bad]])
        tags = tuple(np.concatenate([t[bad], t[bad]]) for t in tags)
        grp = np.concatenate([grp[bad], grp[bad]])
    return AdaptiveResult(
        nodes=np.concatenate(acc_x),
        weights=np.concatenate(acc_w),
        tags=tuple(np.concatenate([a[i] for a in acc_t]) for i in range(len(tags))),
        values=tuple(np.concatenate([a[i] for a in acc_v]) for i in range(len(acc_v[0]))),
        panels=int(n_panels.sum()),
        error=float(err_total.sum()),
        converged=bool(converged.all()),
        group_panels=n_panels,
        group_error=err_total,
        group_converged=converged,
    )


#: The panel budget is at most this many times the initial panels (plus 10 000): the quadratures take 2-10 times
#: as many at their default tolerances; a noisy integrand halves its panels without end.
_GROWTH = 100
def warn_unconverged(what: str, res: AdaptiveResult, rtol: float,
                     advice: str = "raise solver.rtol (1e-8 is the default)", group: int | None = None) -> None:
    """A `TruncationWarning` when the adaptive quadrature of `what` (of its `group`, if given) stopped at its panel
    budget (the result is kept: its estimated error is said)."""
    if group is None:
        converged, panels, error = res.converged, res.panels, res.error
    else:
        converged = bool(res.group_converged[group])
        panels, error = int(res.group_panels[group]), float(res.group_error[group])
    if not converged:
        issue(f"{what}: the wavenumber quadrature stopped at its panel budget ({panels} panels) short of "
              f"its tolerance {rtol:g} (error estimate {error:.3g} m/N; the integrand is too noisy or too steep "
              f"for it here): {advice}", TruncationWarning, stacklevel=4)


def _panel_integrals(omega: np.ndarray) -> np.ndarray:
    """``I[g, j] = int_{-1}^{1} l_j(x) exp(i omega_g x) dx`` of the Lagrange basis on the 15 Kronrod nodes, real
    `omega`.

    Exact for the interpolating polynomial at any ``omega``: Gauss-Legendre
    with 64 nodes for ``|omega| <= 40`` (degree 127; the nodes symmetric, so
    ``cos`` and ``sin`` of the 32 positive ones against the even and odd parts
    of the basis), beyond it the finite sum of integration by parts ``sum_m
    (-1)^m [l^(m) e^{i omega x}]_{-1}^{1} / (i omega)^(m+1)`` (its terms fall
    like ``14/|omega|``; the powers by a running product).
    """
    out = np.empty(omega.shape + (KRONROD_NODES.size,), dtype=complex)
    mid = np.abs(omega) <= 40.0
    if mid.any():
        xp, even, odd, _, _ = _filon_tables()
        arg = np.multiply.outer(omega[mid], xp)
        out[mid] = np.cos(arg) @ even + 1j * (np.sin(arg) @ odd)
    big = ~mid
    if big.any():
        _, _, _, d_plus, d_minus = _filon_tables()
        w = omega[big]
        inv = np.empty((w.size, KRONROD_NODES.size), dtype=complex)
        inv[:] = 1.0 / (1j * w)[:, None]
        inv[:, 1:] *= -1.0  # (-1)^m / (i w)^(m+1) = (1/(i w)) (-1/(i w))^m
        fac = np.cumprod(inv, axis=1)
        e = np.exp(1j * w)[:, None]
        out[big] = (fac * e) @ d_plus - (fac * np.conj(e)) @ d_minus
    return out


def _uniform(ds: np.ndarray) -> bool:
    """Whether `ds` is a run ``d_0 + g h`` of at least 64 offsets (to 1e-12 of the step)."""
    if ds.size < 64:
        return False
    h = (ds[-1] - ds[0]) / (ds.size - 1)
    return bool(h != 0.0 and np.all(np.abs(np.diff(ds) - h) <= 1e-12 * abs(h)))


def _uniform_panel_integrals(d0: float, h: float, n: int, width: np.ndarray) -> np.ndarray:
    """`_panel_integrals` ``(n, len(width), 15)`` at ``omega = (d0 + g h) width`` (``g = 0 .. n-1``): where
    ``|omega| <= 40`` the phases ``exp(i omega x)`` at the 32 Gauss nodes as products ``S[b] R[r]`` of exact
    exponentials (``g = b B + r``, ``B ~ sqrt(n)``: two roundings, and ``n/B + B`` exponentials per node and
    width instead of ``n`` cosines and sines)."""
    xp, even, odd, _, _ = _filon_tables()
    E = run_phases(d0, h, n, np.multiply.outer(width, xp))  # (n, W, 32)
    omega = np.multiply.outer(d0 + h * np.arange(n), width)
    out = (E.real @ even) + 1j * (E.imag @ odd)
    big = np.abs(omega) > 40.0
    if big.any():
        out[big] = _panel_integrals(omega[big])
    return out


_FILON: list = []


def _filon_tables() -> tuple:
    """The 32 positive Gauss-Legendre nodes of 64, the weighted even and odd parts of the Kronrod Lagrange basis at
    them; the basis's derivatives at -+1."""
    if not _FILON:
        xk = KRONROD_NODES
        xg, wg = np.polynomial.legendre.leggauss(64)
        bw = np.array([1.0 / np.prod(xk[j] - np.delete(xk, j)) for j in range(xk.size)])
        t = bw[None, :] / (xg[:, None] - xk[None, :])  # no Gauss-Legendre node is a Kronrod node
        lg = wg[:, None] * t / t.sum(axis=1, keepdims=True)
        pos = xg > 0  # xg ascending and symmetric: node i and 63 - i are -+ one another
        lp, lm = lg[pos], lg[::-1][pos]
        coef = np.linalg.solve(np.vander(xk, xk.size, increasing=True), np.eye(xk.size))
        d_plus, d_minus = np.zeros((xk.size, xk.size)), np.zeros((xk.size, xk.size))
        for j in range(xk.size):
            p = np.polynomial.Polynomial(coef[:, j])
            for m in range(xk.size):
                d_plus[m, j], d_minus[m, j] = p(1.0), p(-1.0)
                p = p.deriv()
        _FILON.append((xg[pos], lp + lm, lp - lm, d_plus, d_minus))
    return _FILON[0]


def phase_weights(u: np.ndarray, wt: np.ndarray, ds: np.ndarray) -> np.ndarray:
    """``(len(ds), len(u))`` weights of ``int g(u) exp(i u d) du`` on the accepted Kronrod panels.

    The nodes `u` come in panels of 15 (`_gauss_kronrod`); where a panel's
    half-width ``h`` times ``|d|`` exceeds 1 the weights are those of the
    interpolating polynomial times the exact phase (a Filon-type rule, so the
    phase needs no nodes of its own however far the offset); elsewhere they
    are the Kronrod weights times ``exp(i u d)``.
    """
    ds = np.atleast_1d(np.asarray(ds, dtype=float))
    if u.size == 0:
        return np.zeros((ds.size, 0), dtype=complex)
    P = u.size // KRONROD_NODES.size
    uu, ww = u.reshape(P, -1), wt.reshape(P, -1)
    half = (uu[:, -1] - uu[:, 0]) / (2.0 * KRONROD_NODES[-1])
    om = ds[:, None] * half[None, :]
    far = np.abs(om) > 1.0
    if far.mean() < 0.5:  # mostly near: all by the Kronrod weights, the far panels overwritten
        W3 = (wt[None, :] * np.exp(1j * ds[:, None] * u[None, :])).reshape(ds.size, P, -1)
    else:  # mostly far: the near panels' exponentials only
        W3 = np.empty((ds.size, P, KRONROD_NODES.size), dtype=complex)
        dd, pp = np.nonzero(~far)
        W3[dd, pp] = ww[pp] * np.exp(1j * ds[dd, None] * uu[pp])
    if far.any():
        dd, pp = np.nonzero(far)
        scale = 0.5 * ww.sum(axis=1)  # the half-width over the norm
        # the panels of an adaptive rule share a few widths (halvings of the initial ones): the integrals of
        # each width once per offset
        width, cls = _width_classes(half)
        centre = uu[:, KRONROD_NODES.size // 2]
        if _uniform(ds):
            step = (ds[-1] - ds[0]) / (ds.size - 1)
            I = _uniform_panel_integrals(ds[0], step, ds.size, width)[dd, cls[pp]]
            phase = run_phases(ds[0], step, ds.size, centre)[dd, pp]
        else:
            I = _panel_integrals(om[dd, pp]) if width.size >= 0.5 * P else \
                _panel_integrals(np.multiply.outer(ds, width))[dd, cls[pp]]
            phase = np.exp(1j * ds[dd] * centre[pp])
        W3[dd, pp] = (scale[pp] * phase)[:, None] * I
    return W3.reshape(ds.size, -1)


def _width_classes(half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct panel half-widths (equal to 4e-16 relative: one rounding of a node apart) and each panel's."""
    order = np.argsort(half, kind="stable")
    hs = half[order]
    new = np.concatenate([[True], np.diff(hs) > 4e-16 * hs[1:]])
    cls = np.empty(half.size, dtype=int)
    cls[order] = np.cumsum(new) - 1
    return hs[new], cls
