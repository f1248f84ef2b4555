"""Beam elements of the time-domain model: exactness against beam theory."""

import numpy as np
import pytest

import fourail
from fourail.timedomain.elements import (
    element_bubble_flexibility,
    element_mass,
    element_stiffness,
    shape_functions,
    shear_parameter,
)

RAIL = fourail.paper_track(damping="viscous").rail

# 5-point Gauss-Legendre rule on [0, 1]: exact for the element's polynomials (degree <= 9).
_GX, _GW = np.polynomial.legendre.leggauss(5)
_GX, _GW = 0.5 * (_GX + 1.0), 0.5 * _GW


def element_stiffness_by_quadrature(bending_stiffness, shear_stiffness, length):
    """Stiffness from the strain energy of the shape functions (test oracle of `element_stiffness`).

    ``K = int EI psi'^T psi' + kappa G A gamma^T gamma dx`` with ``gamma = w' - psi``.
    For Euler-Bernoulli (``shear_stiffness=None``) ``psi = w'``.
    """
    h = float(length)
    phi = shear_parameter(bending_stiffness, shear_stiffness, h)
    nw, dnw, npsi, dnpsi = shape_functions(_GX, h, phi)
    wq = _GW * h
    k = bending_stiffness * np.einsum("q,qi,qj->ij", wq, dnpsi, dnpsi)
    if shear_stiffness is not None:
        g = dnw - npsi
        k += shear_stiffness * np.einsum("q,qi,qj->ij", wq, g, g)
    return k
EI, GA = RAIL.bending_stiffness, RAIL.shear_stiffness


@pytest.mark.parametrize("shear", [GA, None], ids=["timoshenko", "euler-bernoulli"])
@pytest.mark.parametrize("h", [0.006, 0.06, 0.6])
def test_closed_form_stiffness_is_the_strain_energy_of_the_shape_functions(shear, h):
    """K from the closed form equals int EI psi'^2 + kGA gamma^2 with the same shape functions."""
    k = element_stiffness(EI, shear, h)
    kq = element_stiffness_by_quadrature(EI, shear, h)
    # Gauss quadrature is exact for these polynomials: only round-off remains
    assert np.max(np.abs(k - kq)) <= 1e-12 * np.max(np.abs(k))


@pytest.mark.parametrize("h", [0.06, 0.6])
def test_shape_functions_solve_the_static_timoshenko_equations(h):
    """Constant shear force and EI psi'' = -kGA (w' - psi): the element is exact for nodal loads."""
    phi = shear_parameter(EI, GA, h)
    xi = np.linspace(0.0, 1.0, 7)
    nw, dnw, npsi, dnpsi = shape_functions(xi, h, phi)
    gamma = dnw - npsi  # shear strain per unit nodal DOF
    # shear strain constant along the element
    assert np.allclose(gamma, gamma[0], rtol=0, atol=1e-12 * np.abs(gamma).max())
    # EI psi'' (constant for quadratic psi) balances the shear force
    eps = 1e-4
    d2psi = (shape_functions(xi[1:-1] + eps, h, phi)[3] - shape_functions(xi[1:-1] - eps, h, phi)[3]) / (2 * eps * h)
    assert np.allclose(EI * d2psi, -GA * gamma[1:-1], rtol=1e-6, atol=1e-6 * np.abs(GA * gamma).max())


def test_one_element_cantilever_tip_deflection_is_exact():
    """Tip deflection P l^3/(3 EI) + P l/(kGA) of a Timoshenko cantilever with a single element."""
    ell, p = 0.6, 1e5
    k = element_stiffness(EI, GA, ell)[2:, 2:]  # clamp node 1
    w_tip = np.linalg.solve(k, [p, 0.0])[0]
    exact = p * ell**3 / (3 * EI) + p * ell / GA
    assert w_tip == pytest.approx(exact, rel=1e-12)


@pytest.mark.parametrize("shear", [GA, None], ids=["timoshenko", "euler-bernoulli"])
def test_consistent_mass_moves_the_whole_mass_rigidly(shear):
    """A rigid translation has kinetic energy of mass rho A h; a rigid rotation rho A h^3/12 + rho I h."""
    h = 0.06
    rho_i = RAIL.density * RAIL.second_moment if shear else 0.0
    m = element_mass(RAIL.mass_per_length, rho_i, EI, shear, h)
    t = np.array([1.0, 0.0, 1.0, 0.0])
    assert t @ m @ t == pytest.approx(RAIL.mass_per_length * h, rel=1e-12)
    # rigid rotation about the element centre: w = x - h/2, psi = 1
    r = np.array([-h / 2, 1.0, h / 2, 1.0])
    assert r @ m @ r == pytest.approx(RAIL.mass_per_length * h**3 / 12 + rho_i * h, rel=1e-12)


def test_bubble_flexibility_is_the_clamped_beam_deflection_under_the_load():
    """Mid-element: P h^3/(192 EI) + P h/(4 kGA) (guided half-cantilevers); Euler-Bernoulli a^3 b^3/(3 EI h^3)."""
    h = 0.06
    b_mid = element_bubble_flexibility([0.5], EI, GA, h)[0]
    assert b_mid == pytest.approx(h**3 / (192 * EI) + h / (4 * GA), rel=1e-12)
    xi = np.array([0.1, 0.3, 0.77])
    a, b = xi * h, (1 - xi) * h
    assert np.allclose(element_bubble_flexibility(xi, EI, None, h), a**3 * b**3 / (3 * EI * h**3), rtol=1e-12)
    assert np.all(element_bubble_flexibility([0.0, 1.0], EI, GA, h) == 0.0)
