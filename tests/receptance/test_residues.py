"""Residue evaluation of the moving-load receptance blocks against the quadrature."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import fourail
from fourail.receptance._beam import BeamProperties, receptance
from fourail.receptance._kernel import free_rail_tail as _free_tail
from fourail.receptance._pole_search import count_zeros, floquet_poles
from fourail.receptance.moving import receptance_block, residue_block

OFFSETS = (0.0, 3.3, -3.3)
IDX = np.arange(-3, 4)


def _track(kind: str, theory: str = "timoshenko"):
    track = fourail.paper_track(damping=kind)
    if theory != "timoshenko":
        track = dataclasses.replace(track, rail=dataclasses.replace(track.rail, theory=theory))
    return track


def _rel_err(E, ref):
    return np.max(np.abs(E - ref), axis=(1, 2)) / np.max(np.abs(ref))


@pytest.mark.parametrize("kind", ["hysteretic", "constant"])
@pytest.mark.parametrize("speed", [20.0, 40.0, 80.0])
@pytest.mark.parametrize("sigma", [0.0, 1e-4, 0.25, 0.5, 0.75])
def test_matches_quadrature_timoshenko(kind, speed, sigma):
    track = _track(kind)
    ref = receptance_block(track, speed, sigma, IDX, IDX, OFFSETS, rtol=1e-9, extra_segments=60)
    E = residue_block(track, speed, sigma, IDX, IDX, OFFSETS)
    assert E.shape == ref.shape
    assert np.all(_rel_err(E, ref) < 2e-9)


@pytest.mark.parametrize("kind", ["hysteretic", "constant"])
@pytest.mark.parametrize("speed,sigma", [(20.0, 0.5), (40.0, 0.0), (80.0, 1e-4), (80.0, 0.75)])
def test_matches_quadrature_euler_bernoulli(kind, speed, sigma):
    track = _track(kind, "euler-bernoulli")
    ref = receptance_block(track, speed, sigma, IDX, IDX, OFFSETS, rtol=1e-9, extra_segments=60)
    E = residue_block(track, speed, sigma, IDX, IDX, OFFSETS)
    assert np.all(_rel_err(E, ref) < 2e-9)


def test_rectangular_block_and_order_of_indices():
    track = _track("hysteretic")
    rows, cols = np.array([3, -2, 0, 5]), np.array([1, -4, 0])
    ref = receptance_block(track, 40.0, 0.25, rows, cols, (0.0, -1.2), rtol=1e-9, extra_segments=60)
    E = residue_block(track, 40.0, 0.25, rows, cols, (0.0, -1.2))
    assert np.all(_rel_err(E, ref) < 2e-9)


def _exact_free_tail(track, speed, Omega, beta_lo, beta_hi):
    """Free-rail tail at d = 0 integrated numerically with the exact moduli."""
    x, wg = np.polynomial.legendre.leggauss(4000)
    tau = 0.5 * (x + 1.0)
    total = 0.0
    for B, sg in ((beta_hi, 1.0), (-beta_lo, -1.0)):
        beta = sg * B / (1.0 - tau)
        jac = 0.5 * B / (1.0 - tau) ** 2
        bp = BeamProperties(track, Omega - beta * speed)
        total += np.sum(receptance(bp, beta) * jac * wg)
    return total / (2.0 * math.pi)


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_viscous_damping(theory):
    """Viscous damping; at d = 0 the quadrature's free tail (moduli frozen at the
    cut-off) is replaced by the exact tail for the comparison of the diagonal."""
    track = _track("viscous", theory)
    idx = np.arange(0, 1)
    speed, sigma, extra = 80.0, 0.25, 60
    ref = receptance_block(track, speed, sigma, idx, idx, OFFSETS, rtol=1e-9, extra_segments=extra)
    E = residue_block(track, speed, sigma, idx, idx, OFFSETS, extra_segments=extra)
    scale = np.max(np.abs(ref))
    b0 = track.beta0
    for i, m in enumerate(idx):
        Om = (m + sigma) * b0 * speed
        hi = (m - idx.min() + extra + 0.5) * b0
        lo = (m - idx.max() - extra - 0.5) * b0
        ref[0, i, i] += _exact_free_tail(track, speed, Om, lo, hi) - _free_tail(track, speed, Om, lo, hi, 0.0)
    assert np.all(np.max(np.abs(E - ref), axis=(1, 2)) / scale < 2e-9)


@pytest.mark.parametrize("kind,sign", [("hysteretic", 1), ("hysteretic", -1), ("viscous", 0), ("constant", 0)])
@pytest.mark.parametrize("speed", [20.0, 80.0])
def test_no_floquet_pole_missed(kind, sign, speed):
    """Argument principle on each zone: as many zeros of P as poles found."""
    track = _track(kind)
    b0 = track.beta0
    sigma = 0.3
    zones = list(range(-40, 41, 7))
    # the zones around the sleeper-resonance poles of kappa, where extra zeros appear
    from fourail.receptance._floquet import Branch as _Branch

    for wk in _Branch(track, sign).support_poles():
        uk = (sigma * b0 * speed - wk) / speed
        zones += [int(round(uk.real / b0)) + j for j in (-1, 0, 1)]
    poles = floquet_poles(track, speed, sigma, (-45.5 * b0, 45.5 * b0), sign)
    for n in sorted(set(zones)):
        lo, hi = (n - 0.5) * b0, (n + 0.5) * b0
        sel = (poles.real >= lo) & (poles.real < hi)
        for y0, y1 in ((1e-9, 50.0), (-50.0, -1e-9)):
            found = int(np.count_nonzero(sel & (poles.imag > y0) & (poles.imag < y1)))
            assert found == count_zeros(track, speed, sigma, lo, hi, y0, y1, sign, points=400), (n, y0)


def test_zeros_near_the_sleeper_resonance_exist():
    """The pitfall is real: zeros near the kappa pole lie off the stationary branches."""
    track = _track("viscous")
    speed, sigma = 40.0, 0.25
    from fourail.receptance._floquet import Branch as _Branch

    wk = _Branch(track, 0).support_poles()
    uk = (sigma * track.beta0 * speed - wk) / speed
    poles = floquet_poles(track, speed, sigma, (-30 * track.beta0, 30 * track.beta0))
    dist = np.min(np.abs(poles[:, None] - uk[None, :]), axis=0)
    assert np.all(dist < 0.5 * track.beta0)


@pytest.mark.parametrize("kind", ["hysteretic", "constant"])
@pytest.mark.parametrize("speed", [20.0, 40.0])
@pytest.mark.parametrize("sigma", [0.0, 0.25, 0.5, 0.75])
def test_both_closures_agree(kind, speed, sigma):
    """Disjoint pole sets (and, for hysteretic damping, different legs) give the same block."""
    track = _track(kind)
    extra = 30
    _, info = residue_block(track, speed, sigma, IDX, IDX, (0.0,), extra_segments=extra, return_info=True)
    assert info.closure_difference < 1e-10
    zones = IDX.size + 2 * extra
    # about two poles per zone in each half plane
    assert 3.5 * zones < info.poles < 4.5 * zones


def test_solver_block_k50():
    track = _track("hysteretic")
    idx = np.arange(-50, 51)
    ref = receptance_block(track, 40.0, 0.0, idx, idx, (0.0,), rtol=1e-9, extra_segments=60)
    E = residue_block(track, 40.0, 0.0, idx, idx, (0.0,))
    assert _rel_err(E, ref)[0] < 2e-9


@pytest.mark.parametrize("sigma", [0.9, 0.999])
def test_sigma_close_to_one(sigma):
    """The real-axis interval then reaches into the segment s = -2."""
    track = _track("hysteretic")
    ref = receptance_block(track, 40.0, sigma, IDX, IDX, OFFSETS, rtol=1e-9, extra_segments=60)
    E = residue_block(track, 40.0, sigma, IDX, IDX, OFFSETS)
    assert np.all(_rel_err(E, ref) < 2e-9)
    # the closure difference includes the truncation remainder: 30 zones as above
    _, info = residue_block(track, 40.0, sigma, IDX, IDX, (0.0,), extra_segments=30, return_info=True)
    assert info.closure_difference < 1e-10


@pytest.mark.parametrize("kind", ["hysteretic", "constant"])
def test_slow_load_needs_more_zones(kind):
    """At 10 m/s the default number of extra zones grows (500 m/s / c)."""
    track = _track(kind)
    ref = receptance_block(track, 10.0, 0.25, IDX, IDX, OFFSETS, rtol=1e-9, extra_segments=60)
    E = residue_block(track, 10.0, 0.25, IDX, IDX, OFFSETS)
    assert np.all(_rel_err(E, ref) < 2e-9)


@pytest.mark.parametrize("kind,speed,sigma", [("hysteretic", 10.0, 0.1), ("hysteretic", 80.0, 0.77),
                                              ("viscous", 150.0, 0.5), ("constant", 20.0, 0.0)])
def test_newton_steps_suffice(kind, speed, sigma):
    """The default number of Newton steps finds the same poles as many more steps."""
    from fourail.receptance import _floquet as R
    from fourail.receptance._pole_search import newton

    track = _track(kind)
    pr = R.Problem(track, speed, sigma)
    b0 = track.beta0
    signs = (1, -1) if kind == "hysteretic" else (0,)
    for half in (1, -1):
        for sign in signs:
            br = R.Branch(track, sign)
            seeds = pr.seeds(br, np.arange(-61, 62), half)
            n = seeds.size
            with np.errstate(all="ignore"):
                a, _ = newton(pr, br, seeds, np.full(n, sigma), np.full(n, float(sign)), np.zeros(n, int))
                b, _ = newton(pr, br, seeds, np.full(n, sigma), np.full(n, float(sign)), np.zeros(n, int),
                                 iters=30)
            inside = lambda r: r[(np.abs(r.real) < 60 * b0) & (r.imag * half > 1e-12)]  # noqa: E731
            a, b = inside(a), inside(b)
            assert a.size == b.size
            assert np.all(np.min(np.abs(b[:, None] - a[None, :]), axis=1) < 1e-9)


# Tracks far from the paper's (soft, heavily damped ballast; heavy sleepers; fast loads) on
# which a search seeded only from the stationary branches and the sleeper-resonance rings
# missed Floquet poles: near omega = 0 (moving-load poles of the equivalent continuously
# supported rail) and near the sleeper resonance far off the real axis; and where a zero
# next to a leg, well off the axis, needed graded leg panels.
HARD_TRACKS = [
    # kind, L [m], pad k, eta, ballast k, eta, sleeper mass [kg], speed [m/s], sigma, offset [m]
    ("viscous", 0.6, 3.45e8, 0.137, 1.036e7, 0.531, 252.1, 120.0, 0.0, 0.0),
    ("constant", 0.7262, 3.276e8, 0.021, 1.057e7, 1.941, 392.8, 89.2, 0.5, 0.0),
    ("viscous", 0.6824, 1.263e9, 0.434, 2.281e7, 0.303, 446.2, 185.6, 0.0, 1.3),
    ("hysteretic", 0.6212, 1.192e9, 0.416, 1.584e7, 0.627, 637.8, 187.3, 0.5, -2.2),
]


@pytest.mark.parametrize("case", HARD_TRACKS)
def test_hard_tracks_match_quadrature(case):
    from fourail.components.track import DiscreteSupport, Spring

    kind, L, kp, etap, kb, etab, ms, speed, sigma, d = case
    sup = DiscreteSupport(pad=Spring(stiffness=kp, loss_factor=etap), sleeper_mass=ms,
                          ballast=Spring(stiffness=kb, loss_factor=etab))
    track = dataclasses.replace(fourail.paper_track(), support=sup, sleeper_spacing=L).with_damping(kind)
    idx = np.arange(-4, 5)
    ref = receptance_block(track, speed, sigma, idx, idx, (d,), rtol=1e-10, extra_segments=80)
    E = residue_block(track, speed, sigma, idx, idx, (d,))
    assert np.max(np.abs(E - ref)) < 2e-8 * np.max(np.abs(ref))


@pytest.mark.slow
def test_random_tracks_match_quadrature():
    """Twenty random tracks, speeds, sigma and offsets: residues agree with the quadrature."""
    from fourail.components.track import DiscreteSupport, Spring

    rng = np.random.default_rng(2026)
    base = fourail.paper_track()
    worst = 0.0
    for trial in range(20):
        s = base.support
        sup = DiscreteSupport(
            pad=Spring(stiffness=s.pad.stiffness * 10 ** rng.uniform(-1.3, 1), loss_factor=rng.uniform(0.02, 0.5)),
            sleeper_mass=s.sleeper_mass * 10 ** rng.uniform(-0.6, 0.6),
            ballast=Spring(stiffness=s.ballast.stiffness * 10 ** rng.uniform(-1, 0.7),
                           loss_factor=rng.uniform(0.2, 2.0)),
        )
        track = dataclasses.replace(base, support=sup, sleeper_spacing=float(rng.uniform(0.5, 0.75)))
        track = track.with_damping(["hysteretic", "constant", "viscous"][trial % 3])
        if trial % 4 == 3:
            track = dataclasses.replace(track, rail=dataclasses.replace(track.rail, theory="euler-bernoulli"))
        speed, sigma = float(rng.uniform(5, 200)), float(rng.choice([0.0, 0.5, rng.uniform(0, 1)]))
        idx = np.arange(-4, 5)
        offs = (0.0, 1.3, -2.2)
        ref = receptance_block(track, speed, sigma, idx, idx, offs, rtol=1e-10, extra_segments=80)
        E = residue_block(track, speed, sigma, idx, idx, offs)
        worst = max(worst, float(np.max(np.abs(E - ref)) / np.max(np.abs(ref))))
    assert worst < 2e-8


def test_truncation_estimate_bounds_the_remainder_and_zones_adapt():
    """The estimate is above the actual remainder; a slow load on a soft track gets more zones."""
    from fourail.components.track import DiscreteSupport, Spring

    track = fourail.paper_track()
    idx = np.arange(-4, 5)
    ref = residue_block(track, 40.0, 0.25, idx, idx, (0.0, -3.3), extra_segments=200)
    for zones in (10, 20):
        E, info = residue_block(track, 40.0, 0.25, idx, idx, (0.0, -3.3), extra_segments=zones, return_info=True)
        actual = np.max(np.abs(E - ref)) / np.max(np.abs(ref))
        assert actual < info.truncation_estimate < 100 * actual
    # track 9 of the slow random test (stiff pad, light sleeper, soft ballast, 23 m/s):
    # the default 22 zones leave 6e-8, so the block is evaluated again with more
    sup = DiscreteSupport(pad=Spring(stiffness=2.644e9, loss_factor=0.03134), sleeper_mass=92.63,
                          ballast=Spring(stiffness=1.506e7, loss_factor=1.409))
    hard = dataclasses.replace(track, support=sup, sleeper_spacing=0.6218)
    ref = residue_block(hard, 23.11, 0.0, idx, idx, (0.0,), extra_segments=200)
    E22 = residue_block(hard, 23.11, 0.0, idx, idx, (0.0,), extra_segments=22)
    assert np.max(np.abs(E22 - ref)) > 1e-8 * np.max(np.abs(ref))
    E, info = residue_block(hard, 23.11, 0.0, idx, idx, (0.0,), return_info=True)
    assert info.extra_zones > 22 and info.truncation_estimate < 1e-8
    assert np.max(np.abs(E - ref)) < 1e-8 * np.max(np.abs(ref))


@pytest.mark.parametrize("speed", [20.0, 80.0])
@pytest.mark.parametrize("sigma", [0.0, 0.5])
def test_viscous_mirror_blocks_match_quadrature(speed, sigma):
    """sigma = 0 and 1/2 with viscous damping: half the zones searched, the rest mirrored."""
    track = _track("viscous")
    ref = receptance_block(track, speed, sigma, IDX, IDX, OFFSETS, rtol=1e-9, extra_segments=60)
    E = residue_block(track, speed, sigma, IDX, IDX, OFFSETS)
    assert np.all(_rel_err(E, ref) < 2e-9)


@pytest.mark.parametrize("kind", ["hysteretic", "constant", "viscous"])
def test_branch_is_the_tracks_own_stiffness(kind):
    """On the real axis a Floquet branch gives the track's moduli and support stiffness, N/D_s = k_s."""
    from fourail.receptance._floquet import Branch

    track = _track(kind)
    for sign, om in ((1, np.array([3.0, 250.0, 6000.0])), (-1, np.array([-3.0, -250.0, -6000.0]))):
        br = Branch(track, sign if kind == "hysteretic" else 0)
        N, Ds = br.support(om)
        np.testing.assert_allclose(N / Ds, track.support_stiffness(om), rtol=1e-14)
        EI, GA = br.moduli(om)
        EI_t, GA_t = track.rail_moduli(om)
        np.testing.assert_allclose(np.broadcast_to(EI, om.shape), EI_t, rtol=1e-15)
        np.testing.assert_allclose(np.broadcast_to(GA, om.shape), GA_t, rtol=1e-15)


def test_decayed_product_leaves_out_only_decayed_nodes():
    """Far from the load the nodes that have decayed are dropped per block of offsets: the product equals the full
    exp(i d u) @ node to rounding (1e-14 of its largest value), on either half plane, with half the nodes
    decaying at 2-40 /m and offsets to 40 m (where they are below 1e-17 of the largest term)."""
    import fourail.receptance._residue_sums as rs

    rng = np.random.default_rng(11)
    for h in (1.0, -1.0):
        u = rng.uniform(-60, 60, 200) + 1j * h * np.concatenate([rng.uniform(1e-3, 0.5, 100), rng.uniform(2, 40, 100)])
        node = (rng.normal(size=(200, 6)) + 1j * rng.normal(size=(200, 6))) * rng.uniform(0.1, 10, (200, 1))
        ds = h * rng.uniform(0, 40, 3000)
        full = np.exp(1j * np.multiply.outer(ds, u)) @ node
        np.testing.assert_allclose(rs._decayed_product(u, node, ds), full, rtol=0, atol=1e-14 * np.abs(full).max())


@pytest.mark.parametrize("damping, speed", [("hysteretic", 30.0), ("causal", 55.0), ("constant", 80.0)])
def test_a_prepared_blocks_estimate_from_one_entry_decides_as_the_whole_block(damping, speed):
    """A prepared block (fields) bounds its remainder estimate by one diagonal entry of ``E(d0)``, a lower bound
    of the block's scale: wherever that bound is at most the threshold the whole block's estimate is too, and
    above it the whole block is taken, so a block is evaluated again with more zones exactly when it was."""
    from fourail.receptance import _residues as R
    from fourail.receptance._kernel import BlockSpec
    from fourail.receptance._residue_sums import block_sum, row_mirror

    track = fourail.paper_track(damping)
    for sigma in (0.0, 0.3, 0.5):
        spec = dataclasses.replace(BlockSpec.build(track, speed, sigma, np.arange(-24, 25), np.arange(-20, 21),
                                                   [0.0, -1.0]), weights=np.ones((41, 1), complex))
        (block, _), = R.evaluate_blocks([spec], None, 1e-10, False, False, prepared=True)
        half, d0 = block.halves[1], np.zeros(1)
        scale = float(np.max(np.abs(block_sum(spec, half, block.real, row_mirror(spec), d0))))
        for tail in scale * np.geomspace(1e-12, 1e-5, 15):
            bound = R._estimate_below(spec, half, block.real, row_mirror(spec), d0, tail)
            exact = tail / scale
            assert bound >= exact * (1 - 1e-12)
            assert (bound <= R.TRUNCATION_RTOL) == (exact <= R.TRUNCATION_RTOL)
            if bound > R.TRUNCATION_RTOL:
                assert bound == pytest.approx(exact, rel=1e-12)
        assert R._estimate_below(spec, half, block.real, row_mirror(spec), d0, 0.0) == 0.0
