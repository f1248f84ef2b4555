"""The Fourier-series solver on a super-cell track (supports repeating every S bays): harmonics of c/(S L)."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest

import fourail
from fourail.components.supercell import Supercell, SupercellTrack
from fourail.errors import InputError
from fourail.settings import SolverSettings
from fourail.solver.interaction import InteractionSolver

TRACK = fourail.paper_track()
WHEEL = fourail.paper_wheel()


def _solve(track, speed, K, settings=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # K = 10 is not converged: the comparison is of the same truncation
        return InteractionSolver(track, WHEEL, speed, K, settings=settings).solve()


@pytest.mark.parametrize("bays", [2, 5])
@pytest.mark.parametrize("damping", ["hysteretic", pytest.param("causal", marks=pytest.mark.slow)])
def test_identical_sleepers_give_the_periodic_forces(bays, damping):
    """S identical bays, K S harmonics of c/(S L), by the residue methods of both (the super-cell's zones S times
    the periodic's): the lines at multiples of c/L are the periodic solve's within 1e-10 of the largest dynamic
    component (measured 5e-13 to 7e-12, every damping law), the others vanish (1e-12)."""
    track = fourail.paper_track(damping=damping)
    ref = _solve(track, 40.0, 10, SolverSettings(extra_segments=24))
    got = _solve(SupercellTrack(track=track, cell=Supercell(bays=bays)), 40.0, 10 * bays,
                 SolverSettings(extra_segments=24 * bays))
    assert got.supercell_bays == bays and got.sleeper_passing_frequency == pytest.approx(40.0 / (0.6 * bays))
    fa, a = ref.frequencies()[0], ref.amplitudes()[0, 0]
    fb, b = got.frequencies()[0], got.amplitudes()[0, 0]
    sel = np.searchsorted(fb, fa - 1e-9)
    assert np.allclose(fb[sel], fa)
    dyn = np.max(a[fa > 0])
    assert np.max(np.abs(b[sel] - a)) <= 1e-10 * dyn
    assert np.max(np.abs(np.delete(b, sel))) <= 1e-12 * dyn
    assert got.to_dict()["supercell_bays"] == bays


def _hanging_case(tmp_path, speed: float) -> str:
    case = tmp_path / "case.toml"
    case.write_text(f'[motion]\nspeed = {speed}\n[track]\ndamping = "viscous"\n[track.supercell]\nbays = 5\n'
                    "[[track.supercell.sleepers]]\nindex = 0\nballast = { stiffness = 5e3 }\n"
                    "[timedomain]\nelements_per_bay = 5\nmax_frequency = 1000.0\nlead_in_max_frequency = 1000.0\n"
                    "margin_bays = 60\nabsorbing_bays = 15\nperiods = 2\nharmonics = 10\n")
    return case


@pytest.mark.parametrize("speed", [40.0, pytest.param(80.0, marks=pytest.mark.slow)])
def test_a_wheel_over_a_hanging_sleeper_agrees_with_the_time_domain_model(tmp_path, speed, hanging_sleeper_run):
    """A paper wheel over a hanging sleeper (ballast 5 kN/m) every 5 bays, viscous damping, smooth rail: the lines
    at k c/(5 L), k = 1..8, of the Fourier-series solve and of the independent time-domain model (finite
    elements, Newmark; at 40 m/s the session's run, at 80 m/s from a case file by ``fourail.simulate``) agree
    within 0.1 % of the largest dynamic component (measured 0.001 % at 40 m/s, 0.04 % at 80 m/s; the issue's
    bound is 1 %)."""
    if speed == hanging_sleeper_run.speed:
        td, fd = hanging_sleeper_run.timedomain, hanging_sleeper_run.fourier
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            td = fourail.simulate(_hanging_case(tmp_path, speed)).result
        track = fourail.paper_track(damping="viscous")
        hang = dataclasses.replace(track.support, ballast=fourail.Spring(
            stiffness=5e3, loss_factor=track.support.ballast.loss_factor))
        st = SupercellTrack(track=track, cell=Supercell(bays=5, supports=((0, hang),)))
        fd = _solve(st, speed, int(np.ceil(1000.0 / (speed / 3.0))))
    lines = {round(h.frequency_hz, 3): h.amplitude_n for h in td.harmonics(n_harmonics=10)[0]}
    f, a = fd.frequencies()[0], fd.amplitudes()[0, 0]
    largest = max(v for k, v in lines.items() if k > 0)
    for k in range(1, 9):
        fk = k * speed / 3.0
        j = int(np.argmin(np.abs(f - fk)))
        assert f[j] == pytest.approx(fk)
        assert abs(a[j] - lines[round(fk, 3)]) <= 1e-3 * largest, (fk, a[j], lines[round(fk, 3)])
    assert lines[round(speed / 3.0, 3)] > 0.1 * largest  # the super-cell's own line, absent on a uniform track


def test_residues_and_quadrature_give_the_same_forces_over_a_hanging_sleeper_and_a_damper():
    """One wheel, 40 m/s, a hanging sleeper every five bays and a tuned damper: the residue method (default)
    converges in its zones (120 against 480: 2.3e-8 of the largest dynamic line) and the quadrature (rtol 1e-10,
    120 segments) agrees within its own truncation (measured 9.6e-7; 1.4e-7 with 240 segments at rtol 1e-11)."""
    hang = dataclasses.replace(TRACK.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
    damper = fourail.RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35)
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=5, supports=((0, hang),), dampers=(damper,)))
    res = _solve(st, 40.0, 20, SolverSettings(method="residues"))
    far = _solve(st, 40.0, 20, SolverSettings(method="residues", extra_segments=480))
    quad = _solve(st, 40.0, 20, SolverSettings(method="quadrature", rtol=1e-10))
    f, a = far.frequencies()[0], far.amplitudes()[0, 0]
    dyn = np.max(a[f > 0])
    assert np.max(np.abs(res.amplitudes()[0, 0] - a)) <= 1e-7 * dyn
    assert np.max(np.abs(quad.amplitudes()[0, 0] - a)) <= 3e-6 * dyn


def test_critical_speed_is_the_mean_supports():
    """The critical speed of a super-cell is the continuous rail's on its mean support (S identical bays: the
    periodic track's exactly): one hanging sleeper in five lowers it by a few per cent, not to the hanging
    sleeper's own (87.5 m/s); a speed of 100 m/s is solved, one above the critical speed refused."""
    from fourail.receptance.continuous import critical_speed
    from fourail.receptance.supercell_moving import supercell_critical_speed

    same = SupercellTrack(track=TRACK, cell=Supercell(bays=5))
    assert supercell_critical_speed(same) == pytest.approx(critical_speed(TRACK), rel=1e-12)
    soft = dataclasses.replace(TRACK.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=5, supports=((0, soft),)))
    ccr = supercell_critical_speed(st)
    assert 0.9 * critical_speed(TRACK) < ccr < critical_speed(TRACK)
    assert np.all(np.isfinite(_solve(st, 100.0, 8).coefficients))
    with pytest.raises(InputError, match="critical speed"):
        InteractionSolver(st, WHEEL, 1.01 * ccr, 4)


def test_crosscheck_of_a_hanging_sleeper_with_roughness(tmp_path):
    """``fourail.cross_check`` on a super-cell case (hanging sleeper every 5 bays, a 0.2 m harmonic at 200 Hz):
    both models take the super-cell; every line k c/(5L) up to 300 Hz, the roughness line among them, agrees
    within 0.2 % of the largest component (5 elements per bay)."""
    case = tmp_path / "case.toml"
    case.write_text('[motion]\nspeed = 40.0\n[track]\ndamping = "viscous"\n[track.supercell]\nbays = 5\n'
                    '[[track.supercell.sleepers]]\nindex = 0\nballast = { stiffness = 5e3 }\n'
                    '[roughness]\ntype = "harmonic"\nwavelength = 0.2\namplitude = 5e-6\n[solver]\nharmonics = 45\n'
                    "[timedomain]\nelements_per_bay = 5\nmax_frequency = 1000.0\nlead_in_max_frequency = 1000.0\n"
                    "margin_bays = 60\nabsorbing_bays = 15\nperiods = 2\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        xc = fourail.cross_check(case, n_harmonics=22)
    assert xc.fundamental_frequency == pytest.approx(40.0 / 3.0)
    f = xc.frequency_hz
    fs, td = np.abs(xc.fourier[0]), np.abs(xc.timedomain[0])
    assert fs[np.argmin(np.abs(f - 200.0))] > 0.1 * xc.fourier_largest[0]  # the roughness line
    assert np.max(np.abs(xc.fourier[0] - xc.timedomain[0])) <= 2e-3 * xc.fourier_largest[0]
    assert np.all(np.isfinite(fs)) and np.all(np.isfinite(td))
