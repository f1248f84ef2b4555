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


def _soft():
    track = _track()
    return dataclasses.replace(track, sleeper_spacing=0.65, support=dataclasses.replace(
        track.support, pad=fourail.Spring(stiffness=150e6, loss_factor=0.25),
        ballast=fourail.Spring(stiffness=80e6, loss_factor=1.0)))


def _rel(E, ref):
    return float(np.max(np.abs(E - ref)) / np.max(np.abs(ref)))


def _residues(track, speed, sigma, rows, offsets):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ReceptanceFallbackWarning)  # the guard passes: no quadrature behind it
        return residue_block(track, speed, sigma, rows, rows, offsets)


@pytest.mark.parametrize("speed,sigma", [(1.0, 0.0), (5.0, 0.25), (40.0, 0.0), (40.0, 0.5), (80.0, 0.3),
                                         (120.0, 0.1)])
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
