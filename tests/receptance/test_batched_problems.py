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


def test_grouped_adaptive_quadrature_is_each_group_alone():
    """`adaptive_gauss_kronrod` with groups: each group's panels accepted, refined, budgeted and flagged as in a
    run of that group alone (a smooth group converges beside a steep one that stops at its budget), whatever
    the other groups' tolerances."""
    from fourail.receptance._gauss_kronrod import adaptive_gauss_kronrod

    eps = np.array([1.0, 1e-3, 1e-9])  # Lorentzian widths: smooth, steep, too steep for 60 panels

    def run(groups, scale):
        lo = np.concatenate([np.linspace(-1.0, 0.75, 8) for _ in groups])
        hi = lo + 0.25
        g = np.repeat(np.arange(len(groups)), 8)

        def evaluate(x, tags):
            (gg,) = tags
            f = 1.0 / (x * x + eps[np.asarray(groups)[gg]])
            return (f,), f[:, None]

        return adaptive_gauss_kronrod(lo, hi, (g,), evaluate, lambda half: 1e-9 * half, max_panels=60,
                                      groups=g, group_scale=np.asarray(scale))

    both = run([0, 1, 2], [1.0, 10.0, 1.0])
    assert list(both.group_converged) == [True, True, False] and not both.converged
    for k, sc in zip(range(3), (1.0, 10.0, 1.0)):
        alone = run([k], [sc])
        mine = both.tags[0] == k
        np.testing.assert_array_equal(both.nodes[mine], alone.nodes)
        np.testing.assert_array_equal(both.weights[mine], alone.weights)
        assert both.group_panels[k] == alone.panels and both.group_converged[k] == alone.converged
        assert both.group_error[k] == pytest.approx(alone.error, rel=1e-12)
    assert 0.0 < both.group_error[0] <= 1e-9 * 2.0 and both.group_panels[2] >= 60 - 16


@pytest.mark.parametrize("law", ["hysteretic", "causal"])
def test_real_axis_parts_of_several_problems_in_one_loop_equal_each_alone(law):
    """`real_parts` of problems at several speeds and pad stiffnesses, tolerances and blocks in one adaptive loop:
    each problem's nodes and weights those of its own quadrature, its integrand values to rounding."""
    from fourail.receptance._contour import real_parts

    index = np.arange(-10, 11)
    problems = []
    for k, (track, c) in enumerate(zip(*_tracks(law, "speed"))):
        b0 = track.beta0
        problems.append((track, c, index, (1e-8, 1e-10)[k % 2], [(0.0, -0.35 * b0, 0.3 * b0)]))
    for track, c in zip(*_tracks(law, "pad")):
        b0 = track.beta0
        problems.append((track, c, index, 1e-9, [(0.25, -0.1 * b0, 0.6 * b0), (0.5, 0.2 * b0, 0.8 * b0)]))
    together = real_parts(problems)
    for prob, got in zip(problems, together):
        (alone,) = real_parts([prob])
        assert len(got) == len(alone) == len(prob[4])
        for a, b in zip(alone, got):
            np.testing.assert_array_equal(a[0], b[0])  # nodes
            np.testing.assert_array_equal(a[2], b[2])  # weights
            for va, vb in zip((a[3], a[4], *a[5]), (b[3], b[4], *b[5])):
                np.testing.assert_allclose(vb, va, rtol=1e-14, atol=1e-14 * np.max(np.abs(va)))


@pytest.mark.parametrize("law", LAWS)
def test_seeds_of_several_problems_from_one_evaluation_equal_each_ones_own(law):
    """The quadratic's roots of several problems' seed points in one evaluation (`_stacked_seeds`): each request's
    seeds, and the guard's zone heights its problem records, as its own `Problem.seeds`."""
    from fourail.receptance._pole_search import Stacked, _stacked_seeds

    reqs = []
    for key in ("speed", "pad"):
        for track, c in zip(*_tracks(law, key)):
            pr = Problem(track, c, 0.25)
            for sign, half in (((1, 1), (-1, 0)) if law == "hysteretic" else ((0, -1), (0, 0))):
                reqs.append((pr, Branch(track, sign), (-15 * pr.b0, 12 * pr.b0), half))
    reqs.append((reqs[0][0], reqs[0][1], (3.0, 3.0), 0))  # an empty range: no seeds
    mine = [Problem(r[0].track, r[0].c, r[0].sigma) for r in reqs]
    with np.errstate(all="ignore"):  # as in `find_pole_sets`
        got = _stacked_seeds(reqs, Stacked([r[0] for r in reqs], [r[1] for r in reqs]))
    assert got[-1] is None
    for (pr, br, rng, half), own, seeds in zip(reqs[:-1], mine, got[:-1]):
        b0 = pr.b0
        zones = np.arange(np.floor(rng[0] / b0) - 1, np.ceil(rng[1] / b0) + 2)
        with np.errstate(all="ignore"):
            alone = own.seeds(br, zones, half)
        assert seeds.size == alone.size > 0
        np.testing.assert_allclose(seeds, alone, rtol=1e-13, atol=1e-13 * b0)
        key = float(br.sign)
        assert own.zone_heights[key].keys() <= pr.zone_heights[key].keys()
        np.testing.assert_allclose([pr.zone_heights[key][z] for z in own.zone_heights[key]],
                                   list(own.zone_heights[key].values()), rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("law", LAWS)
def test_residues_and_free_rail_columns_of_several_problems_together_equal_each_alone(law):
    """`node_values`: the residues and Newton steps at the poles, the free-rail columns and the legs' ``w`` of
    several problems (speeds and pad stiffnesses) in one evaluation each, as each problem's own (`residues`,
    `free_rail_columns`, `_w`) to rounding."""
    from fourail.receptance._residue_sums import _w, free_rail_columns, node_values, residues

    index = np.arange(-8, 9)
    jobs = []
    for key in ("speed", "pad"):
        for track, c in zip(*_tracks(law, key)):
            pr = Problem(track, c, 0.25)
            br = Branch(track, 1 if law == "hysteretic" else 0)
            up = find_pole_sets([(pr, br, (-10 * pr.b0, 10 * pr.b0), 0)])[0]
            leg = pr.sigma * pr.b0 - 0.3 * pr.b0 + 1j * np.geomspace(0.01, 50.0, 12)
            jobs += [("residues", pr, br, up), ("columns", pr, br, up, index, False),
                     ("columns", pr, br, leg, index, True)]
    got = node_values(jobs)
    for job, answer in zip(jobs, got):
        with np.errstate(all="ignore"):
            if job[0] == "residues":
                own = residues(job[1], job[2], job[3], steps=True)
                # the causal arms of several problems are summed over the union of their relaxation frequencies
                # (other roundings), which the residues near a sleeper resonance (|Res| ~ 4e10) amplify to 6e-13
                np.testing.assert_allclose(answer[0], own[0], rtol=1e-11 if law == "causal" else 1e-13)
                np.testing.assert_allclose(answer[1], own[1], rtol=0, atol=1e-14)  # rounding noise; vs POLE_STEP_RTOL
            else:
                np.testing.assert_allclose(answer[0], free_rail_columns(*job[1:5]), rtol=1e-13)
                if job[5]:
                    np.testing.assert_allclose(answer[1], _w(*job[1:4]), rtol=1e-13)
                else:
                    assert answer[1] is None
