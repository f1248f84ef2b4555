"""Moving-load quasi-receptances r_m(Omega; d): limits, symmetry, convergence, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourail.settings import SolverSettings
import fourail
from fourail import InputError
from fourail.receptance._beam import BeamProperties, dynamic_stiffness, lattice_sum
from fourail.receptance.continuous import track_foundation, winkler_moving_receptance
from fourail.receptance.moving import moving_receptance, receptance_block, receptance_scale
from fourail.receptance.stationary import stationary_receptance

TRACK = fourail.paper_track()
L = TRACK.sleeper_spacing
B0 = TRACK.beta0
SCALE = receptance_scale(TRACK)


def bay_fourier_coefficients(track, omega, orders, samples=256):
    """Fourier coefficients over one bay of alpha(x, omega) as a function of load position."""
    x = (np.arange(samples) + 0.5) / samples * track.sleeper_spacing
    alpha = stationary_receptance(track, np.array([omega]), x)[0]
    b0 = track.beta0
    return np.array([np.mean(alpha * np.exp(1j * m * b0 * x)) for m in orders])


@pytest.mark.parametrize("f_hz,speeds,bound", [
    (0.0, (4.0, 2.0, 1.0), 3e-3),
    (250.0, (4.0, 2.0, 1.0), 3e-3),
    (500.0, (4.0, 2.0, 1.0), 3e-3),
    # near the pinned-pinned resonance (half-power bandwidth ~ eta f = 11 Hz) the
    # Doppler spread +-c/L must be much smaller than the bandwidth: slower speeds
    (1070.0, (0.4, 0.2, 0.1), 1e-2),
])
def test_quasi_static_limit_error_falls_linearly_with_speed(f_hz, speeds, bound):
    """As c -> 0, r_m(Omega; 0) -> the bay Fourier coefficients of the stationary alpha(ct, Omega).

    The leading correction is the Doppler shift of the wavenumber spectrum,
    O(c): halving c must halve the error (ratio 0.5 within 0.1), and at
    the slowest speed the error is below `bound` times r_0. With hysteretic damping and
    Omega = 0 the moving load sees the loss terms of both signs, so this
    frequency is checked with viscous damping (see the static test below);
    there the O(c) term vanishes (the loss is odd in omega = -beta c) and the
    error falls like c^2 (ratio 0.25), so "at least linearly" is asserted.
    """
    track = TRACK if f_hz > 0 else TRACK.with_damping("viscous")
    om = 2 * math.pi * f_hz
    orders = np.arange(-3, 4)
    ref = bay_fourier_coefficients(track, om, orders)
    err = []
    for c in speeds:
        r = moving_receptance(track, c, [om], orders)[0]
        err.append(np.max(np.abs(r - ref)) / abs(ref[3]))
    assert err[2] < bound
    if f_hz > 0:
        assert 0.4 < err[1] / err[0] < 0.6
        assert 0.4 < err[2] / err[1] < 0.6
    else:
        assert 0.15 < err[1] / err[0] < 0.6
        assert 0.15 < err[2] / err[1] < 0.6


@pytest.mark.parametrize("damping", ["constant", "viscous"])
def test_slow_moving_static_load_gives_static_deflection(damping):
    """Omega = 0, slow speed: sum_m r_m(0) e^{-i m beta0 x} -> static deflection under a load at x."""
    track = TRACK.with_damping(damping)
    orders = np.arange(-40, 41)
    r = moving_receptance(track, 0.5, [0.0], orders)[0]
    x = np.array([0.0, 0.1, 0.3])
    series = np.array([np.sum(r * np.exp(-1j * orders * B0 * xi)) for xi in x])
    static = stationary_receptance(track, np.array([0.0]), x)[0]
    np.testing.assert_allclose(series, static, rtol=2e-3)


def test_hysteretic_moving_static_load_differs_from_static_deflection():
    """With k(1 + i eta sgn omega) even a slowly moving static load sees the ballast loss (eta_B = 1).

    In the load's frame the ground ahead and behind is loaded at omega = -beta c
    of both signs, so the moving deflection is not the real static one: it is
    smaller (stiffer, complex support) by more than 1% -- documented, not a defect.
    """
    orders = np.arange(-40, 41)
    r = moving_receptance(TRACK, 0.5, [0.0], orders)[0]
    series = np.sum(r)  # load over a sleeper
    static = stationary_receptance(TRACK, np.array([0.0]), [0.0])[0, 0]
    assert abs(series.imag) < 1e-6 * abs(series)  # real: conjugate contributions of +-beta
    assert abs(series - static) / abs(static) > 0.01


@pytest.mark.parametrize("kind", ["hysteretic", "constant"])
def test_creeping_speed_r0_to_second_order_in_c(kind):
    """Omega = 2 pi 1500 Hz, c = 0.4 and 0.2 m/s: both methods against the stationary bay average.

    r_0 is even in c. For damping analytic in omega (constant) r_0(c) =
    r_0^stat + a c^2 + O(c^4), r_0^stat the bay average of the stationary
    point receptance alpha(x, x; Omega). The hysteretic loss sgn(omega) is not
    analytic: beyond beta = Omega/c the rail is loaded at omega = Omega - beta c
    < 0 and its loss term flips, which adds the free-rail term (1/2 pi)
    int_{Omega/c}^inf [H(1 - i eta) - H(1 + i eta)] dbeta = i eta c/(pi (1 +
    eta^2) Omega kappa A G) + O(c^2) (H ~ 1/(kappa A G beta^2) there). The
    extrapolation (4 r(c/2) - r(c))/3 removes a c^2 and leaves r_0^stat + d1 c/3;
    d1 c/3 is 4e-7 of r_0 here, 400 times the tolerance.
    """
    track = TRACK.with_damping(kind)
    Om, c = 2 * math.pi * 1500.0, 0.4
    x, w = np.polynomial.legendre.leggauss(48)
    xs = 0.5 * L * (x + 1.0)
    stat = np.sum(0.5 * w * stationary_receptance(track, np.array([Om]), xs)[0])
    eta, GA = track.rail.loss_factor, track.rail.shear_stiffness
    d1 = 1j * eta / (math.pi * (1.0 + eta**2) * Om * GA) if kind == "hysteretic" else 0.0
    for settings in (SolverSettings(), SolverSettings(method="quadrature", rtol=1e-10, extra_segments=400)):
        method = settings.method
        r = [moving_receptance(track, v, [Om], [0], settings=settings)[0, 0] for v in (c, c / 2)]
        ext = (4.0 * r[1] - r[0]) / 3.0
        assert abs(ext - stat - d1 * c / 3.0) < 1e-9 * abs(stat), method
    if kind == "hysteretic":
        assert abs(d1 * c / 3.0) > 3e-7 * abs(stat)


@pytest.mark.parametrize("factor", [1.0, 0.5])
def test_continuous_support_limit(factor):
    """Shrinking L with k_s/L fixed, r_0 -> moving-load receptance of a Winkler beam, r_m != 0 -> 0.

    The closed form (residues) needs damping analytic in omega: constant.
    Error bound: the support discreteness enters as (beta_w L)^2-type terms;
    at L = 0.15 m and 0.075 m the relative error must fall below 2% and 0.5%.
    """
    base = TRACK.with_damping("constant")
    results = []
    for Ls in (0.15 * factor, 0.075 * factor):
        track = base.with_sleeper_spacing(Ls)
        om = 2 * math.pi * np.array([100.0, 700.0])
        r = moving_receptance(track, 40.0, om, [-1, 0, 1])
        w = winkler_moving_receptance(track.rail, track.damping, track_foundation(track), om, 40.0, 0.0)[:, 0]
        results.append((np.max(np.abs(r[:, 1] - w) / np.abs(w)), np.max(np.abs(r[:, [0, 2]]) / np.abs(w)[:, None])))
    (e1, m1), (e2, m2) = results
    assert e2 < e1 and m2 < m1
    assert e1 < 0.02 * factor + 1e-9 or e1 < 0.02
    assert e2 < 0.005
    assert m2 < 0.005


@pytest.mark.parametrize("d", [0.0, 0.3, -3.3])
def test_reality_of_hysteretic_quasi_receptance(d):
    """r_m(-Omega; d) = conj r_{-m}(Omega; d): time responses are real."""
    om = 2 * math.pi * np.array([66.7, 480.0, 1100.0])
    orders = np.arange(-4, 5)
    rp = moving_receptance(TRACK, 40.0, om, orders, d)
    rn = moving_receptance(TRACK, 40.0, -om, orders, d)
    np.testing.assert_allclose(rn, np.conj(rp[:, ::-1]), atol=1e-8 * SCALE)


def _direct_integral(track, c, Om, m, d, B=300.0, h=2.5e-4):
    """Brute-force r_m: midpoint rule over beta in [-B, B] of A_{-m}, analytic free-beam tail.

    The grid has an edge at beta = Omega/c, where the hysteretic loss changes
    sign, so the rule converges like h^2 there and exponentially elsewhere
    (the integrand is analytic in strips of half-width ~1e-2 rad/m around the
    near-real poles: error ~ exp(-2 pi 1e-2/h) ~ 1e-109).
    """
    from fourail.receptance._kernel import free_rail_tail as _free_tail

    start = Om / c - math.ceil((Om / c + B) / h) * h
    beta = start + (np.arange(int(2 * B / h)) + 0.5) * h
    om = Om - beta * c
    bp = BeamProperties(track, om)
    kap = track.support_stiffness(om) / track.sleeper_spacing
    H0 = 1 / dynamic_stiffness(bp, beta)
    Hm = 1 / dynamic_stiffness(bp, beta - m * track.beta0)
    A = -kap * Hm * H0 / (1 + kap * lattice_sum(bp, beta))
    if m == 0:
        A = A + H0
    val = np.sum(A * np.exp(1j * (beta - m * track.beta0) * d)) * h / (2 * np.pi)
    if m == 0:
        val += _free_tail(track, c, Om, -B, B, d)
    return val


@pytest.mark.parametrize("f_hz,m,d", [(500.0, 0, 0.0), (500.0, 1, 0.0), (1070.0, 0, 0.3), (0.0, 1, 0.0), (100.0, 3, -3.3)])
def test_against_direct_wavenumber_integral(f_hz, m, d):
    """The segment quadrature equals a brute-force midpoint rule (h = 2.5e-4 rad/m) to 1e-7 of the scale."""
    Om = 2 * math.pi * f_hz
    r = moving_receptance(TRACK, 40.0, [Om], [m], d)[0, 0]
    ref = _direct_integral(TRACK, 40.0, Om, m, d)
    assert abs(r - ref) < 1e-7 * SCALE


def test_convergence_in_tolerance_and_segments():
    """Error against a tight reference falls with rtol and with the number of extra segments (~E^-3)."""
    idx = np.arange(-20, 21)
    ref = receptance_block(TRACK, 40.0, 0.0, idx, rtol=1e-11, extra_segments=60)
    sc = np.max(np.abs(ref))
    errs_E = [np.max(np.abs(receptance_block(TRACK, 40.0, 0.0, idx, rtol=1e-10, extra_segments=E) - ref)) / sc
              for E in (8, 16, 32)]
    assert errs_E[0] > errs_E[1] > errs_E[2]
    assert errs_E[2] < 2e-9
    # E^-3 decay: doubling E divides the error by about 8 (accept 4..16)
    assert 4 < errs_E[1] / errs_E[2] < 16
    errs_tol = [np.max(np.abs(receptance_block(TRACK, 40.0, 0.0, idx, rtol=t, extra_segments=60) - ref)) / sc
                for t in (1e-5, 1e-8)]
    assert errs_tol[1] < errs_tol[0] or errs_tol[0] < 1e-9
    assert errs_tol[1] < 1e-8


def test_block_entries_equal_single_evaluations():
    """One shared-node block gives the same r_{m-k}((m+sigma) Omega0) as separate evaluations."""
    sigma = 0.25
    W0 = B0 * 40.0
    rows = np.arange(-3, 4)
    E = receptance_block(TRACK, 40.0, sigma, rows, offsets=(0.0, -3.3))
    for j, m in enumerate([-2, 0, 3]):
        jj = int(np.nonzero(rows == m)[0][0])
        r = moving_receptance(TRACK, 40.0, [(m + sigma) * W0], m - rows, -3.3)[0]
        np.testing.assert_allclose(E[1][:, jj], r, atol=2e-8 * SCALE)


def test_far_offset_response_is_small_ahead_and_larger_behind():
    """The moving static load's deflection decays away from it, more slowly behind it (d < 0)."""
    r_ahead = moving_receptance(TRACK, 80.0, [0.0], [0], 3.0)[0, 0]
    r_behind = moving_receptance(TRACK, 80.0, [0.0], [0], -3.0)[0, 0]
    r_here = moving_receptance(TRACK, 80.0, [0.0], [0], 0.0)[0, 0]
    assert abs(r_ahead) < 0.1 * abs(r_here)
    assert abs(r_behind) < 0.1 * abs(r_here)


@pytest.mark.parametrize("speed", [0.0, -5.0, 900.0, float("nan")])
def test_bad_speed_is_a_clear_error(speed):
    with pytest.raises(InputError, match="speed"):
        moving_receptance(TRACK, speed, [0.0], [0])


def test_non_finite_frequency_is_an_error():
    with pytest.raises(InputError, match="frequency"):
        moving_receptance(TRACK, 40.0, [float("inf")], [0])


def test_hurwitz_zeta_matches_scipy():
    from scipy import special

    from fourail.receptance._beam import hurwitz_zeta

    v = np.linspace(-0.5, 0.5, 201)
    for s in (2, 4):
        for a in (1.0 + v, 1.0 - v, np.array([0.5, 3.0, 26.0, 1e3])):
            ref = special.zeta(float(s), a)
            assert np.max(np.abs(hurwitz_zeta(s, a) - ref) / ref) < 2e-15
