"""Force harmonics of a wheel on a smooth rail (moving-axle-load excitation) from the time-domain model."""

import numpy as np
import pytest

import fourail
from fourail.timedomain import TimeDomainSettings, simulate

TRACK = fourail.paper_track(damping="viscous")
L = TRACK.sleeper_spacing
C = 40.0
# 1500 Hz covers the first 8 harmonics (533 Hz) with margin; 1 s lead-in leaves ~0.2 % transient;
# 10 elements per bay (half the default) are enough for comparisons between runs with equal settings
QUICK = TimeDomainSettings(elements_per_bay=10, max_frequency=1500.0, lead_in_time=1.0, margin_bays=15)


@pytest.fixture(scope="module")
def runs():
    out = {}
    for a in (0.0, 0.15, 0.6):
        res = simulate(TRACK, fourail.paper_wheel(position=a), C, periods=6, settings=QUICK)
        out[a] = res
    return out


def _amps(res):
    return np.array([c.amplitude for c in res.harmonics(C / L, 8)[0]])


def test_smooth_rail_harmonics_have_the_expected_size(runs):
    """Sleeper-passing excitation at 40 m/s: components of 0.1-3 % of the static load.

    The paper (hysteretic damping) gives 2.0 / 0.6 / 0.4 % for the first three;
    with viscous damping (less damping below 1 kHz) the sizes differ, but all
    stay below 3 % and the first is above 0.3 %. The mean force is the static
    load (the wheel does not accelerate on average): 1e-4 relative.
    """
    res = runs[0.0]
    comps = res.harmonics(C / L, 8, include_mean=True)[0]
    assert comps[0].frequency_hz == 0.0
    assert comps[0].amplitude_n == pytest.approx(100e3, rel=1e-4)
    amps = np.array([c.amplitude_n for c in comps[1:]]) / 100e3
    assert np.all(amps < 0.03) and amps[0] > 0.003
    lo, hi = res.force_range(0)
    assert 0.9 * 100e3 < lo < 100e3 < hi < 1.1 * 100e3
    assert res.steady_state_change(C / L) < 0.01


def test_harmonics_refer_to_the_time_origin_of_each_wheel(runs):
    """A wheel starting at a has P_a(t) = P_0(t + a/c) on the periodic track: P~_k(a) = P~_k(0) e^{i 2 pi k a/L}.

    One bay later (a = L) the model is identical after its shift by whole
    bays: equal to round-off (1e-9). A quarter bay later every component
    turns by k pi/2; the remaining difference is the start-up transient,
    ~0.1 % here, 1 % allowed (the cross-check target).
    """
    k = np.arange(1, 9)
    p0 = _amps(runs[0.0])
    assert np.max(np.abs(_amps(runs[0.6]) - p0)) < 1e-9 * np.max(np.abs(p0))
    pred = p0 * np.exp(2j * np.pi * k * 0.15 / L)
    assert np.max(np.abs(_amps(runs[0.15]) - pred)) < 0.01 * np.max(np.abs(p0))


def test_harmonic_amplitude_convention(runs):
    """``2|P~|`` is the single-sided amplitude: Parseval, variance = sum of amplitude^2 / 2.

    60 harmonics (to 4 kHz) are summed; the ones beyond are below 1 N
    against an rms dynamic force of ~1.4 kN, so they and the remaining
    transient change the variance by < 0.1 %; 1 % allowed. The phase is
    checked by re-synthesising the force: the first 60 harmonics give the
    history within 15 % of its dynamic range (the kinks at the sleepers make
    the series converge slowly, as 1/k^2).
    """
    res = runs[0.0]
    t = res.time[res.window][:-1]
    p = res.contact_force[0, res.window][:-1]  # whole periods: drop the closing sample
    comps = res.harmonics(C / L, 60, include_mean=True)[0]
    assert comps[0].amplitude.real == pytest.approx(p.mean(), rel=1e-12)
    variance = np.mean((p - p.mean()) ** 2)
    assert sum(c.amplitude_n**2 / 2 for c in comps[1:]) == pytest.approx(variance, rel=0.01)
    synth = np.full_like(t, comps[0].amplitude.real)
    for c in comps[1:]:
        synth += c.amplitude_n * np.cos(2 * np.pi * c.frequency_hz * t + c.phase_rad)
    assert np.max(np.abs(synth - p)) < 0.15 * np.ptp(p)


@pytest.mark.slow
def test_harmonics_converge_with_mesh_time_step_and_lead_in():
    """Default settings against 40 elements per bay, 40 steps per period and 3 s lead-in.

    Measured: 0.02 % of the largest component between 10 and 20 elements
    per bay at 40 m/s (the mesh artefact sits at harmonic 10 and 20);
    allowed: 0.5 %, half the 1 % cross-check target.
    """
    wheel = fourail.paper_wheel()
    default = _amps(simulate(TRACK, wheel, C, periods=10))
    fine = _amps(
        simulate(
            TRACK, wheel, C, periods=10,
            settings=TimeDomainSettings(elements_per_bay=40, steps_per_period=40, lead_in_time=3.0),
        )
    )
    assert np.max(np.abs(default - fine)) < 5e-3 * np.max(np.abs(fine))


@pytest.mark.slow
def test_four_wheels_front_bogie_close_to_single_wheel():
    """Paper Sec. 4.3.1: the first bogie's forces are almost those of a single wheel.

    The rear wheels affect the front ones through the rail; for the smooth
    rail the first wheel's harmonics stay within 10 % (of the largest) of the
    single-wheel ones, and all wheels are steady (halves of the window agree to 1 %).
    """
    wheels = [fourail.paper_wheel(position=a) for a in (0.0, -3.3, -10.0, -13.3)]
    res4 = simulate(TRACK, wheels, C, periods=10, settings=QUICK)
    res1 = simulate(TRACK, wheels[0], C, periods=10, settings=QUICK)
    h4 = np.array([c.amplitude for c in res4.harmonics(C / L, 8)[0]])
    h1 = _amps(res1)
    assert np.max(np.abs(h4 - h1)) < 0.1 * np.max(np.abs(h1))
    assert res4.steady_state_change(C / L) < 0.01


def test_rear_wheel_feels_the_front_wheel_more_than_the_front_feels_the_rear(runs):
    """Paper Sec. 4.3: the rail deforms more, and further, behind a moving load than ahead of it.

    Two wheels 1.8 m (3 bays) apart: the change of the trailing wheel's
    harmonics from the single-wheel ones exceeds that of the leading wheel.
    (Measured: 100 % and 15 % of the largest single-wheel component.)
    """
    single = _amps(runs[0.0])
    pair = simulate(
        TRACK, [fourail.paper_wheel(position=0.0), fourail.paper_wheel(position=-1.8)], C, periods=6, settings=QUICK
    )
    front = np.array([c.amplitude for c in pair.harmonics(C / L, 8)[0]])
    rear = np.array([c.amplitude for c in pair.harmonics(C / L, 8)[1]])  # a = -3 L: same phase reference
    change_front = np.max(np.abs(front - single))
    change_rear = np.max(np.abs(rear - single))
    assert change_rear > 2 * change_front > 0
