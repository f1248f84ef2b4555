"""``fourail growth``: JSON of the rates and the evolution, and one-line errors naming the key."""

from __future__ import annotations

import json
import textwrap

import pytest

from fourail.cli import main

CASE = """
[[wheels]]
position = 0.0
[solver]
harmonics = 8
[roughness]
type = "harmonics"
components = [{amplitude = 1e-6, wavelength = 0.26666666666666666}]
[wear]
period_bays = 4
{extra}
[[traffic]]
passes = {passes}
"""


def _run(tmp_path, capsys, extra="", passes="1", *argv):
    case = tmp_path / "case.toml"
    case.write_text(textwrap.dedent(CASE.replace("{extra}", extra).replace("{passes}", passes)))
    code = main(["growth", str(case), *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_growth_json_rates_and_evolution(tmp_path, capsys):
    code, out, _ = _run(tmp_path, capsys, "", "1", "--passes", "1e5", "--updates", "10", "--at", "5e4,1e5",
                        "--json", "--out", str(tmp_path / "g"))
    assert code == 0
    d = json.loads(out)
    rates = [r["rate_db_per_million_passes"] for r in d["growth_rates"]]
    assert d["fastest"]["rate_db_per_million_passes"] == max(rates)
    for r in d["growth_rates"]:  # frequency at the running speed fixes the wavelength
        assert r["frequency_hz"] * r["wavelength_m"] == pytest.approx(40.0)
    assert [e["passes"] for e in d["evolution"]] == pytest.approx([0.0, 5e4, 1e5])
    # the 3/8 in L/2.25 (N = 4) is the roughness: its band is in the first spectrum
    assert d["evolution"][0]["bands"]
    assert d["mean_wear_mm_per_million_passes"] > 0
    assert d["fastest_pattern"][0]["relative_amplitude"] == 1.0
    for f in ("growth_rates.csv", "growth_rates.png", "growth_spectra.csv", "growth_spectra.png", "growth.json",
              "growth_profiles.csv"):
        assert (tmp_path / "g" / f).is_file()


def test_growth_at_outside_the_run(tmp_path, capsys):
    code, _, err = _run(tmp_path, capsys, "", "1", "--passes", "1e5", "--at", "2e5")
    assert code == 2 and "--at" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("extra, passes, key", [
    ("wear_coefficient = -1e-13", "1", "wear.wear_coefficient"),
    ("creepage = -0.01", "1", "wear.creepage"),
    ("", "0", "traffic[0].passes"),
    ("period_bays_ = 3", "1", "period_bays_"),
    ("linearisation = 'x'", "1", "wear.linearisation"),
])
def test_growth_bad_input_one_line(tmp_path, capsys, extra, passes, key):
    text = CASE.replace("period_bays = 4\n", "" if "period_bays_" in extra else "period_bays = 4\n")
    case = tmp_path / "case.toml"
    case.write_text(textwrap.dedent(text.replace("{extra}", extra).replace("{passes}", passes)))
    code = main(["growth", str(case), "--rates"])
    err = capsys.readouterr().err
    assert code == 2
    assert key in err and len(err.strip().splitlines()) == 1


def test_growth_period_not_multiple_of_roughness(tmp_path, capsys):
    code, _, err = _run(tmp_path, capsys, "", "1", "--rates")
    assert code == 0
    case = tmp_path / "case.toml"
    case.write_text(case.read_text().replace("period_bays = 4", "period_bays = 6"))
    assert main(["growth", str(case), "--rates"]) == 2
    err = capsys.readouterr().err
    assert "wear.period_bays" in err and len(err.strip().splitlines()) == 1


def test_growth_profile_not_on_whole_bays(tmp_path, capsys):
    """A measured profile whose samples do not span its period of whole bays: one line, exit 2."""
    (tmp_path / "p.csv").write_text("x_m,z_m\n" + "".join(f"{i / 100},{1e-6 * (i % 7)}\n" for i in range(100)))
    case = tmp_path / "case.toml"
    case.write_text('[roughness]\ntype = "profile"\nfile = "p.csv"\nperiod_bays = 2\n[solver]\nharmonics = 8\n')
    assert main(["growth", str(case), "--rates"]) == 2
    err = capsys.readouterr().err
    assert "period of 2 bays" in err and len(err.strip().splitlines()) == 1


def test_growth_of_a_smooth_rail_resolves_wavelengths_between_the_sleeper_harmonics(tmp_path, capsys):
    """Without ``[wear] period_bays`` a 1-bay roughness period is repeated to 20 bays (lines every L/20 in k)."""
    case = tmp_path / "case.toml"
    case.write_text("[solver]\nharmonics = 6\n")
    assert main(["growth", str(case), "--rates", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["period_bays"] == 20
    waves = sorted({round(r["wavelength_m"], 9) for r in d["growth_rates"]})
    assert len(waves) > 6 * 20 // 2  # not only the sleeper harmonics L/k
    case.write_text("[solver]\nharmonics = 6\n[wear]\nperiod_bays = 1\n")
    assert main(["growth", str(case), "--rates", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["period_bays"] == 1
    assert all(abs(0.6 / r["wavelength_m"] - round(0.6 / r["wavelength_m"])) < 1e-9 for r in d["growth_rates"])
