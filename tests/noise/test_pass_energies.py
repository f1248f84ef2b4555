"""The rail's and sleepers' band energies over a pass (`fourail.receptance.passage`) against independent routes.

The wavenumber-domain integral of the fixed-frame spectra is checked against the pass-by records of
`fourail.track_response.passby` (Floquet-pole residues in the moving frame, time records at fixed points, FFT
band filters): the rail averaged over 64 points of the roughness period, the sleepers over every sleeper of it.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from fourail.io import load_case
from fourail.receptance.passage import pass_energies
from fourail.solver.interaction import InteractionSolver

BANDS = np.arange(17, 33)  # 50 Hz .. 1.6 kHz


def _solved(tmp_path, damping="hysteretic", wheels=(0.0, -2.5), harmonics=40, period=4, extra=""):
    p = tmp_path / "c.toml"
    wh = "".join(f"[[wheels]]\nposition = {a}\n" for a in wheels)
    p.write_text(f'{wh}[track]\ndamping = "{damping}"\n[motion]\nspeed = 27.8\n[roughness]\ntype = "spectrum"\n'
                 f'preset = "iso3095"\nperiod_bays = {period}\nseed = 1\n[solver]\nharmonics = {harmonics}\n' + extra)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        case = load_case(p)
        return case, InteractionSolver(case.track, case.wheels, case.speed, settings=case.solver).solve(case.roughness)


def test_band_energies_equal_the_passby_records_of_rail_and_sleepers(tmp_path):
    from fourail.track_response._signals import band_mean_squares
    from fourail.track_response.fixed_points import passby

    case, r = _solved(tmp_path)
    pe = pass_energies(case.track, r, BANDS, rtol=1e-3)
    assert pe.converged
    N, L, P = r.period_bays, case.track.sleeper_spacing, 64
    x = (np.arange(P) + 0.37) * N * L / P
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pb = passby(case.track, r, x, np.arange(N), extra_orders=8, margin_bays=80, fmin=50, fmax=2000,
                    settings=case.solver)
    dt = pb.time_s[1] - pb.time_s[0]
    T = pb.time_s.size * dt
    rail = band_mean_squares(pb.rail_velocity, dt, BANDS).mean(axis=0) * T
    sleeper = band_mean_squares(pb.sleeper_velocity, dt, BANDS).mean(axis=0) * T
    ballast = band_mean_squares(pb.ballast_force, dt, BANDS).mean(axis=0) * T
    d_rail = 10 * np.log10(pe.rail / rail)
    d_sleeper = 10 * np.log10(pe.sleeper / sleeper)
    d_ballast = 10 * np.log10(pe.ballast_force / ballast)
    # measured: rail within 0.07 dB, sleepers within 0.08 dB (the records' 48 m margins at 50-63 Hz)
    assert np.max(np.abs(d_rail)) < 0.15, d_rail
    assert np.max(np.abs(d_sleeper)) < 0.15, d_sleeper
    # the ballast force falls by 60 dB from 50 Hz to 1.6 kHz: above 500 Hz the records' leakage from the
    # quasi-static pulse (a rectangular window over a 50 kN passage) is what their FFT bands hold
    low = 10 ** (BANDS / 10) < 560
    assert np.max(np.abs(d_ballast[low])) < 0.15, d_ballast


def test_band_energies_converge_in_the_tolerance_and_the_extra_orders(tmp_path):
    case, r = _solved(tmp_path, damping="viscous", wheels=(0.0,), harmonics=30)
    ref = pass_energies(case.track, r, BANDS, rtol=1e-5, extra_orders=48)
    for rtol, extra in ((1e-2, 24), (1e-3, 24), (1e-5, 24)):
        pe = pass_energies(case.track, r, BANDS, rtol=rtol, extra_orders=extra)
        err = max(np.max(np.abs(pe.rail / ref.rail - 1)), np.max(np.abs(pe.sleeper / ref.sleeper - 1)))
        assert err < max(3 * rtol, 1e-5), (rtol, extra, err)


def test_a_contact_patch_only_lowers_the_high_bands(tmp_path):
    # spreading each force over +-a multiplies the load spectra by sinc(beta a): the shear kink's broadband
    # energy under a point force is cut above beta ~ 1/a, the bands well below c/(2 pi a) hardly move
    case, r = _solved(tmp_path, wheels=(0.0,), harmonics=60)
    bands = np.arange(17, 35)  # 50 Hz .. 2.5 kHz, inside K c/L = 2780 Hz
    point = pass_energies(case.track, r, bands, rtol=1e-4)
    patch = pass_energies(case.track, r, bands, patch_half_length=0.01, rtol=1e-4)
    hertz = pass_energies(case.track, r, bands, patch_half_length=0.01, patch_weighting="pressure", rtol=1e-4)
    ratio = patch.rail / point.rail
    assert np.all(ratio <= 1.02), ratio  # the coupled response may rise by a little where the loads are cut
    assert np.all(np.abs(ratio[bands <= 25] - 1) < 0.01)  # up to 316 Hz
    assert ratio[-1] < 0.8 * ratio[bands == 30][0]
    # the elliptical pressure's transform 2 J1(x)/x: the same below 316 Hz, and a cut of the top band too
    assert np.all(np.abs(hertz.rail[bands <= 25] / point.rail[bands <= 25] - 1) < 0.01)
    assert hertz.rail[-1] < 0.8 * point.rail[-1]
    with pytest.raises(Exception, match="patch_weighting"):
        pass_energies(case.track, r, bands, patch_half_length=0.01, patch_weighting="cosine")


def test_sleepers_follow_the_rail_over_them_through_the_pad_and_ballast(tmp_path):
    # a soft ballast isolates nothing below the sleeper's resonance on it and everything far above
    case, r = _solved(tmp_path, wheels=(0.0,), harmonics=40)
    pe = pass_energies(case.track, r, BANDS)
    sup = case.track.support
    f0 = math.sqrt((sup.pad.stiffness + sup.ballast.stiffness) / sup.sleeper_mass) / (2 * math.pi)
    assert 80 < f0 < 300
    ratio = pe.sleeper / pe.rail
    assert ratio[-1] < 1e-2 * ratio[0]


def test_blocks_shared_out_to_workers_give_the_same_energies(tmp_path):
    # each group of blocks is integrated on its own; their sum is the whole within the tolerance
    case, r = _solved(tmp_path, wheels=(0.0, -2.5), harmonics=30, period=4)
    one = pass_energies(case.track, r, BANDS, rtol=1e-4)
    two = pass_energies(case.track, r, BANDS, rtol=1e-4, jobs=2)
    for a, b in ((one.rail, two.rail), (one.sleeper, two.sleeper), (one.ballast_force, two.ballast_force)):
        assert np.allclose(a, b, rtol=3e-4)
    with pytest.raises(Exception, match="jobs"):
        pass_energies(case.track, r, BANDS, jobs=-1)


def test_the_sleepers_alone_equal_those_beside_the_rail(tmp_path):
    """``rail=False`` (the pass-by's ballast-force density) evaluates only the loaded orders of the free rail,
    which the sleepers' response ``G/(1 + kappa S)`` needs: the sleepers' and ballast's energies as with the
    rail's integrand (to the tolerance, which the rail's output no longer steers), the rail's NaN; with two
    workers too."""
    case, r = _solved(tmp_path, wheels=(0.0, -2.5), harmonics=30, period=4)
    both = pass_energies(case.track, r, BANDS, rtol=1e-4)
    for jobs in (1, 2):
        alone = pass_energies(case.track, r, BANDS, rtol=1e-4, rail=False, jobs=jobs)
        assert np.all(np.isnan(alone.rail))
        assert np.allclose(alone.sleeper, both.sleeper, rtol=3e-4, atol=0)
        assert np.allclose(alone.ballast_force, both.ballast_force, rtol=3e-4, atol=0)
