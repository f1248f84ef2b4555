"""``[wear]`` and ``[[traffic]]``: hostile values give an `InputError` naming the table, never another exception."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fourail
from fourail.errors import InputError
from fourail.growth import Traffic, WearLaw
from fourail.io.growth_table import TRAFFIC_KEYS, WEAR_KEYS, growth_setup

_VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-3, 500), st.booleans(),
    st.sampled_from(["", "a", "smooth", "static"]), st.lists(st.floats(-20, 20), max_size=3),
    st.lists(st.sampled_from([0.0, -3.3, math.nan, math.inf]), max_size=3),
    st.just({}),
)


@settings(max_examples=60, deadline=None, database=None, derandomize=True, suppress_health_check=list(HealthCheck))
@given(wear=st.dictionaries(st.sampled_from(sorted(WEAR_KEYS) + ["bogus"]), _VALUES, max_size=4),
       traffic=st.one_of(st.none(), st.just([]), st.lists(
           st.dictionaries(st.sampled_from(sorted(TRAFFIC_KEYS) + ["bogus"]), _VALUES, max_size=4), max_size=2)))
def test_hostile_growth_tables(wear, traffic):
    spec = {"wear": wear} if traffic is None else {"wear": wear, "traffic": traffic}
    wheels = (fourail.paper_wheel(),)
    try:
        setup = growth_setup(spec, wheels, 40.0)
    except InputError as exc:
        msg = str(exc)
        assert "\n" not in msg and ("wear" in msg or "traffic" in msg)
        return
    assert isinstance(setup.wear, WearLaw) and setup.traffic
    for t in setup.traffic:
        assert isinstance(t, Traffic) and t.passes > 0 and math.isfinite(t.passes) and t.speed > 0
    law = setup.wear
    for v in (law.wear_coefficient, law.creepage, law.traction_coefficient):
        assert math.isfinite(v) and v >= 0
