"""`fourail run` and `fourail receptance`: schemas, files, errors."""

from __future__ import annotations

import json
import math
import textwrap

import numpy as np
import pytest

import fourail
from fourail.export import read_csv_columns
from fourail.cli import main
from fourail.receptance.moving import moving_receptance
from fourail.receptance.stationary import stationary_receptance


def run_cli(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def default_json():
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["run", "--json"]) == 0
    return json.loads(buf.getvalue())


def test_run_default_json_schema(default_json):
    d = default_json
    assert d["speed_m_s"] == 40.0 and d["period_bays"] == 1 and d["harmonics"] == 50
    assert set(d) >= {"speed_m_s", "period_bays", "harmonics", "wheels", "warnings", "timing_s"}
    assert set(d["timing_s"]) == {"receptances", "solve", "total"}
    (w,) = d["wheels"]
    assert w["position_m"] == 0.0 and w["static_load_n"] == 100e3
    assert w["min_force_n"] < 100e3 < w["max_force_n"]
    comps = w["components"]
    f = [c["frequency_hz"] for c in comps]
    assert f == sorted(f) and f[0] > 0
    assert len(comps) == 50  # every non-zero frequency solved: k = 1..K
    assert comps[0]["frequency_hz"] == pytest.approx(40 / 0.6)
    assert 0.01 < comps[0]["amplitude_n"] / 100e3 < 0.03
    assert d["warnings"] == []


def test_run_summary_table(capsys):
    code, out, err = run_cli(capsys, "run")
    assert code == 0
    assert "static load 100000 N" in out
    assert "66.6667" in out and "% of static" in out


def test_run_case_file_and_out_folder(tmp_path, capsys):
    case = tmp_path / "case.toml"
    case.write_text(textwrap.dedent("""
        title = "two wheels, harmonic roughness"
        [track]
        preset = "paper"
        [[wheels]]
        position = 0.0
        [[wheels]]
        position = -3.3
        [motion]
        speed = 40.0
        [roughness]
        type = "harmonic"
        amplitude = 1e-5
        frequency = 500.0
        [solver]
        harmonics = 20
    """))
    out = tmp_path / "res"
    code, stdout, err = run_cli(capsys, "run", str(case), "--json", "--out", str(out))
    assert code == 0
    d = json.loads(stdout)
    assert d["period_bays"] == 2 and len(d["wheels"]) == 2
    names = {p.name for p in out.iterdir()}
    assert names == {"result.json", "spectrum.csv", "history.csv", "equivalent_roughness.csv",
                     "force_spectrum.png", "position_history.png", "equivalent_roughness.png"}
    spec = read_csv_columns(out / "spectrum.csv")
    sel = (spec["wheel"] == 0) & np.isclose(spec["frequency_hz"], 500.0)
    assert sel.sum() == 1 and spec["amplitude_n"][sel][0] > 1000
    hist = read_csv_columns(out / "history.csv")
    assert "# column force_wheel0_n [N]" in (out / "history.csv").read_text()
    assert np.all(np.isfinite(hist["force_wheel0_n"])) and hist["x_m"][-1] == pytest.approx(1.2)
    assert (out / "force_spectrum.png").stat().st_size > 10_000


def test_speed_override_keeps_the_roughness_frequency(tmp_path, capsys):
    case = tmp_path / "case.toml"
    case.write_text('[roughness]\ntype = "harmonic"\namplitude = 1e-5\nfrequency = 1000.0\n[solver]\nharmonics = 20\n')
    code, stdout, _ = run_cli(capsys, "run", str(case), "--speed", "80", "--json")
    d = json.loads(stdout)
    assert d["speed_m_s"] == 80.0 and d["period_bays"] == 2  # Table 3: 1000 Hz at 80 m/s: N = 2
    f = [c["frequency_hz"] for c in d["wheels"][0]["components"]]
    assert any(abs(x - 1000.0) < 1e-9 for x in f)


@pytest.mark.parametrize("text,fragment", [
    ("[track]\nsleeper_spacing = -0.6\n", "sleeper_spacing"),
    ("[track.pad]\nstiffness = 0\n", "stiffness"),
    ("[track.ballast]\nloss_factor = -1\n", "loss_factor"),
    ("[track.sleeper]\nmass = 0\n", "sleeper.mass"),
    ("[track]\npreset = \"nope\"\n", "unknown preset"),
    ("[track.rail]\ndensty = 7850\n", "densty"),
    ("[motion]\nspeed = 0\n", "speed"),
    ("[motion]\nspeed = 2000\n", "critical speed"),
    ("[wheels]\nmass = 1\n", "wheels"),
    ("[[wheels]]\nmass = -5\n", "mass"),
    ("[roughness]\ntype = \"sine\"\n", "roughness.type"),
    ("[roughness]\ntype = \"harmonic\"\namplitude = 1e-5\n", "wavelength"),
    ("[solver]\nharmonics = 0\n", "harmonics"),
    ("colour = 1\n", "colour"),
    ("[track\n", "invalid TOML"),
])
def test_bad_case_files_give_one_line_errors(tmp_path, capsys, text, fragment):
    case = tmp_path / "bad.toml"
    case.write_text(text)
    out = tmp_path / "out"
    code, stdout, err = run_cli(capsys, "run", str(case), "--out", str(out))
    assert code == 2
    assert fragment in err
    assert err.count("fourail: error") == 1 and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()  # nothing half-written
    assert not any(p.name.startswith(".fourail-") for p in tmp_path.iterdir())


def test_receptance_stationary_json(capsys):
    code, out, _ = run_cli(capsys, "receptance", "--frequencies", "100,500,1070", "--positions", "0,0.3", "--json")
    assert code == 0
    d = json.loads(out)
    assert d["frequency_hz"] == [100.0, 500.0, 1070.0]
    assert [c["position_m"] for c in d["curves"]] == [0.0, 0.3]
    ref = stationary_receptance(fourail.paper_track(), 2 * np.pi * np.array([100.0, 500.0, 1070.0]), [0.0, 0.3])
    for i, c in enumerate(d["curves"]):
        np.testing.assert_array_equal(np.array(c["real"]) + 1j * np.array(c["imag"]), ref[:, i])


def test_receptance_moving_json(capsys):
    code, out, _ = run_cli(capsys, "receptance", "--speed", "40", "--orders=-3:3", "--offset=0",
                           "--frequencies", "0,500", "--json")
    assert code == 0
    d = json.loads(out)
    assert d["orders"] == [-3, -2, -1, 0, 1, 2, 3] and d["speed_m_s"] == 40.0 and d["offset_m"] == 0.0
    r = np.array(d["real"]) + 1j * np.array(d["imag"])
    assert r.shape == (2, 7)
    ref = moving_receptance(fourail.paper_track(), 40.0, [0.0, 2 * math.pi * 500.0], np.arange(-3, 4))
    np.testing.assert_allclose(r, ref, rtol=1e-12, atol=0)


def test_moving_receptance_says_how_long_it_will_take(tmp_path, capsys):
    """The status line of a moving-load grid gives its expected time (about 25 ms a frequency): 400 points
    are about 10 s before the first is computed."""
    from fourail.resources import SECONDS_PER_MOVING_FREQUENCY, format_duration

    code, _, err = run_cli(capsys, "receptance", "--speed", "40", "--frequencies", "100,200", "--out",
                           str(tmp_path / "r"))
    assert code == 0
    assert f"for 2 frequencies (about {format_duration(2 * SECONDS_PER_MOVING_FREQUENCY)}) ..." in err
    assert format_duration(400 * SECONDS_PER_MOVING_FREQUENCY) == "10 s"


def test_receptance_plot_and_table(tmp_path, capsys):
    png = tmp_path / "fig3.png"
    code, out, _ = run_cli(capsys, "receptance", "--fmin", "50", "--fmax", "3000", "--points", "40", "--plot", str(png))
    assert code == 0 and png.stat().st_size > 10_000
    assert "frequency [Hz]" in out and len(out.splitlines()) == 41


@pytest.mark.parametrize("argv,fragment", [
    (["receptance", "--frequencies", "1,x"], "--frequencies"),
    (["receptance", "--frequencies", "nan"], "finite"),
    (["receptance", "--speed", "-1", "--frequencies", "10"], "speed"),
    (["receptance", "--speed", "40", "--orders", "3:1", "--frequencies", "10"], "--orders"),
    (["receptance", "--fmin", "100", "--fmax", "10"], "fmin"),
])
def test_receptance_bad_input(capsys, argv, fragment):
    code, _, err = run_cli(capsys, *argv)
    assert code == 2 and fragment in err and "Traceback" not in err
