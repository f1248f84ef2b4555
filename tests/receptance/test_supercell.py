"""Stationary receptances of a super-cell track (supports and rail dampers repeating every S bays)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.components.supercell import RailDamper, Supercell, SupercellTrack
from fourail.errors import InputError
from fourail.receptance.stationary import floquet_multipliers
from fourail.receptance.supercell import supercell_floquet_multipliers, supercell_transfer_receptance
from fourail.receptance.transfer import transfer_receptance

TRACK = fourail.paper_track()
OMEGA = 2 * np.pi * np.array([0.0, 50.0, 100.0, 300.0, 1000.0, 1070.0, 3000.0])
XR = np.array([0.0, 0.3, 0.9, 2.1, -1.5, 3.3, 0.15, 7.7])
XL = np.array([0.0, 0.3, 0.1, 0.1, 0.45, -0.2, 2.95, -4.1])


def _hanging(ballast=5e3):
    return dataclasses.replace(TRACK.support, ballast=fourail.Spring(stiffness=ballast, loss_factor=1.0))


@pytest.mark.parametrize("bays", [1, 2, 5])
def test_identical_sleepers_give_the_periodic_track(bays):
    """A super-cell of S identical bays is the periodic track: transfer receptances within 1e-10 of max|r|."""
    got = supercell_transfer_receptance(SupercellTrack(track=TRACK, cell=Supercell(bays=bays)), OMEGA, XR, XL)
    ref = transfer_receptance(TRACK, OMEGA, XR, XL)
    assert np.max(np.abs(got - ref)) <= 1e-10 * np.max(np.abs(ref))


def test_the_multipliers_of_identical_bays_are_powers_of_the_bay_ones():
    """Over S identical bays a Floquet wave is multiplied by lambda^S."""
    lam = floquet_multipliers(TRACK, OMEGA[1:])
    cell = supercell_floquet_multipliers(SupercellTrack(track=TRACK, cell=Supercell(bays=5)), OMEGA[1:])
    assert np.allclose(np.sort_complex(lam**5), np.sort_complex(cell), rtol=0, atol=1e-12)


def test_transfer_receptance_is_reciprocal_with_a_hanging_sleeper_and_dampers():
    """alpha(a, b) = alpha(b, a) on a track of varying supports, spacings and dampers (1e-10 of max|alpha|)."""
    cell = Supercell(bays=3, spacings=(0.55, 0.6, 0.7), supports=((1, _hanging()),),
                     dampers=(RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),
                              RailDamper(position=1.5, mass=2.0, stiffness=4e7, loss_factor=0.2)))
    st = SupercellTrack(track=TRACK, cell=cell)
    a, b = np.array([0.3, 1.2, -2.0, 0.0]), np.array([1.2, 5.9, 0.77, 1.5])
    ab = supercell_transfer_receptance(st, OMEGA, a, b)
    ba = supercell_transfer_receptance(st, OMEGA, b, a)
    assert np.max(np.abs(ab - ba)) <= 1e-10 * np.max(np.abs(ab))


@pytest.mark.parametrize("load", [0.0, 0.6, 0.3, 2.7])
def test_static_support_forces_carry_the_load(load):
    """Static unit load on a track with a hanging sleeper every 5 bays: the support forces k_s,j(0) w(x_j) sum to
    the load (1e-12), and a load over the hanging sleeper is carried by its neighbours."""
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=5, supports=((0, _hanging()),)))
    xs = np.arange(-80, 81) * TRACK.sleeper_spacing
    w = supercell_transfer_receptance(st, [0.0], xs, load)[0].real
    ks = np.array([st.support_stiffness(j % 5, 0.0).real for j in range(-80, 81)])
    forces = ks * w
    assert abs(forces.sum() - 1.0) <= 1e-12
    if load == 0.0:
        uniform = TRACK.support.stiffness(0.0, TRACK.damping).real * transfer_receptance(TRACK, [0.0], xs, 0.0)[0].real
        assert forces[80] < 1e-3  # the hanging sleeper: 1e-4 of the load
        assert forces[79] == pytest.approx(forces[81], rel=1e-9)
        assert forces[79] > 1.6 * uniform[79]  # neighbours 0.416 each against 0.246 on the uniform track


def test_a_damper_tuned_to_1_khz_cuts_the_response_10_m_away_around_its_tuning():
    """3 kg tuned to 1 kHz, loss factor 0.35, at every mid-span: the transfer receptance 10 m from the load drops
    by more than 30 dB at 1 kHz and by more than 2 dB at 700 Hz and 1.4 kHz; at 100 Hz it moves by < 10 %
    (the dampers' 5 kg/m below their tuning act as added mass)."""
    damped = SupercellTrack(track=TRACK, cell=Supercell(bays=1, dampers=(
        RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),)))
    f = np.array([100.0, 700.0, 1000.0, 1400.0])
    plain = np.abs(transfer_receptance(TRACK, 2 * np.pi * f, [10.3], 0.3))[:, 0]
    with_d = np.abs(supercell_transfer_receptance(damped, 2 * np.pi * f, [10.3], 0.3))[:, 0]
    ratio_db = 20 * np.log10(with_d / plain)
    assert abs(with_d[0] / plain[0] - 1.0) < 0.1
    assert ratio_db[2] < -30.0 and ratio_db[1] < -2.0 and ratio_db[3] < -2.0


def test_a_damper_carries_no_static_load_and_is_rigid_far_above_its_tuning():
    """Z(0) = 0; Z -> k_d (1 + i eta) far above the tuning (hysteretic, omega > 0)."""
    d = RailDamper.tuned(position=0.1, mass=2.0, tuned_frequency=800.0, loss_factor=0.3)
    assert d.stiffness_on_rail(0.0, TRACK.damping) == 0
    high = d.stiffness_on_rail(2 * np.pi * 1e6, TRACK.damping)
    assert high == pytest.approx(d.stiffness * (1 + 0.3j), rel=1e-5)
    assert d.tuned_frequency == pytest.approx(800.0)


@pytest.mark.parametrize("make, key", [
    (lambda: Supercell(bays=3, supports=((3, _hanging()),)), "track.supercell.sleepers.index"),
    (lambda: Supercell(bays=3, spacings=(0.6, 0.6)), "track.supercell.spacings"),
    (lambda: Supercell(bays=0), "track.supercell.bays"),
    (lambda: SupercellTrack(track=TRACK, cell=Supercell(bays=2, dampers=(RailDamper(position=1.3, mass=3.0,
                                                                                    stiffness=1e8),))),
     "track.dampers.position"),
    (lambda: RailDamper(position=0.3, mass=3.0, stiffness=-1.0), "track.dampers.stiffness"),
])
def test_bad_layouts_are_refused_naming_the_key(make, key):
    with pytest.raises(InputError, match=key.replace(".", r"\.")):
        make()


def test_decay_rates_of_identical_bays_are_the_periodic_tracks():
    """EN 15461 decay rates and the Floquet decay of an S = 5 super-cell of identical bays, accelerometer in
    bay 2, equal the periodic track's to 1e-10."""
    from fourail.track_response.decay import track_decay_rates

    a = track_decay_rates(TRACK, fmin=100.0, fmax=2000.0, frequencies_per_band=6)
    b = track_decay_rates(SupercellTrack(track=TRACK, cell=Supercell(bays=5)), bay=2, fmin=100.0, fmax=2000.0,
                          frequencies_per_band=6)
    assert np.allclose(a.decay_rate_db_per_m, b.decay_rate_db_per_m, rtol=1e-10, atol=0)
    assert np.allclose(a.floquet_db_per_m, b.floquet_db_per_m, rtol=1e-10, atol=0)


def test_dampers_raise_the_decay_rate_around_their_tuning_and_not_far_below():
    """3 kg at every mid-span tuned to 1 kHz (eta 0.35): the 1 kHz band's decay rate rises from 1.08 to 8.9 dB/m,
    the 800 Hz band's from 1.85 to 4.3; from 50 to 250 Hz it changes by less than 1.5 %."""
    from fourail.track_response.decay import track_decay_rates

    damped = SupercellTrack(track=TRACK, cell=Supercell(bays=1, dampers=(
        RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),)))
    a = track_decay_rates(TRACK, frequencies_per_band=12)
    b = track_decay_rates(damped, frequencies_per_band=12)
    f = a.nominal_hz
    assert b.decay_rate_db_per_m[f == 1000.0][0] > 5 * a.decay_rate_db_per_m[f == 1000.0][0]
    assert b.decay_rate_db_per_m[f == 800.0][0] > 2 * a.decay_rate_db_per_m[f == 800.0][0]
    low = f <= 250.0
    assert np.all(np.abs(b.decay_rate_db_per_m[low] / a.decay_rate_db_per_m[low] - 1.0) < 0.015)


def test_the_accelerometer_bay_must_be_in_the_super_cell():
    from fourail.track_response.decay import track_decay_rates

    with pytest.raises(InputError, match=r"bay \(--bay\) must be an integer in 0\.\.4"):
        track_decay_rates(SupercellTrack(track=TRACK, cell=Supercell(bays=5)), bay=5)
    with pytest.raises(InputError, match=r"in 0\.\.0"):
        track_decay_rates(TRACK, bay=1)
