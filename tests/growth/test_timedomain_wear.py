"""The wear of one pass from the independent time-domain model's force history (Hertz contact).

The time-domain model (`fourail.timedomain.simulate`, finite elements, Hertz
contact with loss of contact, viscous damping) is run with a small roughness;
its contact force over one period (averaged over the periods of the analysis
window) goes through the same wear law, and the depth lines are compared with
those of `GrowthModel.cycle_wear` (Fourier series, linearised contact). Lines
at and above half the element-passing wavenumber are left out: there the
mesh itself excites the rail (a finite-element artefact, not wear physics).
"""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.growth import GrowthModel, Traffic, WearLaw
from fourail.growth.evolution import roughness_lines
from fourail.roughness import Harmonic
from fourail.timedomain import TimeDomainSettings, simulate

N, K, SPEED = 2, 20, 40.0


def _compare(elements_per_bay: int, lead_in: float, periods: int | None, max_frequency: float = 3000.0):
    track = fourail.paper_track().with_damping("viscous")
    wheel = fourail.paper_wheel()
    rough = Harmonic(amplitude=1e-6, wavelength=0.6 / 1.5)  # 100 Hz at 40 m/s, N = 2
    law = WearLaw()
    model = GrowthModel(track, Traffic((wheel,), SPEED), law, N, K)
    H, mean, _ = model.cycle_wear(roughness_lines(model, rough))
    td = simulate(track, wheel, SPEED, roughness=rough, contact="hertz", periods=periods,
                  settings=TimeDomainSettings(elements_per_bay=elements_per_bay, lead_in_time=lead_in,
                                              max_frequency=max_frequency))
    x, P = td.position_history(0)
    period = model.period_length
    n = int(round(period / (x[1] - x[0])))
    reps = len(x) // n
    force = P[:reps * n].reshape(reps, n).mean(axis=0)  # steady state, averaged over whole periods
    F = np.fft.fft(law.depth(force, period, wheel.static_load)) / n
    q = model.q
    lines = F[q % n] * np.exp(-2j * np.pi * q * x[0] / period)  # origin of x at 0
    resolved = model.kept & (np.abs(q) < N * elements_per_bay // 2)
    d = np.abs(np.where(resolved, lines, 0) - np.where(resolved, H, 0))
    rms = float(np.sqrt((d ** 2).sum() / (np.abs(np.where(resolved, H, 0)) ** 2).sum()))
    i_rough = np.nonzero(q == 3)
    return float(F[0].real / mean - 1), rms, float(abs(lines[i_rough][0] / H[i_rough][0] - 1))


def test_one_pass_wear_against_timedomain_short_run():
    """Short run (10 elements per bay, time step for 1.5 kHz, 2 periods, 2 s lead-in): mean wear within 1e-4,
    the dynamic lines within 1 %.

    The lead-in must let the wheel/track transient die out: with 1 s the
    roughness line is still 1-3 % off.
    """
    dmean, rms, rough = _compare(10, 2.0, 2, 1500.0)
    assert abs(dmean) < 1e-4
    assert rms < 0.01 and rough < 0.01


@pytest.mark.slow
def test_one_pass_wear_against_timedomain():
    """20 elements per bay, 3 s lead-in, the default window: the resolved lines within 1 % (rms), the mean 1e-5."""
    dmean, rms, rough = _compare(20, 3.0, None)
    assert abs(dmean) < 1e-5
    assert rms < 0.01 and rough < 0.01
