"""Harmonic-roughness sweeps, joint block evaluation and the sigma / 1 - sigma symmetry."""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.receptance.moving import residue_block, residue_blocks
from fourail.roughness.periodic import Harmonic
from fourail.solver.interaction import InteractionSolver
from fourail.solver.sweep import block_coefficients, grid_frequencies, sweep_frequencies, sweep_speeds
from fourail.errors import InputError

TRACK = fourail.paper_track()
L = TRACK.sleeper_spacing


def test_grid_frequencies_nearest_point_with_small_period():
    f = np.array([50.0, 123.4, 200.0, 1000.0, 2999.0])
    fq, k, N, n = grid_frequencies(40.0, L, f, max_bays=8)
    f0 = 40.0 / L
    assert np.all(N <= 8) and np.all((0 <= n) & (n < N))
    np.testing.assert_allclose(fq, (k + n / N) * f0, rtol=1e-14)
    # the nearest point of the grid (k + n/N) f0, N <= 8, lies within half the finest step
    assert np.all(np.abs(fq - f) <= 0.5 * f0 / 8 + 1e-9)
    # n/N in lowest terms
    assert np.all(np.gcd(n, N) == 1)


@pytest.mark.parametrize("sigma", [0.0, 0.5, 0.25, 0.75, 3 / 7])
def test_block_coefficients_are_those_of_harmonic(sigma):
    K, k0, A, phi = 20, 7, 3e-6, 0.4
    h = Harmonic(amplitude=A, wavelength=L / (k0 + sigma), phase=phi)
    Z = h.coefficients(L, K)
    N = Z.shape[0]
    n = int(round(sigma * N))
    np.testing.assert_allclose(block_coefficients([k0], sigma, K, A, phi)[0], Z[n], atol=1e-20)


@pytest.mark.parametrize("speed", [40.0, 80.0])
def test_sweep_equals_full_solves(speed):
    wheel = fourail.paper_wheel()
    f = np.array([60.0, 1.5 * speed / L, 333.0, 1070.0, 2500.0])
    sw = sweep_frequencies(TRACK, wheel, speed, f, harmonics=50)
    for r in range(f.size):
        h = Harmonic(amplitude=10e-6, wavelength=speed / sw.frequency_hz[r])
        res = InteractionSolver(TRACK, [wheel], speed, 50).solve(h, axle_load=False)
        n = sw.block[r] * res.period_bays // sw.bays[r]
        P = res.coefficients[n, 0, sw.order[r] + 50]
        assert abs(sw.force[r, 0] - P) <= 1e-9 * abs(P)
    # on a multiple of c/L the moving-axle-load part is that of the smooth rail
    smooth = InteractionSolver(TRACK, [wheel], speed, 50).solve()
    on = np.nonzero(sw.block == 0)[0]
    assert on.size
    np.testing.assert_allclose(sw.axle_part[on, 0], smooth.coefficients[0, 0, sw.order[on] + 50], rtol=1e-9)


def test_sweep_two_wheels_and_truncation_check():
    wheels = [fourail.paper_wheel(0.0), fourail.paper_wheel(-2.5)]
    f = np.geomspace(80.0, 1500.0, 12)
    sw = sweep_frequencies(TRACK, wheels, 40.0, f, max_bays=4)
    assert sw.force.shape == (12, 2)
    assert np.all(sw.bays <= 4)
    assert sw.harmonics == int(np.max(sw.order + (sw.block > 0))) + 10
    assert np.max(sw.truncation_change) < 1e-4 and not sw.warnings()
    for r in (0, 6, 11):
        h = Harmonic(amplitude=10e-6, wavelength=40.0 / sw.frequency_hz[r])
        res = InteractionSolver(TRACK, wheels, 40.0, sw.harmonics).solve(h, axle_load=False)
        n = sw.block[r] * res.period_bays // sw.bays[r]
        np.testing.assert_allclose(sw.force[r], res.coefficients[n, :, sw.order[r] + sw.harmonics], rtol=1e-9)


def test_sweep_flags_loss_of_contact():
    sw = sweep_frequencies(TRACK, fourail.paper_wheel(), 40.0, [1070.0], amplitude=2e-3, harmonics=30)
    assert sw.contact_loss()[0]
    assert any("loss of contact" in w for w in sw.warnings())


def test_sweep_errors_name_the_field():
    w = fourail.paper_wheel()
    with pytest.raises(InputError, match="frequencies"):
        sweep_frequencies(TRACK, w, 40.0, [100.0, -5.0])
    with pytest.raises(InputError, match="max_bays"):
        sweep_frequencies(TRACK, w, 40.0, [100.0], max_bays=0)
    with pytest.raises(InputError, match="solver.harmonics"):
        sweep_frequencies(TRACK, w, 40.0, [2000.0], harmonics=20)
    with pytest.raises(InputError, match="speeds"):
        sweep_speeds(TRACK, w, [40.0, 0.0], [100.0])


def test_blocks_sigma_and_one_minus_sigma_are_conjugate_mirrors():
    """C_{1-s}[l, j, k, m] = conj C_s[l, j, -1-k, -1-m], computed directly and through the pair."""
    wheels = [fourail.paper_wheel(0.0), fourail.paper_wheel(-3.3)]
    direct = InteractionSolver(TRACK, wheels, 40.0, 12)
    direct._real_time = False  # evaluate every sigma on its own
    paired = InteractionSolver(TRACK, wheels, 40.0, 12)
    C25 = paired.cross_receptances(0.25)
    C75 = paired.cross_receptances(0.75)  # from the cache of 0.25
    for sg, C in ((0.25, C25), (0.75, C75)):
        ref = direct.cross_receptances(sg)
        assert np.max(np.abs(C - ref)) < 1e-9 * np.max(np.abs(ref))
    # and the relation itself on the directly computed blocks
    ext = direct.cross_receptances(0.75)
    assert np.max(np.abs(ext[:, :, :-1, :-1] - np.conj(direct.cross_receptances(0.25)[:, :, -2::-1, -2::-1]))) \
        < 1e-9 * np.max(np.abs(ext))


def test_prepare_matches_block_by_block():
    wheels = [fourail.paper_wheel()]
    a = InteractionSolver(TRACK, wheels, 40.0, 15)
    a.prepare([0.0, 0.2, 0.5, 0.8, 0.4])
    b = InteractionSolver(TRACK, wheels, 40.0, 15)
    for sg in (0.0, 0.2, 0.5, 0.8, 0.4):
        np.testing.assert_allclose(a.block(sg).matrix, b.block(sg).matrix, rtol=0, atol=1e-12 * np.max(np.abs(b.block(sg).matrix)))


def test_residue_blocks_equal_single_blocks():
    idx = np.arange(-6, 7)
    sig = [0.0, 0.125, 0.5, 0.7]
    for damping in ("hysteretic", "constant"):
        track = fourail.paper_track(damping=damping)
        joint = residue_blocks(track, 40.0, sig, idx, offsets=(0.0, -3.3))
        for s, E in zip(sig, joint):
            np.testing.assert_allclose(E, residue_block(track, 40.0, s, idx, offsets=(0.0, -3.3)), rtol=0, atol=1e-13)


def test_sweep_speeds_in_worker_processes_equals_serial():
    w = fourail.paper_wheel()
    f = [100.0, 700.0]
    seen = []
    serial = sweep_speeds(TRACK, w, [30.0, 50.0], f, harmonics=20, progress=lambda d, t: seen.append((d, t)))
    parallel = sweep_speeds(TRACK, w, [30.0, 50.0], f, harmonics=20, jobs=2)
    assert seen == [(1, 2), (2, 2)]
    for a, b in zip(serial, parallel):
        assert a.speed == b.speed
        np.testing.assert_allclose(a.force, b.force, rtol=1e-12)


def test_sweep_speeds_progress_bar(capsys):
    out = sweep_speeds(TRACK, fourail.paper_wheel(), [40.0, 60.0], [300.0], harmonics=12, progress=True)
    assert [sw.speed for sw in out] == [40.0, 60.0]
    assert "sweep" in capsys.readouterr().err


def test_sweep_reuses_a_given_solver():
    w = fourail.paper_wheel()
    s = InteractionSolver(TRACK, [w], 40.0, 30)
    a = sweep_frequencies(TRACK, w, 40.0, [200.0, 700.0], solver=s)
    b = sweep_frequencies(TRACK, w, 40.0, [200.0, 700.0], harmonics=30)
    np.testing.assert_allclose(a.force, b.force, rtol=1e-12)
    with pytest.raises(InputError, match="same track, wheels and speed"):
        sweep_frequencies(TRACK, w, 50.0, [200.0], solver=s)


def test_speeds_prepared_together_sweep_as_alone(monkeypatch):
    """`sweep_speeds` in this process evaluates the receptances of up to 16 speeds together (one Newton
    iteration over all their seeds), still reporting speed by speed: the forces of each speed's own sweep."""
    import fourail.solver.sweep as sweep

    w, f = fourail.paper_wheel(), [150.0, 420.0, 900.0]
    speeds = [25.0, 40.0, 55.0, 70.0]
    calls = []
    real = sweep._prepared
    monkeypatch.setattr(sweep, "_prepared", lambda *a: calls.append(a[2]) or real(*a))
    seen = []
    together = sweep_speeds(TRACK, w, speeds, f, harmonics=30, progress=lambda d, t: seen.append(d))
    assert calls == [speeds] and seen == [1, 2, 3, 4]
    for c, sw in zip(speeds, together):
        alone = sweep_frequencies(TRACK, w, c, f, harmonics=30)
        np.testing.assert_allclose(sw.force, alone.force, rtol=0, atol=1e-12 * np.max(np.abs(alone.force)))
