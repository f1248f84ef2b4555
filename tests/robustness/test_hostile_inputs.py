"""Regressions of the hostile inputs of issue 24, item 5.

Each test is named after the failure a new user met: a traceback, a hang, a silently wrong number or a
poor message. Bad input now stops with one line naming the field and its accepted range (exit status 2),
large allocations are estimated before they are made, and nothing is written when a command fails.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
import tracemalloc

import numpy as np
import pytest

import fourail
from fourail.cli import main
from fourail.errors import InputError


def run_cli(capsys, *argv):
    """``fourail argv``: (exit status, stdout, stderr); argparse's own exits count as their status."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's usage errors
        code = exc.code
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return code, out, err


def one_error_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) >= 1 and lines[-1].startswith("fourail: error:"), err
    return lines[-1]


def write(path, text: str):
    path.write_text(text, encoding="utf-8")
    return path


PERIOD_63_CASE = ('[roughness]\ntype = "harmonic"\namplitude = 1e-6\nwavelength = 0.590625\n'
                  "[solver]\nharmonics = {K}\n")


# -- 1: decay rates above the rail's cut-on; non-finite numbers in JSON ----------------------------

def test_decay_above_the_rails_cut_on_is_refused_naming_the_limit(capsys):
    """``decay --fmax 1e9 --json`` crashed (``inf`` is not JSON); the text showed a flat 57.9 dB/m."""
    for fmt in ("--json", None):
        code, out, err = run_cli(capsys, "decay", "--fmax", "1e9", *([fmt] if fmt else []))
        line = one_error_line(err)
        assert code == 2 and out == ""
        assert "--fmax" in line and "cut-on" in line and "5000 Hz" in line and "5130 Hz" in line
    # the band holding the cut-on (5000 Hz, 4467-5623 Hz) is the last one accepted
    code, out, _ = run_cli(capsys, "decay", "--fmin", "4000", "--fmax", "5000", "--json")
    assert code == 0 and [b["frequency_hz"] for b in json.loads(out)["bands"]] == [4000.0, 5000.0]


def test_decay_json_writes_null_where_a_rate_is_not_finite():
    from fourail.track_response.decay import track_decay_rates

    rates = track_decay_rates(fourail.paper_track(), fmin=1000, fmax=1250, frequencies_per_band=2)
    odd = dataclasses.replace(rates, floquet_db_per_m=np.array([math.inf, 1.0]),
                              decay_rate_db_per_m=np.array([math.nan, 1.0]))
    doc = odd.to_dict()
    json.dumps(doc, allow_nan=False)
    assert doc["bands"][0]["floquet_decay_db_per_m"] is None and doc["bands"][0]["decay_rate_db_per_m"] is None
    row = odd.text().splitlines()[2].split()
    assert row[:3] == ["1000", "-", "-"]


# -- 2, 15: loss factors, stiffnesses and geometry out of their physical range ---------------------

@pytest.mark.parametrize("table, key, value, names", [
    ("track.rail", "loss_factor", "1e300", ("rail.loss_factor", "0..1")),
    ("track.pad", "loss_factor", "3.0", ("track.pad.loss_factor", "0..2")),
    ("track.ballast", "loss_factor", "1e300", ("track.ballast.loss_factor", "0..2")),
])
def test_loss_factor_1e300_is_refused_at_construction_naming_the_key(tmp_path, capsys, table, key, value, names):
    """``[track.rail] loss_factor = 1e300`` ended in numpy's LinAlgError."""
    case = write(tmp_path / "case.toml", f"[{table}]\n{key} = {value}\n")
    code, _, err = run_cli(capsys, "run", case, "--harmonics", "5")
    line = one_error_line(err)
    assert code == 2 and all(n in line for n in names)
    with pytest.raises(InputError, match=r"rail.loss_factor must be in 0..1"):
        dataclasses.replace(fourail.paper_track().rail, loss_factor=1e300)


@pytest.mark.parametrize("table, key, value, names", [
    ("track.pad", "stiffness", "1e300", ("track.pad.stiffness", "1000..1e+11 N/m")),
    ("track.ballast", "stiffness", "1e-300", ("track.ballast.stiffness", "1000..1e+11 N/m")),
    ("track.rail", "second_moment", "1e-300", ("rail.second_moment", "1e-08..0.001 m^4")),
    ("track.rail", "area", "10.0", ("rail.area", "m^2")),
    ("track.sleeper", "mass", "1e-300", ("sleeper.mass", "1..10000 kg")),
    ("track", "sleeper_spacing", "1e5", ("track.sleeper_spacing", "0.001..5 m")),
])
def test_stiffness_and_geometry_out_of_range_are_refused_naming_the_key(tmp_path, capsys, table, key, value, names):
    """Pad stiffness 1e300 ran 14 s and leaked a RuntimeWarning; ballast stiffness or second_moment 1e-300
    gave "critical speed 0.0 m/s" without naming the key."""
    case = write(tmp_path / "case.toml", f"[{table}]\n{key} = {value}\n")
    t0 = time.perf_counter()
    code, _, err = run_cli(capsys, "run", case, "--harmonics", "5")
    line = one_error_line(err)
    assert code == 2 and all(n in line for n in names) and "critical speed" not in line
    assert time.perf_counter() - t0 < 5
    # the ranges keep every preset, the example track and the continuous-support limit of the tests
    from fourail.components.presets import available_presets, track_from_preset

    for name in available_presets():
        track_from_preset(name)
    fourail.load_case("examples/data/soft_pad_track.toml")
    fourail.paper_track().with_sleeper_spacing(0.0375)


# -- 3: every large allocation estimated before it is made -----------------------------------------

def test_force_extremes_of_a_63_bay_period_do_not_build_the_dense_phase_matrix(tmp_path):
    """The 63-bay harmonic with K = 400 was allowed (its solve is small), then the force extremes built a
    403 704 x 2 403 matrix of phases and the process was killed at 23.6 GB. K = 50 here: 247 MB before."""
    case = fourail.load_case(write(tmp_path / "case.toml", PERIOD_63_CASE.format(K=50)))
    result = fourail.solve(case)
    assert result.period_bays == 63
    tracemalloc.start()
    try:
        pmin, pmax = result.force_extremes(0)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 20e6
    # the same extremes as the series summed directly at the same samples
    N, K = result.period_bays, result.harmonics
    n = max(400 * N, 8 * (2 * K + 1) * N)
    p = result.force_history(np.arange(n) * (N * result.sleeper_spacing / result.speed) / n)
    assert pmin == pytest.approx(p.min(), rel=1e-12) and pmax == pytest.approx(p.max(), rel=1e-12)


def test_force_history_beyond_the_memory_limit_is_refused(tmp_path, monkeypatch):
    case = fourail.load_case(write(tmp_path / "case.toml", PERIOD_63_CASE.format(K=50)))
    result = fourail.solve(case)
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "50MB")
    with pytest.raises(InputError, match=r"force history of wheel 0 at 200000 times .*limit 50 MB.*fewer times"):
        result.force_history(np.linspace(0.0, 1.0, 200_000))
    with pytest.raises(InputError, match=r"history table .*roughness.period_bays"):
        result.table("history", bays=100_000)


def test_passby_records_beyond_the_memory_limit_are_refused_before_the_solve(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "100MB")
    case = write(tmp_path / "case.toml", "[solver]\nharmonics = 10\n")
    points = ",".join(f"{0.05 * i:g}" for i in range(1, 61))
    t0 = time.perf_counter()
    code, out, err = run_cli(capsys, "passby", case, "--positions", points, "--out", tmp_path / "out")
    line = one_error_line(err)
    assert code == 2 and time.perf_counter() - t0 < 10
    assert "pass-by records" in line and "limit 100 MB" in line and "--positions" in line
    assert "solving" not in err and not (tmp_path / "out").exists()


def test_distinct_offsets_count_those_of_the_records():
    from fourail.track_response.fixed_points import distinct_offsets

    x = np.array([0.1, 0.2, 0.37, 0.5, 0.9, 0.0, 0.6, 1.8, 3.0])
    a = np.array([0.0, -3.3, -10.0, -13.3])
    L, c, dt, n = 0.6, 40.0, 0.6 / (40.0 * 116), 10905
    t = -1.234 + dt * np.arange(n)
    d = x[:, None, None] - a[None, :, None] - c * t[None, None, :]
    assert distinct_offsets(x, a, c * dt, n) == np.unique(np.round(d / L * 2**36)).size


def test_decay_grid_beyond_the_memory_limit_names_per_band(monkeypatch, capsys):
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "2MB")
    code, _, err = run_cli(capsys, "decay", "--per-band", "1000")
    line = one_error_line(err)
    assert code == 2 and "--per-band" in line and "--points" not in line


def test_growth_model_beyond_the_memory_limit_is_refused_before_it_is_built(monkeypatch, capsys):
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "50MB")
    t0 = time.perf_counter()
    code, _, err = run_cli(capsys, "growth", "--rates", "--harmonics", "100")
    line = one_error_line(err)
    assert code == 2 and time.perf_counter() - t0 < 10
    assert "growth model" in line and "solver.harmonics" in line and "wear.period_bays" in line


# -- 4: a study of a million points ----------------------------------------------------------------

def test_study_of_a_million_points_is_refused_before_its_points_are_built(tmp_path, monkeypatch, capsys):
    """``"motion.speed" = {start = 10, stop = 80, num = 1000000}`` printed nothing for minutes."""
    monkeypatch.setenv("FOURAIL_MEMORY_LIMIT", "8GB")
    study = write(tmp_path / "study.toml",
                  '[sweep]\n"motion.speed" = {start = 10, stop = 80, num = 1000000}\n')
    t0 = time.perf_counter()
    code, _, err = run_cli(capsys, "study", study, "--jobs", "1", "--out", tmp_path / "s.nc")
    line = one_error_line(err)
    assert code == 2 and time.perf_counter() - t0 < 10
    assert "1000000 points" in line and "'motion.speed'" in line and "limit 8 GB" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]


def test_study_estimate_grows_with_its_points_and_outputs():
    from fourail.studies.run import check_study
    from fourail.studies.spec import study_from_mapping

    small = check_study(study_from_mapping({"sweep": {"motion.speed": [30.0, 40.0]}}))
    large = check_study(study_from_mapping({"sweep": {"motion.speed": [30.0, 40.0]}, "outputs": [
        "force_components", "force_bands", "equivalent_roughness"]}))
    more = check_study(study_from_mapping({"sweep": {"motion.speed": {"start": 10, "stop": 80, "num": 200}}}))
    assert 0 < small < large and more == pytest.approx(100 * small)


def test_long_work_shows_the_time_left(monkeypatch):
    import io
    import types

    from fourail import progress

    clock = iter([0.0, 30.0, 30.0])
    monkeypatch.setattr(progress, "time", types.SimpleNamespace(perf_counter=lambda: next(clock)))
    stream = io.StringIO()
    bar = progress.ProgressBar("study", 100, "point", stream=stream)
    bar.update(25)
    assert stream.getvalue().strip() == "study: 25 % (25/100 point), about 1.5 min left"


# -- 5: growth with a billion updates --------------------------------------------------------------

def test_growth_with_a_billion_updates_is_refused(capsys):
    """``growth --passes 1e5 --updates 1000000000`` stayed at "growth: 0 %"."""
    t0 = time.perf_counter()
    code, _, err = run_cli(capsys, "growth", "--passes", "1e5", "--updates", "1000000000")
    line = one_error_line(err)
    assert code == 2 and time.perf_counter() - t0 < 10 and "--updates" in line and "1..100000" in line
    code, _, err = run_cli(capsys, "growth", "--passes", "1e3", "--updates", "5000")
    assert code == 2 and "--updates 5000 is more than --passes 1000" in one_error_line(err)
    code, _, err = run_cli(capsys, "growth", "--passes", "1e300")
    assert code == 2 and "--passes must be > 0 and at most 1e+10" in one_error_line(err)


def test_growth_reports_the_estimated_time_of_the_evolution():
    lines = []
    fourail.evolve_roughness(fourail.load_case(), passes=1e4, updates=3, report=lines.append)
    assert any(ln.startswith("growth: 3 updates of about") and "in all" in ln for ln in lines)


# -- 6: --out with a suffix the command does not write ---------------------------------------------

@pytest.mark.parametrize("command", [["run"], ["passby", "CASE"], ["study", "STUDY"], ["decay"]])
def test_out_with_a_suffix_the_command_does_not_write_is_refused(tmp_path, capsys, monkeypatch, command):
    """``--out x.txt`` made a folder named x.txt for study, run and passby."""
    monkeypatch.chdir(tmp_path)
    write(tmp_path / "CASE", "[solver]\nharmonics = 5\n")
    write(tmp_path / "STUDY", '[sweep]\n"motion.speed" = [30, 40]\n')
    code, out, err = run_cli(capsys, *command, "--out", "x.txt")
    line = one_error_line(err)
    assert code == 2 and "x.txt" in line and not (tmp_path / "x.txt").exists()
    # a folder name with a dot that is not a file type is still a folder
    result = fourail.solve(fourail.load_case(overrides={"solver": {"harmonics": 5}}))
    result.write(tmp_path / "results.2024")
    assert (tmp_path / "results.2024" / "result.json").is_file()


# -- 7, 16, 17: CSV files: extra columns, a byte-order mark, columns by name -----------------------

PROFILE_ROWS = [(0.0, 0.0), (0.15, 1e-6), (0.3, 0.0), (0.45, -1e-6)]


def _profile(path, header: str | None, rows, bom: bool = False):
    text = ("" if header is None else header + "\n") + "".join(",".join(map(repr, r)) + "\n" for r in rows)
    path.write_bytes((b"\xef\xbb\xbf" if bom else b"") + text.encode("utf-8"))
    return path


def test_profile_csv_with_a_third_column_is_refused_naming_it(tmp_path):
    from fourail.io.csv import read_profile_csv

    with pytest.raises(InputError, match=r"unknown column 'extra' in the header 'x_m,z_m,extra'"):
        read_profile_csv(_profile(tmp_path / "a.csv", "x_m,z_m,extra", [r + (1.0,) for r in PROFILE_ROWS]))
    with pytest.raises(InputError, match=r"row 1: '0.0,0.0,1.0'\); column 3 is not one of them"):
        read_profile_csv(_profile(tmp_path / "b.csv", None, [r + (1.0,) for r in PROFILE_ROWS]))
    with pytest.raises(InputError, match=r"column 'x_m' named twice in the header 'x_m,x_m'"):
        read_profile_csv(_profile(tmp_path / "c.csv", "x_m,x_m", PROFILE_ROWS))


def test_swapped_profile_header_reads_the_columns_by_name(tmp_path):
    from fourail.io.csv import read_profile_csv

    x, z = read_profile_csv(_profile(tmp_path / "p.csv", "z_m,x_m", [(b, a) for a, b in PROFILE_ROWS]))
    assert x.tolist() == [r[0] for r in PROFILE_ROWS] and z.tolist() == [r[1] for r in PROFILE_ROWS]
    assert read_profile_csv(_profile(tmp_path / "q.csv", "Z, X", [(b, a) for a, b in PROFILE_ROWS]))[0][1] == 0.15


def test_a_byte_order_mark_is_accepted_in_every_csv_reader(tmp_path, capsys):
    """A BOM was accepted in a profile (any header was) but refused in a spectrum ('\\ufeffwavelength_m…')."""
    from fourail.export import read_csv_columns
    from fourail.io.csv import read_profile_csv, read_receptance_table
    from fourail.roughness import RoughnessSpectrum

    x, _ = read_profile_csv(_profile(tmp_path / "p.csv", "x_m,z_m", PROFILE_ROWS, bom=True))
    assert x.tolist() == [r[0] for r in PROFILE_ROWS]
    bom = b"\xef\xbb\xbf"
    (tmp_path / "s.csv").write_bytes(bom + b"wavelength_m,level_db\n0.1,5\n0.05,3\n")
    assert RoughnessSpectrum.from_csv(tmp_path / "s.csv").level_db == (5.0, 3.0)
    (tmp_path / "w.csv").write_bytes(bom + b"frequency_hz,real_m_per_n,imag_m_per_n\n10,-1e-9,0\n20,-1e-10,0\n")
    assert read_receptance_table(tmp_path / "w.csv").frequency == (10.0, 20.0)
    result = fourail.solve(fourail.load_case(overrides={"solver": {"harmonics": 5}}))
    path = result.write(tmp_path / "spectrum.csv")
    path.write_bytes(bom + path.read_bytes())
    assert read_csv_columns(path)["frequency_hz"][0] == 0.0
    code, _, err = run_cli(capsys, "run", path)  # the case it carries
    assert code == 0, err


# -- 8, 9, 10, 11: study files and their options ---------------------------------------------------

def test_study_with_an_empty_sweep_is_refused_naming_sweep(tmp_path, capsys):
    for text in ("[sweep]\n", '[sweep]\nmode = "zip"\n', 'outputs = ["force_bands"]\n'):
        code, _, err = run_cli(capsys, "study", write(tmp_path / "study.toml", text))
        line = one_error_line(err)
        assert code == 2 and "[sweep] has no swept key" in line


def test_title_that_is_not_a_string_is_refused(tmp_path, capsys):
    code, _, err = run_cli(capsys, "run", write(tmp_path / "case.toml", "title = 1\n"))
    assert code == 2 and "title must be a string" in one_error_line(err)
    study = write(tmp_path / "study.toml", 'title = 1\n[sweep]\n"motion.speed" = [30, 40]\n')
    code, _, err = run_cli(capsys, "study", study)
    assert code == 2 and "title must be a string" in one_error_line(err)
    with pytest.raises(InputError, match="title must be a string"):
        fourail.Case(fourail.paper_track(), fourail.paper_wheel(), 40.0, title=1)


def test_negative_jobs_is_refused(tmp_path, capsys):
    study = write(tmp_path / "study.toml", '[sweep]\n"motion.speed" = [30, 40]\n')
    code, _, err = run_cli(capsys, "study", study, "--jobs", "-3")
    assert code == 2 and "--jobs must be an integer >= 0" in one_error_line(err)
    code, _, err = run_cli(capsys, "sweep", "--speeds", "40", "--points", "2", "--jobs", "-3", "--no-progress")
    assert code == 2 and "--jobs must be an integer >= 0" in one_error_line(err)
    with pytest.raises(InputError, match="jobs must be an integer >= 0"):
        fourail.sweep(None, jobs=-3)


def test_study_path_that_is_a_folder_is_called_a_study_file(tmp_path, capsys):
    code, _, err = run_cli(capsys, "study", tmp_path)
    line = one_error_line(err)
    assert code == 2 and "study file" in line and "case file" not in line


# -- 12, 13, 14: option values -----------------------------------------------------------------------

def test_growth_negative_passes_gets_the_options_own_message(capsys):
    """``growth --passes -1e6`` got argparse's "expected one argument"."""
    for value in ("-1e6", "-1E+6", "-0.5", "-inf"):
        code, _, err = run_cli(capsys, "growth", "--passes", value)
        assert code == 2 and "--passes must be > 0" in one_error_line(err)


def test_passby_negative_extra_orders_is_refused(tmp_path, capsys):
    case = write(tmp_path / "case.toml", "[solver]\nharmonics = 5\n")
    code, _, err = run_cli(capsys, "passby", case, "--extra-orders", "-5")
    line = one_error_line(err)
    assert code == 2 and "--extra-orders" in line and "0..100" in line and "solving" not in err


def test_decay_per_band_hint_names_per_band(capsys):
    """``decay --per-band 10000000`` was refused with a hint to --points, which decay does not have."""
    code, _, err = run_cli(capsys, "decay", "--per-band", "10000000")
    line = one_error_line(err)
    assert code == 2 and "--per-band" in line and "1..1000" in line and "--points" not in line


def test_found_by_fuzzing_passby_with_374_extra_orders_is_refused_not_half_a_minute(tmp_path, capsys):
    """``passby --extra-orders=374`` with K = 1 made 90 993 samples (28 s): orders beyond +-K are capped at 100."""
    case = tmp_path / "case.toml"
    case.write_text("[solver]\nharmonics = 1\n")
    code, _, err = run_cli(capsys, "passby", str(case), "--extra-orders=374")
    line = err.strip().splitlines()[-1]
    assert code == 2 and "--extra-orders" in line and "0..100" in line and "got 374" in line
