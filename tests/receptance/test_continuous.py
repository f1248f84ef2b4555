"""Closed forms for a rail on a continuous (Winkler) foundation.

The residue formulas are checked against brute-force numerical wavenumber
integrals, classical closed forms and limits; tolerances follow from the
quadrature accuracy or the order of the limit, as stated per test.
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest
from scipy.integrate import IntegrationWarning, quad

import fourail
from fourail import InputError
from fourail.receptance.continuous import (
    RationalFoundation,
    _moving_polynomials,
    _trim,
    track_foundation,
    winkler_critical_speed,
    winkler_moving_receptance,
    winkler_stationary_receptance,
    winkler_wavenumber_stiffness,
)

TWO_PI = 2 * np.pi


def eb(rail):
    return dataclasses.replace(rail, theory="euler-bernoulli")


def brute_force(integrand, d, big=2000.0, intervals=2000, order=40):
    """``(1/2 pi) int exp(i beta d) g(beta) d beta`` by brute-force quadrature.

    ``[-big, big]`` is cut into ``intervals`` pieces on a logarithmic grid
    (width ~1.2 % of |beta|, a few times the half-width of the sharp
    near-real poles for rail loss factor 0.01) with ``order``-point
    Gauss-Legendre on each; the result is returned together with the change
    when the order is halved, a measured bound of the quadrature error. The
    tails ``|beta| > big`` are integrated with QUADPACK's Fourier-integral
    routine (QAWF, which uses only an absolute tolerance: set far below the
    ~1e-9 m/N values) for ``d != 0`` and on the mapped infinite interval for
    ``d = 0``.
    """
    edges = np.logspace(-3, np.log10(big), intervals // 2)
    pts = np.unique(np.concatenate([-edges[::-1], [0.0], edges]))
    lo, hi = pts[:-1], pts[1:]

    def gauss(n):
        x, w = np.polynomial.legendre.leggauss(n)
        t = 0.5 * (lo + hi)[:, None] + 0.5 * (hi - lo)[:, None] * x[None, :]
        vals = integrand(t.ravel()).reshape(t.shape) * np.exp(1j * t * d)
        return np.sum(vals * w[None, :] * 0.5 * (hi - lo)[:, None])

    total = gauss(order)
    change = abs(total - gauss(order // 2))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IntegrationWarning)
        even = lambda t: integrand(np.asarray(t)) + integrand(-np.asarray(t))  # noqa: E731
        odd = lambda t: integrand(np.asarray(t)) - integrand(-np.asarray(t))  # noqa: E731
        if d == 0:
            total += quad(lambda t: even(t).real, big, np.inf, epsabs=1e-30, limit=200)[0]
            total += 1j * quad(lambda t: even(t).imag, big, np.inf, epsabs=1e-30, limit=200)[0]
        else:
            s, w = np.sign(d), abs(d)
            for part, fac in ((lambda t: even(t).real, 1), (lambda t: even(t).imag, 1j)):
                total += fac * quad(part, big, np.inf, weight="cos", wvar=w, limlst=200, epsabs=1e-26)[0]
            # i * odd * sin(beta d)
            for part, fac in ((lambda t: odd(t).real, 1j), (lambda t: odd(t).imag, -1)):
                total += s * fac * quad(part, big, np.inf, weight="sin", wvar=w, limlst=200, epsabs=1e-26)[0]
    return total / TWO_PI, change / TWO_PI


@pytest.fixture(scope="module")
def paper():
    return fourail.paper_track()


# ---------------------------------------------------------------------------
# stationary load
# ---------------------------------------------------------------------------
def test_static_euler_bernoulli_closed_form(paper):
    """omega = 0, EB, real k_f: w(x) = exp(-k|x|)(cos kx + sin k|x|) / (8 EI k^3), k = (k_f/4EI)^(1/4)."""
    rail = eb(paper.rail)
    kf0 = 7.0e7
    x = np.array([0.0, 0.3, -0.9, 2.5])
    got = winkler_stationary_receptance(rail, paper.damping, lambda w: np.full_like(w, kf0), [0.0], x)[0]
    ei = rail.bending_stiffness
    k = (kf0 / (4 * ei)) ** 0.25
    ax = np.abs(x)
    ref = np.exp(-k * ax) * (np.cos(k * ax) + np.sin(k * ax)) / (8 * ei * k**3)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-14 * ref[0])


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_stationary_residues_match_numerical_integral(paper, theory):
    """Residue sum = (1/2 pi) int exp(i beta x)/D(beta, omega) d beta (adaptive quadrature, rel. 1e-12).

    Includes omega = 0 and a negative frequency; foundation k_s(omega)/L of
    the paper track (hysteretic). Tolerance 1e-8 relative to |w(0)|; the
    reference must have converged to 1e-10 (order-halving check).
    """
    rail = paper.rail if theory == "timoshenko" else eb(paper.rail)
    kf = lambda w: paper.support_stiffness(w) / paper.sleeper_spacing  # noqa: E731
    for f in [0.0, 80.0, 500.0, -1200.0, 3000.0]:
        w = TWO_PI * f
        x = np.array([0.0, 0.35, -1.1])
        got = winkler_stationary_receptance(rail, paper.damping, kf, [w], x)[0]
        g = lambda b, w=w: 1.0 / winkler_wavenumber_stiffness(rail, paper.damping, kf, b, w)  # noqa: E731
        ref, change = np.array([brute_force(g, xi) for xi in x]).T
        assert np.all(change < 1e-10 * abs(ref[0]))  # the reference has converged
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-8 * abs(ref[0]), err_msg=f"{f} Hz")


def test_stationary_reality_and_symmetry(paper):
    """Hysteretic: alpha(-omega) = conj alpha(omega); alpha(-x) = alpha(x)."""
    kf = lambda w: paper.support_stiffness(w) / paper.sleeper_spacing  # noqa: E731
    w = TWO_PI * np.array([30.0, 400.0, 2500.0])
    x = np.array([0.0, 0.2, 1.3])
    a = winkler_stationary_receptance(paper.rail, paper.damping, kf, w, x)
    np.testing.assert_allclose(winkler_stationary_receptance(paper.rail, paper.damping, kf, -w, x), np.conj(a), rtol=1e-13)
    np.testing.assert_allclose(winkler_stationary_receptance(paper.rail, paper.damping, kf, w, -x), a, rtol=0)


# ---------------------------------------------------------------------------
# moving load
# ---------------------------------------------------------------------------
CASES = [(om, c, d) for om in (0.0, 100.0, 500.0, -300.0) for c in (20.0, 80.0) for d in (0.0, 0.5, -0.7)]


@pytest.mark.parametrize("kind", ["constant", "viscous"])
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_moving_residues_match_numerical_integral(kind, theory):
    """r(Omega; d) by residues = brute-force quadrature of (1/2 pi) int exp(i beta d)/D(beta, Omega - beta c) d beta.

    D is evaluated directly from the moduli and the foundation function (not
    from the polynomials the residue method builds). Omega = 0, 100, 500 and
    -300 Hz, c = 20 and 80 m/s, d = 0, 0.5, -0.7 m. Tolerance 1e-11 relative
    to |r(Omega; 0)| (measured agreement ~1e-15); the reference must have converged to 1e-12
    (order-halving check).
    """
    tr = fourail.paper_track(kind)
    rail = tr.rail if theory == "timoshenko" else eb(tr.rail)
    fnd = track_foundation(tr)
    for f, c, d in CASES:
        om = TWO_PI * f
        got = winkler_moving_receptance(rail, tr.damping, fnd, om, c, d)[0, 0]
        g = lambda b, om=om, c=c: 1.0 / winkler_wavenumber_stiffness(rail, tr.damping, fnd, b, om - b * c)  # noqa: E731
        ref, change = brute_force(g, d)
        scale = abs(winkler_moving_receptance(rail, tr.damping, fnd, om, c, 0.0)[0, 0])
        assert change < 1e-12 * scale  # the reference has converged
        assert abs(got - ref) < 1e-11 * scale, (f, c, d, got, ref)


def _lower_closure(rail, damping, foundation, big_omega, speed):
    """``r(Omega; 0)`` from the lower-half-plane closure (valid since the integrand is O(beta^-2)).

    Test oracle: the library closes in the upper half plane for d >= 0.
    """
    ell = (rail.bending_stiffness / foundation.static_stiffness) ** 0.25
    numer, p = _moving_polynomials(rail, damping, foundation, big_omega, speed, ell)
    p = _trim(p)
    roots = p.roots()
    lower = roots.imag < 0
    return complex(-1j * np.sum(numer(roots[lower]) / p.deriv()(roots[lower])) / ell)


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_moving_d0_both_closures_agree(theory):
    """d = 0: the integrand is O(beta^-2) (Timoshenko) or O(beta^-4) (EB); upper and lower closures agree (1e-11)."""
    tr = fourail.paper_track("viscous")
    rail = tr.rail if theory == "timoshenko" else eb(tr.rail)
    fnd = track_foundation(tr)
    for f in (0.0, 250.0, 1070.0, -2000.0):
        for c in (5.0, 50.0, 300.0):
            up = winkler_moving_receptance(rail, tr.damping, fnd, TWO_PI * f, c, 0.0)[0, 0]
            low = _lower_closure(rail, tr.damping, fnd, TWO_PI * f, c)
            assert abs(up - low) < 1e-11 * abs(up)


def test_moving_receptance_continuous_in_offset():
    """r(Omega; d) is continuous through d = 0 (the closures switch there)."""
    tr = fourail.paper_track("constant")
    fnd = track_foundation(tr)
    r = winkler_moving_receptance(tr.rail, tr.damping, fnd, TWO_PI * np.array([0.0, 700.0]), 40.0, [-1e-9, 0.0, 1e-9])
    np.testing.assert_allclose(r[:, 0], r[:, 1], rtol=1e-7)
    np.testing.assert_allclose(r[:, 2], r[:, 1], rtol=1e-7)


@pytest.mark.parametrize("kind", ["constant", "viscous"])
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_slow_moving_load_tends_to_stationary_receptance(kind, theory):
    """c -> 0: r(Omega; d) -> alpha(d, Omega) of the stationary load, error O(c).

    The first-order term is the Doppler shift c*beta of the frequency seen by
    each wavenumber component, so the error must fall tenfold per tenfold
    reduction of c (ratio 8-12 checked for Omega != 0); at c = 0.01 m/s it is
    below 1e-4.
    """
    tr = fourail.paper_track(kind)
    rail = tr.rail if theory == "timoshenko" else eb(tr.rail)
    fnd = track_foundation(tr)
    d = np.array([0.0, 0.4, -0.25])
    for f in (0.0, 100.0, 1000.0, 3000.0):
        om = TWO_PI * f
        stat = winkler_stationary_receptance(rail, tr.damping, fnd, [om], d)[0]
        err = [
            np.abs(winkler_moving_receptance(rail, tr.damping, fnd, om, c, d)[0] - stat).max() / np.abs(stat).max()
            for c in (1.0, 0.1, 0.01)
        ]
        assert err[-1] < 1e-4
        if f != 0.0:
            assert 8 < err[0] / err[1] < 12 and 8 < err[1] / err[2] < 12


def test_moving_reality_with_viscous_damping():
    """Viscous damping is a real time-domain model: r(-Omega; d) = conj r(Omega; d) (rounding, 1e-12)."""
    tr = fourail.paper_track("viscous")
    fnd = track_foundation(tr)
    om = TWO_PI * np.array([0.0, 50.0, 400.0, 2000.0])
    d = [0.0, 0.3, -0.3]
    a = winkler_moving_receptance(tr.rail, tr.damping, fnd, om, 60.0, d)
    b = winkler_moving_receptance(tr.rail, tr.damping, fnd, -om, 60.0, d)
    np.testing.assert_allclose(b, np.conj(a), rtol=1e-12, atol=1e-12 * np.abs(a).max())


# ---------------------------------------------------------------------------
# critical speed and input errors
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_critical_speed_is_where_real_roots_appear(paper, theory):
    """Undamped rail on a constant real foundation: no real root of P(beta; Omega=0, c) below c_cr, real roots above.

    EB: c_cr = (4 k EI/(rho A)^2)^(1/4) = 846.5 m/s for k = 7.29e7 N/m^2;
    Timoshenko (found numerically): 822.9 m/s, lower because of shear
    flexibility. Checked at c_cr * (1 -+ 1e-3).
    """
    rail = dataclasses.replace(paper.rail if theory == "timoshenko" else eb(paper.rail), loss_factor=0.0)
    k = paper.static_support_stiffness() / paper.sleeper_spacing
    fnd = RationalFoundation(numerator=(k,))
    c_cr = winkler_critical_speed(rail, k)
    if theory == "euler-bernoulli":
        assert c_cr == pytest.approx((4 * k * rail.bending_stiffness / rail.mass_per_length**2) ** 0.25, rel=1e-14)
    else:
        assert c_cr < winkler_critical_speed(eb(rail), k)
    damping = fourail.Damping(kind="constant")
    ell = (rail.bending_stiffness / k) ** 0.25
    for fac, expect_real in ((1 - 1e-3, False), (1 + 1e-3, True)):
        _, p = _moving_polynomials(rail, damping, fnd, 0.0, fac * c_cr, ell)
        roots = p.roots()
        has_real = bool(np.any(np.abs(roots.imag) < 1e-6 * np.abs(roots)))
        assert has_real is expect_real


def test_input_errors(paper):
    tr = fourail.paper_track("constant")
    fnd = track_foundation(tr)
    c_cr = winkler_critical_speed(tr.rail, fnd.static_stiffness)
    with pytest.raises(InputError, match="hysteretic"):
        winkler_moving_receptance(paper.rail, paper.damping, fnd, 0.0, 40.0)
    with pytest.raises(InputError, match="critical speed"):
        winkler_moving_receptance(tr.rail, tr.damping, fnd, 0.0, c_cr)
    with pytest.raises(InputError, match="speed"):
        winkler_moving_receptance(tr.rail, tr.damping, fnd, 0.0, 0.0)
    with pytest.raises(InputError, match="speed"):
        winkler_moving_receptance(tr.rail, tr.damping, fnd, 0.0, -10.0)
    with pytest.raises(InputError, match="Omega"):
        winkler_moving_receptance(tr.rail, tr.damping, fnd, [0.0, np.nan], 40.0)
    with pytest.raises(InputError, match="offset"):
        winkler_moving_receptance(tr.rail, tr.damping, fnd, 0.0, 40.0, np.inf)
    with pytest.raises(InputError, match="RationalFoundation"):
        winkler_moving_receptance(tr.rail, tr.damping, lambda w: 1e7 + 0 * w, 0.0, 40.0)
    with pytest.raises(InputError, match="hysteretic"):
        track_foundation(paper)
    with pytest.raises(InputError, match="omega"):
        winkler_stationary_receptance(paper.rail, paper.damping, fnd, [np.inf], [0.0])
    with pytest.raises(InputError, match="static_stiffness"):
        RationalFoundation(numerator=(-1e7,))
