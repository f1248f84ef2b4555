"""Pass energies (rail, every sleeper, ballast forces) and rolling noise of a super-cell track."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np

import fourail
from fourail.bands import band_centre, band_edges
from fourail.components.supercell import Supercell, SupercellTrack
from fourail.receptance.passage import _integrand, pass_energies
from fourail.roughness.periodic import Harmonic
from fourail.settings import SolverSettings
from fourail.solver.interaction import InteractionSolver

TRACK = fourail.paper_track()
WHEELS = [fourail.paper_wheel(), dataclasses.replace(fourail.paper_wheel(), position=-2.5)]


def _solve(track, wheels, speed, K, roughness=None, settings=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return InteractionSolver(track, wheels, speed, K, settings=settings).solve(roughness)


def test_identical_sleepers_give_the_periodic_integrands():
    """Two wheels, a harmonic of period 2 bays, S = 2 identical bays: the fixed-frame integrands (rail, sleepers'
    mean, ballast force) at 50 frequencies equal the periodic track's (1e-5, 1e-6, 1e-6 of the largest); the
    two sleepers of the period see the roughness at different phases and differ, their mean does not."""
    rough = Harmonic(amplitude=5e-6, wavelength=1.2 / 7)
    ref = _solve(TRACK, WHEELS, 40.0, 12, rough, SolverSettings(method="quadrature", extra_segments=24))
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=2))
    got = _solve(st, WHEELS, 40.0, 24, rough, SolverSettings(extra_segments=48))
    om = 2 * np.pi * np.linspace(60.0, 900.0, 50)
    a = _integrand(TRACK, ref, None, "uniform", 24)(om)
    b = _integrand(st, got, None, "uniform", 24)(om)  # 24 orders of 2 pi/L: 48 of 2 pi/S_L
    err = np.max(np.abs(a - b[:, :3]), axis=0) / np.max(np.abs(a), axis=0)
    assert err[0] <= 1e-5 and err[1] <= 1e-6 and err[2] <= 1e-6, err
    assert np.max(np.abs(b[:, 3] - b[:, 4])) > 1e-3 * np.max(b[:, 3])


def test_ballast_force_of_each_sleeper_agrees_with_the_time_domain_model(hanging_sleeper_run):
    """A paper wheel at 40 m/s over a hanging sleeper every 5 bays (viscous, smooth rail): the band energies of the
    ballast force of the hanging sleeper, its neighbour and the next, integrated over the pass, against the
    time-domain model's force histories (its recorded field, sleeper j of every super-cell at its passage):
    within 0.25 dB in the bands 10-100 Hz within 30 dB of each sleeper's largest (measured 0.21 dB at most); the
    neighbour carries about 2 dB more than a sleeper of the uniform track in the lowest bands (2.5 and 1.9 dB
    at 10 and 12.5 Hz), the hanging one 75 dB less."""
    run = hanging_sleeper_run
    track, st, c = run.track, run.supercell, run.speed
    bands = np.arange(10, 21)
    pe = pass_energies(st, run.fourier, bands, rtol=1e-3)
    lo, hi = band_edges(np.atleast_1d(band_centre(bands)))
    for p in (0, 1, 2):
        ts, fb = run.ballast_history(p, reach=15.0)
        dt = float(np.median(np.diff(ts)))
        grid = np.arange(ts[0], ts[-1], dt)
        F = np.interp(grid, ts, fb)
        X = np.fft.rfft(F, 8 * F.size) * dt
        fr = np.fft.rfftfreq(8 * F.size, dt)
        e_td = np.array([2 * np.sum(np.abs(X[(fr >= a) & (fr < b)]) ** 2) * fr[1] for a, b in zip(lo, hi)])
        e_fs = pe.ballast_force_by_index[p]
        level = 10 * np.log10(e_td)
        near = level > level.max() - 30.0
        assert np.max(np.abs(10 * np.log10(e_fs / e_td))[near]) <= 0.25, (p, 10 * np.log10(e_fs / e_td))
    uniform = pass_energies(track, _solve(track, fourail.paper_wheel(), c, 15), bands[:2], rtol=1e-3).ballast_force
    by = pe.ballast_force_by_index
    assert np.all(10 * np.log10(by[1, :2] / uniform) > 1.5) and np.all(10 * np.log10(by[0, :2] / uniform) < -60)
    assert np.allclose(pe.ballast_force, by.mean(axis=0))


def test_rail_dampers_lower_the_rolling_noise_at_their_tuning_only(tmp_path):
    """ISO 3095 roughness at 40 m/s: 3 kg dampers tuned to 1 kHz (loss factor 0.35) in every bay lower the rail's
    sound power by more than 6 dB at 1 kHz and change it by less than 0.5 dB at 315 Hz and below; a one-bay
    super-cell without dampers is the periodic track's noise (1e-4 dB; measured 5e-6, the quadrature against the
    residue method)."""
    base = ('[motion]\nspeed = 40.0\n[roughness]\ntype = "spectrum"\npreset = "iso3095"\nperiod_bays = 20\nseed = 7\n'
            '[solver]\nharmonics = 30\n[noise]\nfmax = 1600.0\n')
    plain, cell, damped = (tmp_path / n for n in ("plain.toml", "cell.toml", "damped.toml"))
    plain.write_text(base)
    cell.write_text(base + "[track.supercell]\nbays = 1\n")
    damped.write_text(base + "[[track.dampers]]\nposition = 0.3\nmass = 3.0\ntuned_frequency = 1000.0\n"
                      "loss_factor = 0.35\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a, b, d = (fourail.compute_noise(p) for p in (plain, cell, damped))
    assert np.allclose(10 * np.log10(b.rail_w / a.rail_w), 0.0, atol=1e-4)  # quadrature vs residues
    change = 10 * np.log10(d.rail_w / a.rail_w)
    centre = np.asarray(band_centre(a.band_numbers))
    assert change[np.argmin(np.abs(centre - 1000.0))] < -6.0
    assert np.all(np.abs(change[centre < 350.0]) < 0.5)
