"""One dB convention for force levels: the sweep's level is the rms level of `fourail bands`, re 1 N."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import fourail
from fourail.bands import FORCE_LEVEL_CONVENTION
from fourail.errors import FourailWarning
from fourail.results import bands
from fourail.roughness import Harmonic
from fourail.solver import InteractionSolver


@pytest.fixture(scope="module")
def at_1000_hz(paper_track, paper_wheel):
    """10 µm roughness of wavelength L/15 = 0.04 m at 40 m/s: the excitation is at 1000 Hz, a band centre."""
    sweep = fourail.solver.sweep_frequencies(paper_track, paper_wheel, 40.0, [1000.0], amplitude=10e-6)
    result = InteractionSolver(paper_track, paper_wheel, 40.0, 30).solve(Harmonic(amplitude=10e-6, wavelength=0.04))
    return sweep, result


def test_sweep_level_is_the_band_rms_level(at_1000_hz):
    """Independent paths agree on the rms convention: the sweep's line, the full solve's line, the band sum."""
    sweep, result = at_1000_hz
    assert sweep.frequency_hz[0] == pytest.approx(1000.0)
    f, amp, _ = result.spectrum(0)
    line = int(np.argmin(np.abs(f - 1000.0)))
    # the full solve's 1000 Hz component (roughness + moving axle load) is the sweep's total component
    assert sweep.force_amplitude(total=True)[0, 0] == pytest.approx(amp[line], rel=1e-6)
    assert sweep.level_db_rms(0, total=True)[0] == pytest.approx(20 * math.log10(amp[line] / math.sqrt(2)), abs=1e-5)
    # the 1000 Hz band holds that line and its neighbours k c/L: its level is the sum of their F_rms^2 = (2|P|)^2 / 2
    fb = bands.force_bands(result, 0)
    lo, hi = 1000.0 / 10 ** 0.05, 1000.0 * 10 ** 0.05
    inband = (f >= lo) & (f < hi)
    expected = 10 * math.log10(np.sum(amp[inband] ** 2 / 2))
    band = fb.level_db[int(np.argmin(np.abs(np.asarray(fb.frequency_hz) - 1000.0)))]
    assert band == pytest.approx(expected, abs=1e-6)
    assert band >= sweep.level_db_rms(0, total=True)[0]


def test_peak_level_is_deprecated_and_3_01_db_higher(at_1000_hz):
    sweep, _ = at_1000_hz
    with pytest.warns(FourailWarning, match="level_db_rms"):
        peak = sweep.level_db(0)
    assert peak - sweep.level_db_rms(0) == pytest.approx(20 * math.log10(math.sqrt(2)), abs=1e-12)


def test_outputs_state_the_convention(at_1000_hz, tmp_path):
    sweep, result = at_1000_hz
    text = sweep.to_csv(tmp_path / "sweep.csv").read_text()
    assert FORCE_LEVEL_CONVENTION in text and "# column force_level_db_rms [dB re 1 N]" in text
    assert "force_amplitude_n" in text  # the peak amplitude [N] beside the level
    assert sweep.to_dict()["force_level_convention"] == FORCE_LEVEL_CONVENTION
    fb = bands.force_bands(result, 0)
    assert FORCE_LEVEL_CONVENTION in fb.to_csv(tmp_path / "bands.csv").read_text()
    assert fb.to_dict()["force_level_convention"] == FORCE_LEVEL_CONVENTION
    with warnings.catch_warnings():
        warnings.simplefilter("error", FourailWarning)
        sweep.plot()  # the plot uses the rms level, not the deprecated one
    fourail.plotting.pyplot().close("all")
