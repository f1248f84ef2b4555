"""``fourail reproduce --quick``: every file is written with sane content.

One reduced reproduction (about a minute) is shared by the tests of this
module; the published values they compare with are the paper's Tables 2-3 and
its stated pinned-pinned frequency.
"""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import numpy as np
import pytest

from fourail.cli import main
from fourail.reproduce.paper_tables import paper_table2
from fourail.reproduce import TARGETS, parse_targets
from fourail.errors import InputError

FIGURES = [f"fig{i:02d}" for i in range(2, 17)]
PAPER_TABLE2 = paper_table2()


@pytest.fixture(scope="module")
def out(quick_reproduction) -> Path:
    """The session's one reduced reproduction (shared with tests/plotting/test_figures.py)."""
    return quick_reproduction[0]


def _data_lines(path: Path) -> list[str]:
    """The lines of a CSV file without its ``#`` header (title, version, source, units)."""
    return [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]


def _rows(path: Path) -> list[dict]:
    return list(csv.DictReader(_data_lines(path)))


def _numbers(rows: list[dict], column: str) -> np.ndarray:
    return np.array([float(r[column]) for r in rows if r[column] != ""])


def test_every_figure_and_table_is_written(out):
    folder = out / "out"
    for name in FIGURES:
        png = folder / f"{name}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
        assert png.stat().st_size > 20_000, f"{name}.png looks empty"
        rows = _rows(folder / f"{name}.csv")
        assert len(rows) > 10, name
    for name in ("table2", "table3"):
        assert (folder / f"{name}.csv").is_file() and (folder / f"{name}.md").read_text().startswith("**Table")


def test_csv_numbers_are_finite(out):
    for name in FIGURES:
        text = (out / "out" / f"{name}.csv").read_text()
        assert text.startswith(f"# {name}: ") and "# column " in text  # self-describing header
        reader = csv.reader(_data_lines(out / "out" / f"{name}.csv"))
        header = next(reader)
        for row in reader:
            assert len(row) == len(header)
            for value in row:
                try:
                    v = float(value)
                except ValueError:
                    continue  # labels
                assert math.isfinite(v), (name, row)


def test_pinned_pinned_frequency_in_fig03(out):
    """The mid-span receptance peaks at the first pinned-pinned frequency, stated as about 1070 Hz."""
    rows = [r for r in _rows(out / "out" / "fig03.csv") if r["curve"] == "stationary load at mid-span"]
    f = _numbers(rows, "frequency_hz")
    mag = _numbers(rows, "magnitude_m_per_n")
    band = (f > 800) & (f < 1500)
    f_pp = f[band][np.argmax(mag[band])]
    assert 1000.0 <= f_pp <= 1150.0


def test_fig02_levels_at_the_bay_wavelengths(out):
    """Paper Sec. 4.1: levels at 0.3 and 0.6 m above 0 dB, up to more than 10 dB."""
    rows = _rows(out / "out" / "fig02.csv")
    lev = {(float(r["speed_m_s"]), int(r["order_k"])): float(r["level_db_re_1um"]) for r in rows}
    assert all(lev[(c, k)] > 0 for c in (20.0, 40.0, 80.0) for k in (1, 2))
    assert max(lev.values()) > 10


def test_table2_first_two_components_near_the_paper(out):
    """Table 2 columns 1-2 within 15 % of the paper's value plus half its last printed digit (0.05)."""
    rows = _rows(out / "out" / "table2.csv")
    seen = 0
    for r in rows:
        c, i = float(r["speed_m_s"]), int(r["component"])
        if i > 2:
            continue
        ours, paper = float(r["fourail_percent"]), PAPER_TABLE2[c][i - 1]
        assert float(r["paper_percent"]) == paper
        assert abs(ours - paper) <= 0.15 * paper + 0.05, (c, i, ours, paper)
        assert math.isclose(float(r["frequency_hz"]), i * c / 0.6, rel_tol=1e-9)
        seen += 1
    assert seen == 8


def test_table3_decompositions_match_the_paper(out):
    rows = _rows(out / "out" / "table3.csv")
    assert len(rows) == 9
    assert all(r["agree"] == "yes" for r in rows)
    dash = [r for r in rows if float(r["frequency_hz"]) == 2000 and float(r["speed_m_s"]) == 20]
    assert dash[0]["fourail_k_N_n"].startswith("—") and dash[0]["paper_k_N_n"] == "—"


def test_fig09_moving_wheel_near_moving_roughness_far_from_pinned_pinned(out):
    """Below the first pinned-pinned band both models give the same order of force (within 6 dB)."""
    rows = _rows(out / "out" / "fig09.csv")
    wheel = [r for r in rows if r["model"] == "moving wheel" and float(r["speed_m_s"]) == 40]
    mr = [r for r in rows if r["model"] == "moving roughness, wheel above a sleeper"]
    fw, lw = _numbers(wheel, "frequency_hz"), _numbers(wheel, "level_db_peak_re_1n")
    fm, lm = _numbers(mr, "frequency_hz"), _numbers(mr, "level_db_peak_re_1n")
    sel = (fw > 150) & (fw < 800)
    assert np.all(np.abs(lw[sel] - np.interp(fw[sel], fm, lm)) < 6.0)
    assert np.all((lw > 0) & (lw < 120))


def test_validation_report_is_complete(out):
    text = (out / "out" / "validation.md").read_text()
    assert text == (out / "docs" / "validation.md").read_text()
    for heading in ("## Summary", "## Fig. 2", "## Fig. 3", "## Fig. 4 and Table 2", "## Fig. 9",
                    "## Figs. 12-16", "## Alternative", "## Time-domain cross-check"):
        assert heading in text, heading
    assert not re.search(r"\bnan\b", text, flags=re.IGNORECASE), "a number is missing"
    assert "| Table 3 |" in text and "agrees" in text


def test_validation_report_has_the_track_response_section(out):
    """Decay rates per band against the ISO 3095 limits (the verdict column is the comparison of the two
    numbers), the stop band above the pinned-pinned band, and the pass-by equilibrium."""
    text = (out / "docs" / "validation.md").read_text()
    assert "## What the track feels: decay rates and pass-by" in text
    rows = {}
    for line in text.splitlines():
        m = re.fullmatch(r"\| (\d+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+|-) \| (yes|no|-) \|", line)
        if m:
            rows[int(m.group(1))] = (float(m.group(2)), m.group(4), m.group(5))
    assert sorted(rows)[0] == 50 and sorted(rows)[-1] == 5000 and len(rows) == 21
    for f, (dr, lim, ok) in rows.items():
        assert (lim == "-") == (f < 250) and (ok == "-") == (lim == "-")
        if lim != "-":
            assert ok == ("yes" if dr >= float(lim) else "no"), f
    assert rows[315][0] > 10 * rows[1000][0]  # stop band on the pads against the pinned-pinned band
    m = re.search(r"int F_B dt / \(L W / c\) - 1 = (\S+) ", text)
    assert m and abs(float(m.group(1))) < 1e-3


def test_parse_targets_aliases_and_errors():
    assert parse_targets("fig4, table2") == ["fig04", "table2"]
    assert parse_targets("Fig.9,fig09") == ["fig09"]
    assert parse_targets(None) == list(TARGETS)
    with pytest.raises(InputError):
        parse_targets("fig1")
    with pytest.raises(InputError):
        parse_targets(" , ")


def test_cli_errors_exit_2_with_one_line(tmp_path, capsys):
    assert main(["reproduce", "--only", "fig99", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("fourail: error: --only") and "\n" not in err
    assert main(["reproduce", "--only", "fig4", "--docs", str(tmp_path / "v.md"), "--out", str(tmp_path)]) == 2
    assert "validation" in capsys.readouterr().err
