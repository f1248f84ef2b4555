"""A run read back from its own output repeats the same computation, command-line options included.

The options that replace case values (``sweep --speeds/--frequencies/
--amplitude/--max-bays``, ``--damping``, ``simulate --contact/--harmonics``)
go into the resolved case the outputs carry, so ``fourail <command>
out/<file>.json`` (or ``.csv``) solves the same case without them. And the
commands that solve pass the case's ``[solver]`` settings through. The
resolved case holds every computed default (the contact stiffness of Hertz
radii, a spectrum's drawn seed, realisations and shortest wavelength, the
contact filter's inputs and half-length, the wear law, the time-domain
settings), so the rerun gives the same numbers.
"""

from __future__ import annotations

import json

import pytest

from fourail.cli import main
from fourail.io import case_from_output, load_case
from tests.quick_tables import QUICK_TIMEDOMAIN

SWEEP = ["--speeds", "30,60", "--frequencies", "200,700", "--amplitude", "5", "--max-bays", "4",
         "--jobs", "1", "--no-progress"]


def _json(capsys) -> dict:
    return json.loads(capsys.readouterr().out)


def test_sweep_rerun_from_its_json_and_csv_repeats_the_sweep(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["sweep", *SWEEP, "--out", str(out), "--json"]) == 0
    first = _json(capsys)
    assert first["case"]["sweep"] == {"speeds": [30.0, 60.0], "frequencies": [200.0, 700.0],
                                      "amplitude": pytest.approx(5e-6, rel=1e-15), "max_bays": 4}
    assert case_from_output(out / "sweep.csv")["sweep"] == first["case"]["sweep"]
    assert main(["sweep", str(out / "sweep.json"), "--jobs", "1", "--no-progress", "--json"]) == 0
    again = _json(capsys)
    assert again["sweeps"] == first["sweeps"]  # same speeds, frequencies, amplitude, grid and K
    assert again["case"]["sweep"] == first["case"]["sweep"]
    # an option given again replaces the recorded value, the rest is kept
    assert main(["sweep", str(out / "sweep.csv"), "--speeds", "45", "--no-progress", "--json"]) == 0
    third = _json(capsys)
    assert [sw["speed_m_s"] for sw in third["sweeps"]] == [45.0]
    assert [r["requested_hz"] for r in third["sweeps"][0]["rows"]] == [200.0, 700.0]


def test_sweep_log_grid_and_fixed_truncation_are_recorded(tmp_path, capsys):
    out = tmp_path / "sweep.json"
    args = ["--speeds", "40", "--fmin", "150", "--fmax", "900", "--points", "3", "--harmonics", "30", "--no-progress"]
    assert main(["sweep", *args, "--out", str(out)]) == 0
    capsys.readouterr()
    table = case_from_output(out)["sweep"]
    assert table == {"speeds": [40.0], "fmin": 150.0, "fmax": 900.0, "points": 3, "amplitude": 1e-5,
                     "max_bays": 8, "harmonics": 30}
    assert main(["sweep", str(out), "--no-progress", "--json"]) == 0
    (sw,) = _json(capsys)["sweeps"]
    assert sw["harmonics"] == 30 and len(sw["rows"]) == 3  # not the automatic K of each speed
    assert main(["sweep", str(out), "--frequencies", "500", "--no-progress", "--json"]) == 0
    doc = _json(capsys)
    assert "fmin" not in doc["case"]["sweep"] and doc["case"]["sweep"]["frequencies"] == [500.0]


def test_sweep_table_errors_name_the_key(tmp_path, capsys):
    case = tmp_path / "case.toml"
    case.write_text("[sweep]\nspeeds = [40.0, -5.0]\n")
    assert main(["sweep", str(case), "--no-progress"]) == 2
    assert "sweep.speeds" in capsys.readouterr().err
    case.write_text("[sweep]\nfrequencies = [100.0]\nfmin = 50.0\n")
    assert main(["sweep", str(case), "--no-progress"]) == 2
    assert "either frequencies or fmin" in capsys.readouterr().err


@pytest.mark.parametrize("command, options, key", [
    ("decay", ["--fmin", "400", "--fmax", "630", "--per-band", "4"], "bands"),
    ("receptance", ["--frequencies", "100,1000"], "curves"),
])
def test_damping_override_is_in_the_case_and_the_rerun_repeats_it(tmp_path, capsys, command, options, key):
    """--damping viscous changes the result; the rerun from the output, without the option, gives it again."""
    out = tmp_path / f"{command}.json"
    assert main([command, *options, "--damping", "viscous", "--out", str(out), "--json"]) == 0
    first = _json(capsys)
    assert first["case"]["track"]["damping"] == "viscous"
    assert main([command, *options, "--json"]) == 0
    hysteretic = _json(capsys)
    assert hysteretic[key] != first[key]  # the option matters
    assert main([command, str(out), *options, "--json"]) == 0
    assert _json(capsys)[key] == first[key]


def test_simulate_contact_and_harmonics_options_are_recorded(tmp_path, capsys):
    case = tmp_path / "case.toml"
    case.write_text("[motion]\nspeed = 20.0\n" + QUICK_TIMEDOMAIN + "harmonics = 4\n")
    out = tmp_path / "td.json"
    assert main(["simulate", str(case), "--contact", "hertz", "--harmonics", "3", "--out", str(out)]) == 0
    capsys.readouterr()
    doc = json.loads(out.read_text())
    assert doc["contact"] == "hertz" and len(doc["wheels"][0]["components"]) == 3
    assert doc["case"]["timedomain"]["contact"] == "hertz" and doc["case"]["timedomain"]["harmonics"] == 3
    options = load_case(out).timedomain_options
    assert (options.contact, options.harmonics) == ("hertz", 3)
    assert main(["crosscheck", str(out), "--json"]) == 0  # the linear methods; the recorded contact is named
    assert "cross-check compares both methods with linear contact" in capsys.readouterr().err
    case.write_text("[timedomain]\ncontact = \"rigid\"\n")
    assert main(["simulate", str(case)]) == 2
    assert "timedomain.contact" in capsys.readouterr().err


def _settings_of(args, kwargs) -> tuple:
    """``(rtol, extra_segments)`` of the `SolverSettings` among the arguments of a call."""
    from fourail.settings import SolverSettings

    s = next((a for a in (*args, *kwargs.values()) if isinstance(a, SolverSettings)), None)
    return (None, None) if s is None else (s.rtol, s.extra_segments)


def _record_settings(monkeypatch, module, name: str) -> list:
    """Replace ``module.name`` by a wrapper that records the ``(rtol, extra_segments)`` of every call."""
    calls = []
    original = getattr(module, name)

    def record(*args, **kwargs):
        calls.append(_settings_of(args, kwargs))
        return original(*args, **kwargs)

    monkeypatch.setattr(module, name, record)
    return calls


def test_growth_and_moving_receptance_use_the_case_solver_settings(tmp_path, capsys, monkeypatch):
    """[solver] extra_segments reaches the growth model's solvers; rtol and extra_segments the moving receptance."""
    import fourail.receptance.moving as moving
    from fourail.solver.interaction import InteractionSolver

    case = tmp_path / "case.toml"
    case.write_text("[roughness]\ntype = \"harmonic\"\namplitude = 1e-6\nwavelength = 0.3\n"
                    "[wear]\nperiod_bays = 2\n[solver]\nharmonics = 6\nrtol = 1e-6\nextra_segments = 7\n")
    seen = []
    init = InteractionSolver.__init__

    def spy(self, *args, **kwargs):
        seen.append(_settings_of(args, kwargs))
        init(self, *args, **kwargs)

    monkeypatch.setattr(InteractionSolver, "__init__", spy)
    assert main(["growth", str(case), "--rates", "--json"]) == 0
    capsys.readouterr()
    assert seen and all(s == (1e-6, 7) for s in seen)

    calls = _record_settings(monkeypatch, moving, "moving_receptance")
    assert main(["receptance", str(case), "--speed", "40", "--frequencies", "200", "--orders", "0", "--json"]) == 0
    capsys.readouterr()
    assert calls == [(1e-6, 7)]


def test_passby_uses_the_case_solver_settings_and_its_plot_takes_a_label(tmp_path, capsys, monkeypatch):
    """[solver] rtol and extra_segments reach the pass-by's receptance fields; PassBy.plot(label=) names the curve."""
    import fourail.track_response.fixed_points as fixed_points

    case = tmp_path / "case.toml"
    case.write_text("[track]\ndamping = \"viscous\"\n[solver]\nharmonics = 6\nrtol = 1e-6\nextra_segments = 7\n")
    calls = _record_settings(monkeypatch, fixed_points, "prepare_fields")
    assert main(["passby", str(case), "--positions", "0.3", "--json"]) == 0
    capsys.readouterr()
    assert calls and all(c == (1e-6, 7) for c in calls)

    import matplotlib.pyplot as plt

    import fourail

    track = fourail.paper_track(damping="viscous")
    res = fourail.InteractionSolver(track, fourail.paper_wheel(), 40.0, 6).solve()
    pb = fixed_points.passby(track, res, [0.3], [], samples_per_bay=16)
    ax = pb.plot(label="soft pad")
    pb.plot(ax=ax, label="stiff pad")
    labels = ax.get_legend_handles_labels()[1]
    assert "soft pad" in labels and "stiff pad" in labels
    plt.close(ax.figure)


# -- every computed default is in the resolved case ----------------------------------------------------------------
HERTZ = """title = "Hertz wheel, filtered random roughness"
[[wheels]]
wheel_radius = 0.46
rail_radius = 0.3
[roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
shortest_wavelength = 0.1
realisations = 2
[contact_filter]
model = "1d"
[solver]
harmonics = 8
"""


def test_resolved_case_has_every_computed_default_and_the_rerun_repeats_the_bands(tmp_path, capsys):
    """Contact stiffness of the radii, the drawn seed, realisations, shortest wavelength, the filter's patch."""
    from fourail.components.hertz import hertz_stiffness

    case = tmp_path / "case.toml"
    case.write_text(HERTZ)
    out = tmp_path / "b"
    assert main(["bands", str(case), "--out", str(out), "--json"]) == 0
    first = _json(capsys)
    resolved = first["case"]
    (wheel,) = resolved["wheels"]
    assert wheel["contact_stiffness"] == float(hertz_stiffness(100e3, 0.46, 0.3))
    assert (wheel["wheel_radius"], wheel["rail_radius"]) == (0.46, 0.3)
    rough = resolved["roughness"]
    assert rough["realisations"] == 2 and rough["shortest_wavelength"] == 0.1
    assert isinstance(rough["seed"], int)  # drawn when the case was read: the same phases again
    filt = resolved["contact_filter"]
    assert filt == {"model": "1d", "weighting": "uniform", "load": 100e3, "wheel_radius": 0.46, "rail_radius": 0.3,
                    "youngs_modulus": 2.1e11, "poisson": 0.3, "half_length": first["contact_filter"]["half_length_m"]}
    assert resolved["solver"] == {"harmonics": 8, "rtol": 1e-8, "method": "auto", "guard": "always"}
    for source in ("bands.json", "force_bands.csv", "effective_roughness.csv"):
        assert main(["bands", str(out / source), "--json"]) == 0
        again = _json(capsys)
        assert again["case"] == resolved, source
        for key in ("force_bands", "contact_filter", "effective_roughness"):
            assert again[key] == first[key], (source, key)
    # a file read twice draws two seeds: only the recorded one repeats the numbers
    assert main(["bands", str(case), "--json"]) == 0
    assert _json(capsys)["case"]["roughness"]["seed"] != rough["seed"]


@pytest.mark.parametrize("table, key, value, field", [
    ("wheels", "contact_stiffness", 1.2e9, "wheels[0]"),
    ("contact_filter", "half_length", 0.005, "contact_filter"),
])
def test_a_recorded_default_that_disagrees_with_its_inputs_is_refused(tmp_path, capsys, table, key, value, field):
    case = tmp_path / "case.toml"
    case.write_text(HERTZ)
    assert main(["bands", str(case), "--out", str(tmp_path / "b.json")]) == 0
    capsys.readouterr()
    doc = json.loads((tmp_path / "b.json").read_text())
    entry = doc["case"][table]
    (entry[0] if isinstance(entry, list) else entry)[key] = value
    (tmp_path / "edited.json").write_text(json.dumps(doc))
    assert main(["bands", str(tmp_path / "edited.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field in err[0] and "not both" in err[0] and key in err[0]


def test_with_tables_recomputes_what_follows_from_the_changed_tables(tmp_path):
    """The contact stiffness and the filter's patch follow a new static load; the drawn seed is kept."""
    case = tmp_path / "case.toml"
    case.write_text(HERTZ)
    loaded = load_case(case)
    lighter = loaded.with_tables(wheels=[{"wheel_radius": 0.46, "rail_radius": 0.3, "static_load": 50e3}])
    assert lighter.wheels[0].contact_stiffness < loaded.wheels[0].contact_stiffness
    assert lighter.contact_filter.half_length < loaded.contact_filter.half_length
    assert lighter.spec["contact_filter"]["load"] == 50e3
    assert lighter.spec["roughness"]["seed"] == loaded.spec["roughness"]["seed"]


def test_growth_rerun_from_its_output_repeats_the_rates_with_the_wear_law_recorded(tmp_path, capsys):
    case = tmp_path / "case.toml"
    case.write_text("[roughness]\ntype = \"harmonic\"\namplitude = 1e-6\nwavelength = 0.3\n[solver]\nharmonics = 6\n")
    out = tmp_path / "g"
    assert main(["growth", str(case), "--rates", "--out", str(out), "--json"]) == 0
    first = _json(capsys)
    assert first["case"]["wear"] == {"wear_coefficient": 1e-13, "creepage": 0.003, "traction_coefficient": 0.3,
                                     "wheel_radius": 0.575, "rail_radius": 0.3, "contact_filter": True,
                                     "linearisation": "smooth"}
    assert first["case"]["roughness"]["phase"] == 0.0
    for source in ("growth.json", "growth_rates.csv"):
        assert main(["growth", str(out / source), "--rates", "--json"]) == 0
        again = _json(capsys)
        assert again["case"] == first["case"], source
        assert again["growth_rates"] == first["growth_rates"] and again["fastest"] == first["fastest"], source


def test_simulate_rerun_from_its_output_records_every_time_domain_setting(tmp_path, capsys):
    from fourail.io.case import TIMEDOMAIN_SETTINGS_KEYS

    case = tmp_path / "case.toml"
    case.write_text("[motion]\nspeed = 20.0\n" + QUICK_TIMEDOMAIN)
    out = tmp_path / "td"
    assert main(["simulate", str(case), "--out", str(out)]) == 0
    capsys.readouterr()
    doc = json.loads((out / "timedomain_harmonics.json").read_text())
    table = doc["case"]["timedomain"]
    assert {k for k in TIMEDOMAIN_SETTINGS_KEYS if doc["timedomain_settings"].get(k) is not None} <= set(table)
    assert table["steps_per_period"] == doc["timedomain_settings"]["steps_per_period"]
    assert table["contact"] == "linear" and table["harmonics"] == len(doc["wheels"][0]["components"])
    assert main(["simulate", str(out / "timedomain_harmonics.json"), "--json"]) == 0
    again = _json(capsys)
    assert again["case"] == doc["case"] and again["wheels"] == doc["wheels"]


@pytest.mark.parametrize("tables", [
    HERTZ,
    HERTZ.replace('model = "1d"', 'model = "2d"\nalpha = 0.5'),
    HERTZ.replace('model = "1d"', 'half_length = 0.006\nweighting = "pressure"'),
    HERTZ.replace('model = "1d"', 'model = "2d"\nalpha = 0.5\nhalf_length = 0.006\nhalf_width = 0.004'),
    '[roughness]\ntype = "harmonics"\ncomponents = [{amplitude = 1e-6, wavelength = 0.3}, '
    '{amplitude = 2e-6, frequency = 400.0, phase = 1.0}]\n[contact_filter]\nhalf_length = 0.006\n',
])
def test_the_resolved_case_reads_back_to_itself_and_the_same_roughness(tables):
    """Read from its resolved case, a case is the same case: tables, filter, wheels and roughness coefficients."""
    import numpy as np

    from fourail.io import case_from_mapping

    first = case_from_mapping(_tables(tables))
    again = case_from_mapping(first.spec)
    assert again.spec == first.spec
    assert again.contact_filter == first.contact_filter and again.wheels == first.wheels
    L = first.track.sleeper_spacing
    for a, b in zip(first.realisations, again.realisations, strict=True):
        np.testing.assert_array_equal(a.coefficients(L, first.harmonics), b.coefficients(L, first.harmonics))


def _tables(text: str) -> dict:
    """The tables of a case file's text."""
    import tomllib

    return tomllib.loads(text)
