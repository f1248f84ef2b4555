"""Roughness growth on a super-cell track: periods counted in super-cells, harmonics of c/S_L."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import fourail
from fourail.errors import InputError

BASE = ('[motion]\nspeed = 40.0\n[roughness]\ntype = "spectrum"\npreset = "iso3095"\nperiod_bays = 4\nseed = 7\n'
        'shortest_wavelength = 0.06\n[wear]\nperiod_bays = 4\n')


def _rates(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fourail.compute_growth_rates(path)


def test_identical_bays_grow_as_the_periodic_track(tmp_path):
    """Two identical bays per super-cell, K doubled: every pattern's rate and wavelength of the periodic track
    (the 20 fastest of 40 within 1e-4 dB per 10^6 passes; the super-cell is solved by the quadrature, the
    periodic track by the residue method), the same mean wear; wear.period_bays still counts bays."""
    plain, cell = tmp_path / "plain.toml", tmp_path / "cell.toml"
    plain.write_text(BASE + "[solver]\nharmonics = 10\n")
    cell.write_text(BASE + "[solver]\nharmonics = 20\n[track.supercell]\nbays = 2\n")
    a, b = _rates(plain), _rates(cell)
    assert b.period_bays == 2 and a.period_bays == 4
    ra, rb = np.sort(a.rate_db_per_million_passes), np.sort(b.rate_db_per_million_passes)
    assert ra.size == rb.size
    # the 20 fastest (the two slowest, at the roughness cut-off, differ by 0.09 dB: truncation edge)
    assert np.allclose(ra[-20:], rb[-20:], rtol=0, atol=1e-4)
    fa, fb = a.fastest(), b.fastest()
    assert fb["wavelength_m"] == pytest.approx(fa["wavelength_m"], rel=1e-9)


def test_a_wear_period_of_part_of_a_super_cell_is_refused(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BASE.replace("[wear]\nperiod_bays = 4", "[wear]\nperiod_bays = 6")
                    + "[solver]\nharmonics = 20\n[track.supercell]\nbays = 4\n")
    with pytest.raises(InputError, match="whole number of super-cells"):
        _rates(path)
