"""The pass-by's fields from runs of equally spaced offsets (pole terms from one exponential per block, the
real-axis part from a coarse offset grid): the same histories as term by term at every offset."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import fourail
import fourail.receptance._contour as contour
import fourail.receptance._residue_sums as sums
import fourail.receptance._residues as residues
from fourail.receptance._contour import _lagrange


@pytest.fixture(scope="module")
def rough_bogie(tmp_path_factory):
    """A bogie at 33 m/s on ISO 3095 limit roughness, N = 4, K = 20 (hysteretic: the real-axis interval)."""
    path = tmp_path_factory.mktemp("bogie") / "case.toml"
    path.write_text(
        "[motion]\nspeed = 33.0\n[[wheels]]\nposition = 0.0\n[[wheels]]\nposition = -2.5\n"
        "[roughness]\ntype = \"spectrum\"\npreset = \"iso3095\"\nperiod_bays = 4\nseed = 1\n"
        "shortest_wavelength = 0.05\n[solver]\nharmonics = 20\n")
    return fourail.load_case(path)


def _histories(case):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pb = fourail.compute_passby(case, [0.3, 0.0], [0, 1])
    return pb


def test_pass_by_fields_equal_the_term_by_term_evaluation(rough_bogie, monkeypatch):
    """Wheel by wheel (the evaluation of offsets not on one uniform record), runs of offsets ``d_0 + i h`` take
    ``exp(i u d)`` as ``A[b] R[r]`` in one matrix product, and the hysteretic real-axis part (band-limited in
    ``d``) is interpolated from a grid of pi / (8 B) by 20-point Lagrange stencils: every history within 1e-11
    of its largest value of the evaluation term by term. (The uniform record's wheels summed per side: the next
    test.)"""
    import fourail.track_response.fixed_points as fp

    monkeypatch.setattr(fp, "_uniform", lambda t: False)
    fast = _histories(rough_bogie)
    monkeypatch.setattr(residues.PreparedBlock, "_gridded", lambda self, offsets: False)
    monkeypatch.setattr(sums, "real_contribution_row_contracted", contour._real_row_contracted)
    monkeypatch.setattr(sums, "_progression_product", lambda u, node, ds, ramps=None: None)
    direct = _histories(rough_bogie)
    for name in ("rail_displacement", "rail_velocity", "rail_acceleration", "pad_force", "ballast_force",
                 "sleeper_velocity"):
        a, b = getattr(fast, name), getattr(direct, name)
        assert np.max(np.abs(a - b)) <= 1e-11 * np.max(np.abs(b)), name


def test_progression_product_equals_the_exponentials():
    """``exp(i d u^T) @ node`` for a run of offsets either way from the load, poles of the matching half plane,
    with and without the ramps kept from earlier runs of the same step."""
    rng = np.random.default_rng(3)
    for sign in (1, -1):
        u = rng.uniform(-300, 300, 400) + 1j * sign * rng.uniform(0.01, 150, 400)
        node = rng.normal(size=(400, 3)) + 1j * rng.normal(size=(400, 3))
        ds = sign * (0.013 + 0.0021 * np.arange(3001))
        ramps = {}  # the ramps of a step, reused by later runs of it (a shorter one takes the first rows)
        for d in (ds, ds[::-1], ds, ds[:900]):
            ref = np.exp(1j * np.multiply.outer(d, u)) @ node
            for cache in (None, ramps):
                got = sums._progression_product(u, node, d, cache)
                assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))
        assert len(ramps) == 1  # one step outwards from the load, whichever order the run comes in
    assert sums._progression_product(u, node, np.sort(rng.uniform(0, 1, 100))) is None


def test_runs_of_one_step_together_equal_the_exponentials():
    """`pole_runs`: runs of one step and their own columns, short and long, starting near and far from the load,
    in shared products: each equal to ``exp(i d u^T) @ node_j`` to 1e-12 of its largest value (a far run keeps
    only the slowly decaying nodes; what it leaves out is below 1e-17 of the largest weight), with the ramps
    kept in the cache of a first call."""
    from fourail.receptance.fields import pole_runs

    rng = np.random.default_rng(5)
    for sign in (1, -1):
        u = rng.uniform(-300, 300, 400) + 1j * sign * rng.uniform(0.001, 150, 400)
        node = rng.normal(size=(400, 5)) + 1j * rng.normal(size=(400, 5))
        h = sign * 0.0021
        # offsets within 6.5 m: beyond, the reference's own exponentials lose 1e-12 (|u d| ~ 2000 radians)
        starts = sign * np.array([0.0, 0.013, 2.5, 6.3, 4.0])
        lengths = np.array([3001, 17, 1060, 5, 1200])
        ramps: dict = {}
        for cache in (ramps, ramps, None):
            got = pole_runs(u, node, starts, lengths, h, cache)
            for j, v in enumerate(got):
                d = starts[j] + h * np.arange(lengths[j])
                ref = np.exp(1j * np.multiply.outer(d, u)) @ node[:, j]
                assert v.shape == (lengths[j],)
                assert np.max(np.abs(v - ref)) <= 1e-12 * np.max(np.abs(ref)), (sign, j)
        assert list(ramps) == [h]


def test_lagrange_stencil_reproduces_band_limited_functions():
    """20 nodes, the central interval, 8 samples per pi / B: exp(i v d) for |v| <= B to 1e-13."""
    B, h = 10.0, np.pi / (8 * 10.0)
    nodes = np.arange(-9, 11)
    t = np.linspace(0.0, 1.0, 101)
    lag = _lagrange(t, nodes)
    assert np.allclose(lag.sum(axis=1), 1.0, atol=1e-14, rtol=0)
    for v in (-B, -3.7, 0.0, 5.1, B):
        exact = np.exp(1j * v * h * t)
        interp = lag @ np.exp(1j * v * h * nodes)
        assert np.max(np.abs(interp - exact)) <= 1e-13


def test_the_pass_by_memory_estimate_bounds_the_measured_peak(rough_bogie):
    """`fourail.resources.estimate_passby` (checked before the solve) is not below the traced peak of the pass-by
    (the solve included): the prepared blocks of every sigma are held at once, ~ N orders^2."""
    import tracemalloc

    from fourail.resources import estimate_passby
    from fourail.track_response.fixed_points import check_passby, distinct_offsets

    case = rough_bogie
    a = [w.position for w in case.wheels]
    N = case.roughness.period_bays(case.track.sleeper_spacing)
    x, j, spb, (t0, dt, n, before, after) = check_passby(case.track, a, case.speed, case.harmonics, [0.3, 0.0],
                                                         [0, 1], period_bays=N)
    pts = np.concatenate([x, j * case.track.sleeper_spacing])
    samples = before + n + after
    estimate = estimate_passby(samples, pts.size, len(a), distinct_offsets(pts, a, case.speed * dt, samples), N,
                               2 * (case.harmonics + 8) + 1)
    tracemalloc.start()
    try:
        _histories(case)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= estimate


@pytest.mark.parametrize("below", [9e-10, 7e-10, 3e-10, 0.0, -3e-10, -7e-10])
def test_a_first_offset_just_off_a_whole_step_keeps_its_samples(below):
    """Found by the time-domain cross-check at 80 m/s: a first offset 6e-10 steps below a whole number of steps
    was put one step away (its fraction rounded to 1 - 1e-9 while the whole part stayed), shifting the history
    by one sample (0.4 % of the dynamic part). On a uniform grid the histories equal the distinct-offset path."""
    import fourail.track_response.fixed_points as fp
    from fourail.solver.interaction import InteractionSolver

    track = fourail.paper_track("viscous")
    c, dt, n = 80.0, 5e-5, 400
    res = InteractionSolver(track, (fourail.paper_wheel(),), speed=c, harmonics=8).solve()
    x = 0.3
    t0 = (x - (1200 - below) * c * dt) / c  # (x - c t0) / (c dt) = 1200 - below
    t = t0 + dt * np.arange(n)
    on_grid = fp.fixed_point_displacement(track, res, [x], t, extra_orders=4)[0]
    jitter = t.copy()
    jitter[1] += 1e-13  # not uniform: the distinct offsets, one by one
    reference = fp.fixed_point_displacement(track, res, [x], jitter, extra_orders=4)[0]
    assert np.max(np.abs(on_grid - reference)) <= 1e-9 * np.max(np.abs(reference))


def test_wheels_summed_on_each_side_equal_the_fields_at_exact_offsets(rough_bogie, monkeypatch):
    """The pole terms of the wheels ahead of a point (``d_l >= 0``) summed at the nearest one's offset with the
    phases ``exp(i (u - sigma beta0) s_l)``, those behind likewise, and the blocks' real-axis parts summed on one
    grid: equal, sample by sample, to the fields of each wheel and block evaluated at the exact offsets (one
    offset per call: the exponentials themselves) to 1e-12 of the peak; and to the wheel-by-wheel evaluation
    over runs of offsets (whose grids share a wheel's fraction of a step to 1e-9 of a step) to 1e-11."""
    import math

    import fourail.track_response.fixed_points as fp
    from fourail.receptance.fields import prepare_fields

    case = rough_bogie
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = fourail.solve(case)
    track, c, K, N, a = case.track, res.speed, res.harmonics, res.period_bays, res.positions
    L = track.sleeper_spacing
    b0 = 2 * math.pi / L
    x = np.array([0.3, 1.0])
    dt = L / (c * 100)
    t = (x.min() - 8 * L - a.max()) / c + dt * np.arange(int((x.max() - x.min() + 16 * L + 2.5) / (c * dt)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fast = fp.fixed_point_displacement(track, res, x, t, extra_orders=4)
    m, k, sig = np.arange(-K, K + 1), np.arange(-K - 4, K + 5), np.arange(N) / N
    Q = res.coefficients * np.exp(-1j * (m[None, None, :] + sig[:, None, None]) * b0 * a[None, :, None])
    rw = np.exp(1j * b0 * np.multiply.outer(k[None, :] + sig[:, None], x))
    d = x[:, None, None] - a[None, :, None] - c * t[None, None, :]
    prep = prepare_fields(track, c, sig, k, m, d.ravel(), np.swapaxes(Q, 1, 2), None, row_weights=rw)
    peak = np.max(np.abs(fast))
    for it in sorted({0, 150, t.size // 2, t.size // 2 + 37, t.size - 1,
                      *np.random.default_rng(3).integers(0, t.size, 25).tolist()}):
        exact = np.zeros(x.size, dtype=complex)
        for ix in range(x.size):
            for il in range(a.size):
                dl = d[ix, il, it]
                for n, F in enumerate(prep.at(np.array([dl]), [ix], [il])):
                    exact[ix] += F[0, 0, 0] * np.exp(-1j * sig[n] * b0 * dl)
        assert np.max(np.abs(fast[:, it] - exact.real)) <= 1e-12 * peak, it
    monkeypatch.setattr(fp, "_uniform", lambda t: False)  # run by run, wheel by wheel
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        runs = fp.fixed_point_displacement(track, res, x, t, extra_orders=4)
    assert np.max(np.abs(fast - runs)) <= 1e-11 * peak


def test_wheel_sum_jobs_cover_every_wheel_once_per_sample():
    """Each (point, sample) sees every wheel in exactly one job, on the side of its offset's sign, and each job's
    reference is its wheel nearest the point."""
    import fourail.track_response.fixed_points as fp

    a = np.array([0.0, -2.5, -12.5, -15.0, -15.0])
    x = np.array([0.3, -14.0])
    t = np.linspace(-1.0, 2.0, 301)
    d = x[:, None, None] - a[None, :, None] - 10.0 * t[None, None, :]
    seen = np.zeros(d.shape, dtype=int)
    for ix, first, stop, h, ls, ref in fp._wheel_sum_jobs(d):
        block = d[ix, ls, first:stop]
        assert np.all(block >= 0) if h == 1 else np.all(block < 0)
        assert ref in ls and np.all(np.abs(d[ix, ref, first:stop]) <= np.abs(block).min(axis=0) + 1e-12)
        seen[ix, ls, first:stop] += 1
    assert np.all(seen == 1)


def test_a_block_left_to_the_quadrature_joins_the_wheel_sums(rough_bogie, monkeypatch):
    """A block whose poles fail the completeness guard is evaluated by the wavenumber quadrature, in full and
    wheel by wheel, beside the other blocks' wheel sums and summed real-axis grid: the record as with every
    block by residues, to the quadrature's accuracy (1e-8 of the peak here), with the fallback warning. (A
    short record: the quadrature at every offset is slow.)"""
    import fourail.receptance.fields as fields
    import fourail.track_response.fixed_points as fp
    from fourail.errors import ReceptanceFallbackWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = fourail.solve(rough_bogie)
    track, c, L = rough_bogie.track, res.speed, rough_bogie.track.sleeper_spacing
    x = np.array([0.3])
    t = (0.3 - 1.25) / c + L / (c * 40) * np.arange(-24, 24)  # the point between the two wheels
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reference = fp.fixed_point_displacement(track, res, x, t, extra_orders=4)
    real = fields.evaluate_blocks

    def one_failed(specs, *args, **kwargs):
        out = real(specs, *args, **kwargs)
        return [(None, None) if i == 1 else b for i, b in enumerate(out)]

    monkeypatch.setattr(fields, "evaluate_blocks", one_failed)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        got = fp.fixed_point_displacement(track, res, x, t, extra_orders=4)
    assert any(issubclass(w.category, ReceptanceFallbackWarning) for w in caught)
    assert np.max(np.abs(got - reference)) <= 1e-8 * np.max(np.abs(reference))
