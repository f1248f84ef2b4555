"""``docs/cases.md`` lists every key the case-file readers accept (it cannot drift from the code)."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import pytest

import fourail.components.presets as presets
import fourail.io.case as case
import fourail.io.growth_table as growth_table
import fourail.io.roughness_table as roughness_table
import fourail.io.sweep_table as sweep_table
from fourail import settings as fsettings
from fourail import validation
from fourail.io import load_case

DOC = Path(__file__).resolve().parents[2] / "docs" / "cases.md"

#: Cases that together reach every table reader (each key check is recorded).
CASES = [
    """
    title = "all tables"
    [track]
    preset = "paper"
    damping = "viscous"
    damping_reference_frequency = 500.0
    sleeper_spacing = 0.6
    [track.rail]
    theory = "euler-bernoulli"
    [track.pad]
    stiffness = 3e8
    [track.sleeper]
    mass = 150.0
    [track.ballast]
    loss_factor = 0.8
    [[wheels]]
    position = 0.0
    wheel_radius = 0.46
    rail_radius = 0.3
    [motion]
    speed = 30.0
    [roughness]
    type = "harmonics"
    components = [{amplitude = 1e-6, wavelength = 0.08}]
    [contact_filter]
    model = "1d"
    [solver]
    harmonics = 20
    [timedomain]
    elements_per_bay = 10
    [wear]
    wear_coefficient = 1e-13
    creepage = 0.003
    traction_coefficient = 0.3
    relaxation_length = 0.0
    wheel_radius = 0.46
    rail_radius = 0.3
    contact_filter = true
    period_bays = 4
    linearisation = "static"
    [sweep]
    speeds = [30.0, 40.0]
    fmin = 100.0
    fmax = 1000.0
    points = 20
    amplitude = 1e-5
    max_bays = 4
    harmonics = 40
    [[traffic]]
    passes = 2
    speed = 40.0
    positions = [0.0, -3.3]
    label = "two wheels"
    """,
    """
    [roughness]
    type = "spectrum"
    preset = "iso3095"
    period_bays = 2
    seed = 3
    [contact_filter]
    model = "2d"
    alpha = 1.0
    [[wheels]]
    wheel_radius = 0.46
    rail_radius = 0.3
    [sweep]
    frequencies = [500.0]
    [timedomain]
    contact = "hertz"
    """,
]


def _sections() -> dict[str, str]:
    """Text of each ``## `[table]``` section of the reference, by table name."""
    text = DOC.read_text(encoding="utf-8")
    out: dict[str, str] = {}
    for block in re.split(r"^#{2,3} ", text, flags=re.M)[1:]:
        head, _, body = block.partition("\n")
        for name in re.findall(r"`\[*([a-z_.]+)\]*`", head):
            out[name] = out.get(name, "") + body
        if head.startswith("Top level"):
            out["case"] = body
    return out


def _table_name(section: str) -> str:
    """``wheels[0]`` -> ``wheels``, ``roughness.components[1]`` -> ``roughness.components``."""
    return re.sub(r"\[\d+\]", "", section)


@pytest.fixture(scope="module")
def accepted(tmp_path_factory) -> dict[str, set[str]]:
    seen: dict[str, set[str]] = {}
    original = validation.check_keys

    def recording(section, mapping, allowed):
        seen.setdefault(_table_name(section), set()).update(allowed)
        return original(section, mapping, allowed)

    modules = (case, roughness_table, presets, growth_table, sweep_table, fsettings)
    saved = {m: m.check_keys for m in modules}
    try:
        for m in modules:
            m.check_keys = recording
        folder = tmp_path_factory.mktemp("cases")
        for i, text in enumerate(CASES):
            path = folder / f"case{i}.toml"
            path.write_text(textwrap.dedent(text), encoding="utf-8")
            load_case(path)
    finally:
        for m, f in saved.items():
            m.check_keys = f
    return seen


def test_every_table_read_is_documented(accepted):
    sections = _sections()
    missing = sorted(set(accepted) - set(sections))
    assert not missing, f"tables without a section in docs/cases.md: {missing}"


def test_every_accepted_key_is_documented(accepted):
    sections = _sections()
    missing = [f"[{table}] {key}" for table, keys in accepted.items() for key in sorted(keys)
               if f"`{key}`" not in sections.get(table, "")]
    assert not missing, f"keys accepted by the readers but not in docs/cases.md: {missing}"


def test_the_reference_reaches_every_reader(accepted):
    """The recorded tables include every table of a case file (so the two tests above cover them all)."""
    for table in ("case", "track", "track.rail", "track.pad", "track.sleeper", "track.ballast", "wheels",
                  "motion", "roughness", "roughness.components", "contact_filter", "solver", "timedomain", "sweep"):
        assert table in accepted, table
