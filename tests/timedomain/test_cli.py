"""``fourail simulate``: JSON schema, output files, errors."""

import json

import pytest

from fourail.cli import main
from fourail.export import read_csv_rows
from tests.quick_tables import QUICK_TIMEDOMAIN

FAST = """
[motion]
speed = 20.0

""" + QUICK_TIMEDOMAIN + "harmonics = 4\n"


@pytest.fixture
def case(tmp_path):
    path = tmp_path / "case.toml"
    path.write_text(FAST)
    return path


def test_json_output_schema(case, capsys):
    assert main(["simulate", str(case), "--json"]) == 0
    out = capsys.readouterr()
    data = json.loads(out.out)  # pure JSON on stdout
    assert "simulating" in out.err  # progress on stderr
    assert data["speed_m_s"] == 20.0
    assert isinstance(data["warnings"], list)
    assert data["lead_in"]["automatic"] is False and data["lead_in"]["time_s"] == pytest.approx(0.02, abs=1e-3)
    (wheel,) = data["wheels"]
    assert wheel["position_m"] == 0.0 and wheel["static_load_n"] == 100e3
    assert wheel["min_force_n"] < 100e3 < wheel["max_force_n"]
    comps = wheel["components"]
    assert len(comps) == 4
    f1 = 20.0 / 0.6
    for k, c in enumerate(comps, start=1):
        assert set(c) == {"frequency_hz", "amplitude_n", "phase_rad"}
        assert c["frequency_hz"] == pytest.approx(k * f1, rel=1e-12)
        assert c["amplitude_n"] > 0 and -3.1416 < c["phase_rad"] < 3.1416


def test_speed_option_and_output_files(case, tmp_path, capsys):
    out_dir = tmp_path / "out"
    assert main(["simulate", str(case), "--speed", "30", "--contact", "hertz", "--out", str(out_dir)]) == 0
    text = capsys.readouterr().out
    assert "30 m/s" in text and "hertz" in text
    header, _ = read_csv_rows(out_dir / "timedomain_history.csv")
    assert ",".join(header).startswith("time_s,x0_m,force0_n")  # wheels from 0
    summary = json.loads((out_dir / "timedomain_harmonics.json").read_text())
    assert summary["speed_m_s"] == 30.0 and summary["contact"] == "hertz"


def test_harmonic_roughness_from_frequency(case, tmp_path, capsys):
    assert main(["simulate", str(case), "--json"]) == 0
    smooth = json.loads(capsys.readouterr().out)["wheels"][0]["components"]
    path = tmp_path / "rough.toml"
    path.write_text(FAST + '\n[roughness]\ntype = "harmonic"\namplitude = 1e-6\nfrequency = 100.0\n')
    assert main(["simulate", str(path), "--json"]) == 0
    rough = json.loads(capsys.readouterr().out)["wheels"][0]["components"]
    # 100 Hz at 20 m/s: wavelength 0.2 m, period one bay, so the same frequencies; the
    # roughness changes the third (100 Hz) component most
    assert [c["frequency_hz"] for c in rough] == [c["frequency_hz"] for c in smooth]
    change = [abs(r["amplitude_n"] - s["amplitude_n"]) for r, s in zip(rough, smooth)]
    assert change.index(max(change)) == 2


@pytest.mark.parametrize(
    "text, message",
    [
        ("[motion]\nspeed = -3.0\n", "speed"),
        ("[motion]\nvelocity = 3.0\n", "velocity"),
        ("[[wheels]]\nmass = -1.0\n", "wheels[0].mass"),
        ('[roughness]\ntype = "harmonic"\namplitude = 1e-6\n', "wavelength"),
    ],
)
def test_bad_case_exits_with_a_one_line_message(tmp_path, capsys, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    assert main(["simulate", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 + err.count("fourail simulate:")


def test_case_file_damping_is_replaced_by_viscous_with_a_note(tmp_path):
    """The time-domain model represents only viscous damping: other conventions are replaced, and said so."""
    from fourail import load_case
    from fourail.workflows.timedomain import viscous_track

    path = tmp_path / "c.toml"
    path.write_text('[track]\ndamping = "hysteretic"\ndamping_reference_frequency = 500.0\n')
    track, note = viscous_track(load_case(path).track)
    assert track.damping.kind == "viscous"
    assert track.damping.reference_frequency == 500.0
    assert note is not None and "viscous" in note
    assert viscous_track(track) == (track, None)


def test_result_plot_and_csv(tmp_path):
    """The position-history plot draws one line per wheel (matplotlib imported only here)."""
    import matplotlib

    matplotlib.use("Agg")
    import fourail
    from fourail.timedomain import TimeDomainSettings, simulate

    settings = TimeDomainSettings(elements_per_bay=5, max_frequency=1000.0, lead_in_time=0.02, margin_bays=10)
    res = simulate(fourail.paper_track(damping="viscous"), fourail.paper_wheel(), 20.0, periods=2, settings=settings)
    ax = res.plot()
    assert len(ax.lines) == 1
    x, p = res.position_history(0)
    assert x[0] == pytest.approx(0.0) and x[-1] == pytest.approx(1.2)
    header, rows = read_csv_rows(res.to_csv(tmp_path / "h.csv"))
    assert len(rows) == res.time.size - res.window_start


def test_default_harmonics_reach_past_the_roughness_frequency(tmp_path, capsys):
    """Without a harmonics count, a roughness case reports up to 1.5 times its frequency."""
    path = tmp_path / "rough.toml"
    text = FAST.replace("harmonics = 4\n", "") + '\n[roughness]\ntype = "harmonic"\namplitude = 1e-6\nfrequency = 200.0\n'
    path.write_text(text)
    assert main(["simulate", str(path), "--json"]) == 0
    comps = json.loads(capsys.readouterr().out)["wheels"][0]["components"]
    assert comps[-1]["frequency_hz"] >= 1.5 * 200.0 - 1e-9
    assert any(abs(c["frequency_hz"] - 200.0) < 1e-9 for c in comps)
