"""The integer check every integer input goes through: the field and the accepted range named, bools refused."""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.errors import InputError
from fourail.noise.cnossos import sound_power_levels
from fourail.noise.sound import NoiseSetup
from fourail.roughness.spectrum import load_spectrum_preset
from fourail.roughness.synthesis import realise_profile
from fourail.validation import check_integer


def test_python_and_numpy_integers_in_range_are_taken_as_int():
    assert check_integer("n", 3) == 3
    got = check_integer("n", np.int64(7), 1, 7)
    assert got == 7 and type(got) is int


@pytest.mark.parametrize(("value", "minimum", "maximum", "accepted"), [
    (0, 1, None, ">= 1"), (True, 1, None, ">= 1"), (2.0, 1, None, ">= 1"), ("3", 0, None, ">= 0"),
    (np.bool_(True), 1, None, ">= 1"), (65, 1, 64, "in 1..64"), (0, 1, 64, "in 1..64")])
def test_anything_else_is_refused_naming_the_field_and_range(value, minimum, maximum, accepted):
    with pytest.raises(InputError, match=rf"^sweep max_bays must be an integer {accepted}, got "):
        check_integer("sweep max_bays", value, minimum, maximum)


def test_a_bool_is_not_a_count_where_the_check_used_to_let_it_pass():
    """`axles=True` had passed as one axle and `NoiseSetup(vehicles=True)` as one vehicle."""
    with pytest.raises(InputError, match="axles must be an integer >= 1, got True"):
        sound_power_levels([80.0], [0.0], axles=True)
    with pytest.raises(InputError, match=r"noise.vehicles must be an integer in 1\.\.1000, got True"):
        NoiseSetup(vehicles=True)
    with pytest.raises(InputError, match=r"solver.harmonics must be an integer in 1\.\.\d+, got True"):
        fourail.SolverSettings(harmonics=True)
    with pytest.raises(InputError, match="realisations must be an integer >= 1, got 0"):
        realise_profile(load_spectrum_preset("iso3095"), 13.0, realisations=0)
