"""Energy conservation of the Newmark integration and dissipation by the track's dashpots."""

import numpy as np
import pytest

import fourail
from fourail.roughness import Harmonic
from fourail.timedomain import AbsorbingLayer, TimeDomainSettings, simulate

TRACK = fourail.paper_track(damping="viscous")
# a standing wheel at mid-span; the roughness under it is faded in over 5 ms, which sets the
# wheel and track vibrating, then the system is autonomous for 20 ms
ROUGH = Harmonic(amplitude=20e-6, wavelength=1.0)
WHEEL = fourail.paper_wheel(position=0.3)


def _run(undamped, contact):
    settings = TimeDomainSettings(
        elements_per_bay=10,
        undamped=undamped,
        record_energy=True,
        lead_in_time=0.005,
        max_frequency=2000.0,
        margin_bays=20,
        absorbing_layer=AbsorbingLayer(bays=0) if undamped else AbsorbingLayer(),
    )
    return simulate(TRACK, WHEEL, 0.0, roughness=ROUGH, contact=contact, duration=0.02, settings=settings)


@pytest.mark.parametrize("contact", ["linear", "hertz"])
def test_undamped_system_conserves_energy(contact):
    """The trapezoidal rule conserves the energy of an undamped linear system exactly.

    The contact is solved implicitly at the new time level, so with the
    linear spring only round-off remains: 1e-9 of the vibration energy put
    in by the roughness. For the Hertz spring the rule is not exactly
    conservative; its energy error is of order (omega dt)^2 times the
    nonlinear part of the spring energy, below 1e-3 of the vibration energy here.
    """
    res = _run(True, contact)
    e = res.energy
    injected = abs(e[res.window_start] - e[0])
    assert injected > 0.0
    drift = np.ptp(e[res.window])
    assert drift < (1e-9 if contact == "linear" else 1e-3) * injected


def test_damped_track_dissipates_energy_monotonically():
    """With the dashpots the energy never grows once the excitation is constant (0.0 tolerance up to round-off)."""
    res = _run(False, "linear")
    e = res.energy[res.window]
    assert np.all(np.diff(e) <= 1e-12 * np.abs(e).max())
    assert e[-1] < e[0]
