"""Beam finite elements for the rail: exact-stiffness Timoshenko and Euler-Bernoulli.

The Timoshenko element uses interdependent interpolation: ``w`` and the
bending rotation ``psi`` are interpolated by the exact homogeneous static
solutions (cubic ``w``, quadratic ``psi``, constant shear), so it is free of
shear locking and exact for nodal loads; with the shear parameter ``phi = 12
EI / (kappa G A h^2) = 0`` it is the Hermite-cubic Euler-Bernoulli element
(Friedman and Kosmatka 1993, Computers & Structures 47(3), 473-481). Element
DOFs ``(w1, psi1, w2, psi2)``, ``w`` [m] positive downwards, shear strain
``dw/dx - psi`` (paper Eqs. 1a-b); local coordinate ``xi = (x - x1)/h``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "shear_parameter",
    "shape_functions",
    "element_stiffness",
    "element_mass",
    "element_bubble_flexibility",
]

# 5-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 9,
# which covers every product of the (cubic) shape functions.
_GX, _GW = np.polynomial.legendre.leggauss(5)
_GX = 0.5 * (_GX + 1.0)
_GW = 0.5 * _GW


def shear_parameter(bending_stiffness: float, shear_stiffness: float | None, length: float) -> float:
    """Shear parameter ``phi = 12 EI / (kappa G A h^2)`` [-] of an element.

    Parameters
    ----------
    bending_stiffness : float
        ``E I`` [N m^2].
    shear_stiffness : float or None
        ``kappa G A`` [N]; None for Euler-Bernoulli (``phi = 0``).
    length : float
        Element length ``h`` [m].

    Returns
    -------
    float
    """
    if shear_stiffness is None:
        return 0.0
    return 12.0 * bending_stiffness / (shear_stiffness * length**2)


def shape_functions(xi: ArrayLike, length: float, phi: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Interdependent shape functions ``(nw, dnw, npsi, dnpsi)`` of the element, each ``(n, 4)``.

    ``w(xi) = nw @ u_e``, ``dw/dx = dnw @ u_e``, ``psi = npsi @ u_e``, ``dpsi/dx = dnpsi @ u_e``.

    Parameters
    ----------
    xi : array_like
        Local coordinates in [0, 1], shape ``(n,)``.
    length : float
        Element length ``h`` [m].
    phi : float
        Shear parameter [-] (0 for Euler-Bernoulli).

    Returns
    -------
    tuple of numpy.ndarray
    """
    x = np.atleast_1d(np.asarray(xi, dtype=float))
    h = float(length)
    mu = 1.0 / (1.0 + phi)
    x2, x3 = x * x, x * x * x
    nw = mu * np.stack(
        [
            1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - x),
            h * (x - 2.0 * x2 + x3 + 0.5 * phi * (x - x2)),
            3.0 * x2 - 2.0 * x3 + phi * x,
            h * (-x2 + x3 - 0.5 * phi * (x - x2)),
        ],
        axis=-1,
    )
    dnw = (mu / h) * np.stack(
        [
            -6.0 * x + 6.0 * x2 - phi,
            h * (1.0 - 4.0 * x + 3.0 * x2 + 0.5 * phi * (1.0 - 2.0 * x)),
            6.0 * x - 6.0 * x2 + phi,
            h * (-2.0 * x + 3.0 * x2 - 0.5 * phi * (1.0 - 2.0 * x)),
        ],
        axis=-1,
    )
    npsi = mu * np.stack(
        [
            6.0 * (x2 - x) / h,
            1.0 - 4.0 * x + 3.0 * x2 + phi * (1.0 - x),
            6.0 * (x - x2) / h,
            -2.0 * x + 3.0 * x2 + phi * x,
        ],
        axis=-1,
    )
    dnpsi = (mu / h) * np.stack(
        [
            6.0 * (2.0 * x - 1.0) / h,
            -4.0 + 6.0 * x - phi,
            6.0 * (1.0 - 2.0 * x) / h,
            -2.0 + 6.0 * x + phi,
        ],
        axis=-1,
    )
    return nw, dnw, npsi, dnpsi


def element_stiffness(bending_stiffness: float, shear_stiffness: float | None, length: float) -> np.ndarray:
    """Exact static stiffness matrix ``(4, 4)`` [N/m, N, N m] of a Timoshenko (or Euler-Bernoulli) element.

    Parameters
    ----------
    bending_stiffness, shear_stiffness, length : As `shear_parameter`.

    Returns
    -------
    numpy.ndarray
    """
    h = float(length)
    phi = shear_parameter(bending_stiffness, shear_stiffness, h)
    d = bending_stiffness / ((1.0 + phi) * h**3)
    return d * np.array(
        [
            [12.0, 6.0 * h, -12.0, 6.0 * h],
            [6.0 * h, (4.0 + phi) * h * h, -6.0 * h, (2.0 - phi) * h * h],
            [-12.0, -6.0 * h, 12.0, -6.0 * h],
            [6.0 * h, (2.0 - phi) * h * h, -6.0 * h, (4.0 + phi) * h * h],
        ]
    )


def element_mass(
    mass_per_length: float,
    rotary_inertia: float,
    bending_stiffness: float,
    shear_stiffness: float | None,
    length: float,
) -> np.ndarray:
    """Consistent mass matrix ``(4, 4)`` [kg, kg m, kg m^2] with rotary inertia (exact quadrature).

    Parameters
    ----------
    mass_per_length : float
        ``rho A`` [kg/m].
    rotary_inertia : float
        ``rho I`` [kg m]; 0 drops rotary inertia (Euler-Bernoulli).
    bending_stiffness, shear_stiffness, length : As `shear_parameter`.

    Returns
    -------
    numpy.ndarray
    """
    h = float(length)
    phi = shear_parameter(bending_stiffness, shear_stiffness, h)
    nw, _, npsi, _ = shape_functions(_GX, h, phi)
    wq = _GW * h
    m = mass_per_length * np.einsum("q,qi,qj->ij", wq, nw, nw)
    if rotary_inertia:
        m += rotary_inertia * np.einsum("q,qi,qj->ij", wq, npsi, npsi)
    return m


def element_bubble_flexibility(
    xi: ArrayLike, bending_stiffness: float, shear_stiffness: float | None, length: float
) -> np.ndarray:
    """Flexibility ``b(xi)`` [m/N] of the element clamped at both nodes under a point load at ``xi``.

    Added to the shape-function interpolation it gives the exact static displacement under the load:
    the shear kink a cubic misses, about ``h xi (1 - xi) / (kappa G A)`` (6e-11 m/N mid-element for UIC60
    and h = 6 cm, 8 % of the paper's contact flexibility); 0 at the nodes.

    Parameters
    ----------
    xi : array_like
        Local coordinates of the load in [0, 1].
    bending_stiffness, shear_stiffness, length : As `shear_parameter`.

    Returns
    -------
    numpy.ndarray
    """
    x = np.clip(np.atleast_1d(np.asarray(xi, dtype=float)), 0.0, 1.0)
    h = float(length)
    out = np.zeros_like(x)
    inner = (x > 1e-9) & (x < 1.0 - 1e-9)
    if not np.any(inner):
        return out
    a = x[inner] * h
    b = (1.0 - x[inner]) * h

    def end_block(ell: np.ndarray, sign: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        phi = 0.0 if shear_stiffness is None else 12.0 * bending_stiffness / (shear_stiffness * ell**2)
        d = bending_stiffness / ((1.0 + phi) * ell**3)
        return 12.0 * d, sign * 6.0 * ell * d, (4.0 + phi) * ell * ell * d

    # right-end block of the left part (w2, psi2) and left-end block of the right part (w1, psi1)
    k00a, k01a, k11a = end_block(a, -1.0)
    k00b, k01b, k11b = end_block(b, +1.0)
    k00, k01, k11 = k00a + k00b, k01a + k01b, k11a + k11b
    out[inner] = k11 / (k00 * k11 - k01 * k01)
    return out
