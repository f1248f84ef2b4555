"""Pass-by responses against fourail's own time-domain model (every sleeper explicit; viscous or causal damping
both sides).

The time-domain model follows the wheels and records, over its last period
``L/c`` of steady state, the rail displacement at every node and the
displacement and velocity of every sleeper (``settings.record_field_from``).
The steady state repeats every bay, ``w(x + L, t + L/c) = w(x, t)``, so that
field holds the whole fixed-point history: ``w(x0, tau + nL/c) = w(x0 - nL, tau)``
and ``F_B(x_j, tau) = F_B(0, tau - x_j/c)``, within the 25 bays the model keeps
around the wheels (compared over +-15 bays of the field). The dynamic part is the response minus the static
influence line ``k sum_l W_l alpha(x, a_l + ct; 0)``.
"""

from __future__ import annotations

import pytest

import fourail
from fourail.reproduce.track_checks import passby_against_timedomain


def _compare(wheels, c, harmonics):
    return passby_against_timedomain(wheels, c, harmonics)


def test_one_wheel_40_m_s_against_time_domain():
    """One paper wheel, 40 m/s, smooth rail: rail at mid-span and ballast force of a sleeper within 1 % of their peak dynamic parts."""
    rail, ballast = _compare(fourail.paper_wheel(), 40.0, harmonics=20)
    assert rail < 0.01 and ballast < 0.01, (rail, ballast)


@pytest.mark.slow
@pytest.mark.parametrize("vehicle, c", [("wheel", 40.0), ("wheel", 80.0), ("locomotive", 40.0), ("locomotive", 80.0)])
def test_against_time_domain(vehicle, c):
    """One wheel and the four-wheel locomotive at 40 and 80 m/s: within 1 % of the peak dynamic parts (the
    locomotive at 80 m/s: 0.58 % / 0.11 %, 1.13 % / 1.47 % while the pass-by cut every wheel's series at 30
    bays and so left out the waves the rear bogie radiates, 1.1 % of the peak 30-36 bays away)."""
    wheels = fourail.paper_wheel() if vehicle == "wheel" else fourail.paper_locomotive()
    rail, ballast = _compare(wheels, c, harmonics=30)
    assert rail < 0.01 and ballast < 0.01, (rail, ballast)


def test_causal_one_wheel_40_m_s_against_time_domain():
    """The pass-by's default law (causal: Maxwell arms in both models, the Fourier side by the residue fields with
    the lower closure beside the arms' poles): rail at mid-span and the sleeper's displacement within 1 % of their
    peak dynamic parts (measured 0.16 % and 0.01 %)."""
    rail, sleeper = passby_against_timedomain(fourail.paper_wheel(), 40.0, 20, damping="causal")
    assert rail < 0.01 and sleeper < 0.01, (rail, sleeper)


@pytest.mark.slow
@pytest.mark.parametrize("vehicle, c", [("wheel", 80.0), ("locomotive", 40.0)])
def test_causal_against_time_domain(vehicle, c):
    wheels = fourail.paper_wheel() if vehicle == "wheel" else fourail.paper_locomotive()
    rail, sleeper = passby_against_timedomain(wheels, c, harmonics=30, damping="causal")
    assert rail < 0.01 and sleeper < 0.01, (rail, sleeper)
