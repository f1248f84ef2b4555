"""The finite-track reference (`tests.reference.finite_track`): exact limits, then the periodic track.

Checks, from the most independent to the comparison with fourail:

* the element matrix is symmetric (reciprocity of one segment);
* statics: a beam on two springs (statically determinate, exact), and the
  Winkler beam as the limit of closely spaced supports;
* dynamics of the bare rail against the closed-form receptance of the free
  infinite Euler-Bernoulli and Timoshenko beams;
* reciprocity of the whole assembly with irregular supports and dampers;
* convergence with the number of supports;
* the uniform paper track against fourail's periodic receptance, and a
  hanging sleeper and a single damper against the exact rank-one update of
  that periodic receptance;
* the physics of a hanging sleeper and of tuned rail dampers.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.receptance.transfer import transfer_receptance

from .finite_track import (
    beam_element_stiffness,
    damper_stiffness,
    finite_track_receptance,
    support_stiffness,
    supports_from_track,
    uniform_supports,
)

TWO_PI = 2 * np.pi
RIGID = 1e20  # a ballast stiffness [N/m] standing for a rigid connection


def rel(a, b):
    """Largest relative difference ``|a/b - 1|``."""
    return float(np.max(np.abs(np.asarray(a) / np.asarray(b) - 1.0)))


@pytest.fixture(scope="module")
def track():
    return fourail.paper_track()


def euler_bernoulli(rail):
    return dataclasses.replace(rail, theory="euler-bernoulli")


# ---------------------------------------------------------------------------
# one element, statics, the bare rail
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_element_stiffness_is_symmetric(track, theory):
    """The condensed transfer matrix is a symmetric stiffness, from 0 Hz to above the shear cut-on.

    For element lengths up to ``|k| h = 1.5`` (the assembly uses ``<= 1``); far
    beyond, near the clamped-clamped resonances of the element (first at
    ``|k| h = 4.73``), the condensation loses digits.
    """
    rail = dataclasses.replace(track.rail, theory=theory)
    for h, f_max in ((1e-3, 6000.0), (0.05, 6000.0), (0.13, 6000.0), (0.3, 3000.0), (0.6, 1000.0)):
        omega = TWO_PI * np.array([0.0, 1.0, 0.1 * f_max, 0.5 * f_max, f_max])
        k = beam_element_stiffness(rail, h, omega)
        assert np.max(np.abs(k - k.transpose(0, 2, 1))) <= 1e-12 * np.max(np.abs(k))


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_static_beam_on_two_springs(track, theory):
    """A free-free beam on two end springs is statically determinate: each spring takes half the load.

    Load ``P = 1`` at mid-length ``l/2``: ``w(x) = 1/(2k) + x(3l^2 - 4x^2)/(48 EI)
    + x/(2 kGA)`` for ``x <= l/2`` (the last term for Timoshenko only) and
    symmetric; exact, so the tolerance is rounding.
    """
    rail = dataclasses.replace(track.rail, theory=theory)
    ei = rail.youngs_modulus * rail.second_moment
    kga = rail.shear_coefficient * rail.shear_modulus * rail.area
    length, k = 2.0, 1e8
    supports = [(0.0, k, 0.0, 0.0, RIGID, 0.0), (length, k, 0.0, 0.0, RIGID, 0.0)]
    x = np.array([0.0, 0.3, 0.7, 1.0, 1.55, 2.0])
    w = finite_track_receptance(rail, supports, [], [0.0], 1.0, x, rail_ends=(0.0, length))
    s = np.minimum(x, length - x)
    exact = 1 / (2 * k) + s * (3 * length**2 - 4 * s**2) / (48 * ei)
    if theory == "timoshenko":
        exact = exact + s / (2 * kga)
    assert np.all(w.imag == 0.0)
    assert rel(w[0], exact) < 1e-10


def test_static_winkler_limit(track):
    """Closely spaced supports of ``k_s = s L`` tend to the Winkler foundation ``s`` [N/m^2], as ``L^4``.

    Euler-Bernoulli rail, static and at 0.01 rad/s: ``w(0) = 1/(8 EI beta^3)``,
    ``w(x) = w(0) e^{-beta x} (cos beta x + sin beta x)``, ``beta^4 = s/(4 EI)``,
    with ``s`` the paper track's static support stiffness per metre and
    ``EI`` complex at 0.01 rad/s (hysteretic: the rail's loss factor acts at
    any ``omega > 0``; the inertia term ``rho A omega^2 / s`` is 1e-10). The
    load above a support and at mid-span; the discreteness error, measured
    2.0e-6 at ``L = 0.1`` m, falls 16-fold when ``L`` is halved.
    """
    rail = euler_bernoulli(track.rail)
    omega = np.array([0.0, 0.01])
    ei = rail.youngs_modulus * rail.second_moment * (1 + 1j * rail.loss_factor * np.sign(omega))[:, None]
    s = track.static_support_stiffness() / track.sleeper_spacing
    beta = (s / (4 * ei)) ** 0.25
    x = np.array([0.0, 1.0, 2.0])
    exact = np.exp(-beta * x) * (np.cos(beta * x) + np.sin(beta * x)) / (8 * ei * beta**3)
    errors = []
    for spacing in (0.2, 0.1):
        sup = uniform_supports(int(round(40 / spacing)), spacing, s * spacing, 0.0, 0.0, RIGID, 0.0)
        w = finite_track_receptance(rail, sup, [], omega, 0.0, x)
        mid = finite_track_receptance(rail, sup, [], omega, spacing / 2, spacing / 2 + x)
        errors.append(max(rel(w, exact), rel(mid, exact)))
    assert errors[1] < 1e-5
    assert 12 < errors[0] / errors[1] < 20


def _infinite_beam(rail, omega, x):
    """Closed-form receptance of the free infinite beam at distance ``x >= 0`` from the load (time factor ``e^{+i omega t}``).

    Euler-Bernoulli: ``w = a e^{-ikx} + b e^{-kx}``, ``w'(0) = 0``, ``EI w'''(0+) = 1/2``:
    ``w(x) = -i/(4 EI k^3) (e^{-ikx} - i e^{-kx})``, ``k^4 = rho A omega^2 / EI``.
    Timoshenko: ``w = sum a_j e^{lam_j x}`` with ``lam_j = -sqrt(mu_j)`` and
    ``EI kGA mu^2 + omega^2 (kGA rho I + EI rho A) mu + rho A omega^2 (rho I omega^2 - kGA) = 0``;
    ``psi_j = a_j r_j``, ``r_j = (kGA mu_j + rho A omega^2) / (kGA lam_j)``;
    ``psi(0) = 0`` and ``Q(0+) = kGA (w' - psi)(0+) = -1/2``.
    """
    c = 1 + 1j * rail.loss_factor * np.sign(omega)
    ei = rail.youngs_modulus * rail.second_moment * c
    rho_a = rail.density * rail.area
    om2 = omega[:, None] ** 2
    ei = ei[:, None]
    if rail.theory == "euler-bernoulli":
        k = (rho_a * om2 / ei) ** 0.25
        return -1j / (4 * ei * k**3) * (np.exp(-1j * k * x) - 1j * np.exp(-k * x))
    kga = (rail.shear_coefficient * rail.shear_modulus * rail.area * c)[:, None]
    rho_i = rail.density * rail.second_moment
    qa, qb, qc = ei * kga, om2 * (kga * rho_i + ei * rho_a), rho_a * om2 * (rho_i * om2 - kga)
    disc = np.sqrt(qb**2 - 4 * qa * qc)
    mu = np.stack([(-qb + disc) / (2 * qa), (-qb - disc) / (2 * qa)])
    lam = np.sqrt(mu)
    lam = np.where(lam.real > 0, -lam, lam)
    r = (kga * mu + rho_a * om2) / (kga * lam)
    # a1 r1 + a2 r2 = 0, kGA (a1 (lam1 - r1) + a2 (lam2 - r2)) = -1/2
    det = r[1] * (lam[0] - r[0]) - r[0] * (lam[1] - r[1])
    a1 = -0.5 / kga * r[1] / det
    a2 = 0.5 / kga * r[0] / det
    return a1 * np.exp(lam[0] * x) + a2 * np.exp(lam[1] * x)


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_bare_rail_against_infinite_beam(track, theory):
    """A 400 m free rail (loss factor 0.1, no support) loaded at its centre is the infinite beam to 1e-6.

    The waves reflected at the ends come back attenuated by ``exp(-2 Im(k) 200 m)``,
    below 1e-8 from 200 Hz up (measured 1e-9 Timoshenko, 5e-9 Euler-Bernoulli,
    both at 200 Hz: the reflections).
    """
    rail = dataclasses.replace(track.rail, theory=theory, loss_factor=0.1)
    f = np.geomspace(200.0, 3000.0, 15)
    x = np.array([0.0, 0.3, 1.0, 2.7])
    w = finite_track_receptance(rail, [], [], TWO_PI * f, 0.0, x, rail_ends=(-200.0, 200.0))
    assert rel(w, _infinite_beam(rail, TWO_PI * f, x)) < 1e-6


# ---------------------------------------------------------------------------
# reciprocity and convergence
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
@pytest.mark.parametrize("damping", ["hysteretic", "viscous"])
def test_reciprocity_irregular_track(track, theory, damping):
    """``alpha(load a, response b) = alpha(load b, response a)`` on an irregular track with dampers, to 1e-10.

    Support positions jittered by up to 5 cm, pad and ballast stiffness
    varying by a factor 2, one hanging sleeper, dampers at random places;
    the two load positions are on no support.
    """
    rng = np.random.default_rng(1)
    rail = dataclasses.replace(track.rail, theory=theory)
    n = 300
    x = 0.6 * (np.arange(n) - n // 2) + rng.uniform(-0.05, 0.05, n)
    supports = [
        (xj, 3.5e8 * rng.uniform(0.5, 2), 0.25, 162.0, 5e7 * rng.uniform(0.5, 2), 1.0) for xj in x
    ]
    supports[n // 2 + 3] = (x[n // 2 + 3], 3.5e8, 0.25, 162.0, 5e3, 1.0)
    dampers = [(xd, 3.0, 1.2e8 * rng.uniform(0.7, 1.3), 0.35) for xd in rng.uniform(-20, 20, 30)]
    a, b = 1.37, -4.21
    omega = TWO_PI * np.array([0.0, 20.0, 200.0, 1000.0, 2500.0])
    from_a = finite_track_receptance(rail, supports, dampers, omega, a, [a, b], damping=damping)
    from_b = finite_track_receptance(rail, supports, dampers, omega, b, [a, b], damping=damping)
    assert rel(from_a[:, 1], from_b[:, 0]) < 1e-10


def test_convergence_with_number_of_supports(track):
    """Mid-track receptances of the paper track with 1000 and 2000 supports agree to 1e-6 from 100 Hz to 3 kHz.

    The waves reflected at the ends, 300 m away, have decayed by far more
    than 120 dB (the measured change is ~4e-14, rounding).
    """
    f = np.geomspace(100.0, 3000.0, 100)
    x = [0.0, 0.3, 3.0]
    a1000 = finite_track_receptance(track.rail, supports_from_track(track, 1000), [], TWO_PI * f, 0.0, x)
    a2000 = finite_track_receptance(track.rail, supports_from_track(track, 2000), [], TWO_PI * f, 0.0, x)
    assert rel(a2000, a1000) < 1e-6


# ---------------------------------------------------------------------------
# against fourail's periodic (infinite) track
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def paper_finite(track):
    """The paper track on 1000 supports, 50 Hz to 3 kHz: loads above a sleeper (0) and at mid-span (0.3 m)."""
    f = np.geomspace(50.0, 3000.0, 100)
    x = np.array([0.0, 0.3, 0.6, 0.9, 3.0, 10.2])
    sup = supports_from_track(track, 1000)
    return {
        "f": f,
        "x": x,
        "supports": sup,
        0.0: finite_track_receptance(track.rail, sup, [], TWO_PI * f, 0.0, x),
        0.3: finite_track_receptance(track.rail, sup, [], TWO_PI * f, 0.3, x),
    }


@pytest.mark.parametrize("load", [0.0, 0.3])
def test_paper_track_against_periodic(track, paper_finite, load):
    """Point and transfer receptances of the uniform paper track equal fourail's periodic ones to 1e-4 (measured 5e-10)."""
    f, x = paper_finite["f"], paper_finite["x"]
    periodic = transfer_receptance(track, TWO_PI * f, x, load)
    assert rel(paper_finite[load], periodic) < 1e-4


@pytest.mark.parametrize("variant", ["euler-bernoulli", "constant", "viscous"])
def test_paper_track_variants_against_periodic(track, variant):
    """Euler-Bernoulli rail and the constant and viscous damping kinds agree with the periodic track too."""
    if variant == "euler-bernoulli":
        periodic_track, kwargs = dataclasses.replace(track, rail=euler_bernoulli(track.rail)), {}
    else:
        periodic_track, kwargs = track.with_damping(variant), {"damping": variant}
    f = np.geomspace(50.0, 3000.0, 30)
    x = np.array([0.0, 0.3, 5.0])
    finite = finite_track_receptance(
        periodic_track.rail, supports_from_track(track, 1000), [], TWO_PI * f, 0.3, x, **kwargs
    )
    assert rel(finite, transfer_receptance(periodic_track, TWO_PI * f, x, 0.3)) < 1e-4


def _rank_one(periodic, x_mod, delta_k, omega, x, load):
    """Exact receptance after adding the stiffness `delta_k` at `x_mod` to the periodic track (Sherman-Morrison).

    ``G'(x, l) = G(x, l) - G(x, m) dk G(m, l) / (1 + dk G(m, m))``.
    """
    g_xm = transfer_receptance(periodic, omega, x, x_mod)
    g_ml = transfer_receptance(periodic, omega, x_mod, load)[:, 0]
    g_mm = transfer_receptance(periodic, omega, x_mod, x_mod)[:, 0]
    g_xl = transfer_receptance(periodic, omega, x, load)
    return g_xl - g_xm * (delta_k * g_ml / (1 + delta_k * g_mm))[:, None]


def _hanging(supports, x0, ballast):
    """Copy of `supports` with the ballast stiffness of the sleeper at `x0` replaced."""
    return [(s[0], s[1], s[2], s[3], ballast, s[5]) if s[0] == x0 else s for s in supports]


def test_hanging_sleeper(track, paper_finite):
    """A hanging sleeper (ballast 5e3 N/m at x = 0) raises the point receptance above it at low frequency.

    Statically by a factor 1.69 (measured; one support of 4.4e7 N/m lost
    out of ~3 that carry the load), 1.76 at 1-5 Hz and 2.2 at 50 Hz; above
    the lowered track resonance (about 100 Hz) the ratio falls below 1. The
    whole response equals the rank-one update of the periodic track to 1e-6
    (measured 3e-10).
    """
    rail = track.rail
    sup = _hanging(paper_finite["supports"], 0.0, 5e3)
    f_low = np.array([0.0, 1.0, 5.0, 20.0, 50.0])
    ratio = np.abs(
        finite_track_receptance(rail, sup, [], TWO_PI * f_low, 0.0, [0.0])
        / finite_track_receptance(rail, paper_finite["supports"], [], TWO_PI * f_low, 0.0, [0.0])
    )[:, 0]
    assert 1.6 < ratio[0] < 1.8
    assert np.all(ratio > 1.5)

    f, x = paper_finite["f"], paper_finite["x"]
    omega = TWO_PI * f
    s0 = paper_finite["supports"][len(sup) // 2]
    assert s0[0] == 0.0
    dk = support_stiffness(s0[1], s0[2], s0[3], 5e3, s0[5], omega) - support_stiffness(*s0[1:], omega)
    for load in (0.0, 0.3):
        finite = finite_track_receptance(rail, sup, [], omega, load, x)
        assert rel(finite, _rank_one(track, 0.0, dk, omega, x, load)) < 1e-6


DAMPER_MASS = 3.0
DAMPER_STIFFNESS = DAMPER_MASS * (TWO_PI * 1000.0) ** 2
DAMPER_LOSS = 0.35


def test_single_damper_rank_one(track, paper_finite):
    """One tuned damper at the mid-span x = 0.3 m: the exact rank-one update of the periodic track, to 1e-6."""
    f, x = paper_finite["f"], paper_finite["x"]
    omega = TWO_PI * f
    damper = [(0.3, DAMPER_MASS, DAMPER_STIFFNESS, DAMPER_LOSS)]
    finite = finite_track_receptance(track.rail, paper_finite["supports"], damper, omega, 0.0, x)
    dk = damper_stiffness(DAMPER_MASS, DAMPER_STIFFNESS, DAMPER_LOSS, omega)
    assert rel(finite, _rank_one(track, 0.3, dk, omega, x, 0.0)) < 1e-6


def test_rail_dampers_at_every_mid_span(track, paper_finite):
    """Dampers tuned to 1 kHz at every mid-span cut the transfer receptance 10 m away around 1 kHz.

    Measured (load above a sleeper, response 10.2 m away): -41 dB at
    900 Hz, -52 dB at 1 kHz, -20 dB at 1.1 kHz (but +18 dB at 500 Hz: the
    dampers' mass, 4 kg each there, lowers the cut-on of the rail on its
    pads, where the decay rate falls steeply, 9.9 to 8.1 dB/m). At 100 Hz a damper is its mass, ``m / (1 -
    (f/f_d)^2) = 3.03`` kg (5 kg/m, 8 % of the rail's): the point
    receptance changes by 0.7 % in magnitude (1.6 % as a complex number),
    but the small change of wavenumber accumulates over 10 m, where the
    transfer receptance is 57 dB below the point one and changes by 12 %
    (8 % in magnitude). Dampers of the same mass on a 1000 times stiffer
    spring (a rigid 3 kg) give the same response to 0.1 % (tested to 1 %)
    there.
    """
    rail, sup = track.rail, paper_finite["supports"]
    x_s = [s[0] for s in sup]
    tuned = [(x + 0.3, DAMPER_MASS, DAMPER_STIFFNESS, DAMPER_LOSS) for x in x_s[:-1]]
    rigid = [(x + 0.3, DAMPER_MASS, 1e3 * DAMPER_STIFFNESS, DAMPER_LOSS) for x in x_s[:-1]]
    f = np.array([100.0, 900.0, 1000.0, 1100.0])
    omega, x = TWO_PI * f, [0.0, 10.2]
    none = finite_track_receptance(rail, sup, [], omega, 0.0, x)
    with_tuned = finite_track_receptance(rail, sup, tuned, omega, 0.0, x)
    change_db = 20 * np.log10(np.abs(with_tuned / none))
    assert np.all(change_db[1:, 1] < -15.0)
    assert change_db[2, 1] < -40.0
    # 100 Hz: the damper is a mass
    assert abs(change_db[0, 0]) < 20 * np.log10(1.01)
    assert abs(change_db[0, 1]) < 1.0
    with_rigid = finite_track_receptance(rail, sup, rigid, omega[:1], 0.0, x)
    assert rel(with_tuned[:1], with_rigid) < 0.01
