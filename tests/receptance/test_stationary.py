"""Stationary receptance of the infinite periodically supported rail.

Each test states the physical claim it checks; tolerances are set from the
error sources named in the docstrings (rounding, truncation of the
independent reference, or the order of a limit), not tuned to pass.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pytest
from scipy.linalg import expm

import fourail
from fourail import InputError
from fourail.receptance import _bay
from fourail.receptance.continuous import winkler_stationary_receptance
from fourail.receptance.stationary import floquet_multipliers, stationary_receptance, transfer_receptance
from fourail.components.track import FunctionSupport, Spring, TabulatedSupport

TWO_PI = 2 * np.pi


def euler_bernoulli(track):
    return dataclasses.replace(track, rail=dataclasses.replace(track.rail, theory="euler-bernoulli"))


@pytest.fixture(scope="module")
def track():
    return fourail.paper_track()


# ---------------------------------------------------------------------------
# independent references
# ---------------------------------------------------------------------------
def finite_beam_static(track, x_load, x_resp, n_bays=40):
    """Static deflection of a finite beam of 2*n_bays bays on springs (free ends).

    Textbook closed-form static Timoshenko element stiffness (Przemieniecki),
    ``phi = 12 EI / (kappa A G l^2)`` (0 for Euler-Bernoulli); complex moduli
    allowed. Independent of the dynamic-stiffness and Floquet machinery.
    """
    spacing = track.sleeper_spacing
    ei, ga = (complex(v) for v in track.rail_moduli(np.array(0.0)))
    ks = complex(track.support_stiffness(np.array(0.0)))
    supports = spacing * np.arange(-n_bays, n_bays + 1)
    nodes = np.unique(np.concatenate([supports, [x_load], np.atleast_1d(x_resp)]))
    ndof = 2 * nodes.size
    k = np.zeros((ndof, ndof), dtype=complex)
    for e in range(nodes.size - 1):
        ell = nodes[e + 1] - nodes[e]
        phi = 0.0 if track.rail.theory == "euler-bernoulli" else 12 * ei / (ga * ell**2)
        ke = ei / ((1 + phi) * ell**3) * np.array(
            [
                [12, 6 * ell, -12, 6 * ell],
                [6 * ell, (4 + phi) * ell**2, -6 * ell, (2 - phi) * ell**2],
                [-12, -6 * ell, 12, -6 * ell],
                [6 * ell, (2 - phi) * ell**2, -6 * ell, (4 + phi) * ell**2],
            ]
        )
        k[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += ke
    for xs in supports:
        i = int(np.argmin(np.abs(nodes - xs)))
        k[2 * i, 2 * i] += ks
    f = np.zeros(ndof, dtype=complex)
    f[2 * int(np.argmin(np.abs(nodes - x_load)))] = 1.0
    u = np.linalg.solve(k, f)
    return np.array([u[2 * int(np.argmin(np.abs(nodes - xr)))] for xr in np.atleast_1d(x_resp)])


def green_superposition(track, omega, x_load, x_resp, n_bays=500):
    """Receptance from the free-beam Green function and the support reactions.

    ``w(x) = G(x - x0) - sum_j k_s w_j G(x - jL)`` with the closed-form
    free infinite beam Green function ``G`` (residues), the support
    displacements ``w_j`` solved from the same relation at ``x = jL``, for
    the ``2*n_bays + 1`` supports nearest to the load. The supports omitted
    act through waves that travel out and back, decaying by about
    ``|lambda|^(2 n_bays)``; up to 10 kHz ``|lambda| <= 0.964`` (Timoshenko)
    and ``<= 0.982`` (Euler-Bernoulli) for the paper track, hence 500 and
    1000 bays each side: < 1e-15.
    """
    spacing = track.sleeper_spacing
    xj = spacing * np.arange(-n_bays, n_bays + 1)
    zero = lambda w: np.zeros_like(w, dtype=complex)  # noqa: E731

    def green(dist):
        return winkler_stationary_receptance(track.rail, track.damping, zero, np.array([omega]), dist)[0]

    ks = complex(track.support_stiffness(np.array(omega)))
    idx = np.arange(-2 * n_bays, 2 * n_bays + 1)
    g_lattice = green(spacing * idx)
    gmat = g_lattice[(np.arange(xj.size)[:, None] - np.arange(xj.size)[None, :]) + 2 * n_bays]
    wj = np.linalg.solve(np.eye(xj.size) + ks * gmat, green(xj - x_load))
    xr = np.atleast_1d(x_resp)
    return green(xr - x_load) - ks * (green(np.subtract.outer(xr, xj).ravel()).reshape(xr.size, xj.size) @ wj)


# ---------------------------------------------------------------------------
# (a) static deflection and dynamic cross-check
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
@pytest.mark.parametrize("damping", ["hysteretic", "constant"])
@pytest.mark.parametrize("x_load", [0.0, 0.3, 0.17, -1.03])
def test_static_deflection_matches_finite_beam_on_springs(theory, damping, x_load):
    """omega = 0: the infinite-track flexibility equals that of a long finite beam on springs.

    The finite beam (80 bays, textbook static Timoshenko elements) differs
    from the infinite one by waves decaying as |lambda|^40 = 0.45^40 ~ 1e-14
    (static multipliers ~0.33 +- 0.31i); both are exact otherwise, so the
    tolerance 1e-9 allows for rounding only. With hysteretic damping the
    static stiffnesses are real and so must the deflection be; with
    ``constant`` damping it is complex.
    """
    tr = fourail.paper_track(damping)
    if theory == "euler-bernoulli":
        tr = euler_bernoulli(tr)
    x_resp = np.array([x_load, 0.0, 0.3, x_load + 0.41, x_load - 1.9])
    got = stationary_receptance(tr, [0.0], x_resp, load_position=x_load)[0]
    ref = finite_beam_static(tr, x_load, x_resp)
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    if damping == "hysteretic":
        assert np.all(np.abs(got.imag) <= 1e-12 * np.abs(got.real))
    else:
        assert abs(got[0].imag) > 0.1 * abs(got[0].real)  # loss angle at the load point


def test_static_deflection_softer_at_mid_span(track):
    """Static flexibility: 9.330e-9 m/N above a sleeper, 9.681e-9 m/N at mid-span (0.93 / 0.97 mm per 100 kN)."""
    got = stationary_receptance(track, 0.0, [0.0, 0.3]).real[0]
    assert got[1] > got[0] > 0


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_dynamic_receptance_matches_green_function_superposition(track, theory):
    """omega > 0: agreement with the free-beam Green function plus support reactions.

    Frequencies cover a stop band (150 Hz), the 500 Hz peak, the first and
    second pinned-pinned frequencies, 5 kHz and 10 kHz (where evanescent waves
    grow by e^8 over a bay for Euler-Bernoulli, exercising the stable
    segment formulation). The reference is exact apart from truncation
    (< 1e-15) and rounding in a dense solve of up to 2001 unknowns (measured
    <= 1.6e-12 relative to the largest value): tolerance 1e-10.
    """
    tr = track if theory == "timoshenko" else euler_bernoulli(track)
    x_load = 0.21
    x_resp = np.array([0.21, 0.0, 0.1, 0.3, 0.55, 2.4, -1.7, -0.45])
    for f in [150.0, 500.0, 1070.0, 2700.0, 5000.0, 10000.0]:
        got = stationary_receptance(tr, [TWO_PI * f], x_resp, load_position=x_load)[0]
        ref = green_superposition(tr, TWO_PI * f, x_load, x_resp, n_bays=500 if theory == "timoshenko" else 1000)
        np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max(), err_msg=f"{f} Hz")


def test_stable_when_evanescent_waves_grow_e23_over_a_bay(track):
    """EB rail, L = 1.2 m, 20 and 30 kHz: evanescent waves grow by e^23.6 and e^28.9 across a bay.

    A transfer-matrix eigen-decomposition would lose ~10 digits here; the
    bay-stiffness/cyclic-reduction route keeps full accuracy. Reference: the
    Green-function superposition (500 bays each side, |lambda| <= 0.943 so
    truncation < 1e-25); measured agreement 8e-11, tolerance 1e-9. The
    evanescent multiplier must come out as exp(-23.6) ~ 6e-11.
    """
    tr = euler_bernoulli(dataclasses.replace(track, sleeper_spacing=1.2))
    x_resp = np.array([0.37, 0.0, 0.6, 1.9, -3.1])
    for f in (20000.0, 30000.0):
        got = stationary_receptance(tr, [TWO_PI * f], x_resp, load_position=0.37)[0]
        ref = green_superposition(tr, TWO_PI * f, 0.37, x_resp, n_bays=500)
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-9 * np.abs(ref).max(), err_msg=f"{f} Hz")
    lam = floquet_multipliers(tr, [TWO_PI * 20000.0])[0]
    assert 1e-11 < abs(lam[0]) < 1e-10 and 0.9 < abs(lam[1]) < 1.0


def test_segment_formulation_is_exact_not_discretised(track, monkeypatch):
    """Changing the sub-segment length (the doubling depth) leaves the result unchanged.

    The doubling condenses exact segment stiffnesses, so it introduces no
    discretisation error: results for a maximum growth of 0.25 and 8 per
    sub-segment (up to 5 extra doublings) agree to rounding (1e-10).
    """
    w = TWO_PI * np.array([0.0, 100.0, 1070.0, 5000.0, 10000.0])
    x = [0.0, 0.13, 0.3, 1.9]
    base = [stationary_receptance(t, w, x) for t in (track, euler_bernoulli(track))]
    for growth in (0.25, 8.0):
        monkeypatch.setattr(_bay, "_MAX_GROWTH", growth)
        for t, ref in zip((track, euler_bernoulli(track)), base):
            np.testing.assert_allclose(stationary_receptance(t, w, x), ref, rtol=1e-10)


def test_floquet_multipliers_match_cell_transfer_matrix(track):
    """Two Floquet waves decay each way; their multipliers are eigenvalues of the cell transfer matrix.

    The 4x4 cell transfer matrix of state [w, psi, Q, M] (one bay of paper
    Eqs. 1a-1b plus the support jump Q+ = Q- + k_s w) is built here
    directly; its eigenvalues come in pairs (lambda, 1/lambda) with two
    inside the unit circle, also at omega = 0 (springs). At these moderate
    frequencies the matrix is well conditioned (tolerance 1e-9).
    """
    rail = track.rail
    for f in [0.0, 80.0, 300.0, 1070.0, 2000.0]:
        w = TWO_PI * f
        ei, ga = (complex(v) for v in track.rail_moduli(np.array(w)))
        ks = complex(track.support_stiffness(np.array(w)))
        a = np.zeros((4, 4), dtype=complex)
        a[0, 1], a[0, 2], a[1, 3] = 1.0, 1.0 / ga, 1.0 / ei
        a[2, 0] = -rail.mass_per_length * w**2
        a[3, 1], a[3, 2] = -rail.density * rail.second_moment * w**2, -1.0
        jump = np.eye(4, dtype=complex)
        jump[2, 0] = ks
        eig = np.linalg.eigvals(expm(a * track.sleeper_spacing) @ jump)
        inside = np.sort_complex(eig[np.abs(eig) < 1])
        assert inside.size == 2
        np.testing.assert_allclose(np.sort(np.abs(eig)), np.sort(np.abs(np.concatenate([inside, 1 / inside]))), rtol=1e-9)
        lam = floquet_multipliers(track, [w])[0]
        key = lambda v: v[np.lexsort((v.real, v.imag))]  # noqa: E731
        np.testing.assert_allclose(key(lam), key(inside), rtol=1e-9, atol=1e-12)


def test_receptance_is_continuous_at_nodes_and_load(track):
    """w(x) is continuous across sleepers and across the load point (shear force jumps, w does not).

    Positions 1e-7 m from a sleeper or the load differ from the value on it
    by about the slope times 1e-7 m, i.e. < 1e-5 relative (the slope is at
    most ~ |w| k with k < 50 rad/m up to 10 kHz).
    """
    w = TWO_PI * np.array([0.0, 300.0, 1070.0, 10000.0])
    eps = 1e-7
    for x0 in (0.0, 0.23):
        for xc in (0.0, 0.6, x0):
            at = transfer_receptance(track, w, xc, x0)
            for side in (-eps, eps):
                np.testing.assert_allclose(transfer_receptance(track, w, xc + side, x0), at, rtol=1e-5)


# ---------------------------------------------------------------------------
# (b) continuous-support limit
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_closely_spaced_supports_tend_to_winkler_beam(track, theory):
    """L -> 0 with k_s/L fixed: the receptance tends to the Winkler-beam closed form.

    The support forces sample ``k_f w`` at the nodes; the sampling error is
    set by the smoothness of ``w`` at the load, which has a kink in ``w'``
    (Timoshenko: shear) or in ``w'''`` (Euler-Bernoulli), so the error falls
    like ``L^2`` or ``L^4``. Checked: at L = 0.6/32 m (Timoshenko) the error
    is below 5e-4 (measured 2.2e-4) and halving L divides it by 4 (ratio
    0.2-0.3); at L = 0.6/16 m (EB) it is below 2e-6 (measured 7.2e-7) and
    halving L divides it by 16 (ratio 1/20-1/12). The order of the limit is
    what is tested, not a tuned bound. (Much finer EB spacings reach the
    rounding floor described in the module notes.)
    """
    base = track if theory == "timoshenko" else euler_bernoulli(track)
    kf = lambda w: track.support_stiffness(w) / track.sleeper_spacing  # noqa: E731
    w = TWO_PI * np.array([0.0, 50.0, 100.0, 300.0, 500.0, 1000.0, 2000.0, 5000.0])
    x = np.array([0.0, 0.2, -0.45])
    ref = winkler_stationary_receptance(base.rail, base.damping, kf, w, x)
    errors = []
    for n in (32, 64) if theory == "timoshenko" else (16, 32):
        spacing = track.sleeper_spacing / n
        tr = dataclasses.replace(
            base, sleeper_spacing=spacing, support=FunctionSupport(function=lambda w, s=spacing: kf(w) * s)
        )
        got = stationary_receptance(tr, w, x, load_position=0.0)
        errors.append(np.max(np.abs(got / ref - 1)))
    if theory == "timoshenko":
        assert errors[0] < 5e-4
        assert 0.2 < errors[1] / errors[0] < 0.3
    else:
        assert errors[0] < 2e-6
        assert 1 / 20 < errors[1] / errors[0] < 1 / 12


# ---------------------------------------------------------------------------
# (c) reciprocity, periodicity, symmetry; (d) reality
# ---------------------------------------------------------------------------
W_CHECK = TWO_PI * np.array([0.0, 60.0, 270.0, 530.0, 1070.0, 2860.0, 4000.0, 9000.0])


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_reciprocity(track, theory):
    """alpha(x, x0) = alpha(x0, x) (Maxwell-Betti): the operator is complex symmetric.

    The two sides are computed by different solves (load in different bays);
    rounding only: 1e-9.
    """
    tr = track if theory == "timoshenko" else euler_bernoulli(track)
    xa = np.array([0.1, 1.7, -2.3, 0.0, 0.3, 5.95])
    xb = np.array([1.7, 0.1, 0.5, 0.3, 0.0, -0.4])
    np.testing.assert_allclose(
        transfer_receptance(tr, W_CHECK, xa, xb), transfer_receptance(tr, W_CHECK, xb, xa), rtol=1e-9
    )


def test_periodicity(track):
    """alpha(x + jL, x0 + jL) = alpha(x, x0): the track is periodic with period L (rounding: 1e-9)."""
    spacing = track.sleeper_spacing
    x, x0 = np.array([0.05, 0.4, -0.9, 2.0]), np.array([0.2, 0.2, 0.55, -0.3])
    ref = transfer_receptance(track, W_CHECK, x, x0)
    for j in (1, -3, 7):
        np.testing.assert_allclose(transfer_receptance(track, W_CHECK, x + j * spacing, x0 + j * spacing), ref, rtol=1e-9)


def test_mirror_symmetry_of_point_receptance(track):
    """alpha(-x) = alpha(x) and alpha(L - x) = alpha(x): each bay is symmetric about its centre."""
    x = np.array([0.07, 0.21, 0.3, 0.44])
    ref = stationary_receptance(track, W_CHECK, x)
    np.testing.assert_allclose(stationary_receptance(track, W_CHECK, -x), ref, rtol=1e-9)
    np.testing.assert_allclose(stationary_receptance(track, W_CHECK, track.sleeper_spacing - x), ref, rtol=1e-9)
    # transfer receptance symmetric about the load for a load above a sleeper
    d = np.array([0.1, 0.3, 1.35])
    np.testing.assert_allclose(
        stationary_receptance(track, W_CHECK, d, 0.0), stationary_receptance(track, W_CHECK, -d, 0.0), rtol=1e-9
    )


def test_reality_with_hysteretic_damping(track):
    """alpha(-omega) = conj(alpha(omega)) for hysteretic damping (real time responses), exact to rounding."""
    x = [0.0, 0.13, 0.3]
    np.testing.assert_allclose(
        stationary_receptance(track, -W_CHECK, x), np.conj(stationary_receptance(track, W_CHECK, x)), rtol=1e-12
    )


def test_constant_damping_is_not_conjugate_symmetric():
    """With ``constant`` damping k(1 + i eta) at all omega, alpha(-omega) is not conj(alpha(omega))."""
    tr = fourail.paper_track("constant")
    w = TWO_PI * np.array([100.0, 1000.0])
    a, b = stationary_receptance(tr, -w, [0.0]), np.conj(stationary_receptance(tr, w, [0.0]))
    assert np.all(np.abs(a - b) > 0.1 * np.abs(b))
    np.testing.assert_allclose(a, stationary_receptance(tr, w, [0.0]), rtol=1e-12)  # even in omega


def test_passive_receptance_has_negative_imaginary_part(track):
    """Energy is absorbed for omega > 0: Im alpha(x, x) < 0 with time factor exp(+i omega t)."""
    w = TWO_PI * np.linspace(5.0, 8000.0, 600)
    a = stationary_receptance(track, w, [0.0, 0.17, 0.3])
    assert np.all(a.imag < 0)


# ---------------------------------------------------------------------------
# supports given by tables or functions
# ---------------------------------------------------------------------------
def test_tabulated_and_function_supports_reproduce_discrete_support(track):
    """A support given as a table (at its own grid points) or a function gives the same receptance."""
    f = np.array([0.0, 50.0, 300.0, 1000.0, 3000.0])  # Re k_s > 0 (required by a table) at these
    k = track.support_stiffness(TWO_PI * f)
    tab = dataclasses.replace(track, support=TabulatedSupport(frequency=tuple(f), values=tuple(k)))
    fun = dataclasses.replace(track, support=FunctionSupport(function=track.support_stiffness))
    ref = stationary_receptance(track, TWO_PI * f, [0.0, 0.3])
    np.testing.assert_allclose(stationary_receptance(tab, TWO_PI * f, [0.0, 0.3]), ref, rtol=1e-12)
    np.testing.assert_allclose(stationary_receptance(fun, TWO_PI * f, [0.0, 0.3]), ref, rtol=1e-12)
    # a table is conjugated at negative frequency, like hysteretic damping
    np.testing.assert_allclose(stationary_receptance(tab, -TWO_PI * f, [0.3]), np.conj(ref[:, 1:]), rtol=1e-12)


# ---------------------------------------------------------------------------
# (e) the paper's Fig. 3 features
# ---------------------------------------------------------------------------
def _extrema(f, mag, kind, lo, hi):
    """Local extrema of ``mag`` in [lo, hi] Hz, refined by a parabola through 3 points (log-magnitude)."""
    y = np.log(mag)
    inner = np.arange(1, f.size - 1)
    if kind == "max":
        hit = inner[(y[inner] > y[inner - 1]) & (y[inner] > y[inner + 1])]
    else:
        hit = inner[(y[inner] < y[inner - 1]) & (y[inner] < y[inner + 1])]
    out = []
    for i in hit:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
        fi = f[i] + shift * (f[1] - f[0])
        if lo <= fi <= hi:
            out.append(fi)
    return out


@pytest.fixture(scope="module")
def fig3(track):
    f = np.arange(10.0, 5000.0, 2.0)
    a = np.abs(stationary_receptance(track, TWO_PI * f, [0.0, 0.15, 0.3]))
    return f, a


def test_fig3_first_pinned_pinned_frequency(fig3):
    """First pinned-pinned frequency near 1070 Hz (paper Sec. 4.2.1, D in Fig. 3).

    Found: point-receptance peak at mid-span 1069 Hz, dip above a sleeper
    1107 Hz (2 Hz grid, parabolic refinement). Both must lie in 1000-1150 Hz.
    """
    f, a = fig3
    peaks = _extrema(f, a[:, 2], "max", 1000.0, 1150.0)
    dips = _extrema(f, a[:, 0], "min", 1000.0, 1150.0)
    assert len(peaks) == 1 and len(dips) == 1
    assert abs(peaks[0] - 1070.0) < 20.0
    # at pinned-pinned the mid-span receptance exceeds that above a sleeper by far
    i = int(np.argmin(np.abs(f - peaks[0])))
    assert a[i, 2] > 10 * a[i, 0]


def test_fig3_minimum_above_sleeper_200_300_hz(fig3):
    """Receptance minimum above a sleeper in 200-300 Hz (B in Fig. 3). Found: 268 Hz."""
    f, a = fig3
    dips = _extrema(f, a[:, 0], "min", 200.0, 300.0)
    assert len(dips) == 1
    band = (f >= 150) & (f <= 400)
    assert np.argmin(a[band, 0]) not in (0, band.sum() - 1)


def test_fig3_high_receptance_near_500_hz(fig3):
    """High receptance (low stiffness) near 500 Hz (C in Fig. 3). Found peaks: 528 Hz (sleeper), 527 Hz (mid-span)."""
    f, a = fig3
    for k in (0, 2):
        peaks = _extrema(f, a[:, k], "max", 400.0, 600.0)
        assert len(peaks) == 1
        # a real resonance-like peak: at least twice the receptance at the 200-300 Hz minimum
        assert a[np.argmin(np.abs(f - peaks[0])), k] > 2 * a[(f > 200) & (f < 300), k].min()


def test_fig3_second_pinned_pinned_range(fig3):
    """Second pinned-pinned frequency in 2500-3000 Hz (F in Fig. 3).

    The second pinned-pinned mode has nodes at the sleepers and at mid-span
    and antinodes at the quarter points. Found: dip above a sleeper 2866 Hz,
    dip at mid-span 2866 Hz, peak at the quarter point (x = 0.15 m) 2862 Hz.
    """
    f, a = fig3
    assert len(_extrema(f, a[:, 0], "min", 2500.0, 3000.0)) == 1
    assert len(_extrema(f, a[:, 2], "min", 2500.0, 3000.0)) == 1
    peaks = _extrema(f, a[:, 1], "max", 2500.0, 3000.0)
    assert len(peaks) == 1
    i = int(np.argmin(np.abs(f - peaks[0])))
    assert a[i, 1] > 3 * a[i, 0]


# ---------------------------------------------------------------------------
# input checks, undamped track, performance
# ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(omega=[1.0, np.nan], x=[0.0]), "omega"),
        (dict(omega=[1.0, np.inf], x=[0.0]), "omega"),
        (dict(omega=[1.0], x=[0.0, np.inf]), "x_response"),
        (dict(omega=[1.0], x=[0.0], load_position=np.nan), "x_load"),
        (dict(omega=[[1.0]], x=[0.0]), "omega"),
    ],
)
def test_bad_input_raises_input_error_naming_field(track, kwargs, field):
    with pytest.raises(InputError, match=field):
        stationary_receptance(track, **kwargs)


def test_lossless_track_in_pass_band_raises(track):
    """Without losses a pass band has |lambda| = 1 waves: no decaying solution, clear error."""
    rail = dataclasses.replace(track.rail, loss_factor=0.0)
    sup = dataclasses.replace(
        track.support,
        pad=Spring(stiffness=track.support.pad.stiffness),
        ballast=Spring(stiffness=track.support.ballast.stiffness),
    )
    lossless = dataclasses.replace(track, rail=rail, support=sup)
    with pytest.raises(InputError, match="loss factor"):
        stationary_receptance(lossless, TWO_PI * np.array([300.0, 1000.0]), [0.0])
    # 500 Hz lies in a stop band of the lossless track: waves decay without losses
    assert np.all(np.abs(floquet_multipliers(lossless, [TWO_PI * 500.0])) < 0.9)
    # statically the springs still give decaying waves
    ref = finite_beam_static(lossless, 0.0, [0.0])
    np.testing.assert_allclose(stationary_receptance(lossless, [0.0], [0.0])[0], ref, rtol=1e-9)


def test_performance_1000_frequencies_two_positions(track):
    """1000 frequencies x 2 positions well under 1 s (measured ~0.1 s on 2 cores).

    Best of three runs, so that other processes on a shared machine do not
    make the measurement fail.
    """
    w = TWO_PI * np.linspace(10.0, 5000.0, 1000)
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        a = stationary_receptance(track, w, [0.0, 0.3])
        best = min(best, time.perf_counter() - t0)
    assert best < 1.0
    assert a.shape == (1000, 2) and np.all(np.isfinite(a))
