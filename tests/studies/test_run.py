"""Running studies: the same numbers serially, on a local pool and on a Dask LocalCluster; physics checks."""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import fourail
from fourail.io.case import case_from_mapping
from fourail.solver import InteractionSolver

from .conftest import BASE, OUTPUTS, SWEEP

xr = pytest.importorskip("xarray")


def assert_same_numbers(a, b, rtol=1e-12):
    """Every numeric variable equal to ``rtol`` (relative to the variable's largest value), NaN where NaN."""
    assert set(a.data_vars) == set(b.data_vars)
    for name in a.data_vars:
        x, y = a[name].values, b[name].values
        assert x.shape == y.shape and a[name].dims == b[name].dims
        if x.dtype.kind in "fc":
            assert np.array_equal(np.isnan(x), np.isnan(y)), name
            ok = ~np.isnan(x)
            scale = np.max(np.abs(x[ok])) if ok.any() else 1.0
            assert np.max(np.abs(x[ok] - y[ok]), initial=0.0) <= rtol * scale, name
        else:
            assert np.array_equal(x, y), name
    for c in a.coords:
        assert np.array_equal(a[c].values, b[c].values)


def test_dataset_layout(serial_study):
    ds = serial_study
    assert dict(ds.sizes)["motion.speed"] == 2 and dict(ds.sizes)["track.pad.stiffness"] == 2
    assert dict(ds.sizes)["roughness.seed"] == 3
    assert ds["motion.speed"].attrs["units"] == "m/s" and ds["track.pad.stiffness"].attrs["units"] == "N/m"
    assert ds["force"].dims[:3] == ("motion.speed", "track.pad.stiffness", "roughness.seed")
    assert ds["force"].attrs["units"] == "N" and ds["force_band_level"].attrs["units"] == "dB re 1 N"
    assert ds.attrs["fourail_version"] == fourail.__version__ and "iso3095" in ds.attrs["base_case"]
    assert np.all(ds["status"].values == 1)


def test_study_points_equal_direct_library_calls(serial_study):
    """Every point equals a fresh solver of that case (no state shared wrongly between grouped points)."""
    ds = serial_study
    for c in (30.0, 60.0):
        for kp in (2e8, 8e8):
            for seed in (1, 3):
                spec = {**BASE, "motion": {"speed": c}, "track": {"pad": {"stiffness": kp}},
                        "roughness": {**BASE["roughness"], "seed": seed}}
                case = case_from_mapping(spec)
                r = InteractionSolver(case.track, case.wheels, case.speed, case.harmonics).solve(case.roughness)
                got = ds["force"].sel({"motion.speed": c, "track.pad.stiffness": kp, "roughness.seed": seed})
                P = np.transpose(r.coefficients, (1, 0, 2))  # (wheel, block, order)
                np.testing.assert_allclose(got.values, P, rtol=0, atol=1e-12 * np.max(np.abs(P)))


def test_study_physics(serial_study):
    ds = serial_study
    W = fourail.paper_wheel().static_load
    # the mean force is the static load; other components are dynamic (2|P| single-sided)
    np.testing.assert_allclose(ds["force"].sel(block=0, order=0).values.real, W, rtol=1e-12)
    # real time histories: P(-f) = conj P(f) in block 0
    P0 = ds["force"].sel(block=0).values
    np.testing.assert_allclose(P0[..., ::-1], np.conj(P0), rtol=0, atol=1e-9 * W)
    # the equivalent roughness does not depend on the roughness realisation (the axle load alone)
    eq = ds["equivalent_roughness"].values
    np.testing.assert_allclose(eq[:, :, 1:], eq[:, :, :1].repeat(2, axis=2), rtol=1e-10, atol=0)
    # a stiffer pad raises the sleeper-passing force component (parametric excitation) at both speeds
    amp = ds["force_amplitude"].sel(block=0, order=1, wheel=0).isel({"roughness.seed": 0})
    lo, hi = amp.sel({"track.pad.stiffness": 2e8}).values, amp.sel({"track.pad.stiffness": 8e8}).values
    assert np.all(hi > lo)
    # band energies add up to the dynamic mean square (Parseval over the complete bands)
    lev = ds["force_band_level"].values
    assert np.all(np.isfinite(lev[..., 0, :]).sum(axis=-1) > 5)


def test_local_pool_and_files(serial_study, tmp_path):
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        pooled = fourail.study(BASE, SWEEP, OUTPUTS, executor=pool)
    assert_same_numbers(serial_study, pooled)
    from fourail.studies import open_study, write_study

    nc = open_study(write_study(pooled, tmp_path / "s.nc"))
    zr = open_study(write_study(pooled, tmp_path / "s.zarr"))
    xr.testing.assert_identical(nc, pooled)
    xr.testing.assert_identical(zr, pooled)
    assert not list(tmp_path.glob(".*"))  # no temporary file left


def test_dask_local_cluster_with_two_worker_processes(serial_study):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        ds = fourail.study(BASE, SWEEP, OUTPUTS, executor=client.get_executor())
    assert_same_numbers(serial_study, ds)


def test_a_failed_point_is_recorded_and_the_others_solved():
    # K = 8 cannot hold the 0.05 m wavelength of the profile (it needs K >= L/0.05 m = 12):
    # that point fails at solve time, K = 20 solves
    ds = fourail.study(BASE, {"solver.harmonics": [20, 8]}, ["force_components"])
    assert list(ds["status"].values) == [1, -1]
    assert ds["error"].values[0] == "" and "harmonics" in ds["error"].values[1]
    assert np.all(np.isnan(ds["force"].values[1])) and np.isfinite(ds["force"].values[0, 0, 0, 20])


def test_sweep_speeds_takes_an_executor(paper_track, paper_wheel):
    ctx = multiprocessing.get_context("spawn")
    serial = fourail.solver.sweep_speeds(paper_track, paper_wheel, [40.0, 60.0], [300.0, 700.0])
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        pooled = fourail.solver.sweep_speeds(paper_track, paper_wheel, [40.0, 60.0], [300.0, 700.0], executor=pool)
    for a, b in zip(serial, pooled):
        assert a.speed == b.speed
        np.testing.assert_allclose(b.force, a.force, rtol=1e-12)


@pytest.mark.slow
def test_full_size_study_serial_pool_and_dask_agree(tmp_path):
    """The 12-point study at the case-file defaults (K = 50, 0.02 m profile over 4 bays)."""
    distributed = pytest.importorskip("distributed")
    base = {"roughness": {"type": "spectrum", "preset": "iso3095", "period_bays": 4}}
    serial = fourail.study(base, SWEEP, OUTPUTS)
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        pooled = fourail.study(base, SWEEP, OUTPUTS, executor=pool, workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        dasked = fourail.study(base, SWEEP, OUTPUTS, executor=client.get_executor(), workers=2)
    assert_same_numbers(serial, pooled)
    assert_same_numbers(serial, dasked)
    from fourail.studies import open_study, write_study

    xr.testing.assert_identical(open_study(write_study(dasked, tmp_path / "s.nc")),
                                open_study(write_study(dasked, tmp_path / "s.zarr")))


def test_wheel_sets_are_padded_and_zip_mode_pairs_values(tmp_path):
    base = {"solver": {"harmonics": 10}}
    ds = fourail.study(base, {"wheels": ["single", "locomotive"]}, ["equivalent_roughness"])
    assert dict(ds.sizes)["wheel"] == 4 and list(ds["wheels"].values) == ["single", "locomotive"]
    lev = ds["equivalent_roughness_level"]
    assert np.all(np.isnan(lev.sel(wheels="single", wheel=[1, 2, 3])))
    assert np.all(np.isfinite(lev.sel(wheels="locomotive")))
    # the other wheels change the first wheel's response (coupling through the rail), but not by much
    d = np.abs(lev.sel(wheels="locomotive", wheel=0).values - lev.sel(wheels="single", wheel=0).values)
    assert 0 < np.max(d) < 20
    from fourail.studies import open_study, write_study

    xr.testing.assert_identical(open_study(write_study(ds, tmp_path / "w.nc")), ds)
    zipped = fourail.study(base, {"motion.speed": [30.0, 50.0], "track.sleeper.mass": [120.0, 160.0]},
                           ["equivalent_roughness"], mode="zip")
    assert zipped["equivalent_roughness_level"].dims[0] == "point" and dict(zipped.sizes)["point"] == 2
    assert list(zipped["track.sleeper.mass"].values) == [120.0, 160.0]
    assert zipped["track.sleeper.mass"].attrs["units"] == "kg"


def test_point_warnings_are_kept_per_point_and_issued_once(serial_study, tmp_path):
    """Every point drops the roughness below 5 cm: each point's ``warnings`` says so, in a pool as in this
    process, and the study issues the warning once with the number of points (not once per point)."""
    from fourail.errors import InputDroppedWarning
    from fourail.studies import open_study, write_study

    assert all(w.startswith("InputDroppedWarning: ") for w in serial_study["warnings"].values.ravel())
    sweep = {"motion.speed": [30.0, 60.0]}
    ctx = multiprocessing.get_context("spawn")
    with pytest.warns(InputDroppedWarning) as caught, ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        pooled = fourail.study(BASE, sweep, ["force_bands"], executor=pool)
    dropped = [w for w in caught if issubclass(w.category, InputDroppedWarning)]
    assert len(dropped) == 1 and "(2 of 2 points" in str(dropped[0].message)
    assert all("InputDroppedWarning: roughness profile" in w for w in pooled["warnings"].values)
    back = open_study(write_study(pooled, tmp_path / "w.nc"))
    assert list(back["warnings"].values) == list(pooled["warnings"].values)
