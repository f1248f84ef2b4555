"""Case files with [track.supercell] and [[track.dampers]]: read, resolved, and taken by every task."""

from __future__ import annotations

import json

import numpy as np
import pytest

import fourail
from fourail.cli import main
from fourail.components.supercell import RailDamper, Supercell, SupercellTrack
from fourail.track_response.decay import track_decay_rates

CASE = """title = "Hanging sleeper every fifth, a damper per super-cell"
[track.supercell]
bays = 5
spacings = [0.6, 0.6, 0.6, 0.6, 0.65]
[[track.supercell.sleepers]]
index = 0
ballast = { stiffness = 5e3 }
[[track.supercell.sleepers]]
index = 3
pad = { stiffness = 1.5e8 }
[[track.dampers]]
position = 0.3
mass = 3.0
tuned_frequency = 1000.0
loss_factor = 0.35
"""


def _run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_the_case_file_builds_the_super_cell(tmp_path):
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    case = fourail.load_case(path)
    cell = case.layout
    assert cell.bays == 5 and cell.spacings == (0.6, 0.6, 0.6, 0.6, 0.65)
    st = SupercellTrack(track=case.track, cell=cell)
    assert st.support(0).ballast.stiffness == 5e3 and st.support(0).pad == case.track.support.pad
    assert st.support(3).pad.stiffness == 1.5e8 and st.support(3).pad.loss_factor == case.track.support.pad.loss_factor
    assert st.support(1) == case.track.support
    (d,) = cell.dampers
    assert d.tuned_frequency == pytest.approx(1000.0) and d.position == 0.3 and d.loss_factor == 0.35


def test_decay_of_the_case_file_is_the_library_result_and_its_output_reruns(tmp_path, capsys):
    """``fourail decay CASE --bay 2`` equals `track_decay_rates` of the same SupercellTrack; its JSON carries the
    super-cell in the resolved case, and deciding again from it repeats the rates."""
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    code, _, _ = _run(capsys, "decay", str(path), "--bay", "2", "--fmin", "500", "--fmax", "1250", "--per-band", "4",
                      "--out", str(tmp_path / "out"))
    assert code == 0
    written = json.loads((tmp_path / "out" / "decay_rates.json").read_text())
    assert written["case"]["track"]["supercell"]["bays"] == 5
    assert written["accelerometer_m"] == pytest.approx(1.5)  # mid-span of bay 2: 0.6 + 0.6 + 0.3
    case = fourail.load_case(path)
    lib = track_decay_rates(SupercellTrack(track=case.track, cell=case.layout), bay=2, fmin=500, fmax=1250,
                            frequencies_per_band=4)
    rates = [b["decay_rate_db_per_m"] for b in written["bands"]]
    assert np.allclose(rates, lib.decay_rate_db_per_m, rtol=1e-12)
    code, _, _ = _run(capsys, "decay", str(tmp_path / "out" / "decay_rates.json"), "--bay", "2", "--fmin", "500",
                      "--fmax", "1250", "--per-band", "4", "--out", str(tmp_path / "again"))
    again = json.loads((tmp_path / "again" / "decay_rates.json").read_text())
    assert [b["decay_rate_db_per_m"] for b in again["bands"]] == rates


def test_simulate_takes_the_supercell_but_a_damper_off_its_mesh_is_one_line(tmp_path, capsys):
    """The time-domain model holds sleepers of their own, bays of their own lengths and dampers on rail nodes
    (tests/timedomain/test_supercell_timedomain.py); 5 elements per bay put no node 0.3 m into the cell."""
    path = tmp_path / "case.toml"
    path.write_text(CASE + '[track]\ndamping = "viscous"\n[timedomain]\nelements_per_bay = 5\n')
    code, _, err = _run(capsys, "simulate", str(path))
    lines = err.strip().splitlines()
    assert code == 2 and lines[-1].startswith("fourail: error: track.dampers.position 0.3 m") and "rail node" in lines[-1]
    assert not any("Traceback" in ln for ln in lines)


@pytest.mark.parametrize("text, key", [
    ("[track.supercell]\nbays = 3\n[[track.supercell.sleepers]]\nindex = 3\n", "track.supercell.sleepers.index"),
    ("[track.supercell]\nbays = 3\nspacings = [0.6, 0.6]\n", "track.supercell.spacings"),
    ("[track.supercell]\nbays = 2\n[[track.dampers]]\nposition = 1.3\nmass = 3.0\nstiffness = 1e8\n",
     "track.dampers.position"),
    ("[[track.dampers]]\nposition = 0.3\nmass = 3.0\nstiffness = 1e8\ntuned_frequency = 900.0\n",
     "tuned_frequency"),
    ("[track.supercell]\nbays = 2\nsleeper_count = 4\n", "sleeper_count"),
    ("[track.supercell]\nspacings = [0.6]\n", "bays"),
])
def test_bad_super_cells_are_one_line_naming_the_key(tmp_path, capsys, text, key):
    path = tmp_path / "case.toml"
    path.write_text(text)
    code, _, err = _run(capsys, "decay", str(path))
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and key in lines[0] and "Traceback" not in err


def test_dampers_alone_make_a_one_bay_super_cell(tmp_path):
    path = tmp_path / "case.toml"
    path.write_text("[[track.dampers]]\nposition = 0.3\nmass = 3.0\ntuned_frequency = 1000.0\nloss_factor = 0.35\n")
    case = fourail.load_case(path)
    assert case.layout == Supercell(bays=1, dampers=(RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0,
                                                                      loss_factor=0.35),))


def test_stationary_receptances_of_a_super_cell_case(tmp_path, capsys):
    """``fourail receptance CASE --positions ... --force-at ...`` on a super-cell case is its transfer receptance."""
    from fourail.receptance.supercell import supercell_transfer_receptance

    path = tmp_path / "case.toml"
    path.write_text(CASE)
    code, out, _ = _run(capsys, "receptance", str(path), "--frequencies", "100,1000", "--positions", "0,1.2",
                        "--force-at", "0.3", "--json")
    assert code == 0
    data = json.loads(out)
    case = fourail.load_case(path)
    ref = supercell_transfer_receptance(SupercellTrack(track=case.track, cell=case.layout),
                                        2 * np.pi * np.array([100.0, 1000.0]), [0.0, 1.2], 0.3)
    got = np.array([np.array(c["real"]) + 1j * np.array(c["imag"]) for c in data["curves"]]).T
    assert np.allclose(got, ref, rtol=1e-12, atol=0)


def test_a_case_built_from_components_records_its_super_cell(tmp_path):
    """`Case(..., layout=...)` writes [track.supercell] and [[track.dampers]] into its tables: reading them again
    gives the same layout."""
    hanging = fourail.Spring(stiffness=5e3, loss_factor=1.0)
    track = fourail.paper_track()
    import dataclasses

    layout = Supercell(bays=3, spacings=(0.6, 0.6, 0.7),
                       supports=((1, dataclasses.replace(track.support, ballast=hanging)),),
                       dampers=(RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),))
    case = fourail.Case(track=track, wheels=fourail.paper_wheel(), speed=40.0, layout=layout)
    assert case.spec["track"]["supercell"]["bays"] == 3
    from fourail.io.case import case_from_mapping

    again = case_from_mapping(case.spec, tmp_path)
    assert again.layout == layout


def test_bands_of_identical_bays_are_the_periodic_tracks(tmp_path):
    """``fourail bands`` over two realisations: a super-cell of 2 identical bays (K doubled) gives the periodic
    track's force band levels (mean squares within 1e-5 of the largest band's: the quadrature against the residue
    method)."""
    base = ('[roughness]\ntype = "spectrum"\npreset = "iso3095"\nperiod_bays = 4\nrealisations = 2\nseed = 3\n'
            'shortest_wavelength = 0.1\n')
    plain, cell = tmp_path / "plain.toml", tmp_path / "cell.toml"
    plain.write_text(base + "[solver]\nharmonics = 10\n")
    cell.write_text(base + "[solver]\nharmonics = 20\n[track.supercell]\nbays = 2\n")
    with __import__("warnings").catch_warnings():
        __import__("warnings").simplefilter("ignore")
        a, b = fourail.compute_bands(plain), fourail.compute_bands(cell)
    assert len(a.forces) == len(b.forces) == 2
    for fa, fb in zip(a.forces, b.forces):
        assert np.allclose(fa.frequency_hz, fb.frequency_hz)
        ma, mb = 10 ** (np.array(fa.level_db) / 10), 10 ** (np.array(fb.level_db) / 10)
        assert np.max(np.abs(ma - mb)) <= 1e-5 * np.max(ma)


def test_moving_receptance_of_identical_bays(tmp_path, capsys):
    """``fourail receptance --speed`` on a super-cell of 2 identical bays: order 0 is the periodic track's (2e-8
    of it, the quadrature against the residue method), order 1 of c/S_L (half the sleeper-passing frequency)
    vanishes, order 2 is the periodic order 1; the super-cell is named."""
    cell = tmp_path / "cell.toml"
    cell.write_text("[track.supercell]\nbays = 2\n")
    code, out, _ = _run(capsys, "receptance", str(cell), "--speed", "40", "--frequencies", "100,700",
                        "--orders=0:2", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["supercell_length_m"] == pytest.approx(1.2)
    r = np.array(doc["real"]) + 1j * np.array(doc["imag"])  # (frequencies, orders)
    ref = fourail.compute_receptance(None, [100.0, 700.0], speed=40.0, orders=[0, 1]).values
    assert np.max(np.abs(r[:, 0] - ref[:, 0])) <= 2e-8 * np.max(np.abs(ref[:, 0]))
    assert np.max(np.abs(r[:, 1])) <= 1e-12 * np.max(np.abs(ref[:, 0]))
    assert np.max(np.abs(r[:, 2] - ref[:, 1])) <= 2e-8 * np.max(np.abs(ref[:, 0]))


def test_passby_of_the_super_cell_case(tmp_path, capsys):
    """``fourail passby`` of the super-cell case: every sleeper asked for with its own support at its own place
    (uneven bays: sleeper 5 at 3.05 m, sleeper 0 of the next super-cell), the hanging one carrying almost nothing,
    its neighbours more than the others; the files written."""
    path = tmp_path / "case.toml"
    path.write_text(CASE + "[solver]\nharmonics = 30\n")
    code, out, _ = _run(capsys, "passby", str(path), "--sleepers", "0,1,2,4,5", "--positions", "0.3",
                        "--out", str(tmp_path / "pb"))
    assert code == 0, out
    pb = fourail.compute_passby(path, positions=[0.3], sleepers=[0, 1, 2, 4, 5])
    assert np.allclose(pb.sleeper_x_m, [0.0, 0.6, 1.2, 2.4, 3.05])
    peak = pb.ballast_force.max(axis=1)
    assert peak[0] < 1e-3 * peak[1] and peak[4] < 1e-3 * peak[1]  # the hanging sleeper, here and a cell on
    assert min(peak[1], peak[3]) > peak[2]  # its neighbours carry more
    assert (tmp_path / "pb" / "passby.json").exists() and (tmp_path / "pb" / "ballast_force.png").exists()


def test_sweep_of_identical_bays_is_the_periodic_tracks(tmp_path):
    """``fourail sweep`` on a super-cell of 2 identical bays: at frequencies on both grids (1.25, 3.5 and 7.75 c/L)
    the forces equal the periodic track's (1e-5 relative, measured 4e-6: the quadrature against the residue
    method)."""
    table = "[sweep]\nspeeds = [40.0]\nfrequencies = [83.3333333333, 233.333333333, 516.666666667]\nharmonics = 30\n"
    plain, cell = tmp_path / "plain.toml", tmp_path / "cell.toml"
    plain.write_text(table.replace("harmonics = 30", "harmonics = 15"))
    cell.write_text(table + "[track.supercell]\nbays = 2\n")
    with __import__("warnings").catch_warnings():
        __import__("warnings").simplefilter("ignore")
        a, b = fourail.sweep(plain).sweeps[0], fourail.sweep(cell).sweeps[0]
    assert np.allclose(a.frequency_hz, b.frequency_hz, rtol=1e-9)
    assert np.allclose(b.force, a.force, rtol=1e-5, atol=0)
