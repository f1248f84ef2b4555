"""The quadrature's fields contracted at its nodes equal its blocks formed and then contracted."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.components.damping import Damping
from fourail.receptance._kernel import free_rail_tail
from fourail.receptance._quadrature import QuadratureFields, quadrature_block
from fourail.receptance.moving import block_spec

OFFSETS = np.array([0.0, 0.13, -0.6, 2.5, -7.0, 15.0])


@pytest.mark.parametrize("kind", ["hysteretic", "viscous", "causal"])
@pytest.mark.parametrize("sigma", [0.0, 0.35])
def test_contracted_fields_equal_the_contracted_blocks(kind, sigma):
    track = dataclasses.replace(fourail.paper_track(), damping=Damping(kind=kind))
    rows, cols = np.arange(-6, 7), np.arange(-4, 9)  # not the same indices: some rows have no diagonal column
    rng = np.random.default_rng(4)
    w = rng.standard_normal((cols.size, 3)) + 1j * rng.standard_normal((cols.size, 3))
    rw = rng.standard_normal((rows.size, 2)) + 0.5j
    E, _ = quadrature_block(block_spec(track, 33.0, sigma, rows, cols, OFFSETS), rtol=1e-10, extra_segments=30)
    fields = QuadratureFields(block_spec(track, 33.0, sigma, rows, cols, 0.0), rtol=1e-10, extra_segments=30)
    ref = E @ w
    got = fields.at(OFFSETS, w)
    assert got.shape == ref.shape
    assert np.max(np.abs(got - ref)) <= 1e-13 * np.max(np.abs(ref))
    ph = np.exp(-1j * np.multiply.outer(OFFSETS, rows * track.beta0))
    ref_rows = np.einsum("diq,di,ix->dxq", ref, ph, rw)
    got_rows = fields.at(OFFSETS, w, rw)
    assert np.max(np.abs(got_rows - ref_rows)) <= 1e-13 * np.max(np.abs(ref_rows))


@pytest.mark.parametrize("kind", ["hysteretic", "causal"])
def test_free_rail_tails_of_many_offsets_equal_the_tails_one_by_one(kind):
    track = dataclasses.replace(fourail.paper_track(), damping=Damping(kind=kind))
    d = np.array([0.0, 0.3, -2.0, 15.0, -0.01])
    many = free_rail_tail(track, 33.0, 2000.0, -700.0, 800.0, d)
    one = np.array([free_rail_tail(track, 33.0, 2000.0, -700.0, 800.0, float(x)) for x in d])
    assert isinstance(free_rail_tail(track, 33.0, 2000.0, -700.0, 800.0, 0.3), complex)
    assert np.max(np.abs(many - one)) <= 1e-14 * np.max(np.abs(one))
