"""EN 15461 decay rates: the formula, the synthetic exponential, the paper track's physics, the transfer mobility."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import fourail
from fourail.cli import main
from fourail.receptance.stationary import stationary_receptance
from fourail.receptance.transfer import transfer_accelerance, transfer_mobility, transfer_receptance
from fourail.track_response.decay import (EN15461_POSITIONS_BAYS, decay_intervals, decay_rate,
                                          track_decay_rates)
from fourail.errors import InputError


@pytest.fixture(scope="module")
def rates():
    return track_decay_rates(fourail.paper_track())


def test_positions_and_intervals():
    """29 positions 0 .. 66 bays; the intervals add up to x_max and follow the half-gap rule by hand."""
    x = np.asarray(EN15461_POSITIONS_BAYS) * 0.6
    assert len(EN15461_POSITIONS_BAYS) == 29 and EN15461_POSITIONS_BAYS[-1] == 66.0
    dx = decay_intervals(x)
    assert dx.sum() == pytest.approx(x[-1], rel=1e-14)
    assert dx[0] == pytest.approx(0.075) and dx[11] == pytest.approx((3.5 - 2.5) * 0.6 / 2)
    assert dx[-1] == pytest.approx((66 - 54) * 0.6 / 2)


def test_synthetic_exponential_gives_8686_beta():
    """|A|^2 = exp(-2 beta x): DR = 4.343 / sum = 8.686 beta in the fine-sampling limit; hand sum on the EN grid."""
    beta = 0.2
    x = np.linspace(0.0, 200.0, 200001)
    assert decay_rate(x, np.exp(-2 * beta * x)) == pytest.approx(20 / math.log(10) * beta, rel=1e-7)
    xe = np.asarray(EN15461_POSITIONS_BAYS) * 0.6
    r = np.exp(-2 * beta * xe)
    hand = 4.3429448190325175 / sum(r[n] * (xe[min(n + 1, 28)] - xe[max(n - 1, 0)]) / 2 for n in range(29))
    assert decay_rate(xe, r) == pytest.approx(hand, rel=1e-13)
    assert decay_rate(xe, np.ones(29)) == pytest.approx(4.3429448190325175 / xe[-1], rel=1e-13)  # DR_min


def test_paper_track_physics(rates):
    """Stop band (250-400 Hz) high, pinned-pinned band (1000 Hz) a local minimum; Floquet decay alongside."""
    dr = dict(zip(rates.nominal_hz, rates.decay_rate_db_per_m))
    assert min(dr[250], dr[315], dr[400]) > 15.0
    assert dr[1000] < dr[800] and dr[1000] < dr[1250] and dr[1000] < 1.2
    assert rates.minimum_measurable_db_per_m == pytest.approx(4.343 / (66 * 0.6), rel=1e-3)
    assert np.all(rates.suitable) and np.all(rates.far_field)
    hi = rates.nominal_hz >= 1600  # propagating wave dominates far from the load: within 15 %
    np.testing.assert_allclose(rates.decay_rate_db_per_m[hi], rates.floquet_db_per_m[hi], rtol=0.15)


def test_converged_in_frequencies_per_band(rates):
    """24 frequencies per band (the default) against 72: every band rate within 0.5 %."""
    fine = track_decay_rates(fourail.paper_track(), frequencies_per_band=72)
    np.testing.assert_allclose(rates.decay_rate_db_per_m, fine.decay_rate_db_per_m, rtol=5e-3)


def test_mobility_accelerance_and_point_value():
    """Y = i w alpha, A = -w^2 alpha; reciprocity at 66 bays; the point value is the stationary receptance."""
    tr = fourail.paper_track()
    w = 2 * np.pi * np.array([0.0, 300.0, 1070.0])
    a = transfer_receptance(tr, w, [0.3, 39.9], [39.9, 0.3])
    np.testing.assert_allclose(a[:, 0], a[:, 1], rtol=1e-9)
    np.testing.assert_allclose(transfer_mobility(tr, w, 0.3, 39.9)[:, 0], 1j * w * a[:, 0], rtol=1e-14)
    np.testing.assert_allclose(transfer_accelerance(tr, w, 0.3, 39.9)[:, 0], -w**2 * a[:, 0], rtol=1e-14)
    np.testing.assert_allclose(transfer_receptance(tr, w, 0.17, 0.17)[:, 0],
                               stationary_receptance(tr, w, [0.17])[:, 0], rtol=1e-14)


def test_bad_bands():
    with pytest.raises(InputError, match="fmin"):
        track_decay_rates(fourail.paper_track(), fmin=-1.0)


def test_cli_decay_json(capsys, tmp_path):
    assert main(["decay", "--json", "--per-band", "4", "--out", str(tmp_path / "d")]) == 0
    data = json.loads(capsys.readouterr().out)
    f = [b["frequency_hz"] for b in data["bands"]]
    assert f[0] == 50 and f[-1] == 5000 and len(data["positions_m"]) == 29
    assert data["minimum_measurable_db_per_m"] == pytest.approx(4.343 / 39.6, rel=1e-3)
    assert all(set(b) >= {"decay_rate_db_per_m", "suitable", "iso3095_limit_db_per_m"} for b in data["bands"])
    assert (tmp_path / "d" / "decay_rates.csv").exists() and (tmp_path / "d" / "decay_rates.png").exists()


def test_cli_receptance_force_at(capsys):
    assert main(["receptance", "--force-at", "0.3", "--positions", "1.2", "--frequencies", "0,500", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    ref = transfer_receptance(fourail.paper_track(), 2 * np.pi * np.array([0.0, 500.0]), 1.2, 0.3)[:, 0]
    assert data["force_position_m"] == 0.3
    np.testing.assert_allclose(data["curves"][0]["real"], ref.real, rtol=1e-12)


def test_iso3095_limits_are_read_with_their_source_and_compared_per_band(capsys):
    """The data file's vertical limits (ISO 3095:2013 Figure 3, 250 Hz-5 kHz) reach the JSON and the plot:
    no limit below 250 Hz (null), the 800 Hz value on the log-log line from 630 Hz to 1 kHz, and
    ``meets_iso3095_limit`` is the comparison of the computed rate with the limit."""
    from importlib import resources

    from fourail.track_response.limits import iso3095_decay_limits

    header = (resources.files("fourail") / "data" / "iso3095_decay_limits.csv").read_text(encoding="utf-8")
    assert "ISO 3095:2013" in header and "Figure 3" in header and "phonometry" in header
    lim = iso3095_decay_limits()
    assert sorted(lim) == [250, 315, 400, 500, 630, 800, 1000, 1250, 1600, 2000, 2500, 3150, 4000, 5000]
    assert lim[800] == pytest.approx(lim[630] * (lim[1000] / lim[630]) ** 0.5, abs=0.005)
    assert main(["decay", "--json", "--per-band", "4"]) == 0
    bands = json.loads(capsys.readouterr().out)["bands"]
    for b in bands:
        if b["frequency_hz"] < 250:
            assert b["iso3095_limit_db_per_m"] is None and b["meets_iso3095_limit"] is None
        else:
            assert b["iso3095_limit_db_per_m"] == lim[b["frequency_hz"]]
            assert b["meets_iso3095_limit"] == (b["decay_rate_db_per_m"] >= b["iso3095_limit_db_per_m"])
    rates = track_decay_rates(fourail.paper_track(), frequencies_per_band=4)
    ax = rates.plot()
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert "ISO 3095 minimum (vertical)" in labels and ax.get_yscale() == "log"


def test_cli_decay_table_names_the_bands_below_the_iso3095_limit(capsys):
    """The printed table marks each band against the limit and lists those below it (the JSON's comparison)."""
    assert main(["decay", "--per-band", "4"]) == 0
    text = capsys.readouterr().out
    assert main(["decay", "--json", "--per-band", "4"]) == 0
    bands = json.loads(capsys.readouterr().out)["bands"]
    below = [f"{b['frequency_hz']:g}" for b in bands if b["meets_iso3095_limit"] is False]
    assert below  # the paper track is below the limit in some bands (docs/validation.md)
    assert f"in {len(below)} band(s): {', '.join(below)} Hz" in text
    rows = {line.split()[0]: line.split()[-1] for line in text.splitlines() if line[:10].strip().isdigit()}
    assert all(rows[f] == "NO" for f in below) and rows["50"] == "-"
