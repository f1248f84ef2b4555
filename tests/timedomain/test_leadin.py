"""Lead-in chosen by convergence (`fourail.timedomain.leadin`): the estimate is honest and reported.

A cheap model (4 elements per bay, 400 Hz) of two paper wheels 3.3 m apart
on a harmonic roughness of period 2 bays at 40 m/s (100 Hz; f1 = 33.3 Hz,
where the lightly damped low-frequency transient of the viscous track shows
most): the automatic lead-in is compared with a run whose fixed lead-in is
long enough for the transient to be gone (5 s, 1.5 s of it with the fine step).
"""

from dataclasses import replace

import numpy as np
import pytest

import fourail
from fourail.roughness import Harmonic
from fourail.timedomain import TimeDomainSettings, simulate
from fourail.errors import InputError

TRACK = fourail.paper_track(damping="viscous")
WHEELS = [fourail.paper_wheel(position=0.0), fourail.paper_wheel(position=-3.3)]
ROUGH = Harmonic(amplitude=5e-6, wavelength=0.6 / 1.5)  # 100 Hz at 40 m/s, N = 2
CHEAP = TimeDomainSettings(elements_per_bay=4, max_frequency=400.0, lead_in_max_frequency=100.0, margin_bays=12)


def _harmonics(res):
    return np.array([[c.amplitude for c in comps] for comps in res.harmonics(None, 12)])


@pytest.fixture(scope="module")
def automatic():
    return simulate(TRACK, WHEELS[0], 40.0, settings=CHEAP)


def _check_against_converged_run(wheels, roughness, automatic):
    """The transient left (against the 5 s run) is within the tolerance (1e-4 of the largest harmonic);
    a fixed 0.5 s lead-in is not (the check can fail)."""
    lead = automatic.lead_in
    assert lead.automatic and lead.converged and lead.transient_estimate <= CHEAP.lead_in_tolerance
    assert lead.time_s == pytest.approx(lead.coarse_time_s + lead.fine_time_s)
    assert lead.fine_time_s >= CHEAP.fine_lead_in_time
    reference = simulate(TRACK, wheels, 40.0, roughness=roughness,
                         settings=replace(CHEAP, lead_in_time=5.0, fine_lead_in_time=1.5))
    ref = _harmonics(reference)
    largest = np.max(np.abs(ref))
    assert np.max(np.abs(_harmonics(automatic) - ref)) / largest <= CHEAP.lead_in_tolerance
    short = simulate(TRACK, wheels, 40.0, roughness=roughness, settings=replace(CHEAP, lead_in_time=0.5))
    assert np.max(np.abs(_harmonics(short) - ref)) / largest > 10 * CHEAP.lead_in_tolerance


def test_automatic_lead_in_is_within_its_tolerance_of_the_converged_run_one_wheel(automatic):
    _check_against_converged_run(WHEELS[0], None, automatic)


@pytest.mark.slow
def test_automatic_lead_in_is_within_its_tolerance_of_the_converged_run_two_wheels():
    automatic = simulate(TRACK, WHEELS, 40.0, roughness=ROUGH, settings=CHEAP)
    _check_against_converged_run(WHEELS, ROUGH, automatic)


def test_automatic_lead_in_keeps_the_time_origin(automatic):
    """The window starts at t = 0 with every wheel at its position; the lead-in is in the result and its JSON."""
    t0 = automatic.time[automatic.window_start]
    assert abs(t0) < 1e-12
    assert automatic.positions[:, automatic.window_start] == pytest.approx([WHEELS[0].position], abs=1e-9)
    assert automatic.time[0] == pytest.approx(-automatic.lead_in.time_s)
    d = automatic.to_dict()["lead_in"]
    assert d["automatic"] and d["converged"] and d["transient_estimate"] <= d["tolerance"]
    assert "lead-in" in repr(automatic) and "converged" in repr(automatic)


def test_a_lead_in_that_does_not_converge_says_so():
    """Stopped by max_lead_in_time in the coarse part: the fine part's minimum follows, with a warning."""
    settings = replace(CHEAP, max_lead_in_time=0.4)
    res = simulate(TRACK, WHEELS[0], 40.0, settings=settings)
    period = 1.0 / res.fundamental_frequency
    assert not res.lead_in.converged
    assert res.lead_in.time_s <= 0.4 + CHEAP.fine_lead_in_time + period + 1e-9
    assert res.lead_in.transient_estimate > CHEAP.lead_in_tolerance
    assert any("max_lead_in_time" in w for w in res.warnings)
    assert res.to_dict()["lead_in"]["converged"] is False


def test_recording_the_lead_in_needs_a_fixed_lead_in():
    with pytest.raises(InputError, match="record_field_from"):
        simulate(TRACK, WHEELS[0], 40.0, settings=replace(CHEAP, record_field_from=-0.1))
    with pytest.raises(InputError, match="lead_in_tolerance"):
        TimeDomainSettings(lead_in_tolerance=0.0)


@pytest.mark.slow
def test_two_wheel_component_at_f1_within_the_tolerance_of_the_fourier_series():
    """Two paper wheels (0, -3.3 m) on 10 um roughness at 500 Hz, 40 m/s, default mesh and time step: the
    1.9 N component at f1 = 33.3 Hz, which carries the slow transient (the fixed 2 s lead-in gave 1.47 N
    against 1.95 N), agrees with the Fourier series (K = 50) within the lead-in tolerance times the
    largest harmonic (measured 1e-6 of it, 0.1 % of the component)."""
    from fourail import Case, cross_check

    rough = Harmonic(amplitude=1e-5, wavelength=0.08)
    cc = cross_check(Case(TRACK, WHEELS, 40.0, rough), n_harmonics=16)
    largest = np.max(np.abs(cc.fourier))
    tol = TimeDomainSettings().lead_in_tolerance
    assert np.all(np.abs(cc.timedomain[:, 0] - cc.fourier[:, 0]) <= tol * largest)
    assert not any("transient" in w for w in cc.warnings())
