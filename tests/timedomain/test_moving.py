"""Moving wheels in the time-domain model: quasi-static limit, contact laws, loss of contact, guards."""

from dataclasses import replace

import numpy as np
import pytest

import fourail
from fourail.roughness import Harmonic
from fourail.timedomain import (
    AbsorbingLayer,
    SimulationError,
    TimeDomainSettings,
    simulate,
)
from fourail.errors import InputError
from tests.timedomain.test_static import infinite_beam_deflection

TRACK = fourail.paper_track(damping="viscous")
EB_TRACK = replace(TRACK, rail=replace(TRACK.rail, theory="euler-bernoulli"))
WHEEL = fourail.paper_wheel(position=0.0)
# slow runs resolve 200 Hz only (the lowest wheel/track resonance is ~40 Hz, 50 steps per period)
SLOW = TimeDomainSettings(elements_per_bay=10, max_frequency=200.0, lead_in_time=0.0, margin_bays=15)


def quasi_static_deviation(track, speed, shear):
    res = simulate(track, WHEEL, speed, periods=2, settings=SLOW)
    x, w = res.positions[0], res.rail_displacement[0]
    idx = np.arange(0, x.size, x.size // 72)
    ref = np.array([infinite_beam_deflection(track, xx % track.sleeper_spacing, WHEEL.static_load, shear) for xx in x[idx]])
    return np.max(np.abs(w[idx] - ref)), np.ptp(ref), res


def test_slowly_moving_load_follows_the_static_deflection_euler_bernoulli():
    """At 1 m/s the sleeper-passing frequency (1.7 Hz) is far below the lowest resonance (~40 Hz).

    The dynamic deviation from the static deflection (independent transfer-
    matrix solution) is then of order (1.7/40)^2 = 0.2 % of the deflection
    variation over a bay; 0.5 % allows for the start from rest. It must fall
    as c^2: halving the speed divides it by about 4 (3..5).
    """
    dev1, ptp, res = quasi_static_deviation(EB_TRACK, 1.0, shear=False)
    assert dev1 < 5e-3 * ptp
    dev_half, _, _ = quasi_static_deviation(EB_TRACK, 0.5, shear=False)
    assert 3.0 < dev1 / dev_half < 5.0
    # the wheel rides on the static load: m a is ~ m c^2 w'' ~ 1e-3 N
    assert np.max(np.abs(res.contact_force[0] - WHEEL.static_load)) < 1e-4 * WHEEL.static_load


def test_timoshenko_rail_kinks_at_the_sleepers_and_kicks_the_wheel():
    """A Timoshenko rail on point supports deflects under a load with a slope jump at each sleeper.

    (Shear deformation grows linearly with the distance from the support.)
    The contact point's velocity then jumps by c times the slope jump as the
    wheel passes a sleeper, so the deviation from the static deflection is
    proportional to c, not to c^2: halving the speed halves it (1.6..2.4),
    while it stays a small fraction (< 3 %) of the deflection variation at 1 m/s.
    """
    dev1, ptp, _ = quasi_static_deviation(TRACK, 1.0, shear=True)
    dev_half, _, _ = quasi_static_deviation(TRACK, 0.5, shear=True)
    assert dev1 < 0.03 * ptp
    assert 1.6 < dev1 / dev_half < 2.4


# short runs at 10 m/s with 300 Hz roughness (wavelength 33 mm): 30 ms lead-in, one bay analysed,
# 1500 Hz resolved (5 times the roughness frequency)
SHORT = TimeDomainSettings(
    elements_per_bay=10, max_frequency=1500.0, lead_in_time=0.03, lead_in_max_frequency=1500.0, margin_bays=15
)


def _pair(amplitude):
    rough = Harmonic(amplitude=amplitude, wavelength=10.0 / 300.0)
    lin = simulate(TRACK, WHEEL, 10.0, roughness=rough, contact="linear", periods=1, settings=SHORT)
    hz = simulate(TRACK, WHEEL, 10.0, roughness=rough, contact="hertz", periods=1, settings=SHORT)
    return lin, hz


def test_hertz_contact_approaches_the_linear_spring_for_small_roughness():
    """Hertz minus linear is second order in the dynamic compression.

    ``P_H - P_L = W((1+e)^1.5 - 1 - 1.5 e) ~ (P - W)^2 / (6 W)`` for the same
    compression, so relative to the dynamic force the difference falls with
    the roughness amplitude: below 0.5 % for 1 um (dynamic force ~2 kN), and
    it must grow monotonically with the amplitude. The difference can never
    exceed the static-map estimate ``max (P_L - W)^2 / (6 W)`` by much (the
    dynamics only redistribute it): factor 2 allowed.
    """
    rel = []
    for amplitude in (1e-6, 5e-6, 20e-6):
        lin, hz = _pair(amplitude)
        p_l, p_h = lin.contact_force[0], hz.contact_force[0]
        dyn = np.max(np.abs(p_l - WHEEL.static_load))
        diff = np.max(np.abs(p_h - p_l))
        assert diff < 2.0 * np.max((p_l - WHEEL.static_load) ** 2) / (6 * WHEEL.static_load)
        rel.append(diff / dyn)
    assert rel[0] < 5e-3
    assert rel[0] < rel[1] < rel[2]


def test_large_roughness_makes_the_hertz_wheel_lose_and_regain_contact():
    """250 um at 300 Hz: the linear spring goes into tension, Hertz contact opens and closes again.

    While the contact is open the wheel is in free flight under its load:
    its acceleration is -W/m (checked by second differences of its
    displacement, exact for the Newmark rule up to round-off, 1e-6 relative).
    """
    lin, hz = _pair(250e-6)
    p_l, p_h = lin.contact_force[0], hz.contact_force[0]
    assert p_l.min() < 0.0  # tension in the linear spring
    win = hz.window
    open_ = p_h[win] == 0.0
    assert 0.0 < hz.loss_of_contact(0) < 1.0
    # re-contact: the force is positive again after an open interval
    first_open = np.flatnonzero(open_)[0]
    assert np.any(p_h[win][first_open:] > 0.0)
    assert any("loss of contact" in w for w in hz.warnings)
    # free flight: three consecutive open steps give w'' = -W/m
    ww = hz.wheel_displacement[0][win]
    dt = hz.time_step
    idx = np.flatnonzero(open_[:-2] & open_[1:-1] & open_[2:]) + 1
    assert idx.size > 10
    # Newmark: w_{n+1} - 2 w_n + w_{n-1} = dt^2 (a_{n-1} + 2 a_n + a_{n+1}) / 4
    acc = (ww[idx + 1] - 2 * ww[idx] + ww[idx - 1]) / dt**2
    assert np.allclose(acc, -WHEEL.static_load / WHEEL.mass, rtol=1e-6)


def test_damping_kind_other_than_viscous_is_refused():
    with pytest.raises(InputError, match="viscous"):
        simulate(fourail.paper_track(), WHEEL, 40.0)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(speed=-1.0), "speed"),
        (dict(contact="rigid"), "contact"),
        (dict(speed=0.0), "duration"),
        (dict(periods=0), "periods"),
        (dict(fundamental_frequency=-5.0), "fundamental_frequency"),
        (dict(roughness=lambda x: np.full(np.shape(x), np.nan)), "roughness"),
    ],
)
def test_bad_input_names_the_field(kwargs, field):
    args = dict(speed=40.0)
    args.update(kwargs)
    speed = args.pop("speed")
    with pytest.raises(InputError, match=field):
        simulate(TRACK, WHEEL, speed, settings=SHORT, **args)


def test_settings_are_validated():
    with pytest.raises(InputError, match="elements_per_bay"):
        TimeDomainSettings(elements_per_bay=0)
    with pytest.raises(InputError, match="absorbing_layer.bays"):
        AbsorbingLayer(bays=-1)


def test_energy_guard_stops_a_run_that_gains_energy():
    """A run whose track energy exceeds the limit stops with a message naming the energy."""
    rough = Harmonic(amplitude=20e-6, wavelength=10.0 / 300.0)
    with pytest.raises(SimulationError, match="energy"):
        simulate(TRACK, WHEEL, 10.0, roughness=rough, periods=1, settings=replace(SHORT, energy_limit=1.0001))


def test_reflection_guard_stops_a_run_with_too_short_a_track():
    """Without margin the layer entrances sit next to the wheel: the run must stop."""
    settings = replace(SHORT, margin_bays=0, absorbing_layer=AbsorbingLayer(bays=3), layer_reflection=0.5)
    with pytest.raises(SimulationError, match="reflect"):
        simulate(TRACK, WHEEL, 10.0, periods=1, settings=settings)


def test_linear_contact_response_is_linear_in_the_roughness():
    """With the linear spring the model is linear: P(2A) - P(0) = 2 (P(A) - P(0)) up to round-off.

    (Round-off: 1e-9 of the roughness-induced force, which is ~1e-4 of the
    static load whose history is subtracted.)
    """
    def force(amplitude):
        rough = None if amplitude == 0 else Harmonic(amplitude=amplitude, wavelength=0.0713, phase=0.4)
        res = simulate(TRACK, WHEEL, 10.0, roughness=rough, fundamental_frequency=10.0 / 0.6, periods=1, settings=SHORT)
        return res.contact_force[0]

    p0, p1, p2 = force(0.0), force(2e-6), force(4e-6)
    d1, d2 = p1 - p0, p2 - p0
    assert np.max(np.abs(d2 - 2 * d1)) < 1e-9 * np.max(np.abs(d2)) + 1e-9 * WHEEL.static_load


@pytest.mark.parametrize("positions", [(0.0,), (0.0, -0.2)], ids=["one wheel", "two wheels 0.2 m apart"])
def test_local_influence_table_equals_full_solves(positions):
    """The per-step response to a unit contact force, taken from a one-bay table truncated at 1e-15,
    gives the same histories as solving the whole model for it every step (1e-10 of the dynamic force).

    Two wheels 0.2 m apart are coupled within one step (their local responses overlap),
    which exercises the Gauss-Seidel iteration over the wheels.
    """
    wheels = [fourail.paper_wheel(position=a) for a in positions]
    rough = Harmonic(amplitude=5e-6, wavelength=10.0 / 300.0)
    runs = [
        simulate(TRACK, wheels, 10.0, roughness=rough, contact="hertz", periods=1, settings=replace(SHORT, influence_tolerance=tol))
        for tol in (1e-15, 0.0)
    ]
    fast, full = (r.contact_force for r in runs)
    scale = np.max(np.abs(full - WHEEL.static_load))
    assert np.max(np.abs(fast - full)) < 1e-10 * scale + 1e-12 * WHEEL.static_load


def test_sampled_profile_gives_the_same_run_as_the_harmonic_it_samples():
    """A Profile of a sampled harmonic reproduces the harmonic exactly (trigonometric interpolation),
    so the runs agree to round-off (1e-9 of the dynamic force); its period (2 bays) sets the fundamental.
    """
    from fourail.roughness import Profile

    harmonic = Harmonic(amplitude=3e-6, wavelength=0.08, phase=0.3)  # L/lambda = 7.5: N = 2
    n = 64
    x = np.arange(n) * 1.2 / n
    profile = Profile.from_samples(x, harmonic(x), period_bays=2, sleeper_spacing=0.6)
    runs = [simulate(TRACK, WHEEL, 10.0, roughness=r, periods=1, settings=SHORT) for r in (harmonic, profile)]
    assert runs[0].fundamental_frequency == runs[1].fundamental_frequency == pytest.approx(10.0 / 1.2)
    p_h, p_p = (r.contact_force[0] for r in runs)
    assert np.max(np.abs(p_h - p_p)) < 1e-9 * np.max(np.abs(p_h - WHEEL.static_load))


def test_a_run_that_would_not_finish_is_refused():
    with pytest.raises(InputError, match="max_steps"):
        simulate(TRACK, WHEEL, 0.001, settings=SHORT)
