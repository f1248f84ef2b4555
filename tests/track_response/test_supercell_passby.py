"""Pass-by on a super-cell track (every sleeper with its own support), from the fixed-frame spectra."""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest

import fourail
from fourail.components.supercell import Supercell, SupercellTrack
from fourail.solver.interaction import InteractionSolver
from fourail.track_response.fixed_points import passby
from fourail.track_response.supercell import supercell_passby


def _solve(track, wheels, speed, K):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return InteractionSolver(track, wheels, speed, K).solve()


@pytest.mark.parametrize("speed", [40.0, pytest.param(80.0, marks=pytest.mark.slow)])
def test_ballast_forces_over_a_hanging_sleeper_agree_with_the_time_domain_model(speed, hanging_sleeper_runs):
    """A paper wheel over a hanging sleeper (ballast 5 kN/m) every 5 bays, viscous, smooth rail: the ballast force
    histories of the hanging sleeper, its neighbour and the next, and the rail at a mesh node of bay 0, against the
    time-domain model's recorded field: within 1e-3 of each history's peak (measured 6.5e-5 .. 2.1e-4 at 40 and
    80 m/s; the issue asks 1 %). The neighbour's peak is 57.2 kN at 40 m/s against 51.6 kN static."""
    run = hanging_sleeper_runs(speed)
    st, fld = run.supercell, run.timedomain.field
    L, Lam = 0.6, st.length
    x0 = 0.24  # a rail node of the 5-element mesh, in bay 0
    pb = supercell_passby(st, run.fourier, [x0], [0, 1, 2])
    for col, p in enumerate((0, 1, 2)):
        ts, fb = run.ballast_history(p, reach=12.0)
        keep = (ts > pb.time_s[0]) & (ts < pb.time_s[-1])
        peak = np.max(np.abs(pb.ballast_force[col]))
        assert np.max(np.abs(np.interp(ts[keep], pb.time_s, pb.ballast_force[col]) - fb[keep])) <= 1e-3 * peak
    ts, ws = [], []
    for i, tau in enumerate(fld["time"]):
        xn = fld["rail_x0"] + fld["shift"][i] * L
        for k in range(-3, 4):
            jj = int(np.argmin(np.abs(xn - (x0 - k * Lam))))
            if abs(xn[jj] - (x0 - k * Lam)) < 1e-9:
                ts.append(tau + k * Lam / speed)
                ws.append(fld["rail_w"][i, jj])
    ts, ws = np.array(ts), np.array(ws)
    keep = (ts > pb.time_s[0]) & (ts < pb.time_s[-1])
    assert keep.sum() > 100
    peak = np.max(np.abs(pb.rail_displacement[0]))
    assert np.max(np.abs(np.interp(ts[keep], pb.time_s, pb.rail_displacement[0]) - ws[keep])) <= 1e-3 * peak
    if speed == 40.0:
        assert np.max(pb.ballast_force[1]) == pytest.approx(57.2e3, rel=2e-3)
        assert pb.static_ballast_force[1] == pytest.approx(51.6e3, rel=2e-3)


def test_identical_bays_give_the_periodic_passby():
    """Two wheels, S = 2 identical bays, viscous: the synthesised histories equal the periodic pass-by's
    (moving-frame fields by residues, cusp and kink in closed form: an independent route), relative to each
    history's peak: ballast forces of sleepers 0, 1, 3 within 2e-4 (measured 3.4e-5), the rail displacement at
    mid-span 2e-4 (2.6e-5), the pad forces 5e-3 (1.9e-3) and the rail velocity 2e-2 (8e-3); the static peaks
    1e-5 (1.1e-6)."""
    track = fourail.paper_track(damping="viscous")
    wheels = [fourail.paper_wheel(), dataclasses.replace(fourail.paper_wheel(), position=-2.5)]
    ref = passby(track, _solve(track, wheels, 40.0, 20), [0.3], [0, 1, 3])
    st = SupercellTrack(track=track, cell=Supercell(bays=2))
    got = supercell_passby(st, _solve(st, wheels, 40.0, 40), [0.3], [0, 1, 3])
    bounds = {"ballast_force": 2e-4, "rail_displacement": 2e-4, "pad_force": 5e-3, "rail_velocity": 2e-2}
    for name, bound in bounds.items():
        a, b = getattr(ref, name), getattr(got, name)
        for i in range(a.shape[0]):
            fb = np.interp(ref.time_s, got.time_s, b[i])
            assert np.max(np.abs(fb - a[i])) <= bound * np.max(np.abs(a[i])), (name, i)
    assert np.allclose(got.static_ballast_force, ref.static_ballast_force, rtol=1e-5)
