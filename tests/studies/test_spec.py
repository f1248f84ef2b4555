"""Study files: sweep values, dotted keys, factorial and zip, and errors before any work."""

from __future__ import annotations

import math

import pytest

from fourail.errors import InputError
from fourail.studies.spec import load_study, set_dotted, study_from_mapping, sweep_values


def test_sweep_value_forms():
    assert sweep_values("motion.speed", [20, 40]) == [20, 40]
    lin = sweep_values("k", {"start": 1.0, "stop": 3.0, "num": 3})
    assert lin == [1.0, 2.0, 3.0]
    log = sweep_values("k", {"start": 1e8, "stop": 1e10, "num": 3, "scale": "log"})
    assert log[0] == 1e8 and log[-1] == 1e10 and math.isclose(log[1], 1e9, rel_tol=1e-14)
    assert sweep_values("roughness.seed", {"range": [1, 4]}) == [1, 2, 3, 4]
    assert sweep_values("roughness.seed", {"range": [0, 6, 3]}) == [0, 3, 6]


@pytest.mark.parametrize("spec, message", [
    ([], "empty"),
    ({"start": 1, "stop": 2, "num": 0}, "num must be an integer >= 1"),
    ({"start": 1, "stop": 2, "num": -3}, "num must be an integer >= 1"),
    ({"start": 0, "stop": 2, "num": 3, "scale": "log"}, "log"),
    ({"range": [5, 1]}, "empty"),
    ({"range": [1, 5, 0]}, "step"),
    ({"start": 1, "stop": 2}, "missing num"),
    ({"start": 1, "stop": 2, "num": 2, "step": 1}, "step"),
    ("1:10", "array of values"),
])
def test_bad_sweep_values_name_the_key(spec, message):
    with pytest.raises(InputError, match=message) as err:
        sweep_values("track.pad.stiffness", spec)
    assert "track.pad.stiffness" in str(err.value)


def test_dotted_keys_set_nested_tables_and_array_items():
    m = {"wheels": [{"position": 0.0}, {"position": -3.3}]}
    set_dotted(m, "track.pad.stiffness", 5e8)
    set_dotted(m, "wheels.1.mass", 1000.0)
    assert m["track"] == {"pad": {"stiffness": 5e8}} and m["wheels"][1] == {"position": -3.3, "mass": 1000.0}
    set_dotted(m, "wheels", "locomotive")
    assert [w["position"] for w in m["wheels"]] == [0.0, -3.3, -10.0, -13.3]
    with pytest.raises(InputError, match="index"):
        set_dotted(m, "wheels.7.mass", 1.0)


def test_factorial_and_zip_points():
    sweep = {"motion.speed": [20.0, 40.0, 60.0], "track.pad.stiffness": [1e8, 2e8, 3e8]}
    full = study_from_mapping({"sweep": sweep})
    assert full.shape == (3, 3) and full.size == 9
    pts = full.point_values()
    assert pts[1] == {"motion.speed": 20.0, "track.pad.stiffness": 2e8}  # C order: the last key fastest
    paired = study_from_mapping({"sweep": {**sweep, "mode": "zip"}})
    assert paired.shape == (3,) and [p["track.pad.stiffness"] for p in paired.point_values()] == [1e8, 2e8, 3e8]
    with pytest.raises(InputError, match="equal length"):
        study_from_mapping({"sweep": {"motion.speed": [1.0, 2.0], "roughness.seed": [1], "mode": "zip"}})


def test_points_of_the_study_are_real_cases():
    spec = study_from_mapping({"sweep": {"track.pad.stiffness": [2e8, 8e8], "wheels": ["single", "locomotive"]}})
    cases = spec.cases()
    assert [c.track.support.pad.stiffness for c in cases] == [2e8, 2e8, 8e8, 8e8]
    assert [len(c.wheels) for c in cases] == [1, 4, 1, 4]


@pytest.mark.parametrize("table, message", [
    ({"sweep": {"motion.sped": [40.0]}}, "sped"),
    ({"sweep": {"track.pad.stifness": [1e8]}}, "stifness"),
    ({"sweep": {"motion.speed": [40.0, -1.0]}}, "motion.speed"),
    ({"sweep": {"wheels": ["tram"]}}, "unknown wheel set 'tram'"),
    ({"outputs": ["force_components", "noise"], "sweep": {}}, "known: .*force_bands"),
    ({"sweeps": {}}, "sweeps"),
])
def test_bad_keys_are_reported_before_any_work(table, message):
    with pytest.raises(InputError, match=message):
        study_from_mapping(table).cases()


def test_study_file_with_a_case_file(tmp_path):
    (tmp_path / "case.toml").write_text('[motion]\nspeed = 30.0\n[solver]\nharmonics = 10\n', encoding="utf-8")
    (tmp_path / "study.toml").write_text('case = "case.toml"\n[sweep]\n"track.sleeper.mass" = [100.0, 200.0]\n',
                                         encoding="utf-8")
    spec = load_study(tmp_path / "study.toml")
    cases = spec.cases()
    assert [c.speed for c in cases] == [30.0, 30.0] and [c.track.support.sleeper_mass for c in cases] == [100.0, 200.0]
    (tmp_path / "bad.toml").write_text('[sweep]\n"motion.speed" = []\n', encoding="utf-8")
    with pytest.raises(InputError, match="bad.toml: sweep 'motion.speed': the list of values is empty"):
        load_study(tmp_path / "bad.toml")
