"""The truncation check estimates the truncation error of the force, not only the change of the common orders.

The reference is the same case solved with a much larger ``K``; the error of
truncation ``K`` is the RMS of the difference of the dynamic forces over every
order of the reference (the orders beyond ``K`` counted in full), relative to
the reference's dynamic RMS. The smooth-rail force spectrum decays like
``k^-2`` (the support reactions are concentrated at the sleepers), so the
error at ``K = 50`` is still ~0.4 %: comparing the common orders only gave
less than 0.1 % there.
"""

from __future__ import annotations

import numpy as np
import pytest

import fourail
from fourail.roughness import load_spectrum_preset, spectrum_realisations
from fourail.solver import solve_realisations


def _error(result, reference) -> float:
    K, R = result.harmonics, reference.harmonics
    diff = reference.coefficients[:, 0, :].copy()
    diff[:, R - K:R + K + 1] -= result.coefficients[:, 0, :]
    ref = reference.coefficients[:, 0, :].copy()
    diff[0, R] = ref[0, R] = 0.0
    return float(np.sqrt(np.sum(np.abs(diff) ** 2) / np.sum(np.abs(ref) ** 2)))


@pytest.fixture(scope="module")
def smooth_reference():
    return fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), 40.0, 120).solve()


@pytest.mark.parametrize("K", [30, 50])
def test_smooth_rail_estimate_tracks_the_error(smooth_reference, K):
    r = fourail.InteractionSolver(fourail.paper_track(), fourail.paper_wheel(), 40.0, K).solve()
    est, err = r.convergence()["max_relative_change"], _error(r, smooth_reference)
    assert 2e-3 < err < 2e-2  # a real truncation error, not rounding
    assert 0.5 * err < est < 2.0 * err, (est, err)


def test_rough_rail_estimate_tracks_the_error():
    """Roughness to 4 cm (k <= 15 at 40 m/s): the parametric lines above it are what K = 25 leaves out."""
    track, wheel = fourail.paper_track(), fourail.paper_wheel()
    prof = spectrum_realisations(load_spectrum_preset("iso3095"), 4, track.sleeper_spacing, seed=1,
                                 realisations=1, shortest_wavelength=0.04)
    with pytest.warns(fourail.errors.InputDroppedWarning):
        ref = solve_realisations(fourail.InteractionSolver(track, wheel, 40.0, 70), prof)[0]
        r = solve_realisations(fourail.InteractionSolver(track, wheel, 40.0, 25), prof)[0]
    est, err = r.convergence()["max_relative_change"], _error(r, ref)
    assert 2e-3 < err < 2e-2
    assert 0.5 * err < est < 2.0 * err, (est, err)


def test_truncation_warning_gives_the_size_of_the_dynamic_force():
    """At creeping speed the relative change is large but the force tiny: the warning says both (RMS as the history's)."""
    track, wheel = fourail.paper_track(), fourail.paper_wheel()
    with pytest.warns(fourail.errors.TruncationWarning) as caught:
        r = fourail.InteractionSolver(track, wheel, 0.5, 20).solve()
    text = str(caught[0].message)
    t = np.linspace(0.0, 0.6 / 0.5, 4001)[:-1]
    rms = float(np.std(r.force_history(t)))
    shown = float(text.split("(dynamic force ")[1].split(" N RMS")[0])
    assert shown == pytest.approx(rms, rel=5e-3)  # printed to 3 digits
    assert "% of the static load" in text
