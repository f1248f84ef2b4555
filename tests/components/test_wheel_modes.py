"""A wheel with its modes at the contact point: receptance, the solve, the case file."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

import fourail
from fourail.cli import main
from fourail.components.wheel import WheelMode
from fourail.errors import InputError
from fourail.roughness.periodic import Harmonic

WHEEL = fourail.paper_wheel()
MODE = WheelMode(frequency=1000.0, modal_mass=50.0, loss_factor=1e-3)


def test_the_modal_receptance_adds_each_mode_to_the_rigid_mass():
    """g = -1/(m w^2) + 1/(m_r [w_r^2 (1 + i eta sgn w) - w^2]); g(-w) = conj g(w); at w_r the mode's part is
    -i/(m_r w_r^2 eta)."""
    wheel = dataclasses.replace(WHEEL, modes=(MODE, WheelMode(frequency=2600.0, modal_mass=300.0)))
    om = 2 * np.pi * np.array([100.0, 999.0, 1000.0, 2600.0, 4000.0])
    rigid = -1.0 / (WHEEL.mass * om**2)
    modes = sum(1.0 / (m.modal_mass * ((2 * np.pi * m.frequency) ** 2 * (1 + 1j * m.loss_factor) - om**2))
                for m in wheel.modes)
    assert np.allclose(wheel.wheel_receptance(om), rigid + modes, rtol=1e-14, atol=0)
    assert np.allclose(wheel.wheel_receptance(-om), np.conj(wheel.wheel_receptance(om)), rtol=1e-14, atol=0)
    wr = 2 * np.pi * MODE.frequency
    assert MODE.receptance(wr) == pytest.approx(-1j / (MODE.modal_mass * wr**2 * MODE.loss_factor), rel=1e-12)


def _force(wheel, f):
    rough = Harmonic(amplitude=1e-6, wavelength=40.0 / f)
    return fourail.InteractionSolver(fourail.paper_track(), wheel, 40.0, 40).solve(rough)


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
def test_a_heavy_stiff_mode_is_a_rigid_wheel_and_a_resonant_one_unloads_the_contact():
    """A mode at 49 kHz with 1e7 kg changes the contact force by < 1e-8; a 50 kg mode at 1 kHz (eta 1e-3) makes the
    wheel soft there: the 1 kHz force drops from 1122 N to about 2 N (the wheel takes the roughness), and it is
    smaller than the rigid wheel's at 900 and 1100 Hz too."""
    stiff = dataclasses.replace(WHEEL, modes=(WheelMode(frequency=4.9e4, modal_mass=1e7, loss_factor=1e-3),))
    modal = dataclasses.replace(WHEEL, modes=(MODE,))
    a, b = _force(WHEEL, 1000.0), _force(stiff, 1000.0)
    assert np.max(np.abs(a.coefficients - b.coefficients)) <= 1e-8 * np.max(np.abs(a.coefficients))
    for f, factor in ((1000.0, 100.0), (900.0, 2.0), (1100.0, 2.0)):
        rigid = _force(WHEEL, f).component_at(f).amplitude_n
        resonant = _force(modal, f).component_at(f).amplitude_n
        assert resonant * factor < rigid, (f, rigid, resonant)


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
def test_the_wheel_velocity_at_the_contact_is_i_omega_g_p():
    res = _force(dataclasses.replace(WHEEL, modes=(MODE,)), 950.0)
    om = 2 * np.pi * res.frequencies()
    v = res.wheel_velocity()
    g = res.wheels[0].wheel_receptance(om[om != 0])
    assert np.allclose(v[:, 0][om != 0], 1j * om[om != 0] * g * res.coefficients[:, 0][om != 0], rtol=1e-13, atol=0)


def test_modes_and_a_tabulated_receptance_are_refused_together_and_bad_modes_name_the_key():
    table = fourail.TabulatedReceptance(frequency=(1.0, 1e4), receptance=(-1e-8, -1e-12))
    with pytest.raises(InputError, match="either a tabulated receptance or modes"):
        dataclasses.replace(WHEEL, receptance=table, modes=(MODE,))
    with pytest.raises(InputError, match=r"wheels\.modes\.modal_mass"):
        WheelMode(frequency=1000.0, modal_mass=0.0)


CASE = """[[wheels]]
position = 0.0
[[wheels.modes]]
frequency = 1000.0
modal_mass = 50.0
loss_factor = 1e-3
[roughness]
type = "harmonic"
amplitude = 1e-6
wavelength = 0.04
[solver]
harmonics = 40
"""


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
def test_the_case_file_takes_modes_records_them_and_reruns(tmp_path, capsys):
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    case = fourail.load_case(path)
    assert case.wheels[0].modes == (MODE,)
    assert main(["run", str(path), "--out", str(tmp_path / "out")]) == 0
    capsys.readouterr()
    data = json.loads((tmp_path / "out" / "result.json").read_text())
    assert data["case"]["wheels"][0]["modes"] == [{"frequency": 1000.0, "modal_mass": 50.0, "loss_factor": 0.001}]
    again = fourail.load_case(tmp_path / "out" / "result.json")
    assert again.wheels[0].modes == (MODE,)


@pytest.mark.parametrize("text, key", [
    ("[[wheels]]\n[[wheels.modes]]\nfrequency = 1000.0\n", "modal_mass"),
    ("[[wheels]]\n[[wheels.modes]]\nfrequency = 1000.0\nmodal_mass = -3.0\n", "wheels[0].modes.modal_mass"),
    ("[[wheels]]\n[[wheels.modes]]\nfrequency = 1000.0\nmodal_mass = 3.0\ndamping = 0.1\n", "damping"),
])
def test_bad_modes_in_a_case_file_are_one_line(tmp_path, capsys, text, key):
    path = tmp_path / "case.toml"
    path.write_text(text)
    code = main(["run", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and key in err[0]


def test_the_time_domain_model_refuses_a_wheel_with_modes(tmp_path, capsys):
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    code = main(["simulate", str(path)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and "modes" in err[-1] and "rigid masses" in err[-1]
