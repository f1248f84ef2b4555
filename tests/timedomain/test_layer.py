"""The absorbing layers at the model ends: reflection of a broadband pulse."""

import numpy as np
import pytest

import fourail
from fourail.timedomain import TimeDomainSettings
from fourail.timedomain.model import AbsorbingLayer, BandedSPD, TrackModel

TRACK = fourail.paper_track(damping="viscous")
DT = 1.6e-5


def pulse_history(first_sleeper, bays, layer, x_probe, duration):
    """Rail displacement at `x_probe` after a 0-3 kHz force pulse at x = 0.3 m (Newmark, as the model)."""
    model = TrackModel(TRACK, first_sleeper=first_sleeper, bays=bays, elements_per_bay=10, absorbing_layer=layer)
    solver = BandedSPD(model.K + 4 / DT**2 * model.M + 2 / DT * model.C)
    n = model.n_dof
    u, v, a = np.zeros(n), np.zeros(n), np.zeros(n)
    src = model.w_dof[np.argmin(np.abs(model.x_nodes - 0.3))]
    probe = model.w_dof[np.argmin(np.abs(model.x_nodes - x_probe))]
    tau = 1.0 / 3000.0
    out = np.empty(int(duration / DT))
    for i in range(out.size):
        f = np.zeros(n)
        f[src] = 1e3 * np.exp(-((((i + 1) * DT) - 4 * tau) / tau) ** 2)
        un = solver.solve(f + model.M @ (4 / DT**2 * u + 4 / DT * v + a) + model.C @ (2 / DT * u + v))
        an = 4 / DT**2 * (un - u) - 4 / DT * v - a
        v, a, u = v + DT / 2 * (a + an), an, un
        out[i] = u[probe]
    return out


def _reflection(duration, margin_bays=10):
    layer = TimeDomainSettings().absorbing_layer
    # reference: no layer, ends so far away that nothing returns within `duration`
    # (fastest waves ~2 km/s in the rail, the pulse is weak beyond)
    far = int(np.ceil(2100.0 * duration / 2 / TRACK.sleeper_spacing))
    ref = pulse_history(-far, 2 * far, AbsorbingLayer(bays=0), -margin_bays * TRACK.sleeper_spacing, duration)
    first = -margin_bays - layer.bays
    model = pulse_history(first, 2 * (margin_bays + layer.bays), layer, first * TRACK.sleeper_spacing + layer.bays * TRACK.sleeper_spacing, duration)
    return np.max(np.abs(model - ref)) / np.max(np.abs(ref))


def test_default_layer_reflects_less_than_its_design_bound():
    """What returns from the default layer is below `layer_reflection` (0.5 %) of the incident pulse.

    Measured at the layer entrance 6 m from the source as the difference to a
    track so long that no reflection arrives in 60 ms, enough for the fast
    (high-frequency) waves to cross the 15 m layer and return; the slow test
    waits 0.25 s for the low-frequency ones. Measured 0.31 % in both.
    """
    assert _reflection(0.06) < TimeDomainSettings().layer_reflection


@pytest.mark.slow
def test_default_layer_reflects_less_than_its_design_bound_long():
    """As above over 0.25 s, which also catches the slow, low-frequency reflections."""
    assert _reflection(0.25) < TimeDomainSettings().layer_reflection
