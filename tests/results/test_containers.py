"""Result containers: frozen data without a solver, one export convention, plots returning Axes."""

from __future__ import annotations

import dataclasses

import gc
import json
import pickle

import numpy as np
import pytest

import fourail
from fourail import plotting
from fourail.export import read_csv_rows
from fourail.results import (
    EffectiveRoughness,
    ForceBands,
    ForceBandStatistics,
    HarmonicSweep,
    InteractionResult,
    effective_roughness,
    force_band_statistics,
    force_bands,
)
from fourail.solver import BlockSystem, InteractionSolver, sweep_frequencies
from fourail.errors import InputError


def _holds_a_solver(obj, depth=4) -> bool:
    """Whether an InteractionSolver is reachable from ``obj`` within ``depth`` references."""
    seen, todo = set(), [(obj, 0)]
    while todo:
        o, d = todo.pop()
        if isinstance(o, InteractionSolver):
            return True
        if id(o) in seen or d >= depth or isinstance(o, (np.ndarray, str, bytes, float, int)):
            continue
        seen.add(id(o))
        todo.extend((r, d + 1) for r in gc.get_referents(o))
    return False


def test_result_holds_no_solver_pickles_and_round_trips(paper_track, paper_wheel):
    solver = InteractionSolver(paper_track, paper_wheel, 40.0, 20)
    result = solver.solve(fourail.roughness.Harmonic(amplitude=1e-5, wavelength=0.6 / 3.5))
    before = result.to_dict()
    mean = result.rail_displacement()[0, 0, 20]
    k, z = result.equivalent_roughness(0)
    del solver
    gc.collect()
    assert not _holds_a_solver(result)
    data = pickle.dumps(result)
    assert b"InteractionSolver" not in data
    back = pickle.loads(data)
    assert json.loads(json.dumps(back.to_dict())) == before
    np.testing.assert_array_equal(back.coefficients, result.coefficients)
    assert back.rail_displacement()[0, 0, 20] == mean
    np.testing.assert_array_equal(back.equivalent_roughness(0)[1], z)
    assert back.convergence() == result.convergence()


def test_to_dict_never_solves(default_result, monkeypatch):
    def fail(*args, **kwargs):
        raise AssertionError("to_dict solved again")

    monkeypatch.setattr(InteractionSolver, "solve_block", fail)
    monkeypatch.setattr(InteractionSolver, "solve", fail)
    d = default_result.to_dict()
    assert d["warnings"] == [] and len(d["wheels"][0]["components"]) == 50
    default_result.warnings()


def test_stored_truncation_check_is_the_solver_s(default_solver, default_result):
    Z, P = default_result.roughness_coefficients, default_result.coefficients
    (again,) = default_solver.truncation_checks(Z[None], P[None], axle_load=True)
    conv = default_result.convergence()
    assert conv["reduced_harmonics"] == again["reduced_harmonics"] == 40
    np.testing.assert_allclose(conv["relative_change"], again["relative_change"], rtol=1e-9)
    with pytest.raises(InputError, match="truncation"):
        default_result.convergence(reduced=30)
    bare = default_solver.solve(check_truncation=False)
    with pytest.raises(InputError, match="without the truncation check"):
        bare.convergence()


def test_existence_check_only_when_asked(default_result, harmonic_result):
    assert default_result.existence is None
    assert not any("existence" in w for w in default_result.warnings())
    ex = harmonic_result.existence
    assert len(ex.sigma) == 4 and ex.worst_condition_number < 1e8 and ex.passed
    assert ex.to_dict()["passed"] and ex.to_dict()["limit"] == ex.limit
    assert not any("existence" in w for w in harmonic_result.warnings())
    failed = dataclasses.replace(ex, condition_number=(1e12,) * 4)
    assert not failed.passed and "FAILED" in failed.describe()
    worse = dataclasses.replace(harmonic_result, existence=failed)
    assert any(w.category.__name__ == "ExistenceWarning" for w in worse.warnings())


def test_single_wheel_and_bad_wheels(paper_track, paper_wheel):
    s = InteractionSolver(paper_track, paper_wheel, 40.0, 5)
    assert len(s.wheels) == 1
    with pytest.raises(InputError, match="wheels"):
        InteractionSolver(paper_track, 3.0, 40.0, 5)
    with pytest.raises(InputError, match="wheels"):
        InteractionSolver(paper_track, [paper_wheel, "wheel"], 40.0, 5)


def test_block_is_public_read_only_data(default_solver):
    blk = default_solver.block(0.0)
    assert isinstance(blk, BlockSystem)
    assert blk.matrix.shape == (100, 100) and 0 not in blk.orders
    with pytest.raises(ValueError):
        blk.matrix[0, 0] = 0.0
    assert "BlockSystem(" in repr(blk)


@pytest.fixture(scope="module")
def containers(paper_track, paper_wheel, harmonic_result):
    from fourail.roughness.spectrum import load_spectrum_preset
    from fourail.io.roughness_table import roughness_realisations
    from fourail.solver import solve_realisations

    solver = InteractionSolver(paper_track, paper_wheel, 40.0, 30)
    spec = {"type": "spectrum", "preset": "iso3095", "period_bays": 2, "seed": 1, "realisations": 2}
    rs = roughness_realisations(spec, None, speed=40.0, track=paper_track)
    results = solve_realisations(solver, rs)
    sweep = sweep_frequencies(paper_track, paper_wheel, 40.0, [200.0, 500.0, 900.0], harmonics=25)
    assert load_spectrum_preset("iso3095") is not None
    return {
        "result": harmonic_result,
        "sweep": sweep,
        "bands": force_bands(results[0]),
        "statistics": force_band_statistics(results),
        "effective": effective_roughness(results[0]),
    }


def test_every_container_has_a_one_line_repr_and_json_dict(containers):
    kinds = {"result": InteractionResult, "sweep": HarmonicSweep, "bands": ForceBands,
             "statistics": ForceBandStatistics, "effective": EffectiveRoughness}
    for name, obj in containers.items():
        assert isinstance(obj, kinds[name])
        text = repr(obj)
        assert "\n" not in text and len(text) < 160 and "array" not in text and "Solver" not in text
        json.dumps(obj.to_dict(), allow_nan=False)


def _check_csv(path, columns):
    header = [ln for ln in path.read_text().splitlines() if ln.startswith("#")]
    assert header[0].startswith("# ") and any(ln.startswith("# fourail ") for ln in header)
    assert any(ln.startswith("# source: ") for ln in header)
    for c in columns:
        assert any(ln.startswith(f"# column {c.name} [{c.unit}]") for ln in header), c.name
    names, rows = read_csv_rows(path)
    assert names == [c.name for c in columns] and len(rows) == len(columns[0].values)


def test_every_to_csv_has_a_header_with_units(containers, tmp_path):
    res = containers["result"]
    for table in ("spectrum", "history", "equivalent_roughness"):
        path = res.to_csv(tmp_path / f"{table}.csv", table=table)
        _check_csv(path, res.table(table))
    names, rows = read_csv_rows(tmp_path / "spectrum.csv")
    amp = [float(r[names.index("amplitude_n")]) for r in rows if r[0] == "0"]  # wheels from 0
    f, a, _ = res.spectrum(0)
    np.testing.assert_allclose(amp[1:], a, rtol=1e-14)  # the first row is the static load at f = 0
    for name in ("sweep", "bands", "statistics", "effective"):
        obj = containers[name]
        path = obj.to_csv(tmp_path / f"{name}.csv")
        assert path == tmp_path / f"{name}.csv"
        _check_csv(path, obj.table())
    with pytest.raises(InputError, match="table"):
        res.table("nope")


def test_every_plot_returns_axes_and_never_sets_a_backend(containers, monkeypatch):
    import matplotlib
    from matplotlib.axes import Axes

    def no_backend(*args, **kwargs):
        raise AssertionError("the library set a matplotlib backend")

    monkeypatch.setattr(matplotlib, "use", no_backend)
    plt = plotting.pyplot()
    res = containers["result"]
    axes = [res.plot(), res.plot(kind="history", bays=4), res.plot(kind="equivalent_roughness")]
    axes += [containers[n].plot() for n in ("sweep", "bands", "statistics", "effective")]
    _, given = plt.subplots()
    assert res.plot(ax=given) is given
    assert plotting.plot_sweep([containers["sweep"]], ax=given, total=True) is given
    for ax in axes:
        assert isinstance(ax, Axes) and ax.has_data()
    f = np.array([100.0, 200.0])
    pair = plotting.plot_receptance(f, {"a": np.array([1e-9 + 1e-10j, 2e-9 - 1e-10j])})
    assert len(pair) == 2 and all(isinstance(a, Axes) for a in pair)
    with pytest.raises(InputError, match="plot kind"):
        res.plot(kind="nope")
    plt.close("all")
