"""The validation report's section on roughness growth by wear: computed, not copied."""

from __future__ import annotations

import re

from fourail.reproduce.growth_checks import GROWTH_WEAR, growth_lines


def _rows(lines):
    return [ln for ln in lines if ln.startswith("| one wheel") or ln.startswith("| locomotive")]


def test_the_section_tabulates_both_relaxation_lengths_for_one_wheel_and_the_locomotive():
    lines = growth_lines(quick=True)
    assert lines[0] == "## Roughness growth by wear"
    rows = _rows(lines)
    assert len(rows) == 4
    assert {r.split("|")[2].strip() for r in rows} == {"0", "a"}
    # the mean wear h0 = k_w f_T xi0 3W/(4b) is the same for every row (same wheel load, same law)
    wear = {float(r.rstrip(" |").split("|")[-1]) for r in rows}
    assert len(wear) == 1 and 0.5 < wear.pop() < 5.0
    assert f"k_w = {GROWTH_WEAR['wear_coefficient']:g} 1/Pa" in "\n".join(lines)


def test_the_lag_of_the_tangential_force_slows_the_fastest_short_wave_growth():
    """Relaxation over the Hertz semi-axis suppresses the fast short-wave band of the steady law (docs/growth.md)."""
    rows = _rows(growth_lines(quick=True))
    rate = {}
    for r in rows:
        cells = [c.strip() for c in r.strip("|").split("|")]
        rate[(cells[0], cells[1])] = float(re.findall(r"[-\d.]+", cells[3])[-1])
    assert rate[("one wheel", "a")] < rate[("one wheel", "0")]
    assert rate[("locomotive (4 wheels)", "a")] < rate[("locomotive (4 wheels)", "0")]
