"""Regressions of the reliability failures of long trains, sleeper passages and large jobs (issue 24, "Found").

Each test is named after the failure it guards against; the large-offset receptances (items 1 and 2) are in
``tests/receptance/test_large_offsets.py``.
"""

from __future__ import annotations

import numpy as np
import pytest

import fourail


def _viscous(f_ref: float, speed: float, wheels=None):
    case = fourail.load_case(None).with_tables(
        track={"damping": "viscous", "damping_reference_frequency": f_ref}, motion={"speed": speed})
    return case if wheels is None else case.with_tables(wheels=[{"position": a} for a in wheels])


def _second_difference(pb, name: str, row: int, x: float, guard: int) -> float:
    """max |second difference| of a history, ``guard`` samples either side of each passage left out, over its peak."""
    h = getattr(pb, name)[row]
    t = pb.time_s
    tau = pb.passage_times(x)
    near = np.min(np.abs(t[1:-1, None] - tau[None, :]), axis=1)
    keep = near > guard * (t[1] - t[0])
    return float(np.abs(np.diff(h, 2))[keep].max() / np.abs(h).max())


# -- 3: the pass-by rang at the sleeper passage ------------------------------------------------------------------

@pytest.fixture(scope="module")
def ringing_case():
    """The issue's case: one paper wheel, 80 m/s, viscous damping with f_ref = 100 Hz, points 0 and 0.3 m."""
    return fourail.compute_passby(_viscous(100.0, 80.0), [0.0, 0.3], [0])


def test_passby_velocity_does_not_alternate_sample_to_sample(ringing_case):
    """Away from the passage instants (2 samples either side) the second difference of the rail velocity stays
    below 3 % of its peak at the sleeper and at mid-span (measured 1.3e-2 and 4.5e-2 within 2 samples, 1.5e-2
    beyond 4; the records alternated by 0.01 m/s, 30 % of the peak, when the offsets were snapped to L/2^20 and
    the shear's relaxation went through the series), and the pad force below 1 % (measured 3.2e-3)."""
    pb = ringing_case
    assert _second_difference(pb, "rail_velocity", 0, 0.0, 2) < 0.03
    assert _second_difference(pb, "rail_velocity", 1, 0.3, 4) < 0.03
    assert _second_difference(pb, "pad_force", 0, 0.0, 2) < 0.01


def test_passby_velocity_has_no_offset_snapping_noise():
    """Finely sampled (2000 per bay), the rail velocity at mid-span is smooth away from the passages (40 samples
    either side): second difference below 1e-3 of its peak (measured 2.4e-4; 7e-3, alternating, when the offsets
    were snapped to L/2^20 = 0.6 um to share their fields, which put 3e-10 m of noise on the displacement)."""
    pb = fourail.compute_passby(_viscous(100.0, 80.0), [0.3], [], samples_per_bay=2000)
    assert _second_difference(pb, "rail_velocity", 0, 0.3, 40) < 1e-3


def test_passby_passage_values_are_the_histories_limits(ringing_case):
    """At each passage the exact values just before and after the wheel continue the samples: the rail velocity
    at mid-span is continuous through the viscous shear's relaxation, and equals the samples before the passage
    extrapolated to it (quadratic through 6 samples) within 0.5 % (measured 0.16 %)."""
    pb = ringing_case
    before, after = pb.passage_values["rail_velocity"][1]
    assert before == pytest.approx(after, abs=1e-6)
    t, v = pb.time_s, pb.rail_velocity[1]
    tau = pb.passage_times(0.3)[0]
    i = np.searchsorted(t, tau)
    left = np.polyval(np.polyfit(t[i - 7:i - 1] - tau, v[i - 7:i - 1], 2), 0.0)
    assert before == pytest.approx(left, rel=5e-3)


@pytest.mark.parametrize("speed", [40.0, 80.0])
@pytest.mark.parametrize("wheels", [None, (0.0, -2.5, -12.5, -15.0)], ids=["one", "locomotive"])
@pytest.mark.parametrize("damping", ["hysteretic", "viscous-1000"])
def test_passby_peaks_converge_in_orders_and_harmonics(speed, wheels, damping):
    """Peak pad force, ballast force and rail velocity (samples and passage instants) agree to 0.1 % between the
    default, 40 extra response orders and K = 100 (measured <= 4e-4 for the rail velocity, <= 1e-5 for the
    forces; 1.5 % with viscous f_ref = 100 Hz before)."""
    case = fourail.load_case(None).with_tables(motion={"speed": speed})
    if damping != "hysteretic":
        case = case.with_tables(track={"damping": "viscous", "damping_reference_frequency": 1000.0})
    if wheels is not None:
        case = case.with_tables(wheels=[{"position": a} for a in wheels])
    peaks = []
    for K, extra in ((None, 8), (None, 40), (100, 8)):
        c = case if K is None else case.with_tables(solver={"harmonics": K})
        pb = fourail.compute_passby(c, [0.3], [0], extra_orders=extra)
        peaks.append([pb.peak("pad_force"), pb.peak("ballast_force"), pb.peak("rail_velocity", 0, absolute=True)])
    peaks = np.array(peaks)
    spread = (peaks.max(axis=0) - peaks.min(axis=0)) / peaks.max(axis=0)
    assert spread.max() < 1e-3, spread


def test_causal_passby_peaks_converge_and_do_not_alternate():
    """The pass-by's default law (causal; histories from the fixed-frame spectra): one wheel at 80 m/s, peaks
    converged to 0.1 % between the default, 40 extra orders and K = 100 (measured <= 5.5e-4 for the rail
    velocity with the locomotive, 1e-5 for the forces), the pad force's second difference below 1 % of its peak
    and the rail velocity's at mid-span below 3 % away from the passages (measured 1.0e-3 and 2.8e-2; at the
    sleeper the largest, 3.9e-2, is the kink the wheel makes passing the next sleeper arriving 0.6 m away: a
    single sample, first order in the time step, not an alternation)."""
    case = fourail.load_case(None).with_tables(motion={"speed": 80.0})
    peaks = []
    for K, extra in ((None, 8), (None, 40), (100, 8)):
        c = case if K is None else case.with_tables(solver={"harmonics": K})
        pb = fourail.compute_passby(c, [0.3], [0], extra_orders=extra)
        assert pb.damping.startswith("causal")
        peaks.append([pb.peak("pad_force"), pb.peak("ballast_force"), pb.peak("rail_velocity", 0, absolute=True)])
        if K is None and extra == 8:
            assert _second_difference(pb, "rail_velocity", 0, 0.3, 4) < 0.03
            assert _second_difference(pb, "pad_force", 0, 0.0, 2) < 0.01
    peaks = np.array(peaks)
    spread = (peaks.max(axis=0) - peaks.min(axis=0)) / peaks.max(axis=0)
    assert spread.max() < 1e-3, spread


# -- 6: the completeness guard at every speed ----------------------------------------------------------------

@pytest.mark.parametrize("K", [100, 150])
def test_guard_does_not_miscount_near_axis_zeros_below_the_real_axis_with_constant_damping(K):
    """Constant damping, 80 m/s, guard on: the argument-principle count of a block with K >= 100 took a pair of
    zeros just below the real axis for a missing pole (their -2 pi of phase fell between two samples of the
    real-axis side) and sent the block to the quadrature (6 s, a fallback warning). The zeros below the axis
    are the images ``2 sigma beta0 - u`` of those above it and are now divided out there as well."""
    import warnings as _w

    with _w.catch_warnings():
        _w.simplefilter("error", fourail.errors.ReceptanceFallbackWarning)
        _w.simplefilter("ignore", fourail.errors.TruncationWarning)
        fourail.InteractionSolver(fourail.paper_track("constant"), fourail.paper_wheel(), 80.0, K,
                                  settings=fourail.SolverSettings(guard="always", method="residues")).solve()


@pytest.mark.parametrize("K, speed", [(100, 60.0), (100, 80.0), (150, 70.0)])
def test_guard_does_not_miscount_near_axis_zeros_below_the_real_axis_with_hysteretic_damping(K, speed):
    """Hysteretic damping, guard on: at K = 100 and 60 m/s zones |n| ~ 94-99 of branch + were counted 3 for 2
    poles (two zeros of the other half plane at Im u = -0.007 and -0.015 beta0, between two samples of the
    real-axis side, not images of any pole found) and the block went to the quadrature (9-14 s). The zone is
    now counted again with those zeros found and divided out: no fallback, the same forces as unguarded."""
    import warnings as _w

    forces = {}
    for guard in ("always", "never"):
        with _w.catch_warnings():
            _w.simplefilter("error", fourail.errors.ReceptanceFallbackWarning)
            _w.simplefilter("ignore", fourail.errors.TruncationWarning)
            res = fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), speed, K,
                                            settings=fourail.SolverSettings(guard=guard)).solve()
        forces[guard] = np.asarray(res.coefficients)
    assert np.max(np.abs(forces["always"] - forces["never"])) <= 1e-12 * np.max(np.abs(forces["never"]))


def test_guard_follows_the_tops_with_few_points():
    """Off the real axis the guard follows ``P exp(2 i h u L)``, nearly constant there: a constant-damping block at
    40 m/s, K = 50 takes 2 012 evaluations of ``P`` (4 572 before), the same count of poles."""
    import fourail.receptance._completeness as completeness
    import fourail.receptance._floquet as floquet

    calls = []
    original = floquet.Problem.P

    def counted(self, br, z):  # in a solve only the guard's contours evaluate P itself
        calls.append(np.size(z))
        return original(self, br, z)

    guard = completeness.complete_steps
    seen = []

    def wrapped(*args):
        out = yield from guard(*args)
        seen.append(out)
        return out

    import fourail.receptance._residues as residues
    residues.complete_steps = wrapped
    floquet.Problem.P = counted
    try:
        fourail.InteractionSolver(fourail.paper_track("constant"), fourail.paper_wheel(), 40.0, 50,
                                  settings=fourail.SolverSettings(guard="always")).solve()
    finally:
        residues.complete_steps = guard
        floquet.Problem.P = original
    assert len(seen) == 1 and seen[0][1]
    assert sum(calls) < 2500, sum(calls)


# -- 4: a hysteretic pass-by at low speed said nothing -----------------------------------------------------------

@pytest.fixture(scope="module")
def creeping():
    """One paper wheel at 1 m/s on a smooth rail, hysteretic (the solve's default) and viscous damping."""
    case = fourail.load_case(None).with_tables(motion={"speed": 1.0})
    return {kind: fourail.compute_passby(case.with_tables(track={"damping": kind}), [0.3], [0])
            for kind in ("hysteretic", "viscous")}


def test_hysteretic_passby_at_low_speed_says_how_far_it_is_from_the_static_track(creeping):
    """At 1 m/s the hysteretic law's odd tail lifts the rail by 0.23 mm (33 % of the peak) and puts the ballast in
    tension (-4.2 kN) with a peak 1.09 x the static one: the summary and the files say so in numbers; the viscous
    (causal) track is within 0.1 % of the static influence line and gets no such note."""
    hyst, visc = creeping["hysteretic"], creeping["viscous"]
    notes = " ".join(hyst.notes)
    assert "distorts the quasi-static pass" in notes and "the rail lifts by" in notes
    assert "note: at 1 m/s the hysteretic law distorts" in hyst.text()
    assert visc.peak("ballast_force") == pytest.approx(visc.static_ballast_force[0], rel=1e-3)
    assert not any("distorts" in n or "lifts" in n for n in visc.notes)


def test_viscous_acceleration_peak_leaves_out_the_shear_relaxation(creeping):
    """With viscous damping the rail's shear relaxes within eta_R/omega_ref = 1.6 us after a passage, an
    acceleration of c P omega_ref/(eta_R kappa G A) = 250 m/s^2 at 1 m/s, far below the contact patch: the
    acceleration record holds it band-limited, so its peak is that of the pass (0.18 m/s^2; 252 when the
    passage sample took the relaxation's value)."""
    visc = creeping["viscous"]
    assert visc.peak("rail_acceleration", 0, absolute=True) < 1.0
