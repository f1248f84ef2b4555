"""``fourail roughness``: JSON and table output, realised profile files, analysis."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fourail.cli import main
from fourail.io.csv import read_profile_csv
from fourail.roughness.spectrum import load_spectrum_preset

ISO3095_DB = [
    17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
    -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0,
]  # fmt: skip


def _json(capsys) -> dict:
    out = capsys.readouterr().out
    return json.loads(out)  # pure JSON on stdout, nothing else


def test_preset_json_lists_bands_long_to_short(capsys):
    assert main(["roughness", "--preset", "iso3095", "--json"]) == 0
    data = _json(capsys)
    assert list(data) == ["fourail_version", "command", "bands"]  # the inputs, then the spectrum
    lam = [b["wavelength_m"] for b in data["bands"]]
    assert lam == sorted(lam, reverse=True)
    assert [b["level_db"] for b in data["bands"]] == ISO3095_DB
    # Full double precision: the exact base-10 centres survive the round trip.
    assert lam == list(load_spectrum_preset("iso3095").wavelength_m)
    assert lam[0] == 10**-0.4


def test_preset_table_is_readable(capsys):
    assert main(["roughness", "--preset", "iso3095"]) == 0
    out = capsys.readouterr().out
    assert "ISO 3095" in out
    rows = [ln.split() for ln in out.splitlines() if ln.strip() and ln.split()[0] in ("40", "0.315")]
    assert rows[0][0] == "40" and float(rows[0][-1]) == 17.1
    assert rows[-1][0] == "0.315" and float(rows[-1][-1]) == -11.0


def test_file_spectrum(tmp_path, capsys):
    p = tmp_path / "rail.csv"
    p.write_text("# source: test rail\nwavelength_m,level_db\n0.1,3.5\n0.05,-1.25\n")
    assert main(["roughness", "--file", str(p), "--json"]) == 0
    data = _json(capsys)
    assert data["bands"] == [{"wavelength_m": 0.1, "level_db": 3.5}, {"wavelength_m": 0.05, "level_db": -1.25}]
    assert data["command"] == f"fourail roughness --file {p} --json"


def test_realise_then_analyse_reproduces_the_preset(tmp_path, capsys):
    out = tmp_path / "profile.csv"
    args = ["roughness", "--preset", "iso3095", "--realise", "--period-bays", "10", "--seed", "7", "--out", str(out)]
    assert main(args) == 0
    capsys.readouterr()
    x, z = read_profile_csv(out)
    assert [ln for ln in out.read_text().splitlines() if not ln.startswith("#")][0] == "x_m,z_m"
    assert x[0] == 0.0
    assert x.size * (x[1] - x[0]) == pytest.approx(6.0, rel=1e-12)  # 10 bays of 0.6 m, end point not repeated
    # Band levels within 0.5 dB of the input (here to rounding of the CSV's full precision).
    for extra in ([], ["--period-bays", "10"]):
        assert main(["roughness", "--analyse", str(out), "--json", *extra]) == 0
        bands = _json(capsys)["bands"]
        assert [b["wavelength_m"] for b in bands] == pytest.approx(list(load_spectrum_preset("iso3095").wavelength_m))
        assert np.max(np.abs(np.array([b["level_db"] for b in bands]) - ISO3095_DB)) < 1e-6
    # Same seed, same file; the table form of the analysis prints all bands.
    out2 = tmp_path / "again.csv"
    assert main([*args[:-1], str(out2)]) == 0
    def data(p):  # the files name the command line that wrote them (and so their own name)
        return [ln for ln in p.read_text().splitlines() if not ln.startswith("# command:")]

    assert data(out2) == data(out)
    capsys.readouterr()
    assert main(["roughness", "--analyse", str(out)]) == 0
    assert "0.315" in capsys.readouterr().out


def test_realise_with_sleeper_spacing_and_json_summary(tmp_path, capsys):
    out = tmp_path / "p.csv"
    assert main(
        ["roughness", "--preset", "iso3095", "--realise", "--period-bays", "4", "--sleeper-spacing", "0.65",
         "--seed", "1", "--out", str(out), "--json"]
    ) == 0  # fmt: skip
    summary = _json(capsys)
    assert summary["period_length_m"] == pytest.approx(2.6)
    x, z = read_profile_csv(out)
    assert summary["n_samples"] == x.size
    assert summary["rms_m"] == pytest.approx(float(np.sqrt(np.mean(z**2))), rel=1e-12)


@pytest.mark.parametrize(
    "argv, message",
    [
        (["roughness"], "give --preset"),
        (["roughness", "--preset", "nope"], "unknown roughness preset"),
        (["roughness", "--preset", "iso3095", "--realise", "--out", "x.csv"], "--period-bays"),
        (["roughness", "--preset", "iso3095", "--realise", "--period-bays", "3"], "--out"),
        (["roughness", "--preset", "iso3095", "--realise", "--period-bays", "1", "--out", "x.csv"], "lengthen the period"),
        (["roughness", "--preset", "iso3095", "--realise", "--period-bays", "0", "--out", "x.csv"], "--period-bays"),
        (["roughness", "--preset", "iso3095", "--seed", "3"], "only with --realise"),
        (["roughness", "--file", "does-not-exist.csv"], "cannot read"),
        (["roughness", "--analyse", "does-not-exist.csv"], "cannot read"),
    ],
)
def test_errors_are_one_line_messages(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    err = captured.err.strip()
    assert err.startswith("fourail: error:") and message in err
    assert len(err.splitlines()) == 1
    assert not (tmp_path / "x.csv").exists()


def test_analyse_period_mismatch_is_reported(tmp_path, capsys):
    out = tmp_path / "p.csv"
    main(["roughness", "--preset", "iso3095", "--realise", "--period-bays", "3", "--seed", "2", "--out", str(out)])
    capsys.readouterr()
    assert main(["roughness", "--analyse", str(out), "--period-bays", "4"]) == 2
    assert "does not match" in capsys.readouterr().err
