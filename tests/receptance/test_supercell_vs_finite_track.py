"""The super-cell receptances against a brute-force finite track (2 000 explicit supports and dampers, solved
directly; `tests/reference/finite_track.py`, written independently of the frequency-domain code)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.components.supercell import RailDamper, Supercell, SupercellTrack
from fourail.receptance.supercell import supercell_transfer_receptance
from tests.reference.finite_track import finite_track_receptance

TRACK = fourail.paper_track()
OMEGA = 2 * np.pi * np.array([20.0, 50.0, 100.0, 250.0, 500.0, 800.0, 1000.0, 1250.0, 2000.0, 3000.0])


def _explicit(st: SupercellTrack, cells: int):
    """The super-cell track written out: `cells` super-cells either side of x = 0, every support and damper."""
    supports, dampers = [], []
    for c in range(-cells, cells):
        origin = c * st.length
        for j, x in enumerate(st.sleeper_positions):
            s = st.support(j)
            supports.append((origin + x, s.pad.stiffness, s.pad.loss_factor, s.sleeper_mass, s.ballast.stiffness,
                             s.ballast.loss_factor))
        for d in st.cell.dampers:
            dampers.append((origin + d.position, d.mass, d.stiffness, d.loss_factor))
    return supports, dampers


def _compare(st: SupercellTrack, load: float, response: np.ndarray) -> float:
    cells = int(np.ceil(1000 * TRACK.sleeper_spacing / st.length))  # about 2 000 supports
    supports, dampers = _explicit(st, cells)
    ref = finite_track_receptance(TRACK.rail, supports, dampers, OMEGA, load, response)
    got = supercell_transfer_receptance(st, OMEGA, response, load)
    return float(np.max(np.abs(got - ref) / np.max(np.abs(ref), axis=1, keepdims=True)))


HANGING = dataclasses.replace(TRACK.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
DAMPER = RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35)


@pytest.mark.parametrize("name, cell, load", [
    ("hanging sleeper, S = 5, load over it", Supercell(bays=5, supports=((0, HANGING),)), 0.0),
    ("hanging sleeper, S = 5, load at mid-span of bay 2", Supercell(bays=5, supports=((0, HANGING),)), 1.5),
    ("dampers at mid-span, S = 1", Supercell(bays=1, dampers=(DAMPER,)), 0.3),
    ("dampers at mid-span of bay 0, S = 2", Supercell(bays=2, dampers=(DAMPER,)), 0.9),
    ("uneven bays, soft pad, two dampers, S = 3",
     Supercell(bays=3, spacings=(0.55, 0.6, 0.7),
               supports=((1, dataclasses.replace(TRACK.support, pad=fourail.Spring(stiffness=1.2e8, loss_factor=0.2))),),
               dampers=(DAMPER, RailDamper(position=1.4, mass=2.0, stiffness=4e7, loss_factor=0.2))), 0.2),
])
def test_point_and_transfer_receptances_equal_the_finite_track(name, cell, load):
    """Point and transfer receptances (to 12 m either side) within 1e-8 of the finite track's largest at each frequency,
    20 Hz-3 kHz (measured 1.4e-10 to 2.2e-10; the requirement is 1e-4)."""
    st = SupercellTrack(track=TRACK, cell=cell)
    response = load + np.array([0.0, 0.3, -0.45, 1.2, -2.1, 4.0, 7.35, -12.0])
    assert _compare(st, load, response) < 1e-8, name
