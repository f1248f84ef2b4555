"""The residue method with causal damping (generalised Maxwell arms) against the wavenumber quadrature."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest

import fourail
from fourail.components import Damping
from fourail.errors import ReceptanceFallbackWarning
from fourail.receptance._floquet import Branch
from fourail.receptance.moving import quasi_receptance_block, receptance_block, residue_block
from fourail.settings import SolverSettings

OFFSETS = (0.0, 0.2, 3.3, -0.4, -3.3)
IDX = np.arange(-6, 7)


def _track(theory: str = "timoshenko", **damping):
    track = fourail.paper_track()
    if theory != "timoshenko":
        track = dataclasses.replace(track, rail=dataclasses.replace(track.rail, theory=theory))
    return dataclasses.replace(track, damping=Damping(kind="causal", **damping))


def _support_track(L, kp, etap, kb, etab, ms, theory="timoshenko"):
    from fourail.components.track import DiscreteSupport, Spring

    sup = DiscreteSupport(pad=Spring(stiffness=kp, loss_factor=etap), sleeper_mass=ms,
                          ballast=Spring(stiffness=kb, loss_factor=etab))
    track = dataclasses.replace(_track(theory), support=sup, sleeper_spacing=L)
    return track


def _soft():
    return _support_track(0.65, 150e6, 0.25, 80e6, 1.0, fourail.paper_track().support.sleeper_mass)


def _rel(E, ref):
    return float(np.max(np.abs(E - ref)) / np.max(np.abs(ref)))


def _residues(track, speed, sigma, rows, offsets):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ReceptanceFallbackWarning)  # the guard passes: no quadrature behind it
        return residue_block(track, speed, sigma, rows, rows, offsets)


@pytest.mark.parametrize("speed,sigma", [(0.1, 0.0), (1.0, 0.0), (5.0, 0.25), (40.0, 0.0), (40.0, 0.5), (80.0, 0.3),
                                         (120.0, 0.1), (250.0, 0.2)])
def test_causal_residues_match_the_quadrature(speed, sigma):
    track = _track()
    ref = receptance_block(track, speed, sigma, IDX, IDX, OFFSETS, rtol=1e-10, extra_segments=48)
    assert _rel(_residues(track, speed, sigma, IDX, OFFSETS), ref) < 1e-8


@pytest.mark.parametrize("track", [_track("euler-bernoulli"), _track(stiffness_at=100.0), _soft(),
                                   _track(band=(5.0, 2000.0))], ids=["euler", "k-at-100Hz", "soft-pads", "band"])
def test_causal_residues_on_other_tracks_and_laws(track):
    for speed, sigma in ((20.0, 0.5), (60.0, 0.7)):
        ref = receptance_block(track, speed, sigma, IDX, IDX, OFFSETS, rtol=1e-10, extra_segments=48)
        assert _rel(_residues(track, speed, sigma, IDX, OFFSETS), ref) < 1e-8


def test_causal_branch_is_the_tracks_own_law():
    """The branch's one array of arms gives the track's moduli and support stiffness, on the real axis and off it
    (the lower half plane of omega, where the law is analytic)."""
    track = _track()
    br = Branch(track, 0)
    om = np.array([-6000.0, -3.0, 0.0, 3.0, 250.0, 6000.0, 40.0 - 300.0j, -900.0 - 20.0j])
    N, Ds = br.support(om)
    np.testing.assert_allclose(N / Ds, track.support_stiffness(om), rtol=1e-13)
    EI, GA = br.moduli(om)
    EI_t, GA_t = track.rail_moduli(om)
    np.testing.assert_allclose(EI, EI_t, rtol=1e-13)
    np.testing.assert_allclose(GA, GA_t, rtol=1e-13)
    # the sleeper resonance of the stiffening springs: D_s = 0 there
    for w in br.support_poles():
        assert abs(br.support(np.array([w]))[1][0]) < 1e-9 * track.support.pad.stiffness


def test_causal_closures_agree_and_the_lower_one_is_continuous_at_the_load():
    """Both closures at d = 0 (the lower one beside the arms' poles on legs reaching past the deepest), and the
    lower closure at d -> 0- equal to the upper one at d = 0 (the rail's displacement is continuous)."""
    track = _track()
    for speed, sigma in ((40.0, 0.3), (5.0, 0.0), (120.0, 0.5)):
        _, info = residue_block(track, speed, sigma, IDX, return_info=True)
        assert info.closure_difference < 1e-8
        E = _residues(track, speed, sigma, IDX, (0.0, -1e-6))
        assert _rel(E[1], E[0]) < 2e-6  # the slope's share over 1 um, as with hysteretic damping (3e-7)


def test_causal_residues_need_no_other_method():
    track = _track()
    r = quasi_receptance_block(track, 40.0, 0.0, [-2, 0, 2], offsets=(0.0, -1.0),
                               settings=SolverSettings(method="residues"))
    np.testing.assert_array_equal(r, quasi_receptance_block(track, 40.0, 0.0, [-2, 0, 2], offsets=(0.0, -1.0)))


def test_causal_one_wheel_solve_by_residues_equals_the_quadrature_solve():
    track = _track()
    fast = fourail.InteractionSolver(track, fourail.paper_wheel(), 40.0, 30).solve()
    slow = fourail.InteractionSolver(track, fourail.paper_wheel(), 40.0, 30, settings=SolverSettings(
        method="quadrature", rtol=1e-10, extra_segments=48)).solve()
    P, Q = fast.coefficients[0, 0], slow.coefficients[0, 0]
    dynamic = np.max(np.abs(np.delete(Q, 30)))
    # as the hysteretic residue and quadrature solves (4e-7 here): the static line, 1e2 times the dynamic ones,
    # carries the quadrature's tolerance relative to the static deflection into the dynamic scale
    assert np.max(np.abs(P - Q)) < 1e-6 * dynamic
    assert abs(P[30] - Q[30]) < 1e-9 * abs(Q[30])


def test_causal_locomotive_solve_by_residues_equals_the_quadrature_solve():
    """Wheels behind wheels: the cross receptances at d < 0 by the lower closure."""
    track = _track()
    loco = fourail.paper_locomotive()
    fast = fourail.InteractionSolver(track, loco, 40.0, 20).solve()
    slow = fourail.InteractionSolver(track, loco, 40.0, 20, settings=SolverSettings(
        method="quadrature", rtol=1e-10, extra_segments=48)).solve()
    P, Q = fast.coefficients, slow.coefficients
    assert np.max(np.abs(P - Q)) < 1e-6 * np.max(np.abs(np.delete(Q, 20, axis=-1)))


# the hard tracks of the hysteretic tests (heavy, soft, heavily damped; fast loads), the causal law holding the
# ballast's loss factor (1.2 at most over 20 Hz-5 kHz)
HARD = [  # L [m], pad k, eta, ballast k, eta, sleeper mass [kg], speed [m/s], sigma
    (0.6, 3.45e8, 0.137, 1.036e7, 0.531, 252.1, 120.0, 0.0),
    (0.7262, 3.276e8, 0.021, 1.057e7, 1.2, 392.8, 89.2, 0.5),
    (0.6212, 1.192e9, 0.416, 1.584e7, 0.627, 637.8, 187.3, 0.5),
]


@pytest.mark.parametrize("case", HARD)
def test_causal_residues_on_hard_tracks(case):
    *support, speed, sigma = case
    track = _support_track(*support)
    idx = np.arange(-4, 5)
    offsets = (0.0, 1.3, -2.2, -0.05)
    # 80 extra segments leave the quadrature itself 3e-8 off at 187 m/s (the residues keep 160 zones there)
    ref = receptance_block(track, speed, sigma, idx, idx, offsets, rtol=1e-11, extra_segments=200)
    assert _rel(_residues(track, speed, sigma, idx, offsets), ref) < 1e-8


@pytest.mark.slow
def test_causal_residues_on_random_tracks():
    """Twenty random tracks, speeds (1-200 m/s), sigma and offsets, a quarter with Euler-Bernoulli rails: within
    1e-8 of a quadrature of 200 extra segments at rtol 1e-11 (one of 80 segments is itself 2e-8 off), the
    guard passing or falling back to the quadrature."""
    rng = np.random.default_rng(7)
    s = fourail.paper_track().support
    worst = 0.0
    for trial in range(20):
        track = _support_track(float(rng.uniform(0.5, 0.75)), s.pad.stiffness * 10 ** rng.uniform(-1.3, 1),
                               rng.uniform(0.02, 0.5), s.ballast.stiffness * 10 ** rng.uniform(-1, 0.7),
                               rng.uniform(0.2, 1.3), s.sleeper_mass * 10 ** rng.uniform(-0.6, 0.6),
                               "euler-bernoulli" if trial % 4 == 3 else "timoshenko")
        speed, sigma = float(rng.uniform(1, 200)), float(rng.choice([0.0, 0.5, rng.uniform(0, 1)]))
        idx = np.arange(-4, 5)
        offsets = (0.0, 1.3, -2.2, -0.05)
        ref = receptance_block(track, speed, sigma, idx, idx, offsets, rtol=1e-11, extra_segments=200)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ReceptanceFallbackWarning)
            E = residue_block(track, speed, sigma, idx, idx, offsets)
        worst = max(worst, _rel(E, ref))
    assert worst < 1e-8
