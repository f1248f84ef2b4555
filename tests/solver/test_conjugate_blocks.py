"""The real form of the sigma = 0 block: the same solutions as the complex system, and only where it holds."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.components.damping import Damping
from fourail.roughness.periodic import Harmonic, HarmonicSum
from fourail.solver import _conjugate
from fourail.solver.interaction import InteractionSolver, _Block, _split


def _symmetric(M: int, K: int, seed: int = 3):
    """A random wheel-major matrix of orders -K..K without 0 with ``A[J, J] = conj(A)``."""
    keep = np.concatenate([np.arange(-K, 0), np.arange(1, K + 1)])
    J = _conjugate.partners(keep, 0.0, M)
    rng = np.random.default_rng(seed)
    n = M * keep.size
    B = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n)) + 4.0 * np.sqrt(n) * np.eye(n)
    return B + np.conj(B[np.ix_(J, J)]), keep, J


def test_partners_are_the_order_reflection_within_each_wheel():
    keep = np.array([-2, -1, 1, 2])
    assert _conjugate.partners(keep, 0.0, 2).tolist() == [3, 2, 1, 0, 7, 6, 5, 4]
    assert _conjugate.partners(keep, 0.25, 2) is None  # only sigma = 0 mirrors onto itself
    assert _conjugate.partners(np.arange(-2, 3), 0.0, 1) is None  # k = 0 would be its own mirror
    assert _conjugate.partners(np.array([-2, -1, 1]), 0.0, 1) is None  # not closed


def test_real_form_solves_any_right_hand_side_as_the_complex_system():
    A, keep, J = _symmetric(3, 6)
    rf = _conjugate.real_form(A, J, keep)
    assert rf is not None and rf.matrix.dtype == float and rf.matrix.shape == A.shape
    rng = np.random.default_rng(5)
    b = rng.standard_normal((A.shape[0], 3)) + 1j * rng.standard_normal((A.shape[0], 3))
    b[:, 0] = b[J, 0].conj() + b[:, 0]  # one right-hand side of the mirrored kind, two general ones
    b[J, 0] = b[:, 0].conj()
    x = rf.solution(np.linalg.solve(rf.matrix, rf.rhs(b)))
    ref = np.linalg.solve(A, b)
    assert np.max(np.abs(x - ref)) <= 1e-13 * np.max(np.abs(ref))
    assert np.max(np.abs(x[J, 0] - np.conj(x[:, 0]))) <= 1e-13 * np.max(np.abs(ref))


def test_split_in_real_form_gives_the_full_and_the_inner_solutions():
    A, keep, J = _symmetric(2, 8, seed=11)
    rf = _conjugate.real_form(A, J, keep)
    inner = (np.arange(2)[:, None] * keep.size + np.flatnonzero(np.abs(keep) <= 5)[None, :]).ravel()
    b = np.random.default_rng(2).standard_normal((A.shape[0], 2)) + 0.5j
    blk = _Block(sigma=0.0, matrix=A, keep=keep, axle_rhs=None, row0=None)
    x, y1 = blk.solve_split(b, inner)
    assert blk.real_form() is not None
    ref_x, ref_y = _split(A, b, inner)
    scale = np.max(np.abs(ref_x))
    assert np.max(np.abs(x - ref_x)) <= 1e-13 * scale
    assert np.max(np.abs(y1 - np.linalg.solve(A[np.ix_(inner, inner)], b[inner]))) <= 1e-13 * scale
    assert np.max(np.abs(y1 - ref_y)) <= 1e-13 * scale
    for _ in range(3):  # the third solve on keeps the real LU factors
        assert np.max(np.abs(blk.solve(b) - np.linalg.solve(A, b))) <= 1e-13 * scale
    assert blk.lu is not None and blk.lu[0].dtype == float
    odd = inner[1:]  # one unknown without its mirror: the complex system's split
    assert blk.real_form().indices(odd) is None
    x, y1 = blk.solve_split(b, odd)
    assert np.max(np.abs(y1 - np.linalg.solve(A[np.ix_(odd, odd)], b[odd]))) <= 1e-13 * scale


def test_a_matrix_that_is_not_conjugate_symmetric_has_no_real_form():
    A, keep, J = _symmetric(2, 5)
    off = A.copy()
    off[0, 3] += 1e-8 * np.max(np.abs(A))  # one entry, far above rounding
    assert _conjugate.real_form(off, J, keep) is None
    bad = A.copy()
    bad[1, 1] = np.nan
    assert _conjugate.real_form(bad, J, keep) is None
    assert _conjugate.real_form(A, None, keep) is None


@pytest.mark.parametrize("kind,real", [("hysteretic", True), ("viscous", True), ("causal", True),
                                       ("constant", False)])
def test_the_sigma_zero_block_has_a_real_form_exactly_for_real_time_damping(kind, real):
    track = dataclasses.replace(fourail.paper_track(), damping=Damping(kind=kind))
    s = InteractionSolver(track, fourail.paper_locomotive(), 30.0, 12)
    assert (s._block(0.0).real_form() is not None) is real
    assert s._block(0.25).real_form() is None


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
def test_forces_in_real_form_equal_the_complex_solves(monkeypatch):
    rough = HarmonicSum((Harmonic(amplitude=2e-6, wavelength=0.6 / 3.0), Harmonic(amplitude=1e-6, wavelength=0.6 / 5.5)))
    args = (fourail.paper_track(), fourail.paper_locomotive(), 40.0, 20)
    real = InteractionSolver(*args).solve(rough)
    monkeypatch.setattr(_Block, "real_form", lambda self: None)
    ref = InteractionSolver(*args).solve(rough)
    dyn = np.abs(ref.coefficients).copy()
    dyn[0, :, 20] = 0
    assert np.max(np.abs(real.coefficients - ref.coefficients)) <= 1e-13 * dyn.max()
    assert real.truncation["max_relative_change"] == pytest.approx(ref.truncation["max_relative_change"], rel=1e-9)
