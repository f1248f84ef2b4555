"""The completeness guard of the fast (residue) receptances, against the quadrature.

Issue 12, Found 1: at creeping speeds with constant or viscous damping the
residue method lost the Floquet poles of the central zone (their Newton
iterations stopped at the rounding noise of P) and returned r_0(0) 64 % off
(constant) or 3.3e-13 instead of 9.55e-9 m/N (viscous), with no warning;
`ResidueInfo.closure_difference` missed it. Now the poles are kept, and the
guard (argument-principle count per group of zones, `_completeness`) checks
that none is missing: it repairs, or falls back to the quadrature with a
`ReceptanceFallbackWarning`.

The remaining differences at creeping speeds and high frequencies (1e-8 to
5e-6 of max|r| with every pole count right) were the quadrature's: its
free-rail tail froze the rail's hysteretic loss at the cut-off, but at
creeping speeds the tail holds ``beta = Omega/c`` where ``omega = Omega -
beta c`` changes sign; with viscous damping the 48-node tail rule missed the
loss term overtaking the stiffness; and the reference kept too few segments
at high frequencies (see ``docs/theory.md``, Section 7).
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import pytest

import fourail
from fourail.errors import ReceptanceFallbackWarning
from fourail.receptance import _completeness as completeness
from fourail.receptance import _pole_search as pole_search
from fourail.receptance._floquet import Branch, Problem
from fourail.receptance.moving import moving_receptance
from fourail.settings import GUARD_SPEED, SolverSettings

ORDERS = range(-3, 4)


def _reference(track, speed, omega, rtol=1e-12):
    # the quadrature's coupled remainder beyond its segments falls like E^-3 and grows with the
    # frequency (|r| falls), at any speed: 1800 Hz, 1.4e-7 of max|r| with the default 24 segments,
    # 2.6e-9 with 100, 5e-11 with 400; its tolerance is relative to the static scale, so at high
    # frequencies rtol = 1e-10 leaves up to 4e-9 of max|r| (1690 Hz), 1e-12 leaves 1e-10, at no extra cost
    # (at ordinary speeds rtol = 1e-12 is slow: there 1e-10 leaves 4e-10 of max|r|, 40 m/s, 300 Hz)
    return moving_receptance(track, speed, omega, ORDERS,
                             settings=SolverSettings(method="quadrature", rtol=rtol, extra_segments=800))


@pytest.mark.parametrize("kind", ["viscous", "constant"])
def test_creeping_speed_receptances_are_not_silently_wrong(kind):
    """The reproduction of the issue: 0.1 m/s, r_m(0) against the quadrature."""
    track = fourail.paper_track().with_damping(kind, *((100.0,) if kind == "viscous" else ()))
    res = moving_receptance(track, 0.1, [0.0], ORDERS)
    ref = _reference(track, 0.1, [0.0])
    assert abs(ref[0, 3]) == pytest.approx(9.549e-9 if kind == "viscous" else 7.559e-9, rel=1e-3)
    assert np.max(np.abs(res - ref)) < 1e-8 * np.max(np.abs(ref))


def test_guard_finds_the_poles_newton_lost():
    """The central zone's poles lost (as the old stopping rule dropped noise-limited roots at 0.1 m/s): the guard
    sees the missing zone and repairs it."""
    track = fourail.paper_track().with_damping("viscous", 100.0)
    b0 = track.beta0
    pr, br = Problem(track, 0.1, 0.0), Branch(track, 0)
    found = pole_search.find_pole_sets([(pr, br, (-20 * b0, 20 * b0), 0)])[0]
    central = np.abs(found.real) < 0.5 * b0
    assert central.sum() == 4
    found = found[~central]
    poles, complete, added = completeness.complete_poles(pr, br, -20 * b0, 20 * b0, found, [1, -1], True)
    assert added >= 1 or not complete
    # the argument principle counts them independently of the seeds
    edges = completeness.zone_edges(pr, -0.5 * b0, 0.5 * b0)
    assert completeness.count_in_zones(pr, br, edges, np.full(edges.size - 1, b0), 1).sum() == 2


def test_guard_falls_back_to_the_quadrature_with_a_warning(monkeypatch):
    """A pole set the guard cannot complete gives the quadrature's block and a ReceptanceFallbackWarning."""
    track = fourail.paper_track(damping="constant")
    monkeypatch.setattr(completeness, "repair", lambda pr, br, edges, heights, zones, h, poles, *more: poles)
    real_find = pole_search.find_pole_sets

    def lose_one(requests):  # drop the first pole of every request
        return [p[1:] for p in real_find(requests)]

    import fourail.receptance._residues as residues

    monkeypatch.setattr(residues, "find_pole_sets", lose_one)
    with pytest.warns(ReceptanceFallbackWarning, match="completeness guard"):
        # 40 m/s: above the automatic guard's speed
        got = moving_receptance(track, 40.0, [2 * math.pi * 300.0], ORDERS, settings=SolverSettings(guard="always"))
    ref = _reference(track, 40.0, [2 * math.pi * 300.0], 1e-10)  # 24 segments: 3e-8 of max|r| off
    assert np.max(np.abs(got - ref)) < 1e-8 * np.max(np.abs(ref))


def test_guard_setting_runs_below_its_speed_or_when_asked():
    """always (default): on every block; auto: below GUARD_SPEED only; never: none; anything else is an input error."""
    from fourail import InputError

    assert SolverSettings().guard == "always" and SolverSettings().guard_on(80.0)
    auto = SolverSettings(guard="auto")
    assert auto.guard_on(0.1) and not auto.guard_on(40.0) and not auto.guard_on(GUARD_SPEED)
    assert SolverSettings(guard="always").guard_on(40.0)
    assert not SolverSettings(guard="never").guard_on(0.1)
    with pytest.raises(InputError, match="solver.guard must be one of 'auto', 'always', 'never'"):
        SolverSettings(guard="sometimes")


def _random_support(rng, ballast_eta_max: float):
    """The paper track with its pad, ballast and sleeper mass drawn at random (in that order)."""
    base = fourail.paper_track()
    sup = base.support
    pad = dataclasses.replace(sup.pad, stiffness=sup.pad.stiffness * 10 ** rng.uniform(-0.7, 0.7),
                              loss_factor=rng.uniform(0.05, 0.4))
    ballast = dataclasses.replace(sup.ballast, stiffness=sup.ballast.stiffness * 10 ** rng.uniform(-0.7, 0.7),
                                  loss_factor=rng.uniform(0.2, ballast_eta_max))
    mass = sup.sleeper_mass * 10 ** rng.uniform(-0.4, 0.4)
    return dataclasses.replace(base, support=dataclasses.replace(sup, pad=pad, ballast=ballast, sleeper_mass=mass))


def _random_track(rng):
    kind = rng.choice(["hysteretic", "constant", "viscous"])
    track = _random_support(rng, 1.5)
    args = (float(rng.uniform(20.0, 500.0)),) if kind == "viscous" else ()
    return track.with_damping(str(kind), *args), str(kind)


def _creeping_case(track, rng) -> dict:
    """A creeping speed (0.05-1 m/s) and a frequency drawn at random: the residues against the quadrature."""
    speed = float(10 ** rng.uniform(math.log10(0.05), 0.0))
    f = float(rng.choice([0.0, rng.uniform(0.0, 2000.0)]))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = moving_receptance(track, speed, [2 * math.pi * f], ORDERS)
    fired = any(issubclass(w.category, ReceptanceFallbackWarning) for w in caught)
    ref = _reference(track, speed, [2 * math.pi * f])
    err = float(np.max(np.abs(res - ref)) / np.max(np.abs(ref)))
    return {"speed": speed, "f": f, "error": err, "fired": fired}


def _check_random_case(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    track, kind = _random_track(rng)
    return {"seed": seed, "kind": kind, **_creeping_case(track, rng)}


@pytest.mark.parametrize("seed", [3, 11, 12, 1013])
def test_random_track_and_creeping_speed_residues_agree_or_guard_fires(seed):
    """Seed 1013 (hysteretic, 0.24 m/s, 1140 Hz): the quadrature's free-rail tail missed the flip of the
    rail's loss term at beta = Omega/c and made the quadrature 7e-7 of max|r| off, not the residues."""
    r = _check_random_case(seed)
    assert r["error"] < 1e-8 or r["fired"], r


def test_a_pole_beside_a_sleeper_resonance_does_not_overflow_its_residue():
    """Seed 1357 (constant damping, 0.25 m/s, Omega = 0): one Floquet pole sits next to the pole of kappa at
    the heavily damped sleeper resonance, |Im u| L = 345; (N/L) dd overflowed before the division by dP and
    the whole block came back NaN, with no warning. Now finite and equal to the quadrature."""
    r = _check_random_case(1357)
    assert r["kind"] == "constant" and r["f"] == 0.0 and not r["fired"]
    assert r["error"] < 1e-10, r


def test_a_block_that_is_not_finite_falls_back_to_the_quadrature(monkeypatch):
    """Should a pole term still overflow, the block is the quadrature's, with a ReceptanceFallbackWarning."""
    import fourail.receptance._residue_sums as residues  # where the blocks' driver evaluates them

    real_residues = residues.residues

    def one_nan(pr, br, up, **kw):
        out = real_residues(pr, br, up, **kw)
        res = out[0] if kw.get("steps") else out
        res[0] = complex("nan")
        return out

    monkeypatch.setattr(residues, "residues", one_nan)
    track = fourail.paper_track(damping="constant")
    with pytest.warns(ReceptanceFallbackWarning, match="completeness guard"):
        got = moving_receptance(track, 40.0, [2 * math.pi * 300.0], ORDERS)
    ref = _reference(track, 40.0, [2 * math.pi * 300.0], 1e-10)  # 24 segments: 3e-8 of max|r| off
    assert np.all(np.isfinite(got))
    assert np.max(np.abs(got - ref)) < 1e-8 * np.max(np.abs(ref))


@pytest.mark.slow
def test_500_random_tracks_speeds_and_dampings():
    out = [_check_random_case(seed) for seed in range(1000, 1500)]
    bad = [r for r in out if not (r["error"] < 1e-8 or r["fired"])]
    kinds = {k: sum(r["kind"] == k for r in out) for k in ("hysteretic", "constant", "viscous")}
    assert not bad, (bad[:5], len(bad), kinds)
    assert min(kinds.values()) > 100


def test_a_receptance_fallback_is_listed_in_the_sweep_warnings(monkeypatch):
    """A block the guard sends to the quadrature appears in HarmonicSweep.warnings() (and its JSON)."""
    from fourail.solver import sweep_frequencies

    monkeypatch.setattr(completeness, "repair", lambda pr, br, edges, heights, zones, h, poles, *more: poles)
    real_find = pole_search.find_pole_sets
    import fourail.receptance._residues as residues

    monkeypatch.setattr(residues, "find_pole_sets", lambda requests: [p[1:] for p in real_find(requests)])
    with pytest.warns(ReceptanceFallbackWarning):
        sw = sweep_frequencies(fourail.paper_track(damping="constant"), fourail.paper_wheel(), 40.0, [500.0],
                            harmonics=20, settings=SolverSettings(guard="always"))
    assert any(w.category is ReceptanceFallbackWarning for w in sw.warnings())
    assert any(d["category"] == "ReceptanceFallbackWarning" for d in sw.to_dict()["warnings"])


def _random_causal_case(seed: int) -> dict:
    """A random causal track (ballast loss factor the law holds, <= 1.2) at a creeping speed, as `_check_random_case`."""
    rng = np.random.default_rng(seed)
    return {"seed": seed, **_creeping_case(_random_support(rng, 1.2).with_damping("causal"), rng)}


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_random_causal_track_at_a_creeping_speed_agrees_or_guard_fires(seed):
    """The causal law by the residue method (the legs leaning beside the Maxwell arms' poles, which at creeping
    speeds lie thousands of rad/m below the axis) against the quadrature."""
    r = _random_causal_case(seed)
    assert r["error"] < 1e-8 or r["fired"], r


@pytest.mark.slow
def test_100_random_causal_tracks_at_creeping_speeds():
    out = [_random_causal_case(seed) for seed in range(2000, 2100)]
    bad = [r for r in out if not (r["error"] < 1e-8 or r["fired"])]
    assert not bad, (bad[:5], len(bad))
