"""Each workflow function called from Python gives the numbers its command prints and writes.

The command line is argparse + the workflow + ``result.write(--out)``: the
JSON document of the Python result equals the command's ``--json`` output
(timings and the command line aside), and the files it writes are the
command's files.
"""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest

import fourail
from fourail.cli import main

CASE = """
title = "Two wheels, harmonic roughness"
[[wheels]]
position = 0.0
[[wheels]]
position = -2.5
[roughness]
type = "harmonic"
amplitude = 10e-6
frequency = 500.0
[solver]
harmonics = 12
[sweep]
speeds = [30.0, 50.0]
frequencies = [200.0, 700.0]
[wear]
period_bays = 2
[timedomain]
elements_per_bay = 6
max_frequency = 1000.0
periods = 2
lead_in_time = 0.05
"""

#: Keys that differ from run to run.
VOLATILE = {"timing_s", "runtime_s", "command", "seconds"}


def _strip(value):
    if isinstance(value, dict):
        return {k: _strip(v) for k, v in value.items() if k not in VOLATILE}
    if isinstance(value, list):
        return [_strip(v) for v in value]
    return value


@pytest.fixture(scope="module")
def case_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("workflows") / "case.toml"
    path.write_text(textwrap.dedent(CASE))
    return path


def _command(capsys, *argv) -> dict:
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


WORKFLOWS = [
    ("solve", ["run"], lambda c: fourail.solve(c)),
    ("solve_existence", ["run", "--existence"], lambda c: fourail.solve(c, existence=True)),
    ("sweep", ["sweep", "--jobs", "1", "--no-progress"], lambda c: fourail.sweep(c, jobs=1)),
    ("compute_bands", ["bands"], lambda c: fourail.compute_bands(c)),
    ("compute_receptance", ["receptance", "--frequencies", "100,700", "--positions", "0,0.3"],
     lambda c: fourail.compute_receptance(c, [100.0, 700.0], positions=[0.0, 0.3])),
    ("compute_receptance_moving", ["receptance", "--speed", "40", "--orders=-2:2", "--frequencies", "0,500"],
     lambda c: fourail.compute_receptance(c, [0.0, 500.0], speed=40.0, orders=range(-2, 3))),
    ("compute_decay_rates", ["decay", "--fmin", "100", "--fmax", "1000", "--per-band", "4"],
     lambda c: fourail.compute_decay_rates(c, fmin=100.0, fmax=1000.0, per_band=4)),
    ("compute_passby", ["passby", "--positions", "0.3", "--sleepers", "0"],
     lambda c: fourail.compute_passby(c, [0.3], [0])),
    ("compute_growth_rates", ["growth", "--rates"], lambda c: fourail.compute_growth_rates(c)),
    ("evolve_roughness", ["growth", "--passes", "1e4", "--updates", "4"],
     lambda c: fourail.evolve_roughness(c, passes=1e4, updates=4)),
    ("simulate", ["simulate"], lambda c: fourail.simulate(c)),
    ("cross_check", ["crosscheck"], lambda c: fourail.cross_check(c)),
]


@pytest.mark.parametrize("name, argv, call", WORKFLOWS, ids=[w[0] for w in WORKFLOWS])
def test_workflow_gives_the_numbers_of_its_command(name, argv, call, case_file, capsys, tmp_path):
    command = _command(capsys, argv[0], str(case_file), *argv[1:])
    result = call(fourail.load_case(case_file))
    capsys.readouterr()
    assert _strip(result.document()) == _strip(command)
    # the files are the command's: the same names, the same JSON
    out_cli, out_py = tmp_path / "cli", tmp_path / "py"
    assert main([argv[0], str(case_file), *argv[1:], "--out", str(out_cli)]) == 0
    result.write(out_py)
    capsys.readouterr()
    assert sorted(p.name for p in out_py.iterdir()) == sorted(p.name for p in out_cli.iterdir())
    doc = result.FILES[".json"]
    assert _strip(json.loads((out_py / doc).read_text())) == _strip(json.loads((out_cli / doc).read_text()))


def test_a_case_built_from_components_solves_as_the_case_file(case_file):
    """``Case(track, wheels, speed, roughness, SolverSettings)`` is the case file's case."""
    read = fourail.load_case(case_file)
    built = fourail.Case(read.track, read.wheels, read.speed, read.roughness, fourail.SolverSettings(harmonics=12))
    a, b = fourail.solve(read), fourail.solve(built)
    np.testing.assert_array_equal(a.coefficients, b.coefficients)
    assert fourail.solve(None).inputs.title.startswith("Default case")


def test_with_tables_replaces_case_keys(case_file):
    read = fourail.load_case(case_file)
    faster = read.with_tables(motion={"speed": 60.0}, solver={"harmonics": 8})
    assert faster.speed == 60.0 and faster.harmonics == 8 and faster.spec["motion"]["speed"] == 60.0
    assert faster.roughness.wavelength == pytest.approx(60.0 / 500.0)  # a harmonic given by frequency keeps it
    built = fourail.Case(read.track, read.wheels, 40.0)
    with pytest.raises(fourail.InputError, match="built from components"):
        built.with_tables(motion={"speed": 60.0})


def test_outputs_of_a_case_built_from_components_repeat_it(tmp_path):
    """The tables of a component-built case go into its files, and reading them back gives the same forces."""
    rough = fourail.roughness.Harmonic(amplitude=1e-5, wavelength=0.08)
    case = fourail.Case(fourail.paper_track(damping="viscous"), fourail.paper_wheel(), 40.0, rough,
                        fourail.SolverSettings(harmonics=10))
    result = fourail.solve(case)
    result.write(tmp_path / "out")
    again = fourail.solve(fourail.load_case(tmp_path / "out" / "result.json"))
    np.testing.assert_array_equal(again.coefficients, result.coefficients)
    profile = fourail.roughness.Profile(z=tuple(np.linspace(0, 1e-6, 64)), period_bays_=1, sleeper_spacing=0.6)
    with pytest.warns(fourail.FourailWarning, match="cannot carry all of it"):
        fourail.Case(fourail.paper_track(), fourail.paper_wheel(), 40.0, profile)
