"""``fourail study``: bad input is one line and exit 2 before any work; a dead scheduler fails fast."""

from __future__ import annotations

import socket
import time

import numpy as np
import pytest

from fourail.cli import main

pytest.importorskip("xarray")

GOOD = '''outputs = ["equivalent_roughness"]
[base.solver]
harmonics = 10
[sweep]
"motion.speed" = [30.0, 50.0]
'''


def _run(tmp_path, text, *options, capsys):
    (tmp_path / "study.toml").write_text(text, encoding="utf-8")
    code = main(["study", str(tmp_path / "study.toml"), "--no-progress", *options])
    return code, capsys.readouterr()


@pytest.mark.parametrize("sweep, message", [
    ('"motion.sped" = [40.0]', "unknown key in [motion]: sped"),
    ('"motion.speed" = []', "sweep 'motion.speed': the list of values is empty"),
    ('"track.pad.stiffness" = {start = 1e8, stop = 1e9, num = 0}', "num must be an integer >= 1, got 0"),
    ('"roughness.seed" = {range = [3, 1]}', "empty"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, sweep, message):
    code, cap = _run(tmp_path, f"[sweep]\n{sweep}\n", "--out", str(tmp_path / "s.nc"), capsys=capsys)
    assert code == 2
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("fourail: error: ") and message in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]  # nothing written


def test_bad_output_name_and_suffix(tmp_path, capsys):
    code, cap = _run(tmp_path, 'outputs = ["noise"]\n', capsys=capsys)
    assert code == 2 and "known: decay_rates, equivalent_roughness, force_bands, force_components, rolling_noise" in cap.err
    code, cap = _run(tmp_path, GOOD, "--out", str(tmp_path / "s.csv"), capsys=capsys)
    assert code == 2 and ".nc (netCDF) or .zarr" in cap.err


def test_scheduler_that_does_not_answer(tmp_path, capsys):
    with socket.socket() as s:  # a free local port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    start = time.monotonic()
    code, cap = _run(tmp_path, GOOD, "--scheduler", f"tcp://127.0.0.1:{port}", "--connect-timeout", "2",
                     "--out", str(tmp_path / "s.zarr"), capsys=capsys)
    assert code == 2 and time.monotonic() - start < 30
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1 and f"cannot reach the Dask scheduler tcp://127.0.0.1:{port}" in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.toml"]


def test_missing_scheduler_file(tmp_path, capsys):
    code, cap = _run(tmp_path, GOOD, "--scheduler-file", str(tmp_path / "none.json"), capsys=capsys)
    assert code == 2 and "file not found" in cap.err


def test_summary_and_file(tmp_path, capsys):
    code, cap = _run(tmp_path, GOOD, "--jobs", "1", capsys=capsys)
    assert code == 0 and "motion.speed" in cap.out and "equivalent_roughness_level" in cap.out
    code, cap = _run(tmp_path, GOOD, "--jobs", "1", "--out", str(tmp_path / "s.nc"), capsys=capsys)
    assert code == 0 and (tmp_path / "s.nc").is_file() and not (tmp_path / "s.nc.partial").exists()
    from fourail.studies import open_study

    ds = open_study(tmp_path / "s.nc")
    # the file holds what the library gives for the same case
    import numpy as np

    import fourail

    r = fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), 50.0, 10).solve()
    lev = ds["equivalent_roughness_level"].sel({"wheel": 0, "motion.speed": 50.0}).values
    np.testing.assert_allclose(lev, r.equivalent_roughness_levels(0)[1], rtol=0, atol=1e-9)
    code, cap = _run(tmp_path, GOOD, "--out", str(tmp_path / "s.nc"), "--jobs", "1", capsys=capsys)
    assert code == 0  # a complete file is replaced


def test_resume_needs_out(tmp_path, capsys):
    code, cap = _run(tmp_path, GOOD, "--resume", capsys=capsys)
    assert code == 2 and "--resume needs --out" in cap.err


def test_scheduler_address_runs_on_dask(tmp_path, capsys):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        code, cap = _run(tmp_path, GOOD, "--scheduler", cluster.scheduler_address, "--out",
                         str(tmp_path / "d.zarr"), capsys=capsys)
    assert code == 0, cap.err
    code, cap = _run(tmp_path, GOOD, "--jobs", "1", "--out", str(tmp_path / "s.zarr"), capsys=capsys)
    from fourail.studies import open_study

    a, b = open_study(tmp_path / "d.zarr"), open_study(tmp_path / "s.zarr")
    lev_a, lev_b = a["equivalent_roughness_level"].values, b["equivalent_roughness_level"].values
    np.testing.assert_allclose(lev_a, lev_b, rtol=0, atol=1e-10)


def test_a_pad_stiffness_study_of_rolling_noise(tmp_path, capsys):
    # the study output is fourail noise at each point: softer pads, a louder track at 1 kHz
    text = ('outputs = ["rolling_noise"]\n[base]\ntitle = "pads"\n[base.motion]\nspeed = 27.8\n'
            '[base.roughness]\ntype = "spectrum"\npreset = "iso3095"\nperiod_bays = 2\nseed = 1\n'
            '[base.contact_filter]\nhalf_length = 0.006\n[base.solver]\nharmonics = 30\n'
            '[sweep]\n"track.pad.stiffness" = [2e8, 9e8]\n')
    code, cap = _run(tmp_path, text, "--out", str(tmp_path / "s.nc"), capsys=capsys)
    assert code == 0, cap.err
    import xarray as xr

    import fourail

    with xr.open_dataset(tmp_path / "s.nc") as ds:
        lh = ds["track_transfer"].sel(cnossos_band=1000.0).values
        assert lh[0] > lh[1]
        assert ds["sound_power_level"].dims[-2:] == ("component", "cnossos_band")
        soft = ds["sound_power_dba"].isel({"track.pad.stiffness": 0}).values
    # the point is the command's computation of the same case
    single = tmp_path / "soft.toml"
    single.write_text('title = "pads"\n[track.pad]\nstiffness = 2e8\n[motion]\nspeed = 27.8\n[roughness]\n'
                      'type = "spectrum"\npreset = "iso3095"\nperiod_bays = 2\nseed = 1\n[contact_filter]\n'
                      'half_length = 0.006\n[solver]\nharmonics = 30\n')
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        nz = fourail.compute_noise(single)
    assert soft == pytest.approx([nz.total_dba(c) for c in ("rail", "sleeper", "wheel", "total")], abs=1e-9)


def test_a_damper_study_of_decay_rates_on_a_supercell_track(tmp_path, capsys):
    # decay_rates needs no moving solution: it takes [[track.dampers]], and each point is fourail decay
    text = ('outputs = ["decay_rates"]\n[base]\ntitle = "dampers"\n[[base.track.dampers]]\nposition = 0.3\n'
            'mass = 3.0\ntuned_frequency = 1000.0\nloss_factor = 0.35\n'
            '[sweep]\n"track.dampers.0.mass" = [1.0, 3.0]\n')
    code, cap = _run(tmp_path, text, "--out", str(tmp_path / "d.nc"), capsys=capsys)
    assert code == 0, cap.err
    import xarray as xr

    import fourail

    with xr.open_dataset(tmp_path / "d.nc") as ds:
        got = ds["decay_rate"].isel({"track.dampers.0.mass": 1}).values
        assert ds["decay_rate"].sel(decay_band=1000.0).values[1] > ds["decay_rate"].sel(decay_band=1000.0).values[0]
    single = tmp_path / "one.toml"
    single.write_text('title = "dampers"\n[[track.dampers]]\nposition = 0.3\nmass = 3.0\ntuned_frequency = 1000.0\n'
                      'loss_factor = 0.35\n')
    rates = fourail.compute_decay_rates(single)
    n = min(len(got), len(rates.decay_rate_db_per_m))
    assert np.allclose(got[:n], rates.decay_rate_db_per_m[:n], rtol=1e-12)
    # an output that does not take a super-cell refuses it, naming itself
    from fourail.studies.outputs import Output, _REGISTRY, register_output

    decay = _REGISTRY["decay_rates"]
    register_output(Output("periodic_only", decay.variables, decay.compute, decay.coords, moving=False,
                           supercell=False))
    try:
        code, cap = _run(tmp_path, text.replace('"decay_rates"', '"decay_rates", "periodic_only"'), capsys=capsys)
    finally:
        del _REGISTRY["periodic_only"]
    assert code == 2 and "the outputs periodic_only do not take a super-cell track" in cap.err


def test_a_study_of_which_sleeper_hangs_solves_each_point_as_fourail_run(tmp_path, capsys):
    """force_components over a super-cell of 3 bays, the hanging sleeper swept over the three places: each point is
    the run of its case; moving the hanging sleeper along the cell only moves the time origin of the smooth rail's
    axle-load excitation, so the line amplitudes do not depend on where it hangs (1e-6)."""
    import warnings

    import xarray as xr

    import fourail

    base = ('[base]\ntitle = "hanging"\n[base.solver]\nharmonics = 12\n[base.track.supercell]\nbays = 3\n'
            '[[base.track.supercell.sleepers]]\nindex = 0\nballast = { stiffness = 5e3 }\n')
    text = 'outputs = ["force_components"]\n' + base + '[sweep]\n"track.supercell.sleepers.0.index" = [0, 1, 2]\n'
    code, cap = _run(tmp_path, text, "--out", str(tmp_path / "h.nc"), capsys=capsys)
    assert code == 0, cap.err
    with xr.open_dataset(tmp_path / "h.nc") as ds:
        amp = ds["force_amplitude"].isel(wheel=0, block=0).values  # (index, order)
        freq = ds["component_frequency"].isel(block=0).values[1]
    one = tmp_path / "one.toml"
    one.write_text('title = "hanging"\n[solver]\nharmonics = 12\n[track.supercell]\nbays = 3\n'
                   '[[track.supercell.sleepers]]\nindex = 1\nballast = { stiffness = 5e3 }\n')
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = fourail.solve(one)
    assert np.allclose(amp[1], ref.amplitudes()[0, 0], rtol=1e-12, atol=0)
    assert np.allclose(freq, ref.frequencies()[0])
    assert np.isclose(freq[13], ref.speed / 1.8)  # order 1: the super-cell's line c/(3 L)
    assert np.allclose(amp[0], amp[2], rtol=1e-6) and np.allclose(amp[0], amp[1], rtol=1e-6)
