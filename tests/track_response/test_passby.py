"""Pass-by responses at fixed points: equilibrium of the support reaction, the quasi-static limit, bad input."""

from __future__ import annotations

import dataclasses
import json
import warnings

import numpy as np
import pytest

from fourail.settings import SolverSettings
import fourail
from fourail.cli import main
from fourail.receptance.transfer import transfer_receptance
from fourail.track_response.fixed_points import passby
from fourail.errors import InputError

L, W = 0.6, 100e3


def _eb(track):
    return dataclasses.replace(track, rail=dataclasses.replace(track.rail, theory="euler-bernoulli"))


@pytest.fixture(scope="module")
def eb_pass():
    tr = _eb(fourail.paper_track("viscous"))
    res = fourail.InteractionSolver(tr, fourail.paper_wheel(), speed=40.0, harmonics=6).solve()
    return tr, passby(tr, res, [0.3], [0, 1])


def test_equilibrium_of_the_ballast_force(eb_pass):
    """int F_B dt over the pass = L W / c (the mean support reaction carries the load): 1e-5 (Euler-Bernoulli rail)."""
    _, p = eb_pass
    dt = p.time_s[1] - p.time_s[0]
    for i in range(2):
        assert p.ballast_force[i].sum() * dt == pytest.approx(L * W / 40.0, rel=1e-5)
        assert p.pad_force[i].sum() * dt == pytest.approx(L * W / 40.0, rel=1e-5)


@pytest.fixture(scope="module")
def timoshenko_k10():
    track = fourail.paper_track("viscous")
    return track, fourail.InteractionSolver(track, [fourail.paper_wheel()], speed=40.0, harmonics=10).solve()


def test_equilibrium_on_the_timoshenko_rail(timoshenko_k10):
    """Timoshenko rail: int F_B dt of two sleepers = L W / c to 1e-6 (measured <= 4e-7), with 8 and 20 extra
    response orders alike (1e-7 apart; 1.2e-4 apart before the truncated orders' share of the kink at the sleeper
    was restored, 2.9e-4 off). The record runs 150 bays either side: the rail still rings when a 30-bay record
    ends (waves of 120-180 Hz at 2e-4..8e-4 of the peak, decaying ~0.6 dB/m), whose missing integral is 3e-6 of
    the ballast and 3e-5 of the pad impulse there, 2e-7 at 150 bays.

    The pad's dashpot passes the viscous shear's relaxation after each passage (1.6 us, shorter than a sample):
    the samples are the exact values, the one on the passage the value just before it, so the sum of the pad
    force misses at most ``c_P |Delta| dt / 2`` per passage (``Delta = c P / kappa G A``), 1.5e-5 of the impulse
    at 76 samples per bay, 9e-6 at 124 (measured 1.35e-5 and 8.4e-6)."""
    track, res = timoshenko_k10
    rail, pad = track.rail, track.support.pad
    jump = 40.0 * W / (rail.shear_coefficient * rail.shear_modulus * rail.area)
    dashpot = track.damping.dashpot(float(np.real(pad.stiffness)), pad.loss_factor)
    ballast, pads = [], []
    for extra in (8, 20):
        p = passby(track, res, [], [0, 3], extra_orders=extra, margin_bays=150)
        dt = p.time_s[1] - p.time_s[0]
        ballast.append(p.ballast_force.sum(axis=1) * dt / (L * W / 40.0) - 1.0)
        pads.append(p.pad_force.sum(axis=1) * dt / (L * W / 40.0) - 1.0)
        assert np.abs(pads[-1]).max() < 1e-6 + dashpot * jump * dt / 2 / (L * W / 40.0), (pads, dt)
    ballast = np.array(ballast)
    assert np.abs(ballast).max() < 1e-6, ballast
    assert np.abs(ballast[0] - ballast[1]).max() < 3e-7, ballast


def test_the_cusp_under_the_wheel_does_not_alias_into_the_support_forces(timoshenko_k10):
    """The Timoshenko rail's shear cusp under the wheel (dw/dt jumps by -c P/(kappa G A) as it passes) is taken
    out of the sampled record before the support filter: int F_B dt no longer depends on the time step
    (38 and 152 samples per bay, 100-bay records: 6e-8 apart; 5.6e-6 = (dt_38^2 - dt_152^2) c W/(12 kappa G A)
    / (L W/(c k_s)) before), nor does the ballast force history (1.0e-5 of its peak apart at the common
    instants, 3.0e-4 before)."""
    track, res = timoshenko_k10
    coarse, fine = (passby(track, res, [], [0], samples_per_bay=spb, margin_bays=100) for spb in (38, 152))
    impulse = [p.ballast_force[0].sum() * (p.time_s[1] - p.time_s[0]) / (L * W / 40.0) for p in (coarse, fine)]
    assert abs(impulse[0] - impulse[1]) < 3e-7, impulse
    np.testing.assert_allclose(coarse.time_s, fine.time_s[::4], rtol=0, atol=1e-12)
    peak = fine.ballast_force[0].max()
    assert np.abs(coarse.ballast_force[0] - fine.ballast_force[0][::4]).max() < 5e-5 * peak


def test_the_record_end_does_not_spike_the_acceleration(timoshenko_k10):
    """Viscous damping: the rail still rings when the record ends (1e-2 of the peak acceleration), and the FFT
    derivatives see the record extended by two bays, so its last bay is no louder than the two before it
    (0.72 against 1.0 % of the peak; 18.5 % when the derivative met the record's abrupt end)."""
    track, res = timoshenko_k10
    p = passby(track, res, [0.3], [])
    spb = round(L / (40.0 * (p.time_s[1] - p.time_s[0])))
    acc = np.abs(p.rail_acceleration[0])
    assert acc[-spb:].max() < 1.5 * acc[-3 * spb:-spb].max(), (acc[-spb:].max(), acc[-3 * spb:-spb].max())


def test_sleepers_differ_by_the_passage_time(eb_pass):
    """Sleeper 1 sees what sleeper 0 saw L/c earlier (smooth rail, one wheel): 1e-6 of the peak."""
    _, p = eb_pass
    shift = round((L / 40.0) / (p.time_s[1] - p.time_s[0]))
    f0, f1 = p.ballast_force
    np.testing.assert_allclose(f1[shift:], f0[:-shift], atol=1e-6 * f0.max())


def test_dynamic_amplification_and_passages(eb_pass):
    """Peak ballast force a few per cent above the static influence-line peak; rail peak at the passage."""
    _, p = eb_pass
    amp = p.ballast_force[0].max() / p.static_ballast_force[0]
    assert 1.0 < amp < 1.2
    t_peak = p.time_s[np.argmax(p.rail_displacement[0])]
    assert abs(t_peak - p.passage_times(0.3)[0]) < 0.2 * L / 40.0


def test_quasi_static_limit():
    """c -> 0 (2 m/s): rail displacement at mid-span is the static influence line W alpha(x, a + ct; 0) within 1 %."""
    tr = fourail.paper_track("viscous")
    res = fourail.InteractionSolver(tr, fourail.paper_wheel(), speed=2.0, harmonics=4).solve()
    p = passby(tr, res, [0.3], [], margin_bays=12, samples_per_bay=16)
    ref = W * transfer_receptance(tr, [0.0], 0.3, 2.0 * p.time_s)[0].real
    np.testing.assert_allclose(p.rail_displacement[0], ref, atol=1e-2 * ref.max())


def test_bad_input():
    tr = fourail.paper_track("viscous")
    res = fourail.InteractionSolver(tr, fourail.paper_wheel(), speed=40.0, harmonics=2).solve()
    with pytest.raises(InputError, match="--positions"):
        passby(tr, res, [1e6], [])
    with pytest.raises(InputError, match="--sleepers"):
        passby(tr, res, [], [0.5])
    with pytest.raises(InputError, match="--sleepers"):
        passby(tr, res, [], [100000])


def test_cli_passby_json_and_errors(tmp_path, capsys):
    case = tmp_path / "c.toml"
    case.write_text('[track]\ndamping = "viscous"\n[motion]\nspeed = 40.0\n[solver]\nharmonics = 3\n')
    assert main(["passby", str(case), "--positions", "0,0.3", "--sleepers", "0", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [r["x_m"] for r in data["rail"]] == [0.0, 0.3]
    assert len(data["rail"][0]["displacement_m"]) == len(data["time_s"])
    s = data["sleepers"][0]
    assert s["index"] == 0 and s["peak_ballast_force_n"] == pytest.approx(max(s["ballast_force_n"]))
    assert main(["passby", str(case), "--positions", "1e9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("fourail: error:") and "--positions" in err[0]


@pytest.mark.parametrize("damping", ["hysteretic", "viscous", "constant"])
def test_contracted_fields_equal_the_contracted_blocks(damping):
    """quasi_receptance_fields = quasi_receptance_blocks @ weights (rounding: 1e-12), every damping and sigma."""
    from fourail.receptance.fields import quasi_receptance_fields
    from fourail.receptance.moving import quasi_receptance_blocks

    tr = fourail.paper_track(damping)
    m, k = np.arange(-4, 5), np.arange(-7, 8)
    d = np.array([-3.1, -0.2, 0.0, 0.25, 2.0])
    sig = [0.0, 0.5, 0.3]
    rng = np.random.default_rng(3)
    w = rng.normal(size=(3, m.size, 2)) + 1j * rng.normal(size=(3, m.size, 2))
    for E, F, wi in zip(quasi_receptance_blocks(tr, 40.0, sig, k, m, d),
                        quasi_receptance_fields(tr, 40.0, sig, k, m, d, w), w):
        ref = E @ wi
        np.testing.assert_allclose(F, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_cli_passby_out_writes_csv_and_plots(tmp_path, capsys):
    from fourail.export import read_csv_columns

    case = tmp_path / "c.toml"
    case.write_text('[track]\ndamping = "viscous"\n[motion]\nspeed = 40.0\n[solver]\nharmonics = 2\n')
    out = tmp_path / "pb"
    assert main(["passby", str(case), "--positions", "0.3", "--sleepers", "0", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "peak ballast force" in text
    cols = read_csv_columns(out / "passby.csv")
    assert "time_s" in cols and "ballast_force_0_n" in cols
    # every history, velocities included, each described as what it is
    assert {"rail_velocity_0_m_s", "sleeper_velocity_0_m_s", "sleeper_acceleration_0_m_s2",
            "sleeper_displacement_0_m"} <= set(cols)
    header = (out / "passby.csv").read_text().split("\ntime_s")[0]
    assert "sleeper j = 0: sleeper displacement, downwards positive" in header
    for name in ("rail_displacement.png", "ballast_force.png", "bands.png"):
        assert (out / name).stat().st_size > 0


@pytest.mark.parametrize("damping, method", [("hysteretic", "residues"), ("viscous", "residues"),
                                             ("constant", "residues"), ("constant", "quadrature")])
def test_row_contracted_fields_equal_the_contracted_fields(damping, method):
    """row_weights: sum_i rw[i, x] exp(-i k_i beta0 d) F[d][i, q] formed at the poles equals it formed from the
    fields (rounding: 1e-12), every damping, sigma = 0, 1/2 and 0.3, offsets on both sides (and the quadrature path)."""
    from fourail.receptance.fields import quasi_receptance_fields

    tr = fourail.paper_track(damping)
    m, k = np.arange(-3, 4), np.arange(-6, 7)
    d = np.array([-2.9, -0.1, 0.0, 0.35, 1.7])
    sig = [0.0, 0.5, 0.3]
    rng = np.random.default_rng(5)
    w = rng.normal(size=(3, m.size, 2)) + 1j * rng.normal(size=(3, m.size, 2))
    rw = rng.normal(size=(3, k.size, 3)) + 1j * rng.normal(size=(3, k.size, 3))
    ph = np.exp(-1j * np.multiply.outer(d, k * tr.beta0))[:, :, None]
    kw = dict(settings=SolverSettings(method=method, rtol=1e-10))
    for F, G, r in zip(quasi_receptance_fields(tr, 40.0, sig, k, m, d, w, **kw),
                       quasi_receptance_fields(tr, 40.0, sig, k, m, d, w, row_weights=rw, **kw), rw):
        ref = np.einsum("diq,ix->dxq", F * ph, r)
        np.testing.assert_allclose(G, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("rows_contracted", [False, True])
def test_fields_of_a_block_failing_the_guard_come_from_the_quadrature(monkeypatch, rows_contracted):
    """A block whose poles fail the completeness guard ((None, None)) is computed by the quadrature with a
    ReceptanceFallbackWarning, as the blocks are: the same fields as the residues (two methods: 1e-7 of the
    largest), never None."""
    import fourail.receptance.fields as fields_module
    from fourail.errors import ReceptanceFallbackWarning

    tr = fourail.paper_track("hysteretic")
    m, k = np.arange(-3, 4), np.arange(-6, 7)
    d = np.array([-1.3, 0.0, 0.4])
    sig = [0.0, 0.3]
    rng = np.random.default_rng(7)
    w = rng.normal(size=(2, m.size, 2)) + 1j * rng.normal(size=(2, m.size, 2))
    kw = {"row_weights": rng.normal(size=(2, k.size, 2)) + 0j} if rows_contracted else {}
    good = fields_module.quasi_receptance_fields(tr, 40.0, sig, k, m, d, w, **kw)
    real = fields_module.evaluate_blocks

    def losing_the_second(specs, *args, **kwargs):
        out = real(specs, *args, **kwargs)
        return [(None, None) if s.sigma == 0.3 else res for s, res in zip(specs, out)]

    monkeypatch.setattr(fields_module, "evaluate_blocks", losing_the_second)
    with pytest.warns(ReceptanceFallbackWarning, match="sigma = 0.3"):
        again = fields_module.quasi_receptance_fields(tr, 40.0, sig, k, m, d, w, **kw)
    for F, G in zip(good, again):
        assert G is not None
        np.testing.assert_allclose(G, F, rtol=0, atol=1e-7 * np.abs(F).max())


def test_hysteretic_odd_part_does_not_vanish_at_creeping_speed():
    """docs/theory.md §8: the hysteretic field around a moving static load has an odd, 1/d part that does not
    depend on the speed: the rail ahead of the wheel is lifted 6x more than with constant damping, at 1 and 5 m/s
    alike; a record too coarse for any band of 20 Hz-5 kHz says so instead of failing."""
    lows = {}
    for kind, c in (("hysteretic", 5.0), ("hysteretic", 1.0), ("constant", 5.0)):
        track = fourail.paper_track(damping=kind)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fourail.errors.TruncationWarning)
            res = fourail.InteractionSolver(track, fourail.paper_wheel(), c, 10).solve()
        pb = passby(track, res, [0.3], [], samples_per_bay=16)
        lows[kind, c] = float(pb.rail_displacement.min())
        if c == 1.0:  # 16 samples per bay at 1 m/s: Nyquist 13 Hz
            assert pb.band_numbers.size == 0 and any("Nyquist" in n for n in pb.notes)
            assert pb.to_dict()["rail"][0]["velocity_band_db"] == []
    assert lows["hysteretic", 1.0] == pytest.approx(lows["hysteretic", 5.0], rel=1e-3)
    assert lows["hysteretic", 5.0] < 5.0 * lows["constant", 5.0] < 0.0
