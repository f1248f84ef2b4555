"""The free-rail tail of the wavenumber quadrature against an independent adaptive integral.

At creeping speeds ``beta = Omega/c`` (where ``omega = Omega - beta c`` and with
it the sign of the hysteretic loss term change) lies far beyond the
integrated segments, inside the tail. With the moduli frozen at the cut-off
the tail missed the flipped loss beyond that point: Im r_0 off by
``eta/(pi Omega kappa A G)`` per m/s, 7e-7 of max|r| at 0.24 m/s and
1140 Hz, which made the quadrature, not the residues, wrong in the
creeping-speed comparison. With viscous damping the loss term overtakes the
stiffness at ``t = B/beta ~ eta B c/omega_ref``, unresolved by a 48-node rule.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import fourail
from fourail.receptance._beam import BeamProperties, receptance
from fourail.receptance._kernel import free_rail_tail

TRACK = fourail.paper_track()


def _adaptive_tail(track, c, Om, B, d):
    """(1/2pi) int_{|beta| > B} H(beta, Omega - beta c) e^{i beta d} by QUADPACK, cut at omega = 0.

    d = 0: in ``t = B/|beta|`` on 80 geometric pieces of ``[1e-16, 1]`` plus the
    cut (adaptive 21-point Kronrod; the part below 1e-16 is ``O(1e-32)``).
    d != 0: composite Gauss-Legendre in beta, panels resolving the oscillation.
    """
    def h(beta):
        bp = BeamProperties(track, np.array([Om - beta * c]))
        return complex(receptance(bp, np.array([beta]))[0])

    total = 0.0 + 0.0j
    for sign in (1.0, -1.0):
        cuts = [B] + ([sign * Om / c] if sign * Om > B * c else [])
        if d == 0.0:
            pts = sorted(set(np.geomspace(1e-16, 1.0, 81)) | {B / x for x in cuts})
            for lo, hi in zip(pts[:-1], pts[1:]):
                for part, unit in ((np.real, 1.0), (np.imag, 1j)):
                    v, _ = quad(lambda t, part=part: part(h(sign * B / t) * B / t**2), lo, hi,
                                epsabs=0.0, epsrel=1e-13, limit=200)
                    total += unit * v
            continue
        # d != 0: 16-point Gauss-Legendre panels of width 25 rad/m (beta d <= 1.25 rad per panel) up to
        # 4e6 rad/m; the oscillating remainder beyond is below 2 |H(X)|/|d| = 1e-20 m/N (checked)
        x, w = np.polynomial.legendre.leggauss(16)
        X = 4e6
        for lo, hi in zip(cuts, cuts[1:] + [X]):
            e = np.linspace(lo, hi, int(math.ceil((hi - lo) / 25.0)) + 1)
            mid, hw = 0.5 * (e[1:] + e[:-1]), 0.5 * (e[1:] - e[:-1])
            beta = sign * (mid[:, None] + hw[:, None] * x[None, :]).ravel()
            bp = BeamProperties(track, Om - beta * c)
            total += np.sum((hw[:, None] * w[None, :]).ravel() * receptance(bp, beta) * np.exp(1j * beta * d))
        assert 2.0 * abs(h(sign * X)) / abs(d) < 1e-6 * abs(total)
    return total / (2.0 * math.pi)


@pytest.mark.parametrize("d", [0.0, 0.05])
def test_hysteretic_tail_flips_its_loss_where_omega_changes_sign(d):
    """0.24 m/s, 1140 Hz: the tail (cut-off 24.5 zones out) holds beta = Omega/c = 3e4 rad/m."""
    c, Om = 0.24, 2 * math.pi * 1140.0
    B = 24.5 * TRACK.beta0
    got = free_rail_tail(TRACK, c, Om, -B, B, d)
    ref = _adaptive_tail(TRACK, c, Om, B, d)
    if d == 0.0:
        # the frozen-moduli tail was off by ~ eta c/(pi Omega GA) = 4e-16 m/N, 1e-4 of the tail
        flip = TRACK.rail.loss_factor * c / (math.pi * Om * TRACK.rail.shear_stiffness)
        assert abs(got - ref) < 1e-3 * flip
        assert abs(got - ref) < 1e-7 * abs(ref)
    else:  # the oscillation leaves a tail 100 times smaller; the frozen one was 7e-6 of it off
        assert abs(got - ref) < 2e-6 * abs(ref)


@pytest.mark.parametrize("c,f", [(0.41, 1807.0), (0.1, 300.0), (40.0, 500.0)])
def test_viscous_tail_at_zero_offset_resolves_the_growing_loss_term(c, f):
    """Viscous damping, d = 0: the numerical tail equals the adaptive integral to 1e-9 of it."""
    track = TRACK.with_damping("viscous", 100.0)
    Om = 2 * math.pi * f
    B = 24.5 * track.beta0
    got = free_rail_tail(track, c, Om, -B, B, 0.0)
    ref = _adaptive_tail(track, c, Om, B, 0.0)
    assert abs(got - ref) < 1e-9 * abs(ref)
