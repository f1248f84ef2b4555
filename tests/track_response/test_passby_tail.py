"""The far field of hysteretic damping beyond the pass-by window: the series itself there, its 1/d limit, and
histories without steps where a wheel enters or leaves the window."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fourail
from fourail.track_response._tail import far_field
from fourail.track_response.fixed_points import fixed_point_displacement, passby

L, C = 0.6, 40.0
pytestmark = pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")  # K kept small: the model, not K, is checked


@pytest.fixture(scope="module")
def one_wheel():
    tr = fourail.paper_track()  # hysteretic
    return tr, fourail.InteractionSolver(tr, fourail.paper_wheel(), speed=C, harmonics=6).solve()


def test_far_field_is_the_series_beyond_the_window(one_wheel):
    """At 30-60 bays the closed-form tail equals the Fourier-series field (evaluated with a 100-bay window)
    to 1e-3 of the tail (measured 2e-4), on both sides of the wheel, at mid-span and over a sleeper."""
    tr, res = one_wheel
    d = np.concatenate([np.linspace(-60, -30.5, 12), np.linspace(30.5, 60, 12)]) * L
    for x in (0.3, 0.0):
        t = (x - res.positions[0] - d) / C
        series = fixed_point_displacement(tr, res, [x], t, margin_bays=100)[0]
        tail = far_field(tr, res, np.array([x]), d[None, None, :], 30 * L)[0, 0]
        assert np.all(np.sign(series) == -np.sign(d))  # upward ahead of the wheel, downward behind
        np.testing.assert_allclose(tail, series, rtol=1e-3)


def test_far_field_tends_to_the_static_jump_over_d(one_wheel):
    """d w(d) -> (W/pi) Im(L/k_s(0+)) as |d| -> infinity (int alpha(x, x'; 0+) dx' = L/k_s for a uniform
    load): within 1e-3 at 2000 bays."""
    tr, res = one_wheel
    ks = complex(tr.support_stiffness(np.array([1e-6]))[0])
    limit = res.wheels[0].static_load / math.pi * (L / ks).imag
    d = np.array([-2000.0, 2000.0]) * L
    w = far_field(tr, res, np.array([0.3]), d[None, None, :], 30 * L)[0, 0]
    np.testing.assert_allclose(d * w, limit, rtol=1e-3)
    viscous = fourail.paper_track("viscous")
    assert not far_field(viscous, res, np.array([0.3]), d[None, None, :], 30 * L).any()


def _crossing_steps(t, w, x, positions, margin_bays: float) -> list[float]:
    """Step at each instant a wheel crosses |d| = margin: the difference across it less its neighbours' mean."""
    steps = []
    for a in positions:
        for side in (1, -1):
            k = int(np.searchsorted(t, (x - a - side * margin_bays * L) / C)) - 1
            if 2 <= k < w.size - 3:
                dw = np.diff(w[k - 2:k + 4])
                steps.append(abs(dw[2] - 0.5 * (dw[1] + dw[3])) / w.max())
    return steps


@pytest.fixture(scope="module")
def two_wheels():
    tr = fourail.paper_track()
    wheels = [fourail.paper_wheel(position=0.0), fourail.paper_wheel(position=-2.5)]
    return tr, fourail.InteractionSolver(tr, wheels, speed=C, harmonics=4).solve()


def test_history_is_continuous_where_wheels_cross_the_window(two_wheels):
    """Two wheels, the series cut at 30 bays: no step where a wheel enters or leaves the window (< 1e-4 of the
    peak, measured 2.4e-6; 1.5e-2 when the far field was left out), and the quiet tails vary smoothly
    (largest sample-to-sample change where no wheel is within 10 bays below 1e-3 of the peak: measured
    5.8e-4, the slope of the tail at 16 samples per bay, against 1.5e-2 without the far field)."""
    tr, res = two_wheels
    a = res.positions
    t = (0.3 - 30 * L - a.max()) / C + L / (16 * C) * np.arange(16 * 63 + 1)
    w = fixed_point_displacement(tr, res, [0.3], t, margin_bays=30)[0]
    steps = _crossing_steps(t, w, 0.3, a, 30.0)
    assert len(steps) == 2 and max(steps) < 1e-4, steps  # rear wheel entering, front wheel leaving
    far = np.all(np.abs(a[:, None] + C * t[None, :] - 0.3) > 10 * L, axis=0)
    assert np.abs(np.diff(w))[far[1:]].max() < 1e-3 * w.max(), np.abs(np.diff(w))[far[1:]].max() / w.max()


def test_a_short_record_shows_what_a_long_one_shows(two_wheels):
    """A pass-by record has every wheel from the series at every sample, so a 10-bay record is the 30-bay one
    at its instants (1e-9 of the peak): no wheel enters or leaves a window (the 10-bay record had steps of
    7e-4 and 1.5e-3 of the peak where a wheel crossed it, with only the 1/d tail beyond)."""
    tr, res = two_wheels
    short, long = (passby(tr, res, [0.3], [], samples_per_bay=16, margin_bays=m) for m in (10, 30))
    shift = 20 * 16
    np.testing.assert_allclose(short.time_s, long.time_s[shift:shift + short.time_s.size], rtol=0, atol=1e-12)
    np.testing.assert_allclose(short.rail_displacement[0], long.rail_displacement[0][shift:shift + short.time_s.size],
                               rtol=0, atol=1e-9 * long.rail_displacement[0].max())


def test_the_record_ends_do_not_spike_the_velocity(two_wheels):
    """With hysteretic damping a record begins and ends inside the 1/d tails (w there 2.8 % of the peak); the
    derivatives are taken on the record extended by the support's memory, so its ends are not abrupt steps:
    the velocity in the first and last bay stays below 5 % of its peak (measured 0.5 %; 40 % when the FFT
    derivative met the bare record's ends, 5 times the peak for the gallery's locomotive at K = 30)."""
    tr, res = two_wheels
    p = passby(tr, res, [0.3], [], samples_per_bay=16)
    v = np.abs(p.rail_velocity[0])
    assert abs(p.rail_displacement[0][0]) > 5e-3 * p.rail_displacement[0].max()  # the record starts in the tail
    assert max(v[:16].max(), v[-16:].max()) < 0.05 * v[32:-32].max()
