"""Shared fixtures: the paper's track, wheel and locomotive, and solved default cases.

The solved cases are session-scoped: a test must not change them (results
are frozen data; a solver's caches only grow).
"""

from __future__ import annotations

import pytest

import fourail
from fourail.roughness import Harmonic
from fourail.solver import InteractionSolver


@pytest.fixture(scope="session")
def paper_track():
    """The track of the paper's Table 1 (hysteretic damping)."""
    return fourail.paper_track()


@pytest.fixture(scope="session")
def paper_wheel():
    """The paper's locomotive wheel at ``a = 0``."""
    return fourail.paper_wheel()


@pytest.fixture(scope="session")
def paper_locomotive():
    """The four wheels of the paper's locomotive."""
    return fourail.paper_locomotive()


@pytest.fixture(scope="session")
def default_solver(paper_track, paper_wheel):
    """One paper wheel at 40 m/s, K = 50 (the default case of ``fourail run``)."""
    return InteractionSolver(paper_track, paper_wheel, 40.0, 50)


@pytest.fixture(scope="session")
def default_result(default_solver):
    """The default case solved on a smooth rail."""
    return default_solver.solve()


@pytest.fixture(scope="session")
def harmonic_result(paper_track, paper_locomotive):
    """Two locomotive wheels at 40 m/s, K = 20, a 10 um harmonic of L/7.25 (N = 4), existence checked."""
    solver = InteractionSolver(paper_track, paper_locomotive[:2], 40.0, 20)
    return solver.solve(Harmonic(amplitude=10e-6, wavelength=0.6 / 7.25), check_existence=True)


@pytest.fixture(scope="session")
def quick_reproduction(tmp_path_factory):
    """One ``fourail reproduce --quick`` for the whole session (about a minute), every figure checked when saved.

    Returns ``(folder, problems)``: the output folder (``out/`` and
    ``docs/validation.md`` in it) and, per PNG written, the problems found
    by `tests.figure_checks.figure_problems` (unlabelled axes, overlapping
    tick labels).
    """
    from fourail.cli import main

    from .figure_checks import recording_saves

    folder = tmp_path_factory.mktemp("reproduction")
    docs = folder / "docs" / "validation.md"
    with pytest.MonkeyPatch.context() as mp, recording_saves(mp) as problems:
        assert main(["reproduce", "--quick", "--out", str(folder / "out"), "--docs", str(docs)]) == 0
    return folder, problems


class HangingSleeperRun:
    """A paper wheel at `speed` over a hanging sleeper (ballast 5 kN/m) every 5 bays, viscous damping, smooth rail:
    the super-cell track, the time-domain model's run (5 elements per bay, 60 margin bays, two periods, the last
    one's field recorded) and the Fourier-series solution to 1 kHz (``K = ceil(1 kHz S_L / c)`` of c/S_L)."""

    def __init__(self, speed: float = 40.0):
        import dataclasses
        import math
        import warnings

        from fourail.components.supercell import Supercell, SupercellTrack
        from fourail.timedomain import TimeDomainSettings, simulate

        self.speed = speed
        self.track = fourail.paper_track(damping="viscous")
        hang = dataclasses.replace(self.track.support, ballast=fourail.Spring(
            stiffness=5e3, loss_factor=self.track.support.ballast.loss_factor))
        self.cell = Supercell(bays=5, supports=((0, hang),))
        self.supercell = SupercellTrack(track=self.track, cell=self.cell)
        base = TimeDomainSettings(elements_per_bay=5, max_frequency=1000.0, lead_in_max_frequency=1000.0,
                                  margin_bays=60, record_field_from=self.supercell.length / self.speed)
        settings = dataclasses.replace(base, absorbing_layer=dataclasses.replace(base.absorbing_layer, bays=15))
        K = math.ceil(1000.0 * self.supercell.length / speed)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.timedomain = simulate(self.track, [fourail.paper_wheel()], self.speed, periods=2,
                                       settings=settings, cell=self.cell)
            self.fourier = InteractionSolver(self.supercell, fourail.paper_wheel(), self.speed, K).solve()

    def ballast_history(self, sleeper: int, reach: float):
        """``(t, F_B)``: the time-domain ballast force [N] of sleeper `sleeper` of every super-cell within `reach`
        [m] of the wheel, each at its time of the passage over sleeper `sleeper` of super-cell 0, sorted."""
        import numpy as np

        f, st, L = self.timedomain.field, self.supercell, self.track.sleeper_spacing
        sup = st.support(sleeper)
        kb, cb = sup.ballast.stiffness, self.track.damping.dashpot(sup.ballast.stiffness, sup.ballast.loss_factor)
        x_p = st.sleeper_positions[sleeper]
        ts, fb = [], []
        for i, tau in enumerate(f["time"]):
            xs = f["sleeper_x0"] + f["shift"][i] * L
            sel = (np.mod(np.round(xs / L).astype(int), st.cell.bays) == sleeper) & (np.abs(xs) <= reach)
            ts.append(tau - (xs[sel] - x_p) / self.speed)
            fb.append(kb * f["sleeper_w"][i, sel] + cb * f["sleeper_v"][i, sel])
        ts, fb = np.concatenate(ts), np.concatenate(fb)
        order = np.argsort(ts)
        return ts[order], fb[order]


@pytest.fixture(scope="session")
def hanging_sleeper_runs():
    """`HangingSleeperRun` at a speed [m/s], each speed made once per session."""
    made: dict = {}

    def at(speed: float) -> HangingSleeperRun:
        if speed not in made:
            made[speed] = HangingSleeperRun(speed)
        return made[speed]

    return at


@pytest.fixture(scope="session")
def hanging_sleeper_run(hanging_sleeper_runs):
    """`HangingSleeperRun` at 40 m/s (three test modules compare with it)."""
    return hanging_sleeper_runs(40.0)
