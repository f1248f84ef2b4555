"""The Filon-type weights of the real-axis quadrature: ``int g(u) exp(i u d) du`` on Gauss-Kronrod panels."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from fourail.receptance._gauss_kronrod import KRONROD_NODES, KRONROD_WEIGHTS, _panel_integrals, phase_weights


@functools.lru_cache(maxsize=1)
def _reference_rule():
    """1500 Gauss-Legendre nodes and weights (exact for the phase to ``|omega|`` ~ 2 900) and the Lagrange basis of
    the Kronrod nodes at them."""
    xk = KRONROD_NODES
    x, w = np.polynomial.legendre.leggauss(1500)
    basis = np.stack([np.prod([(x - xk[m]) / (xk[j] - xk[m]) for m in range(xk.size) if m != j], axis=0)
                      for j in range(xk.size)], axis=1)  # (nodes, 15)
    return x, w, basis


@pytest.mark.parametrize("omega", [0.0, 1e-9, 0.7, 12.0, 39.9, 40.1, 250.0, 2500.0])
def test_panel_integrals_are_exact_for_the_interpolating_polynomial(omega):
    """``int_{-1}^{1} l_j(x) e^{i omega x} dx`` of each Lagrange basis polynomial on the 15 Kronrod nodes
    against a 1500-node Gauss-Legendre rule of the polynomial times the phase (1e-12; both branches, the
    Gauss rule below 40 and integration by parts above)."""
    x, w, basis = _reference_rule()
    want = (w * np.exp(1j * omega * x)) @ basis
    got = _panel_integrals(np.array([omega]))[0]
    assert np.max(np.abs(got - want)) <= 1e-12 * max(1.0, np.max(np.abs(want)))


def test_phase_weights_integrate_a_smooth_function_at_any_offset():
    """A smooth ``g`` on 40 panels: the weights give ``int g e^{i u d} du`` of Gaussian ``g`` (closed form) within
    1e-10 of ``int |g|`` at offsets from 0 to far beyond the panels' resolution (mostly near and mostly far
    panels: both ways of forming them)."""
    edges = np.linspace(-8.0, 8.0, 41)
    hw, mid = 0.5 * np.diff(edges), 0.5 * (edges[1:] + edges[:-1])
    u = (mid[:, None] + hw[:, None] * KRONROD_NODES[None, :]).ravel()
    wt = (hw[:, None] * KRONROD_WEIGHTS[None, :]).ravel()
    g = np.exp(-u**2)
    for ds in (np.linspace(0.0, 0.5, 7), np.linspace(0.0, 6.0, 61)):
        got = phase_weights(u, wt, ds) @ g
        want = np.sqrt(np.pi) * np.exp(-ds**2 / 4.0)
        assert np.max(np.abs(got - want)) <= 1e-10 * np.sqrt(np.pi)
