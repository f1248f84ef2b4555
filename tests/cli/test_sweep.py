"""``fourail sweep``: output schema, files and errors."""

from __future__ import annotations

import json

import numpy as np

from fourail.cli import main


def test_sweep_json(capsys):
    assert main(["sweep", "--speeds", "40", "--fmin", "100", "--fmax", "1500", "--points", "12", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    (sw,) = doc["sweeps"]
    assert sw["speed_m_s"] == 40.0 and sw["harmonics"] >= 1500 / (40 / 0.6) + 5
    rows = sw["rows"]
    assert len(rows) == 12
    f = np.array([r["frequency_hz"] for r in rows])
    req = np.array([r["requested_hz"] for r in rows])
    assert np.all(np.abs(f - req) <= 0.5 * (40 / 0.6) / 8 + 1e-9)
    for r in rows:
        assert r["bays_N"] <= 8 and r["force_amplitude_n"] > 0
        # dB of the rms re 1 N: 20 log10(2|P| / sqrt(2)), 3.01 dB below the former peak level 20 log10(2|P|)
        assert abs(r["force_level_db_rms"] - (20 * np.log10(r["force_amplitude_n"]) - 20 * np.log10(np.sqrt(2)))) < 1e-9
        assert "force_level_db" not in r
    assert "rms" in doc["force_level_convention"] and "rms" in sw["force_level_convention"]
    assert doc["timing_s"]["total"] > 0


def test_sweep_out_folder(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["sweep", "--speeds", "30,60", "--points", "8", "--jobs", "1", "--no-progress",
                 "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {"sweep.csv", "sweep.json", "sweep.png"}
    lines = [ln for ln in (out / "sweep.csv").read_text().splitlines() if not ln.startswith("#")]
    assert len(lines) == 1 + 2 * 8 and lines[0].startswith("speed_m_s,requested_hz,frequency_hz")
    assert "# column frequency_hz [Hz]" in (out / "sweep.csv").read_text()
    text = capsys.readouterr().out
    assert "30 m/s" in text and "60 m/s" in text


def test_sweep_bad_speeds(capsys):
    assert main(["sweep", "--speeds", "80:20:10"]) == 2
    assert "--speeds" in capsys.readouterr().err


def test_sweep_input_errors_before_any_work(capsys):
    assert main(["sweep", "--max-bays", "0"]) == 2
    assert "--max-bays" in capsys.readouterr().err
    assert main(["sweep", "--harmonics", "10", "--points", "5"]) == 2
    err = capsys.readouterr().err
    assert "solver.harmonics" in err and "sweep:" not in err  # no progress bar started
