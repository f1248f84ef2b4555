"""Moving-load receptances far from the load (long trains): the 1/d law of hysteretic damping, both methods.

With hysteretic damping the loss factor jumps at ``omega = 0``, so the
moving static load's field has an odd far field ``r_0(0; d) = A/d``: the
jump of the integrand at the load's wavenumber is that of the track's static
flexibility ``L/k_s + sum_{n != 0} H(n beta0, 0)``, and
``A = -Im[L/k_s(0-) + sum_{n != 0} H(n beta0, 0-)] / pi`` (the loss taken
with ``omega -> 0-``). The real-axis part of the residue method and every
panel of the quadrature integrate ``exp(i u d)`` exactly with the panels'
interpolants, and the legs are graded towards the real axis, so that the
offsets of a long train are as accurate as the near ones.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import fourail
from fourail.receptance.moving import moving_receptance
from fourail.settings import SolverSettings
from fourail.solver import InteractionSolver

SPEED = 40.0


def far_field_constant(track) -> float:
    """``A`` [m^2/N] of ``r_0(0; d) = A/d`` from the static flexibilities (no receptance code)."""
    sup, rail, L = track.support, track.rail, track.sleeper_spacing
    s = -1.0  # beta -> 0+ is omega = -beta c -> 0-
    flex = (1 / (sup.pad.stiffness * (1 + 1j * s * sup.pad.loss_factor))
            + 1 / (sup.ballast.stiffness * (1 + 1j * s * sup.ballast.loss_factor)))
    EI = rail.youngs_modulus * rail.second_moment * (1 + 1j * s * rail.loss_factor)
    kGA = rail.shear_coefficient * rail.shear_modulus * rail.area * (1 + 1j * s * rail.loss_factor)
    beta = np.arange(1, 400_000) * track.beta0
    lattice = 2 * np.sum(1 / (EI * beta**4) + 1 / (kGA * beta**2))
    return -float(np.imag(L * flex + lattice)) / math.pi


@pytest.mark.parametrize("d", [-1000.0, -300.0, -60.0, -20.0, 20.0, 60.0, 300.0, 1000.0])
def test_hysteretic_static_field_follows_its_far_field_law(d):
    """Found: r_0(0; -60 m) had the wrong sign and r_0(0; -300 m) was 1e-9 m/N; now within 1e-3 of A/d."""
    track = fourail.paper_track()
    r = moving_receptance(track, SPEED, [0.0], [0], d)[0, 0]
    A = far_field_constant(track)
    assert abs(r.real * d / A - 1.0) < 1e-3
    scale = abs(moving_receptance(track, SPEED, [0.0], [0], 0.0)[0, 0])
    assert abs(r.imag) < 1e-12 * scale  # Omega = 0 on a mirror-symmetric track: real


def test_sideband_orders_fall_like_the_rail_far_field():
    """Found: r_+-1(0; -300 m) was 4e-12 m/N; it is the 1/d field of the rail's lattice term, ~1e-16."""
    track = fourail.paper_track()
    r = moving_receptance(track, SPEED, [0.0], [-1, 1], -300.0)[0]
    assert np.all(np.abs(r) < 2e-15)


@pytest.mark.parametrize("kind", ["hysteretic", "viscous", "constant"])
@pytest.mark.parametrize("d", [-100.0, 20.0, 60.0])
def test_quadrature_and_residues_agree_far_from_the_load(d, kind):
    """Found: the quadrature was 0.7 % off at 20 m; both methods now agree (the quadrature to its tolerance)."""
    track = fourail.paper_track().with_damping(kind)
    w = [0.0, 2 * math.pi * 400.0]
    res = moving_receptance(track, SPEED, w, range(-2, 3), d)
    quad = moving_receptance(track, SPEED, w, range(-2, 3), d,
                             SolverSettings(method="quadrature", rtol=1e-10, extra_segments=60))
    scale = np.max(np.abs(moving_receptance(track, SPEED, w, range(-2, 3), 0.0)))
    assert np.max(np.abs(res - quad)) < 1e-8 * scale


@pytest.mark.parametrize("kind", ["viscous", "constant"])
def test_analytic_damping_has_no_far_field(kind):
    """Found: the quadrature gave -1.6e-10 m/N at 300 m with viscous damping; the fields decay exponentially.

    (At 100 m the waves the sleepers make the moving load radiate at c/L are still 5e-10 of max|r| with
    viscous damping, which is light at their 67 Hz; they are below 1e-12 from 150 m on.)"""
    track = fourail.paper_track().with_damping(kind)
    w = [0.0, 2 * math.pi * 300.0]
    scale = np.max(np.abs(moving_receptance(track, SPEED, w, [0], 0.0)))
    for d in (-1000.0, -300.0, 300.0, 1000.0):
        assert np.max(np.abs(moving_receptance(track, SPEED, w, range(-1, 2), d))) < 1e-12 * scale
    assert np.max(np.abs(moving_receptance(track, SPEED, w, [0], 150.0))) < 1e-12 * scale


@pytest.mark.parametrize("kind", ["hysteretic", "viscous", "constant"])
def test_two_wheels_300_m_apart_are_two_single_wheels(kind):
    """Found: wheels at 0 and -300 m gave the 66.7 Hz component 6.3 % low with hysteretic damping.

    Viscous and constant: each wheel's force within 1e-6 of a single wheel's. Hysteretic: the far-field
    coupling shifts each wheel's mean rail displacement by A W/d (6.8e-7 m here) and its forces by less
    than 1e-5 of the largest dynamic component."""
    track = fourail.paper_track().with_damping(kind)
    wheel = fourail.paper_wheel()
    one = InteractionSolver(track, wheel, SPEED, 30).solve()
    two = InteractionSolver(track, [fourail.paper_wheel(position=0.0), fourail.paper_wheel(position=-300.0)],
                            SPEED, 30).solve()
    P1 = one.coefficients[:, 0]
    dynamic = np.abs(P1).copy()
    dynamic[0, 30] = 0.0
    for l in (0, 1):
        change = np.max(np.abs(two.coefficients[:, l] - P1)) / dynamic.max()
        assert change < (1e-5 if kind == "hysteretic" else 1e-6)
    if kind == "hysteretic":
        shift = far_field_constant(track) * wheel.static_load / 300.0  # wheel 1 is 300 m behind wheel 0
        got = two.mean_rail_displacement - one.mean_rail_displacement
        assert got.real == pytest.approx([shift, -shift], rel=1e-3)
