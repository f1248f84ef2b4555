"""``fourail bands``: JSON, tables and files of band levels for a case with realisations and a contact filter."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fourail.cli import main
from fourail.components.hertz import contact_semi_axes
from fourail.roughness.spectrum import RoughnessSpectrum

CASE = """
title = "ISO 3095 limit roughness, filtered"
[motion]
speed = 40.0
[solver]
harmonics = 20
[roughness]
type = "spectrum"
preset = "iso3095"
period_bays = 2
seed = 2
shortest_wavelength = 0.04
realisations = {realisations}
[contact_filter]
rail_radius = 0.3
"""


@pytest.fixture
def case(tmp_path):
    def write(realisations: int = 2, extra: str = "") -> str:
        p = tmp_path / f"case{realisations}.toml"
        p.write_text(CASE.format(realisations=realisations) + extra)
        return str(p)

    return write


def test_json_lists_force_statistics_and_effective_roughness(case, capsys, tmp_path):
    out = tmp_path / "bands"
    assert main(["bands", case(2), "--json", "--out", str(out)]) == 0
    data = json.loads(capsys.readouterr().out)  # pure JSON on stdout
    assert data["realisations"] == 2 and data["speed_m_s"] == 40.0 and data["wheel"] == 0
    a, _ = contact_semi_axes(100e3, 0.575, 0.3)  # preset wheel load and radius
    assert data["contact_filter"]["half_length_m"] == pytest.approx(a, rel=1e-12)
    fb = data["force_bands"]
    assert [b["nominal_hz"] for b in fb][:3] == [31.5, 63.0, 100.0]
    assert all(b["std_db"] >= 0 for b in fb) and any(b["std_db"] > 0.1 for b in fb)
    assert all(b["min_db"] <= b["mean_db"] <= b["max_db"] for b in fb)
    # complete bands only: below K c/L = 1333 Hz
    assert max(b["frequency_hz"] for b in fb) * 10**0.05 <= 20 * 40 / 0.6
    eff = data["effective_roughness"]
    lam = [b["wavelength_m"] for b in eff]
    assert lam == sorted(lam, reverse=True)
    assert eff[0]["actual_db"] is None and eff[0]["equivalent_db"] > 0  # 63 cm: axle load only
    # files: the total loads back as a spectrum, with speed and wheel in its source
    back = RoughnessSpectrum.from_csv(out / "effective_roughness.csv")
    assert np.allclose(back.level_db, [b["level_db"] for b in eff], rtol=0, atol=1e-12)
    assert "40 m/s" in back.source and "wheel 0" in back.source
    text = (out / "force_bands.csv").read_text()
    rows = [ln for ln in text.splitlines() if not ln.startswith("#")]
    assert rows[0] == "frequency_hz,nominal_hz,mean_db,std_db,energy_mean_db,min_db,max_db"
    assert len(rows) == 1 + len(fb) and "# source: " in text
    for name in ("force_bands.png", "effective_roughness.png"):
        assert (out / name).stat().st_size > 1000


def test_table_of_one_realisation(case, capsys):
    assert main(["bands", case(1)]) == 0
    text = capsys.readouterr().out
    assert "ISO 3095 limit roughness, filtered" in text
    assert "1 realisation" in text and "Hertz half-length a = 7.978 mm" in text
    force = text.split("dB re 1 N]")[1].split("total effective")[0]
    assert force.splitlines()[1].split() == ["band", "[Hz]", "level"]
    row63 = [ln.split() for ln in text.splitlines() if ln.split()[:1] == ["63"]]
    assert len(row63) == 2  # the 63 Hz force band and the 63 cm roughness band


@pytest.mark.parametrize(
    "args, extra, message",
    [
        ([], "alpha = 0.5\n", "contact_filter.alpha applies to model = '2d' only"),
        ([], "half_lenght = 0.008\n", "unknown key in [contact_filter]: half_lenght"),
        (["--wheel", "1"], "", "--wheel must be in 0..0"),
    ],
)
def test_bad_input_exits_with_a_one_line_message(case, capsys, args, extra, message):
    assert main(["bands", case(2, extra), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fourail: error:") and message in err and "\n" not in err
