"""A run read back from its own output repeats the same computation, command-line options included.

The options that replace case values (``sweep --speeds/--frequencies/
--amplitude/--max-bays``, ``--damping``, ``simulate --contact/--harmonics``)
go into the resolved case the outputs carry, so ``fourail <command>
out/<file>.json`` (or ``.csv``) solves the same case without them. And the
commands that solve pass the case's ``[solver]`` settings through.
"""

from __future__ import annotations

import json

import pytest

from fourail.cli import main
from fourail.io import case_from_output, load_case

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
    case.write_text("[motion]\nspeed = 20.0\n[timedomain]\nelements_per_bay = 5\nmax_frequency = 1000.0\n"
                    "lead_in_time = 0.02\nlead_in_max_frequency = 1000.0\nmargin_bays = 10\nabsorbing_bays = 15\n"
                    "periods = 2\nharmonics = 4\n")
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
    calls = _record_settings(monkeypatch, fixed_points, "quasi_receptance_fields")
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
