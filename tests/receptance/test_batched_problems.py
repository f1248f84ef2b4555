"""Neighbouring problems (study points: speeds, supports) evaluated together: the same poles and blocks as each
on its own."""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.io.case import case_from_mapping
from fourail.receptance._floquet import Branch, Problem
from fourail.receptance._pole_search import find_pole_sets
from fourail.receptance._residues import evaluate_blocks
from fourail.receptance.moving import block_spec

LAWS = ("hysteretic", "causal", "viscous", "constant")


def _tracks(law, key):
    """Four tracks of the paper's with `key` varied: one track at four speeds, or four pad stiffnesses."""
    if key == "speed":
        return [fourail.paper_track(law)] * 4, [20.0, 35.0, 57.0, 80.0]
    tracks = [case_from_mapping({"track": {"damping": law, "pad": {"stiffness": kp}}}).track
              for kp in (1e8, 2.5e8, 5e8, 1e9)]
    return tracks, [40.0] * 4


@pytest.mark.parametrize("key", ["speed", "pad"])
@pytest.mark.parametrize("law", LAWS)
def test_one_newton_iteration_over_several_problems_finds_each_ones_poles(law, key):
    """The seeds of several problems refined together (each with its own speed, moduli, springs and masses: the
    same arithmetic element by element) give each problem's poles as its own search does (to rounding)."""
    tracks, speeds = _tracks(law, key)
    reqs = []
    for track, c in zip(tracks, speeds):
        pr = Problem(track, c, 0.3)
        for sign in ((1, -1) if law == "hysteretic" else (0,)):
            reqs.append((pr, Branch(track, sign), (-25 * pr.b0, 25 * pr.b0), 0))
    alone = [find_pole_sets([r])[0] for r in reqs]
    together = find_pole_sets(reqs)
    for a, b in zip(alone, together):
        assert a.size == b.size > 0
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a))


def test_newton_runs_in_chunks_of_whole_requests_find_the_same_poles(monkeypatch):
    """The seeds of many requests (the 20 blocks of a pass-by's fields) refined in runs of whole requests, at
    most `NEWTON_SEEDS` seeds each: the same poles as in one run, to rounding (every step is element by element
    and the merging of near roots is within a request; numpy's vector loops round the last bit by position)."""
    from fourail.receptance import _pole_search

    track = fourail.paper_track("hysteretic")
    reqs = [(Problem(track, 33.0, n / 8), Branch(track, sign), (-20 * track.beta0, 20 * track.beta0), 0)
            for n in range(8) for sign in (1, -1)]
    monkeypatch.setattr(_pole_search, "NEWTON_SEEDS", 10**9)
    whole = find_pole_sets(reqs)
    monkeypatch.setattr(_pole_search, "NEWTON_SEEDS", 1)
    assert len(_pole_search._seed_chunks([10] * len(reqs))) == len(reqs)
    for a, b in zip(whole, find_pole_sets(reqs)):
        assert a.size == b.size > 0
        assert np.max(np.abs(a - b)) <= 1e-14 * np.max(np.abs(a))


def test_problems_that_cannot_share_an_iteration_are_searched_apart():
    """Another sleeper spacing or damping law: each problem's search on its own, the same poles."""
    a, b = fourail.paper_track("hysteretic"), fourail.paper_track("constant")
    c = case_from_mapping({"track": {"sleeper_spacing": 0.65}}).track
    reqs = [(Problem(t, 40.0, 0.0), Branch(t, 1), (-20 * t.beta0, 20 * t.beta0), 0) for t in (a, b, c)]
    for r, got in zip(reqs, find_pole_sets(reqs)):
        np.testing.assert_array_equal(got, find_pole_sets([r])[0])


@pytest.mark.parametrize("law", ["hysteretic", "causal"])
def test_blocks_of_a_batch_of_points_equal_each_points_own(law):
    """`evaluate_blocks` over the blocks of eight points (speeds and pad stiffnesses), one pole search and one
    real-axis quadrature per problem: each block within 1e-12 of max|E| of its own evaluation."""
    specs = []
    for track, c in zip(*_tracks(law, "speed")):
        specs.append(block_spec(track, c, 0.0, np.arange(-12, 13), None, [0.0, -1.3]))
    for track, c in zip(*_tracks(law, "pad")):
        specs.append(block_spec(track, c, 0.5, np.arange(-12, 13), None, [0.0]))
    alone = [evaluate_blocks([s], None, 1e-10, False, True)[0][0] for s in specs]
    together = [b for b, _ in evaluate_blocks(specs, None, 1e-10, False, [True] * len(specs))]
    for a, b in zip(alone, together):
        assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(a))


@pytest.mark.parametrize("law", ["hysteretic", "causal", "viscous"])
def test_guard_contours_of_several_problems_followed_together_equal_each_alone(law):
    """`winding_many`: the contour sides of several problems' guards (their known zeros divided out, rows of
    different widths padded) give each problem's phase changes and resolution as `_winding` alone, and so the
    same counts; with a known zero left out of one problem's deflation, the same count (the deflation divides
    out what its exact phase adds back)."""
    from fourail.receptance import _completeness as G

    tracks, speeds = _tracks(law, "pad")
    jobs, sides = [], []
    for track, c in zip(tracks, [25.0, 40.0, 60.0, 75.0]):
        pr, br = Problem(track, c, 0.0), Branch(track, 1)
        lo, hi = -12 * pr.b0, 12 * pr.b0
        poles = find_pole_sets([(pr, br, (lo, hi), 0)])[0]
        edges = G.zone_edges(pr, lo, hi, poles)
        heights = G._heights(pr, br, edges, poles[poles.imag > 0])
        sd = G._total_sides(pr, edges, heights, 1, poles)
        sides.append((sd, G.found_in_zones(edges, heights, poles, 1).sum()))
        jobs.append((pr, br, *sd["job"]))
    together = G.winding_many(jobs)
    for job, (phase, ok), (sd, found) in zip(jobs, together, sides):
        p1, ok1 = G._winding(*job)
        np.testing.assert_allclose(phase, p1, rtol=0, atol=1e-9)
        np.testing.assert_array_equal(ok, ok1)
        assert G._total_count(sd, phase, ok, None) == found
    pr, br, a, b, n0, near, tilt = jobs[1]
    fewer = list(jobs)
    fewer[1] = (pr, br, a, b, n0, near[1:], tilt)
    again = G.winding_many(fewer)
    assert G._total_count(sides[1][0], *again[1], None) == sides[1][1]
