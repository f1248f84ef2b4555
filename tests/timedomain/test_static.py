"""Static deflection of the finite-element track against the infinite periodically supported beam.

The reference is computed here independently of the finite elements: the
exact static transfer matrix of a Timoshenko (or Euler-Bernoulli) beam over
one bay, the support spring jump, and the decaying Floquet solutions of the
infinite periodic beam on both sides of the load.
"""

import numpy as np
import pytest

import fourail
from fourail.timedomain.model import TrackModel

TRACK = fourail.paper_track(damping="viscous")
W = 100e3


def infinite_beam_deflection(track, x0, load, shear=True):
    """Deflection [m] under a downward point load `load` at 0 <= x0 < L of the infinite track.

    State ``s = (w, psi, M, Q)`` with ``M = EI psi'``, ``Q = kGA (w' - psi)``:
    ``w' = psi + Q/kGA``, ``psi' = M/EI``, ``M' = -Q``, ``Q' = 0`` between
    loads (paper Eqs. 1a-b, static); a downward force ``F`` makes ``Q`` jump by
    ``-F``, a support of static stiffness ``k_s`` by ``+k_s w``.
    """
    L = track.sleeper_spacing
    ei = track.rail.bending_stiffness
    inv_ga = 1.0 / track.rail.shear_stiffness if shear else 0.0
    ks = track.static_support_stiffness()

    def field(ell):
        return np.array(
            [
                [1.0, ell, ell**2 / (2 * ei), -(ell**3) / (6 * ei) + ell * inv_ga],
                [0.0, 1.0, ell / ei, -(ell**2) / (2 * ei)],
                [0.0, 0.0, 1.0, -ell],
                [0.0, 0.0, 0.0, 1.0],
            ]
        )

    jump = np.eye(4)
    jump[3, 0] = ks
    x0 = max(x0, 1e-9 * L)  # a load "on" the sleeper sits just to its right
    mono = field(x0) @ jump @ field(L - x0)  # from x0+ over one bay
    lam, vec = np.linalg.eig(mono)
    decay = np.abs(lam) < 1.0
    assert decay.sum() == 2
    a = np.hstack([vec[:, decay], -vec[:, ~decay]])
    coef = np.linalg.solve(a, np.array([0.0, 0.0, 0.0, -load]))
    return float(np.real(vec[:, decay] @ coef[:2])[0])


def fe_deflection(x0, elements_per_bay, bays=60, theory="timoshenko", corrected=True):
    track = TRACK
    if theory != "timoshenko":
        from dataclasses import replace

        track = replace(TRACK, rail=replace(TRACK.rail, theory=theory))
    model = TrackModel(track, first_sleeper=-bays // 2, bays=bays, elements_per_bay=elements_per_bay)
    u = model.static_solution(np.array([x0]), np.array([W]))
    dofs, vals, bubble = model.load_vectors(np.array([x0]))
    w = float(vals[0] @ u[dofs[0]])
    return w + (bubble[0] * W if corrected else 0.0)


def test_reference_agrees_with_the_expected_magnitude():
    """The paper's track deflects 0.8-1 mm under 100 kN (sanity of the reference itself)."""
    assert 0.8e-3 < infinite_beam_deflection(TRACK, 0.0, W) < 1.0e-3
    assert infinite_beam_deflection(TRACK, 0.3, W) > infinite_beam_deflection(TRACK, 0.0, W)


@pytest.mark.parametrize("x0", [0.0, 0.3, 0.1234], ids=["sleeper", "mid-span", "inside-element"])
@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_static_deflection_equals_infinite_beam(x0, theory):
    """With the element bubble the FE static deflection is exact for any mesh.

    The elements are exact for static nodal loads and the bubble adds the
    clamped-element deflection under an interior load, so only the finite
    length (60 bays; the deflection decays by ~1e-10 over 15 bays) and
    round-off separate FE and reference: 1e-9 relative.
    """
    ref = infinite_beam_deflection(TRACK, x0, W, shear=(theory == "timoshenko"))
    for epb in (1, 3, 10):  # the load point is a node, or inside an element, depending on the mesh
        assert fe_deflection(x0, epb, theory=theory) == pytest.approx(ref, rel=1e-9)


def test_interpolated_deflection_converges_with_mesh_and_the_bubble_removes_the_error():
    """Without the bubble, reading w by the shape functions misses the shear kink: error ~ h/(4 kGA) W.

    At mid-element of 6 cm elements that is 6 um (0.6 % of the deflection),
    falling linearly with the element length.
    """
    ref = infinite_beam_deflection(TRACK, 0.3, W)
    errors = []
    for epb in (3, 5, 9, 15):  # mid-span is mid-element for odd meshes
        h = TRACK.sleeper_spacing / epb
        err = ref - fe_deflection(0.3, epb, corrected=False)
        errors.append(err / ref)
        expected = (h**3 / (192 * TRACK.rail.bending_stiffness) + h / (4 * TRACK.rail.shear_stiffness)) * W
        assert err == pytest.approx(expected, rel=1e-6)
    assert all(e1 > e2 > 0 for e1, e2 in zip(errors, errors[1:]))
    # first-order convergence (the shear part dominates); the h^3 bending part falls faster,
    # so the ratio exceeds the element-length ratio 5 a little (by 3 % for 20 cm elements)
    assert 5.0 < errors[0] / errors[-1] < 5.0 * 1.05
