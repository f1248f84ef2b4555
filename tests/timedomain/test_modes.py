"""Natural frequencies of a rail span: finite elements against Timoshenko beam theory."""

import numpy as np
import pytest
from scipy.linalg import eigh

import fourail
from fourail.timedomain.elements import element_mass, element_stiffness

RAIL = fourail.paper_track(damping="viscous").rail
L = 0.6


def analytic_pinned_pinned(n, timoshenko=True):
    """Frequency [Hz] of mode n of a simply supported span of length L.

    ``w = sin(kx)``, ``psi = cos(kx)``, ``k = n pi / L`` in paper Eqs. (1a-b):
    ``(kGA k^2 - rho A w^2)(EI k^2 + kGA - rho I w^2) = (kGA k)^2``.
    """
    k = n * np.pi / L
    ra, ri = RAIL.density * RAIL.area, RAIL.density * RAIL.second_moment
    ei, ga = RAIL.bending_stiffness, RAIL.shear_stiffness
    if not timoshenko:
        return k * k * np.sqrt(ei / ra) / (2 * np.pi)
    # quadratic in w^2: ra ri w^4 - (ra (ei k^2 + ga) + ri ga k^2) w^2 + ei ga k^4 = 0
    a, b, c = ra * ri, -(ra * (ei * k * k + ga) + ri * ga * k * k), ei * ga * k**4
    w2 = (-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)
    return np.sqrt(w2) / (2 * np.pi)


def fe_pinned_pinned(n_el, modes=2, timoshenko=True):
    h = L / n_el
    shear = RAIL.shear_stiffness if timoshenko else None
    rho_i = RAIL.density * RAIL.second_moment if timoshenko else 0.0
    ke = element_stiffness(RAIL.bending_stiffness, shear, h)
    me = element_mass(RAIL.mass_per_length, rho_i, RAIL.bending_stiffness, shear, h)
    n = 2 * (n_el + 1)
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    for e in range(n_el):
        d = slice(2 * e, 2 * e + 4)
        K[d, d] += ke
        M[d, d] += me
    free = [i for i in range(n) if i not in (0, n - 2)]  # w = 0 at both ends, psi free
    w2 = eigh(K[np.ix_(free, free)], M[np.ix_(free, free)], eigvals_only=True)[:modes]
    return np.sqrt(w2) / (2 * np.pi)


def test_first_pinned_pinned_frequency_is_near_the_papers():
    """The paper puts the first pinned-pinned frequency of its track at about 1070 Hz."""
    assert 1000 < analytic_pinned_pinned(1) < 1100


@pytest.mark.parametrize(
    "timoshenko, order, default_error",
    [(True, 2, 2e-3), (False, 4, 2e-4)],
    ids=["timoshenko", "euler-bernoulli"],
)
def test_span_frequencies_converge_to_beam_theory(timoshenko, order, default_error):
    """Consistent-mass elements converge from above (Rayleigh-Ritz) at the element's order.

    Euler-Bernoulli Hermite cubics: eigenvalue error O(h^4). The
    interdependent Timoshenko element has a constant shear strain per
    element, so its shear strain is O(h) accurate in a vibration mode and the
    frequencies converge as O(h^2) (it is exact only for static loads).
    Halving the mesh must cut the error by at least 0.8 * 2^order (0.8
    leaves room for the pre-asymptotic range of 3 elements). With 10
    elements per bay, the default mesh, the first pinned-pinned frequency
    is 0.16 % high for Timoshenko (1e-5 for Euler-Bernoulli); the bound
    checks the first mode.
    """
    exact = np.array([analytic_pinned_pinned(n, timoshenko) for n in (1, 2)])
    errors = []
    for n_el in (3, 6, 12):
        fe = fe_pinned_pinned(n_el, timoshenko=timoshenko)
        assert np.all(fe >= exact * (1 - 1e-12))
        errors.append((fe - exact) / exact)
    errors = np.array(errors)
    assert np.all(errors[0] / errors[1] > 0.8 * 2**order)
    assert np.all(errors[1] / errors[2] > 0.8 * 2**order)
    first = (fe_pinned_pinned(10, timoshenko=timoshenko)[0] - exact[0]) / exact[0]
    assert 0 < first < default_error
