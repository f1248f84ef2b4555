"""The 12-point study of the tests (2 speeds x 2 pad stiffnesses x 3 roughness seeds), reduced K."""

from __future__ import annotations

import pytest

BASE = {
    "solver": {"harmonics": 20},
    "roughness": {"type": "spectrum", "preset": "iso3095", "period_bays": 2, "shortest_wavelength": 0.05},
}
SWEEP = {"motion.speed": [30.0, 60.0], "track.pad.stiffness": [2e8, 8e8], "roughness.seed": {"range": [1, 3]}}
OUTPUTS = ["force_components", "force_bands", "equivalent_roughness"]


@pytest.fixture(scope="session")
def serial_study():
    """The 12-point study run in this process."""
    import fourail

    return fourail.study(BASE, SWEEP, OUTPUTS)
