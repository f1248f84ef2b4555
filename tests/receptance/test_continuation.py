"""Pole continuation: blocks and poles carried along chains of neighbouring problems agree with isolated ones.

Every chain starts from a seeded search; each later point starts Newton's
method from the poles of the point before (`PoleSet`), is checked by the
completeness guard and ends with the poles and the block an isolated
(seeded) evaluation gives.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.errors import InputError
from fourail.receptance import _residues as residues
from fourail.receptance.moving import PoleSet, continuation_active, residue_blocks
from fourail.solver.sweep import sweep_speeds

ROWS = np.arange(-3, 4)


def _guarded_poles(ps: PoleSet) -> dict:
    """Per block and request (guarded ones: those whose poles enter the residue sums), the sorted poles."""
    return {(key, j): np.sort_complex(c.poles) for key, entries in ps.blocks.items() for j, c in enumerate(entries)
            if c.half == 0 or c.half == entries[0].half}


def _same_poles(a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    if a.size != b.size:
        return False
    return bool(np.all(np.min(np.abs(a[:, None] - b[None, :]), axis=1) < tol))


def _run_chain(points, sigmas, offsets):
    """Continued and isolated blocks along `points` ((track, speed)); the last point's pole sets."""
    carried, worst = None, 0.0
    for track, speed in points:
        iso_set, con_set = PoleSet(), PoleSet()
        iso = residue_blocks(track, speed, sigmas, ROWS, offsets=offsets, found=iso_set)
        con = residue_blocks(track, speed, sigmas, ROWS, offsets=offsets, poles=carried, found=con_set)
        for a, b in zip(iso, con):
            worst = max(worst, float(np.max(np.abs(a - b)) / np.max(np.abs(a))))
        carried = con_set
    return worst, iso_set, con_set, track


def _assert_same_last_poles(iso_set, con_set, track):
    pi, pc = _guarded_poles(iso_set), _guarded_poles(con_set)
    assert pi.keys() == pc.keys()
    for k in pi:
        assert _same_poles(pi[k], pc[k], 1e-6 * track.beta0), (k, pi[k].size, pc[k].size)


def test_speed_chain_from_half_a_metre_per_second_ends_with_the_isolated_poles():
    """0.5 to 80 m/s (creeping speeds, where the zones are narrow and the guard runs anyway), both closures."""
    track = fourail.paper_track()
    speeds = np.geomspace(0.5, 80.0, 12)
    worst, iso_set, con_set, _ = _run_chain([(track, float(c)) for c in speeds], [0.3], (0.0, -1.1))
    assert worst < 1e-9
    _assert_same_last_poles(iso_set, con_set, track)


def test_chain_across_the_sleeper_resonance_with_a_heavily_damped_ballast():
    """Sleeper mass x0.25 to x4 (the resonance sweeps the zones near omega = 0), ballast loss factor 1.5."""
    base = fourail.paper_track()
    sup = base.support
    ballast = dataclasses.replace(sup.ballast, loss_factor=1.5)
    points = [(dataclasses.replace(base, support=dataclasses.replace(sup, ballast=ballast,
                                                                    sleeper_mass=sup.sleeper_mass * f)), 30.0)
              for f in np.geomspace(0.25, 4.0, 9)]
    worst, iso_set, con_set, track = _run_chain(points, [0.0, 0.45], (0.0,))
    assert worst < 1e-9
    _assert_same_last_poles(iso_set, con_set, track)


def _random_track(rng):
    """As the random tracks of the residue tests: pad, ballast, sleeper mass, spacing and damping varied."""
    base = fourail.paper_track()
    sup = base.support
    kind = str(rng.choice(["hysteretic", "constant", "viscous"]))
    pad = dataclasses.replace(sup.pad, stiffness=sup.pad.stiffness * 10 ** rng.uniform(-0.7, 0.7),
                              loss_factor=rng.uniform(0.05, 0.4))
    ballast = dataclasses.replace(sup.ballast, stiffness=sup.ballast.stiffness * 10 ** rng.uniform(-0.7, 0.7),
                                  loss_factor=rng.uniform(0.2, 1.5))
    track = dataclasses.replace(base, support=dataclasses.replace(
        sup, pad=pad, ballast=ballast, sleeper_mass=sup.sleeper_mass * 10 ** rng.uniform(-0.4, 0.4)),
        sleeper_spacing=float(rng.uniform(0.5, 0.75)))
    return track.with_damping(kind, *((float(rng.uniform(20.0, 500.0)),) if kind == "viscous" else ()))


@pytest.mark.parametrize("seed", [4, 9])
def test_speed_chains_on_random_tracks_end_with_the_isolated_poles(seed):
    rng = np.random.default_rng(seed)
    track = _random_track(rng)
    top = min(120.0, 0.8 * fourail.receptance.continuous.critical_speed(track))
    speeds = np.linspace(0.25 * top, top, 6)
    worst, iso_set, con_set, _ = _run_chain([(track, float(c)) for c in speeds], [0.0, 0.3], (0.0, 1.3, -2.2))
    assert worst < 1e-9, track
    _assert_same_last_poles(iso_set, con_set, track)


def test_a_lost_pole_is_caught_and_recovered(monkeypatch):
    """One pole deleted from the carried set and one from the continued search: the guard restores both."""
    track = fourail.paper_track()
    start = PoleSet()
    residue_blocks(track, 40.0, [0.3], ROWS, found=start)
    entries = start.blocks[0.3]
    first = entries[0]
    # delete one pole from the carried set (the first request: the upper poles of F+)
    entries = (dataclasses.replace(first, poles=first.poles[1:], previous=first.previous[1:]), *entries[1:])
    start.blocks[0.3] = entries
    real = residues.continue_pole_sets

    def lose_one(requests, carried):  # and the continued search loses a pole of zone -5 (rows -3..3: used)
        sets, origins = real(requests, carried)
        k = int(np.argmin(np.abs(sets[0].real + 5.0 * track.beta0)))
        return [np.delete(sets[0], k), *sets[1:]], [np.delete(origins[0], k), *origins[1:]]

    monkeypatch.setattr(residues, "continue_pole_sets", lose_one)
    iso = residue_blocks(track, 41.0, [0.3], ROWS)[0]
    got = residue_blocks(track, 41.0, [0.3], ROWS, poles=start)[0]
    assert start.stats["repaired"] + start.stats["reseeded"] >= 1
    assert np.max(np.abs(got - iso)) < 1e-9 * np.max(np.abs(iso))
    # without the guard the loss would have gone through: the check is what recovers it
    monkeypatch.setattr(residues, "complete_poles", lambda pr, br, lo, hi, poles, needed, force=False:
                        (poles, True, 0))
    blind = residue_blocks(track, 41.0, [0.3], ROWS, poles=start)[0]
    assert np.max(np.abs(blind - iso)) > 1e-6 * np.max(np.abs(iso))


def test_sweep_over_speeds_with_and_without_continuation_agree():
    track, wheel = fourail.paper_track(), fourail.paper_wheel()
    freqs = [120.0, 450.0, 900.0]
    kw = dict(max_bays=2, harmonics=30)
    a = sweep_speeds(track, wheel, [38.0, 40.0, 42.0], freqs, continuation=True, **kw)
    b = sweep_speeds(track, wheel, [38.0, 40.0, 42.0], freqs, continuation=False, **kw)
    for x, y in zip(a, b):
        assert np.max(np.abs(x.force - y.force)) < 1e-8 * np.max(np.abs(y.force))


def test_continuation_policy_and_bad_input(monkeypatch):
    monkeypatch.delenv("FOURAIL_POLE_CONTINUATION", raising=False)
    assert not continuation_active()
    monkeypatch.setenv("FOURAIL_POLE_CONTINUATION", "always")
    assert continuation_active()
    monkeypatch.setenv("FOURAIL_POLE_CONTINUATION", "often")
    with pytest.raises(InputError, match="FOURAIL_POLE_CONTINUATION"):
        continuation_active()
    with pytest.raises(InputError, match="poles must be a PoleSet"):
        fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), 40.0, 5, poles=[1.0])


@pytest.mark.parametrize("seed", range(6))
def test_the_guard_catches_a_deleted_pole_on_random_tracks(seed, monkeypatch):
    """Any one pole removed from a complete set: the count sees it (repair off), and the repair restores it."""
    import math

    from fourail.receptance import _completeness as completeness
    from fourail.receptance._floquet import Branch, Problem
    from fourail.receptance._pole_search import find_pole_sets

    rng = np.random.default_rng(seed)
    track = _random_track(rng)
    speed = min(10 ** rng.uniform(math.log10(5.0), math.log10(120.0)),
                0.9 * fourail.receptance.continuous.critical_speed(track))
    pr = Problem(track, speed, float(rng.uniform()))
    br = Branch(track, 1 if track.damping.kind == "hysteretic" else 0)
    lo, hi, h = -30.5 * track.beta0, 0.0, int(rng.choice([1, -1]))
    poles = find_pole_sets([(pr, br, (lo, hi), h)])[0]
    lost = np.delete(poles, int(rng.integers(poles.size)))
    with monkeypatch.context() as m:
        m.setattr(completeness, "repair", lambda pr, br, edges, heights, zones, h, poles, *more: poles)
        assert not completeness.complete_poles(pr, br, lo, hi, lost, [h], True)[1]
    got, ok, added = completeness.complete_poles(pr, br, lo, hi, lost, [h], True)
    assert ok and added >= 1
    assert _same_poles(np.sort_complex(got[np.sign(got.imag) == h]), np.sort_complex(poles), 1e-6 * track.beta0)
