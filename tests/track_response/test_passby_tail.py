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


def _crossing_steps(p, margin_bays: float) -> list[float]:
    """Step at each instant a wheel crosses |d| = margin: the difference across it less its neighbours' mean."""
    steps = []
    for i, x in enumerate(p.rail_x_m):
        w = p.rail_displacement[i]
        for a in p.wheel_positions_m:
            for side in (1, -1):
                k = int(np.searchsorted(p.time_s, (x - a - side * margin_bays * L) / C)) - 1
                if 2 <= k < w.size - 3:
                    dw = np.diff(w[k - 2:k + 4])
                    steps.append(abs(dw[2] - 0.5 * (dw[1] + dw[3])) / w.max())
    return steps


def test_history_is_continuous_where_wheels_cross_the_window():
    """Two wheels: no step where a wheel enters or leaves the 30-bay window (< 1e-4 of the peak, measured 2.4e-6; 1.5e-2
    when the far field was left out), and the quiet tails vary smoothly (largest sample-to-sample change
    where no wheel is within 10 bays below 1e-3 of the peak: measured 5.8e-4, the slope of the tail at 16
    samples per bay, against 1.5e-2 without the far field)."""
    tr = fourail.paper_track()
    wheels = [fourail.paper_wheel(position=0.0), fourail.paper_wheel(position=-2.5)]
    res = fourail.InteractionSolver(tr, wheels, speed=C, harmonics=4).solve()
    p = passby(tr, res, [0.3], [], samples_per_bay=16)
    steps = _crossing_steps(p, 30.0)
    assert len(steps) == 2 and max(steps) < 1e-4, steps  # rear wheel entering, front wheel leaving
    w = p.rail_displacement[0]
    far = np.all(np.abs(p.wheel_positions_m[:, None] + C * p.time_s[None, :] - 0.3) > 10 * L, axis=0)
    assert np.abs(np.diff(w))[far[1:]].max() < 1e-3 * w.max(), np.abs(np.diff(w))[far[1:]].max() / w.max()
