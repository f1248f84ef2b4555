"""The Fourier-series interaction solver: paper tables, symmetry, convergence, limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fourail
from fourail.reproduce.paper_tables import paper_table2
from fourail import InputError
from fourail.solver.moving_roughness import moving_roughness_force
from fourail.roughness.periodic import Harmonic, HarmonicSum, Profile, decompose_wavelength
from fourail.solver.interaction import InteractionSolver

TRACK = fourail.paper_track()
WHEEL = fourail.paper_wheel()
W = WHEEL.static_load
L = TRACK.sleeper_spacing


@pytest.fixture(scope="module")
def solver40():
    return InteractionSolver(TRACK, [WHEEL], 40.0, 50)


@pytest.fixture(scope="module")
def smooth40(solver40):
    return solver40.solve()


# paper Table 2: first three components (% of static load) at 20/40/60/80 m/s
TABLE2 = paper_table2()


@pytest.mark.parametrize("speed", sorted(TABLE2))
def test_table2_first_two_components(speed):
    """Single wheel, smooth rail: the 1st and 2nd harmonics (2|P|/W) agree with Table 2 within 16%.

    The paper's values are rounded to 0.1% and some cannot be reproduced
    from its own parameters (see docs/validation.md); the tolerance is the
    agreement expected of a verified solver, not a fit. The third column is
    not asserted: the paper's identical 0.4% at 200, 300 and 400 Hz is not
    reproduced (ours: 1.0, 1.0, 0.8%).
    """
    res = InteractionSolver(TRACK, [WHEEL], speed, 50).solve()
    f, amp, _ = res.spectrum(0)
    f0 = speed / L
    np.testing.assert_allclose(f[:3], f0 * np.arange(1, 4), rtol=1e-12)
    pct = 100 * amp[:3] / W
    for i in range(2):
        assert abs(pct[i] - TABLE2[speed][i]) <= 0.16 * TABLE2[speed][i], (speed, i, pct[i])


def test_second_component_as_strong_as_first_at_high_speed():
    """At 60-80 m/s twice the sleeper-passing frequency (200-270 Hz) lies in the stiff range of the track."""
    r60 = InteractionSolver(TRACK, [WHEEL], 60.0, 30).solve()
    _, a, _ = r60.spectrum(0)
    assert a[1] > 0.9 * a[0]
    r20 = InteractionSolver(TRACK, [WHEEL], 20.0, 30).solve()
    _, a, _ = r20.spectrum(0)
    assert a[1] < 0.5 * a[0]


def test_convergence_in_truncation(solver40):
    """The leading harmonics are converged in K: K = 30 and K = 50 agree to 1e-5 (first 3) and 1e-4 (first 8).

    Harmonic k couples to orders beyond K through r_{m-k}, which decays like
    |m-k|^-2 or faster, so the truncation error grows towards k ~ K.
    """
    r50 = solver40.solve()
    r30 = InteractionSolver(TRACK, [WHEEL], 40.0, 30).solve()
    a50 = r50.spectrum(0)[1][:8]
    a30 = r30.spectrum(0)[1][:8]
    np.testing.assert_allclose(a30[:3], a50[:3], rtol=1e-5)
    np.testing.assert_allclose(a30, a50, rtol=1e-4)
    # the smooth-rail force spectrum decays like k^-2: the lines beyond K = 50 hold ~0.44 % of the RMS
    assert r50.convergence()["max_relative_change"] < 1e-2


def test_smooth_rail_components_are_conjugate_symmetric(smooth40):
    """P_{0,-k} = conj P_{0,k}: the force history is real."""
    P = smooth40.coefficients[0, 0]
    np.testing.assert_allclose(P[::-1], np.conj(P), atol=1e-9 * W)
    t = np.linspace(0, L / 40.0, 7)
    hist = smooth40.force_history(t)
    assert np.all(np.isfinite(hist))
    assert abs(np.mean(smooth40.force_history(np.linspace(0, L / 40.0, 2001)[:-1])) - W) < 1e-6 * W


def test_block_symmetry_for_real_roughness():
    """Block N-n at order -(k+1) is the conjugate of block n at order k (80 m/s, 500 Hz: N = 4)."""
    s = InteractionSolver(TRACK, [WHEEL], 80.0, 30)
    r = s.solve(Harmonic(amplitude=1e-5, wavelength=80.0 / 500.0, phase=0.4))
    N = r.period_bays
    assert N == 4
    K = r.harmonics
    P = r.coefficients[:, 0, :]
    for n in range(1, N):
        for k in range(-K + 1, K):
            assert abs(P[N - n, -(k + 1) + K] - np.conj(P[n, k + K])) < 1e-8 * W


def test_table3_decompositions():
    """Paper Table 3: (k, N, n) of L/lambda = k + n/N for 500/1000/2000 Hz at 20/40/80 m/s."""
    expected = {
        (500, 20): (15, 1, 0), (500, 40): (7, 2, 1), (500, 80): (3, 4, 3),
        (1000, 20): (30, 1, 0), (1000, 40): (15, 1, 0), (1000, 80): (7, 2, 1),
        (2000, 20): (60, 1, 0), (2000, 40): (30, 1, 0), (2000, 80): (15, 1, 0),
    }
    for (f, c), knn in expected.items():
        assert decompose_wavelength(c / f, L) == knn
    # 2000 Hz at 20 m/s needs k = 60 > K = 50: the paper's "-"
    with pytest.raises(InputError, match="harmonics"):
        InteractionSolver(TRACK, [WHEEL], 20.0, 50).solve(Harmonic(amplitude=1e-5, wavelength=0.01))


def test_wavelength_without_short_representation_is_an_error():
    with pytest.raises(InputError, match="wavelength"):
        decompose_wavelength(0.6 / math.pi, L, max_bays=64)


@pytest.mark.parametrize("f_exc", [500.0, 2000.0])
def test_excitation_component_nearly_independent_of_speed_away_from_pinned_pinned(f_exc):
    """10 um roughness at 500 and 2000 Hz: the force at the excitation frequency varies < 3% for 40-80 m/s."""
    amps = []
    for c in (40.0, 80.0):
        r = InteractionSolver(TRACK, [WHEEL], c, 40).solve(Harmonic(amplitude=1e-5, wavelength=c / f_exc))
        comp = r.component_at(f_exc)
        assert abs(comp.frequency_hz - f_exc) < 1e-9 * f_exc
        amps.append(comp.amplitude_n)
    assert abs(amps[1] - amps[0]) < 0.03 * amps[0]


def test_moving_roughness_model_agrees_away_from_pinned_pinned_and_not_near_it(solver40):
    """Moving wheel vs classic moving roughness (paper Sec. 4.2.2 / Fig. 9).

    At 2000 Hz the two agree within the spread of the moving-roughness model
    over the bay (sleeper vs mid-span). Near the first pinned-pinned frequency
    (1000 Hz) the moving-roughness model depends strongly on the wheel's place
    in the bay (factor > 2), and the moving wheel lies between the two.
    """
    for f, expect_close in ((2000.0, True), (1000.0, False)):
        r = solver40.solve(Harmonic(amplitude=1e-5, wavelength=40.0 / f))
        moving = r.component_at(f).amplitude_n
        mr = np.abs(moving_roughness_force(TRACK, WHEEL, [f, f], 1e-5, 0.0)[0]), \
            np.abs(moving_roughness_force(TRACK, WHEEL, [f], 1e-5, 0.3)[0])
        lo, hi = min(mr), max(mr)
        if expect_close:
            assert hi / lo < 1.1
            assert 0.95 * lo < moving < 1.05 * hi
        else:
            assert hi / lo > 2.0
            assert lo < moving < hi


def test_new_roughness_reuses_factorisations(solver40):
    """A second roughness at the same speed costs no receptance evaluation; solve_many equals solve."""
    solver40.solve()
    before = solver40.timing["receptances"]
    r1 = solver40.solve(Harmonic(amplitude=1e-5, wavelength=0.6 / 7))
    r2 = solver40.solve(Harmonic(amplitude=2e-5, wavelength=0.6 / 7, phase=1.0))
    assert solver40.timing["receptances"] == before
    Z = np.stack([r1.roughness_coefficients, r2.roughness_coefficients])
    many = solver40.solve_many(Z, axle_load=True)
    np.testing.assert_allclose(many[0], r1.coefficients, atol=1e-9 * W)
    np.testing.assert_allclose(many[1], r2.coefficients, atol=1e-9 * W)


def test_linearity_in_roughness(solver40):
    """Roughness-only response scales with amplitude and superposes over harmonics."""
    h1 = Harmonic(amplitude=1e-5, wavelength=0.6 / 5)
    h2 = Harmonic(amplitude=3e-6, wavelength=0.6 / 9, phase=0.7)
    p1 = solver40.solve(h1, axle_load=False).coefficients
    p2 = solver40.solve(h2, axle_load=False).coefficients
    p12 = solver40.solve(HarmonicSum((h1, h2)), axle_load=False).coefficients
    np.testing.assert_allclose(p12, p1 + p2, atol=1e-9 * W)


def test_profile_equals_its_harmonics(solver40):
    """A sampled profile gives the same forces as the harmonics it is made of (FFT route of Eqs. 6-7)."""
    N = 2
    x = np.arange(512) * N * L / 512
    z = 4e-6 * np.cos(2 * np.pi * x / (N * L / 5) + 0.3) + 2e-6 * np.cos(2 * np.pi * x / (N * L / 16))
    prof = Profile.from_samples(x, z, N, L)
    hs = HarmonicSum((Harmonic(amplitude=4e-6, wavelength=N * L / 5, phase=0.3),
                      Harmonic(amplitude=2e-6, wavelength=N * L / 16)))
    np.testing.assert_allclose(prof(x), z, atol=1e-12)
    pa = solver40.solve(prof).coefficients
    pb = solver40.solve(hs).coefficients
    np.testing.assert_allclose(pa, pb, atol=1e-8 * W)


def test_equivalent_roughness_levels(smooth40):
    """Eq. (33): levels > 0 dB at 0.6 and 0.3 m (paper Sec. 4.1) and falling towards short wavelength.

    Below 0.2 m the levels fall steadily down to the wavelengths whose
    frequency at 40 m/s approaches the pinned-pinned resonance (~1 kHz,
    lambda ~ 0.04 m), where the track's receptance varies strongly along the bay.
    """
    lam, lev = smooth40.equivalent_roughness_levels(0)
    assert lam[0] == pytest.approx(0.6) and lam[1] == pytest.approx(0.3)
    assert lev[0] > 0 and lev[1] > 0
    short = (lam < 0.25) & (lam > 0.05)
    assert np.all(np.diff(lev[short]) < 0)
    # level convention: a 10 um amplitude harmonic is 17 dB re 1 um
    assert 20 * math.log10(math.sqrt(2) * 5e-6 / 1e-6) == pytest.approx(16.99, abs=0.01)


def test_equivalent_roughness_reproduces_axle_load_force(solver40, smooth40):
    """Feeding the equivalent roughness (Eq. 34) as roughness, without the axle load, gives the same force."""
    k, z = smooth40.equivalent_roughness(0)
    K = smooth40.harmonics
    Z = np.zeros((1, 2 * K + 1), dtype=complex)
    Z[0, k + K] = z
    Z[0, -k + K] = np.conj(z)
    p = solver40.solve_many(Z[None], axle_load=False)[0]
    dyn = smooth40.coefficients.copy()
    dyn[0, 0, K] = 0
    np.testing.assert_allclose(p, dyn, atol=1e-8 * W)


def test_four_wheels_front_wheel_nearly_single_wheel():
    """Paper Sec. 4.3.1: the front wheel's force nearly equals the single wheel's (smooth rail, 40 m/s)."""
    pos = fourail.components.presets.load_preset("paper")["locomotive"]["positions"]
    s4 = InteractionSolver(TRACK, [fourail.paper_wheel(a) for a in pos], 40.0, 30)
    r4 = s4.solve()
    r1 = InteractionSolver(TRACK, [WHEEL], 40.0, 30).solve()
    a4 = r4.spectrum(0)[1][:3]
    a1 = r1.spectrum(0)[1][:3]
    np.testing.assert_allclose(a4, a1, rtol=0.03)
    # the rear wheel of a bogie is influenced by the front one more than the reverse
    d_front = np.abs(r4.spectrum(0)[1][:3] - a1).max()
    d_rear = np.abs(r4.spectrum(1)[1][:3] - a1).max()
    assert d_rear > d_front
    ex = s4.existence_check(points=2)
    assert ex.worst_condition_number < 1e8


def test_loss_of_contact_is_reported(solver40):
    r = solver40.solve(Harmonic(amplitude=1e-3, wavelength=40.0 / 500.0))
    assert r.force_extremes(0)[0] < 0
    assert any("loss of contact" in w for w in r.warnings())
    assert not solver40.solve().warnings()


def test_existence_condition_holds_for_the_paper_case(solver40):
    """Eq. (32): the block matrices are regular for sigma in [0, 1)."""
    ex = solver40.existence_check(points=4)
    assert min(ex.smallest_singular_value) > 1e-6 and ex.passed
    assert ex.worst_condition_number < 1e6


def test_continuous_support_limit_gives_no_axle_load_excitation():
    """Paper Sec. 3: on a continuously supported rail the moving axle load excites nothing.

    Halving the support spacing (k_s/L, m_S/L kept) repeatedly: the
    equivalent roughness of the axle load (the excitation) falls by more
    than 2 times per halving, and the force at the sleeper-passing
    frequency, though amplified on the way by the track's resonances as
    c/L sweeps through them, ends below 2% of its value at L = 0.6 m.
    """
    amps, zs = [], []
    for Ls in (0.6, 0.3, 0.15, 0.075, 0.0375):
        track = TRACK.with_sleeper_spacing(Ls)
        r = InteractionSolver(track, [WHEEL], 40.0, 10).solve()
        amps.append(r.spectrum(0)[1][0])
        zs.append(abs(r.equivalent_roughness(0)[1][0]))
    assert all(b < a / 2 for a, b in zip(zs, zs[1:]))
    assert amps[-1] < 0.02 * amps[0]


def test_bad_solver_input():
    with pytest.raises(InputError, match="harmonics"):
        InteractionSolver(TRACK, [WHEEL], 40.0, 0)
    with pytest.raises(InputError, match="speed"):
        InteractionSolver(TRACK, [WHEEL], -1.0)
    with pytest.raises(InputError, match="same position"):
        InteractionSolver(TRACK, [WHEEL, WHEEL], 40.0)
    with pytest.raises(InputError, match="critical speed"):
        InteractionSolver(TRACK, [WHEEL], 900.0, 5).solve()


def test_sorted_unique_is_numpy_unique():
    from fourail.arrays import sorted_unique

    rng = np.random.default_rng(3)
    a = np.round(rng.standard_normal((5, 7)), 1)
    u, inv = sorted_unique(a, return_inverse=True)
    ref_u, ref_inv = np.unique(a, return_inverse=True)
    np.testing.assert_array_equal(u, ref_u)
    np.testing.assert_array_equal(inv, ref_inv.ravel())
    np.testing.assert_array_equal(sorted_unique([3, 1, 3, 2]), [1, 2, 3])
    assert sorted_unique([]).size == 0
