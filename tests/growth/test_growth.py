"""Roughness growth by wear: exact nulls, the linear map against the full wear law, pass groups, forces."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fourail.errors import InputError
from fourail.growth import GrowthModel, Traffic, WearLaw, evolve, growth_rates
from fourail.growth.evolution import roughness_lines
from fourail.roughness import Harmonic
from fourail.solver import InteractionSolver

K, N = 12, 4


@pytest.fixture(scope="module")
def two_wheels(paper_locomotive):
    return tuple(paper_locomotive[:2])


@pytest.fixture(scope="module")
def model(paper_track, two_wheels):
    """Two locomotive wheels at 40 m/s, N = 4, K = 12, relaxation over the patch."""
    return GrowthModel(paper_track, Traffic(two_wheels, 40.0, 1.0), WearLaw(), N, K)


def _rough(model, amplitude=1e-6):
    return roughness_lines(model, Harmonic(amplitude=amplitude, wavelength=0.6 / 2.25))


@pytest.mark.parametrize("field", ["wear_coefficient", "creepage", "traction_coefficient"])
def test_null_wear_leaves_profile_bitwise(paper_track, two_wheels, field):
    m = GrowthModel(paper_track, Traffic(two_wheels, 40.0), WearLaw(**{field: 0.0}), N, K)
    Z0 = _rough(m)
    ev = evolve(m, Z0, 1e6, 5)
    assert np.array_equal(ev.coefficients[-1], Z0)
    assert ev.mean_wear_m[-1] == 0.0


def test_steady_law_is_relaxation_zero():
    """l = 0: h = k_w f_T xi0 3 N / (4 b(N)) sample by sample (filter off), b from Hertz at each N."""
    from fourail.components.hertz import contact_semi_axes

    law = WearLaw(relaxation_length=0.0, contact_filter=False)
    x = np.arange(256) / 256 * 2.4
    force = 1e5 * (1 + 0.3 * np.cos(2 * np.pi * x / 0.6) + 0.1 * np.sin(2 * np.pi * 7 * x / 2.4))
    b = np.array([contact_semi_axes(f, law.wheel_radius, law.rail_radius)[1] for f in force])
    expect = law.scale * 3 * force / (4 * b)
    np.testing.assert_allclose(law.depth(force, 2.4, 1e5), expect, rtol=1e-12)
    # and a tiny relaxation length converges to it
    tiny = WearLaw(relaxation_length=1e-9, contact_filter=False).depth(force, 2.4, 1e5)
    np.testing.assert_allclose(tiny, expect, rtol=1e-6)
    # no wear where the contact is lost
    assert np.all(law.depth(force - 1.2e5, 2.4, 1e5)[force < 1.2e5] == 0.0)


def test_linear_map_matches_full_law(model):
    """The linearised map of each block is the derivative of the full wear law (about the smooth rail)."""
    Z0 = np.zeros((N, 2 * K + 1), dtype=complex)
    H0, _, _ = model.cycle_wear(Z0)
    n = 1
    orders, B, _ = model.linear_block(n)
    lam, V = np.linalg.eig(B)
    v = V[:, np.argmax(lam.real)]
    eps = 1e-9
    Z = Z0.copy()
    Z[n, orders + K] = eps * v
    mirror = -orders - 1
    ok = np.abs(mirror) <= K
    Z[N - n, mirror[ok] + K] = np.conj(eps * v[ok])
    H, _, _ = model.cycle_wear(Z)
    dz = -(H - H0)[n, orders + K] / eps
    np.testing.assert_allclose(dz, B @ v, rtol=0, atol=1e-6 * np.abs(B @ v).max())


def _eigen_run(model, updates, cycles):
    n = 1
    orders, B, _ = model.linear_block(n)
    lam, V = np.linalg.eig(B)
    i = int(np.argmax(lam.real))
    v = V[:, i]
    Z = np.zeros((N, 2 * K + 1), dtype=complex)
    amp = 1e-9
    Z[n, orders + K] = amp * v
    mirror = -orders - 1
    ok = np.abs(mirror) <= K
    Z[N - n, mirror[ok] + K] = np.conj(amp * v[ok])
    ev = evolve(model, Z, cycles, updates)
    ratio = abs(np.vdot(v, ev.coefficients[-1][n, orders + K])) / amp
    return ratio, lam[i]


def test_evolution_follows_eigen_prediction(model):
    """Small roughness, small pass groups: amplitude ratio = exp(Re(lambda) P) within 1e-3; groups converge."""
    _, B, _ = model.linear_block(1)
    lam = np.linalg.eigvals(B)
    cycles = 1.0 / lam.real.max()  # one neper of growth
    r200, l1 = _eigen_run(model, 500, cycles)
    r400, _ = _eigen_run(model, 1000, cycles)
    expect = math.exp(l1.real * cycles)
    assert abs(r400 / expect - 1) < 1e-3
    # halving the pass group halves the (first-order) error
    e200, e400 = abs(r200 / expect - 1), abs(r400 / expect - 1)
    assert e400 < 0.6 * e200
    assert abs(r400 / r200 - 1) < 2e-3


def test_rates_report_and_moving_roughness_limit(paper_track, paper_wheel):
    """One wheel, ``about="static"``: the sleeper-averaged moving-wheel rate is near the moving-roughness rate
    at long wavelengths, where the track's receptance hardly depends on the position in the bay."""
    m = GrowthModel(paper_track, Traffic((paper_wheel,), 40.0), WearLaw(), 4, 20)
    r = growth_rates(m, about="static")
    d = r.to_dict()
    assert d["fastest"]["rate_db_per_million_passes"] == pytest.approx(r.rate_db_per_million_passes.max())
    assert len(d["growth_rates"]) == r.wavelength_m.size
    assert np.all(np.diff(r.wavelength_m) <= 0)
    np.testing.assert_allclose(r.frequency_hz * r.wavelength_m, 40.0, rtol=1e-12)
    long_ = r.wavelength_m > 1.5
    mr = 0.5 * (r.moving_roughness["sleeper"] + r.moving_roughness["midspan"])
    np.testing.assert_allclose(r.rate_db_per_million_passes[long_], mr[long_], rtol=0.1)
    # mean wear: 3 k_w f_T xi0 W / (4 b) per pass, in mm per million passes
    law = WearLaw()
    assert r.mean_wear_mm_per_million_passes == pytest.approx(law.mean_depth(1e5) * 1e9)


def test_one_pass_wear_from_run_force_history(paper_track, two_wheels, model):
    """The wear of one pass from the `InteractionResult` force history (``fourail run``) equals the model's."""
    rough = Harmonic(amplitude=1e-6, wavelength=0.6 / 2.25)
    res = InteractionSolver(paper_track, two_wheels, 40.0, K).solve(rough, check_truncation=False)
    x = model.positions()
    law = model.wear
    h = sum(law.depth(res.position_history(x, l), model.period_length, w.static_load)
            for l, w in enumerate(two_wheels))
    H, mean, _ = model.cycle_wear(_rough(model))
    Hr, mean_r = model.to_lines(h)
    assert mean_r == pytest.approx(mean, rel=1e-9)
    # the history also holds the force lines at the truncation edge (k = K) without a conjugate partner;
    # the model leaves them out: the depth lines differ by their (tiny) share
    np.testing.assert_allclose(Hr, H, rtol=0, atol=1e-6 * np.abs(H).max())


def test_bad_input_names_the_key(paper_track, paper_wheel):
    with pytest.raises(InputError, match="wear.wear_coefficient"):
        WearLaw(wear_coefficient=-1e-13)
    with pytest.raises(InputError, match="wear.creepage"):
        WearLaw(creepage=-0.1)
    with pytest.raises(InputError, match="traffic.passes"):
        Traffic((paper_wheel,), 40.0, 0.0)
    with pytest.raises(InputError, match="traffic"):
        GrowthModel(paper_track, [], WearLaw(), 4, 5)
    m = GrowthModel(paper_track, Traffic((paper_wheel,), 40.0), WearLaw(), 4, 5)
    with pytest.raises(InputError, match="period_bays"):
        roughness_lines(m, Harmonic(amplitude=1e-6, wavelength=0.6 / 1.2))


def test_containers_export_and_plot(model, tmp_path):
    """Rates and evolution: one-line repr, JSON-ready dict, CSV read back, plots with labelled axes."""
    import json

    from fourail import plotting
    from fourail.export import read_csv_columns

    from ..figure_checks import figure_problems

    rates = growth_rates(model)
    ev = evolve(model, _rough(model), 1e5, 4, outputs=[5e4, 1e5])
    for obj in (rates, ev):
        assert "\n" not in repr(obj)
        json.dumps(obj.to_dict(), allow_nan=False)
    cols = read_csv_columns(rates.to_csv(tmp_path / "rates.csv"))
    np.testing.assert_allclose(cols["rate_db_per_million_passes"], rates.rate_db_per_million_passes, rtol=1e-9)
    cols = read_csv_columns(ev.to_csv(tmp_path / "spectra.csv"))
    assert len(cols) == 1 + len(ev.axle_passes) == 4
    cols = read_csv_columns(ev.profiles_to_csv(tmp_path / "profiles.csv"))
    np.testing.assert_allclose(cols[next(k for k in cols if k.startswith("z_m_after_0"))], ev.profiles[0], atol=1e-15)
    for obj in (rates, ev):
        ax = obj.plot()
        assert not figure_problems(ax.figure)
        plotting.pyplot().close(ax.figure)
    # the initial profile is the roughness itself
    np.testing.assert_allclose(ev.profiles[0], _rough_samples(model), atol=1e-15)


def _rough_samples(model):
    x = model.positions()
    return 1e-6 * np.cos(2 * np.pi * x / (0.6 / 2.25))


def test_warnings_loss_of_contact_and_linear_range(paper_track, paper_wheel):
    """No warning for a small roughness; larger ones are flagged (linear contact range, then loss of contact)."""
    from fourail.errors import ContactLossWarning

    m = GrowthModel(paper_track, Traffic((paper_wheel,), 40.0), WearLaw(), 4, 8)
    rough = [evolve(m, Harmonic(amplitude=a, wavelength=0.6 / 2.25), 10.0, 1) for a in (1e-6, 1e-4, 4e-4)]
    assert rough[0].warnings() == []
    assert "linear contact range" in rough[1].warnings()[0]
    assert rough[2].warnings()[0].category is ContactLossWarning


def test_traffic_cycle_is_the_sum_of_its_entries(paper_track, two_wheels):
    """Two entries with 2 and 3 passes: the map of a cycle is 2 B_A + 3 B_B; rates are per axle pass."""
    law = WearLaw()
    a, b = Traffic(two_wheels, 40.0, 2.0), Traffic(two_wheels[:1], 60.0, 3.0)
    mix = GrowthModel(paper_track, [a, b], law, N, K)
    ma = GrowthModel(paper_track, Traffic(two_wheels, 40.0, 1.0), law, N, K)
    mb = GrowthModel(paper_track, Traffic(two_wheels[:1], 60.0, 1.0), law, N, K)
    for n in (0, 1, 2):
        _, B, c = mix.linear_block(n)
        _, Ba, ca = ma.linear_block(n)
        _, Bb, cb = mb.linear_block(n)
        np.testing.assert_allclose(B, 2 * Ba + 3 * Bb, rtol=1e-12, atol=1e-12 * np.abs(B).max())
        if n == 0:  # the smooth-rail pattern adds up too
            np.testing.assert_allclose(c, 2 * ca + 3 * cb, rtol=1e-12, atol=1e-12 * np.abs(c).max())
    assert mix.axles_per_cycle == 2 * 2 + 3 * 1
    assert growth_rates(mix).mean_wear_mm_per_million_passes == pytest.approx(law.mean_depth(1e5) * 1e9)
