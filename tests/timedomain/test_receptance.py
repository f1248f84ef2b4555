"""Dynamic check of the finite-element track matrices: point receptance against the continuous beam.

The reference is the exact harmonic response of the infinite Timoshenko beam
on periodic supports (paper Eqs. 1a-b with viscous complex moduli), by the
bay transfer matrix and its decaying Floquet solutions, written here
independently of the finite elements. The FE receptance solves
``(K + i w C - w^2 M) u = f`` on a long model whose absorbing layers stand in
for the infinite track.
"""

import numpy as np
import pytest
import scipy.sparse.linalg as spla
from scipy.linalg import expm

import fourail
from fourail.timedomain.model import AbsorbingLayer, TrackModel

TRACK = fourail.paper_track(damping="viscous")
L = TRACK.sleeper_spacing


def beam_receptance(omega, x0):
    """Displacement [m/N] under a unit harmonic downward load at x0 in [0, L) of the infinite track."""
    rail = TRACK.rail
    f = TRACK.damping.factor(rail.loss_factor, omega)
    ei, ga = rail.bending_stiffness * f, rail.shear_stiffness * f
    ra, ri = rail.density * rail.area, rail.density * rail.second_moment
    # s = (w, psi, M, Q): w' = psi + Q/GA, psi' = M/EI, M' = -Q - rho I w^2 psi, Q' = -rho A w^2 w
    a = np.array(
        [
            [0, 1, 0, 1 / ga],
            [0, 0, 1 / ei, 0],
            [0, -ri * omega**2, 0, -1],
            [-ra * omega**2, 0, 0, 0],
        ],
        dtype=complex,
    )
    jump = np.eye(4, dtype=complex)
    jump[3, 0] = TRACK.support_stiffness(np.array(omega))
    x0 = max(x0, 1e-9 * L)
    mono = expm(a * x0) @ jump @ expm(a * (L - x0))
    lam, vec = np.linalg.eig(mono)
    order = np.argsort(np.abs(lam))
    dec, grow = vec[:, order[:2]], vec[:, order[2:]]
    assert np.abs(lam[order[1]]) < 1 < np.abs(lam[order[2]])
    coef = np.linalg.solve(np.hstack([dec, -grow]), np.array([0, 0, 0, -1.0]))
    return (dec @ coef[:2])[0]


def fe_receptance(omega, x0, elements_per_bay):
    model = TrackModel(
        TRACK, first_sleeper=-100, bays=200, elements_per_bay=elements_per_bay,
        absorbing_layer=AbsorbingLayer(bays=60),
    )
    dofs, vals, bubble = model.load_vectors(np.array([x0]))
    rhs = np.zeros(model.n_dof, dtype=complex)
    rhs[dofs[0]] = vals[0]
    z = (model.K + 1j * omega * model.C - omega**2 * model.M).tocsc()
    u = spla.spsolve(z, rhs)
    return vals[0] @ u[dofs[0]] + bubble[0]


@pytest.mark.parametrize("f_hz", [30.0, 80.0, 250.0, 500.0, 1000.0, 1500.0, 2500.0])
@pytest.mark.parametrize("x0", [0.0, 0.3], ids=["sleeper", "mid-span"])
def test_fe_receptance_converges_to_the_continuous_beam(f_hz, x0):
    """The FE point receptance converges as h^2 to the continuous beam.

    Bounds for 10 elements per bay, relative to |receptance|: 1 % up to
    1 kHz, 2.5 % above (the element's frequency error grows as (k h)^2;
    measured 0.7 % at 1 kHz, 1.6 % at 2.5 kHz). Halving the elements must
    cut the error at least 3-fold (h^2 gives 4; measured 3.9-4.1), unless
    it is already at the solver's round-off level (< 1e-5).
    """
    omega = 2 * np.pi * f_hz
    ref = beam_receptance(omega, x0)
    err10 = abs(fe_receptance(omega, x0, 10) - ref) / abs(ref)
    err20 = abs(fe_receptance(omega, x0, 20) - ref) / abs(ref)
    assert err10 < (0.01 if f_hz <= 1000 else 0.025)
    assert err20 <= err10 / 3 or err10 < 1e-5


@pytest.mark.parametrize("x0", [0.0, 0.3], ids=["sleeper", "mid-span"])
def test_receptance_at_the_pinned_pinned_resonance_converges(x0):
    """At the sharp pinned-pinned resonance (1070 Hz) the FE peak is shifted by the element's
    frequency error (+0.16 % for 10 elements per bay, +0.04 % for 20), which the small damping
    turns into 7-14 % / 2-4 % error in the receptance; still h^2 convergence (ratio >= 3).
    """
    omega = 2 * np.pi * 1070.0
    ref = beam_receptance(omega, x0)
    err = [abs(fe_receptance(omega, x0, n) - ref) / abs(ref) for n in (10, 20, 40)]
    assert err[0] / err[1] > 3 and err[1] / err[2] > 3
    assert err[1] < 0.05
