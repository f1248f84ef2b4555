"""The case reader: one [roughness] schema, [timedomain] options, TOML and CSV file errors."""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.io import roughness_table
from fourail.io.case import Case, case_from_mapping, load_case
from fourail.io.csv import read_profile_csv, read_receptance_table, write_profile_csv
from fourail.roughness import Harmonic
from fourail.errors import InputError

HARMONIC = {"type": "harmonic", "amplitude": 10e-6, "wavelength": 0.08}


def test_an_unknown_roughness_key_is_reported_once_naming_it(monkeypatch):
    """[roughness] is checked by one schema, once: the error names the key once, with the accepted keys."""
    calls = []
    check = roughness_table.check_keys

    def counting(section, mapping, allowed):
        calls.append(section)
        return check(section, mapping, allowed)

    monkeypatch.setattr(roughness_table, "check_keys", counting)
    with pytest.raises(InputError) as info:
        case_from_mapping({"roughness": {**HARMONIC, "colour": "red"}})
    message = str(info.value)
    assert message.startswith("unknown key in [roughness]: colour; accepted: ")
    assert message.count("colour") == 1 and len(message.splitlines()) == 1
    assert calls.count("roughness") == 1
    calls.clear()
    case = case_from_mapping({"roughness": HARMONIC})
    assert calls.count("roughness") == 1
    assert case.roughness == Harmonic(amplitude=10e-6, wavelength=0.08)


def test_timedomain_table_is_read_with_the_case(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("[timedomain]\nelements_per_bay = 5\nabsorbing_bays = 15\nperiods = 2\nharmonics = 4\n")
    case = load_case(path)
    opts = case.timedomain_options
    assert opts.periods == 2 and opts.harmonics == 4
    kwargs = opts.settings_kwargs()
    assert kwargs["elements_per_bay"] == 5 and kwargs["absorbing_layer"].bays == 15
    assert load_case(None).timedomain_options.settings_kwargs() == {}
    path.write_text("[timedomain]\nelement_per_bay = 5\n")
    with pytest.raises(InputError, match=r"unknown key in \[timedomain\]: element_per_bay"):
        load_case(path)
    assert "1 wheel(s) at 40 m/s" in repr(load_case(None)) and isinstance(load_case(None), Case)


@pytest.mark.parametrize("content, message", [
    (None, "case file not found"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe", "not UTF-8 text"),
    (b"title = 'a'\x00\n", "not a text file"),
    ("[track\n", "invalid TOML"),
])
def test_bad_case_files_give_one_line_errors(tmp_path, content, message):
    path = tmp_path / "c.toml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    elif content is not None:
        path.write_text(content)
    with pytest.raises(InputError, match=message) as info:
        load_case(path)
    assert len(str(info.value).splitlines()) == 1
    with pytest.raises(InputError, match="is a directory"):
        load_case(tmp_path)


def test_profile_files_with_or_without_header_and_comments(tmp_path):
    x = np.arange(8) * 0.15
    z = 1e-6 * np.cos(2 * np.pi * x / 0.6)
    plain = tmp_path / "plain.csv"
    plain.write_text("".join(f"{a!r},{b!r}\n" for a, b in zip(x.tolist(), z.tolist())))
    commented = tmp_path / "commented.csv"
    commented.write_text("# measured\n\nx,z\n# a comment between rows\n" + plain.read_text())
    for path in (plain, commented):
        xr, zr = read_profile_csv(path)
        assert np.array_equal(xr, x) and np.array_equal(zr, z)
    out = write_profile_csv(tmp_path / "w.csv", x, z, source="test\nprofile")
    assert out == tmp_path / "w.csv"
    text = out.read_text()
    assert text.startswith("# ") and "# source: test profile\n" in text and "# column x_m [m]" in text
    xr, zr = read_profile_csv(out)
    assert np.array_equal(xr, x) and np.array_equal(zr, z)
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,z_m\n0,1\n0.1,abc\n")
    with pytest.raises(InputError, match="two numbers"):
        read_profile_csv(bad)
    with pytest.raises(InputError, match="cannot read profile file"):
        read_profile_csv(tmp_path / "missing.csv")


def test_profile_roughness_from_a_headerless_file(tmp_path):
    x = np.arange(64) * 1.2 / 64
    h = Harmonic(amplitude=5e-6, wavelength=0.08)
    (tmp_path / "p.csv").write_text("".join(f"{a!r},{b!r}\n" for a, b in zip(x.tolist(), h(x).tolist())))
    case = case_from_mapping({"roughness": {"type": "profile", "file": "p.csv", "period_bays": 2}}, tmp_path)
    assert case.roughness.coefficients(0.6, 30) == pytest.approx(h.coefficients(0.6, 30), abs=1e-18)


def test_wheel_receptance_table(tmp_path):
    path = tmp_path / "wheel.csv"
    path.write_text("# wheel\nfrequency_hz,real_m_per_n,imag_m_per_n\n10,-1e-9,0\n2000,-1e-12,-1e-13\n")
    table = read_receptance_table(path)
    assert table.frequency == (10.0, 2000.0) and table.receptance[1] == complex(-1e-12, -1e-13)
    case = case_from_mapping({"wheels": [{"receptance_file": "wheel.csv"}]}, tmp_path)
    assert case.wheels[0].receptance == table
    with pytest.raises(InputError, match=r"wheels\[0\].receptance_file not found"):
        case_from_mapping({"wheels": [{"receptance_file": "none.csv"}]}, tmp_path)
    path.write_text("frequency_hz,real_m_per_n\n10,1\n20,2\n")
    with pytest.raises(InputError, match="must have columns frequency_hz,real_m_per_n,imag_m_per_n"):
        read_receptance_table(path)
    assert fourail.io.load_case is load_case


def test_the_automatic_lead_in_is_set_from_the_case_file(tmp_path):
    """``lead_in_tolerance`` and ``max_lead_in_time`` reach the time-domain settings; bad values name the key."""
    from fourail.timedomain import TimeDomainSettings

    path = tmp_path / "case.toml"
    path.write_text("[timedomain]\nlead_in_tolerance = 1e-3\nmax_lead_in_time = 4.0\n")
    kw = load_case(path).timedomain_options.settings_kwargs()
    assert kw == {"lead_in_tolerance": 1e-3, "max_lead_in_time": 4.0}
    settings = TimeDomainSettings(**kw)
    assert settings.lead_in_time is None and settings.lead_in_tolerance == 1e-3 and settings.max_lead_in_time == 4.0
    with pytest.raises(InputError, match="lead_in_tolerance"):
        TimeDomainSettings(lead_in_tolerance=-1.0)
